#include "core/util/process_resources.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace lookout {

ProcessResources ReadProcessResources() {
  ProcessResources r;
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line)) {
    std::istringstream fields(line);
    std::string key;
    long value = 0;
    fields >> key >> value;
    if (key == "VmRSS:") r.rss_mib = value / 1024.0;  // kB
    if (key == "Threads:") r.threads = static_cast<int>(value);
  }
  std::error_code error;
  for (auto it = std::filesystem::directory_iterator("/proc/self/fd", error);
       !error && it != std::filesystem::directory_iterator(); it.increment(error)) {
    ++r.open_fds;
  }
  if (r.open_fds > 0) --r.open_fds;  // the directory listing's own descriptor
  return r;
}

}  // namespace lookout
