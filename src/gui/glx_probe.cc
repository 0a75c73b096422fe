#include "gui/glx_probe.h"

#include <cstdlib>

// Xlib's macros (None, Bool, Status...) clash with Qt's names: this file includes no Qt.
#include <GL/glx.h>
#include <X11/Xlib.h>

namespace lookout::gui {

std::string GlxProblem() {
  const char* name = std::getenv("DISPLAY");
  const std::string display_name = name ? name : "";
  if (display_name.empty()) return "no X display to draw through (DISPLAY is not set)";
  Display* display = XOpenDisplay(nullptr);
  if (!display) return "cannot open the X display " + display_name;
  std::string problem;
  int error_base = 0, event_base = 0;
  if (!glXQueryExtension(display, &error_base, &event_base)) {
    problem = "the X display " + display_name + " offers no GLX (OpenGL)";
  } else {
    // What VTK asks for at the least: RGB and depth, drawn into a window.
    const int attributes[] = {GLX_DRAWABLE_TYPE,
                              GLX_WINDOW_BIT,
                              GLX_RENDER_TYPE,
                              GLX_RGBA_BIT,
                              GLX_RED_SIZE,
                              1,
                              GLX_GREEN_SIZE,
                              1,
                              GLX_BLUE_SIZE,
                              1,
                              GLX_DEPTH_SIZE,
                              1,
                              None};
    int count = 0;
    GLXFBConfig* configs = glXChooseFBConfig(display, DefaultScreen(display), attributes, &count);
    if (!configs || count == 0) {
      problem = "the X display " + display_name + " has no OpenGL frame buffer configuration";
    }
    if (configs) XFree(configs);
  }
  XCloseDisplay(display);
  return problem;
}

}  // namespace lookout::gui
