#pragma once

#include <string>

namespace lookout::gui {

// Empty when the X display in $DISPLAY offers GLX with a frame buffer configuration VTK can
// draw into, else what is missing. VTK's X render window aborts the process in that case, so
// ask here first. Opens and closes a display connection of its own.
std::string GlxProblem();

}  // namespace lookout::gui
