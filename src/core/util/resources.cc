#include "core/util/resources.h"

#include "core/util/check.h"

#include <cstdlib>
#include <filesystem>
#include <vector>

namespace lookout {
namespace fs = std::filesystem;

std::string ResourcePath(const std::string& relative) {
  std::vector<fs::path> roots;
  if (const char* env = std::getenv("LOOKOUT_DATA_DIR")) roots.emplace_back(env);
  roots.emplace_back(LOOKOUT_SOURCE_DATA_DIR);
  roots.emplace_back(LOOKOUT_INSTALL_DATA_DIR);
  std::string searched;
  for (const fs::path& root : roots) {
    const fs::path candidate = root / relative;
    if (fs::exists(candidate)) return fs::absolute(candidate).string();
    searched += " " + candidate.string();
  }
  throw Error("resource '" + relative + "' not found; searched:" + searched +
              ". Set LOOKOUT_DATA_DIR to the folder holding scenarios/.");
}

std::string UserDataDir() {
  fs::path dir;
  if (const char* xdg = std::getenv("XDG_DATA_HOME"); xdg && *xdg) {
    dir = fs::path(xdg) / "lookout";
  } else if (const char* home = std::getenv("HOME"); home && *home) {
    dir = fs::path(home) / ".local" / "share" / "lookout";
  } else {
    dir = fs::temp_directory_path() / "lookout";
  }
  std::error_code ec;
  fs::create_directories(dir, ec);
  LOOKOUT_CHECK(!ec) << "cannot create the data folder " << dir.string() << ": " << ec.message();
  return dir.string();
}

}  // namespace lookout
