#pragma once

#include <filesystem>
#include <string>

namespace lookout::testing {

// A data set of ../shared/data (see its README) next to the source tree, else under
// /work/shared/data; empty when neither has it, so the test can skip.
inline std::string SharedData(const std::string& set) {
  namespace fs = std::filesystem;
  for (const std::string& root :
       {std::string(LOOKOUT_SHARED_DATA_DIR), std::string("/work/shared/data")}) {
    if (fs::is_directory(fs::path(root) / set)) return (fs::path(root) / set).string();
  }
  return "";
}

}  // namespace lookout::testing
