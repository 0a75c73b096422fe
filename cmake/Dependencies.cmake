# Every third-party dependency is found here, once (GUIDE §8). All come from Debian 12 packages
# installed by scripts/install-deps.sh; nothing is downloaded at build time.
find_package(Threads REQUIRED)
find_package(OpenCV 4 REQUIRED COMPONENTS core imgproc imgcodecs videoio calib3d aruco)
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
# Recordings are written with libav directly for kill-safety (src/core/io/recording_writer.cc).
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBAV REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil)
# Geodesy (WGS84 geodesics, local tangent planes): linked by nav/ only (src/core/nav/geodesy.cc).
# Debian 12 ships no CMake package configuration for it (only a find module outside CMake's
# path), so it is found through its pkg-config file.
pkg_check_modules(GEOGRAPHICLIB REQUIRED IMPORTED_TARGET geographiclib)
# The bridge network's gpsd input, through libgps (src/core/bridge/line_reader.cc).
pkg_check_modules(LIBGPS REQUIRED IMPORTED_TARGET libgps)
# Live cameras: RTSP and GStreamer pipelines read through appsink directly, with timeouts and
# bus errors OpenCV's GStreamer capture does not look at (src/core/live/gst_grabber.cc).
pkg_check_modules(GSTREAMER REQUIRED IMPORTED_TARGET gstreamer-1.0 gstreamer-app-1.0 gstreamer-video-1.0)

if(LOOKOUT_BUILD_GUI)
  # Multimedia: the alert tones (QSoundEffect, src/gui/alert_sound.cc), linked by src/gui only.
  find_package(Qt5 5.15 REQUIRED COMPONENTS Core Gui Widgets Concurrent Multimedia Test)
  # No GUISupportQt: the plan view renders offscreen and paints a QImage (src/gui/plan_view.h).
  find_package(VTK 9 REQUIRED COMPONENTS RenderingOpenGL2 RenderingCore RenderingAnnotation
               RenderingFreeType CommonCore)
  # Asked directly whether GLX is there before VTK, which aborts without it (src/gui/glx_probe.h).
  find_package(X11 REQUIRED)
  find_package(OpenGL REQUIRED COMPONENTS GLX)
endif()

if(LOOKOUT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()
if(LOOKOUT_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
