# lookout_core: C++17, OpenCV, Eigen. No Qt at all (GUIDE §1); .ci/run proves it by building
# this library and its tests with LOOKOUT_BUILD_GUI=OFF, where Qt is never searched for.
set(core_dirs util geometry image detect stereo sim io live horizon calib track pipeline eval)
set(core_srcs)
foreach(dir ${core_dirs})
  file(GLOB dir_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cc)
  list(APPEND core_srcs ${dir_srcs})
endforeach()

lookout_add_library(NAME lookout_core ALIAS lookout::core
  SRCS ${core_srcs}
  PUBLIC_LINK ${OpenCV_LIBS} Eigen3::Eigen Threads::Threads yaml-cpp
  PRIVATE_LINK nlohmann_json::nlohmann_json PkgConfig::LIBAV PkgConfig::GSTREAMER)
target_include_directories(lookout_core SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(lookout_core PRIVATE
  LOOKOUT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/resources"
  LOOKOUT_INSTALL_DATA_DIR="${LOOKOUT_DATA_DIR}")
# The SSD search is the measurement's inner loop: let the compiler vectorise it.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/stereo/ssd_matcher.cc PROPERTIES COMPILE_OPTIONS "-O3")
# The scan lines vectorise at -O2 with the vectoriser on; -O3 is slower for them (the run split).
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/detect/salient_points.cc PROPERTIES COMPILE_OPTIONS "-ftree-vectorize")
