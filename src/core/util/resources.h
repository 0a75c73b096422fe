#pragma once

#include <string>

namespace lookout {

// Absolute path of a bundled resource such as "scenarios/demo.yaml". Looks in
// $LOOKOUT_DATA_DIR, then the source tree's resources/ (a build tree), then the installed
// share/lookout. Throws lookout::Error listing the places searched when it is in none.
std::string ResourcePath(const std::string& relative);

// Folder for per-user generated data such as the demo recording:
// $XDG_DATA_HOME/lookout or ~/.local/share/lookout (created when missing).
std::string UserDataDir();

}  // namespace lookout
