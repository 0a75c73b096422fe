#pragma once

#include <filesystem>
#include <string>

namespace lookout::testing {

// A data set of ../shared/data (see its README) next to the source tree, found through the
// CMake-given LOOKOUT_SHARED_DATA_DIR; empty when it is not there, so the test can skip.
inline std::string SharedData(const std::string& set) {
  const std::filesystem::path dir = std::filesystem::path(LOOKOUT_SHARED_DATA_DIR) / set;
  return std::filesystem::is_directory(dir) ? dir.string() : std::string();
}

}  // namespace lookout::testing
