# Test support for live cameras (issue 8): a loopback RTSP server that plays a stereo pair, and
# its own test. Not product code. Without gst-rtsp-server the live tests are left out.
pkg_check_modules(GST IMPORTED_TARGET gstreamer-1.0 gstreamer-app-1.0 gstreamer-rtsp-server-1.0)
if(NOT GST_FOUND)
  message(STATUS "gstreamer-rtsp-server-1.0 not found: the live camera tests are not built")
  return()
endif()

add_library(lookout_rtsp_test_server STATIC demo_frames.cc frame_code.cc rtsp_test_server.cc)
# Users include "live/rtsp_test_server.h".
target_include_directories(lookout_rtsp_test_server PUBLIC ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(lookout_rtsp_test_server
  PUBLIC lookout::core ${OpenCV_LIBS}
  PRIVATE PkgConfig::GST Threads::Threads)
lookout_target_defaults(lookout_rtsp_test_server)

lookout_add_test(NAME live_rtsp_server_test SERIAL SRCS rtsp_test_server_test.cc
  LINK lookout_rtsp_test_server LABELS live)

# The live source and `lookout record` end to end against the server; runs the CLI.
lookout_add_test(NAME live_cameras_test SERIAL SRCS live_cameras_test.cc
  LINK lookout_rtsp_test_server Threads::Threads LABELS live)
target_compile_definitions(live_cameras_test PRIVATE LOOKOUT_CLI="$<TARGET_FILE:lookout>")
add_dependencies(live_cameras_test lookout)

# The RTSP soak's cameras (scripts/soak.sh --rtsp): a recording served as two network cameras.
add_executable(lookout_rtsp_camera_pair rtsp_camera_pair_main.cc)
target_link_libraries(lookout_rtsp_camera_pair PRIVATE lookout_rtsp_test_server lookout::io)
lookout_target_defaults(lookout_rtsp_camera_pair)
