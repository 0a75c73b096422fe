# Checks, YAML fields, parameter tables, resources, thread hand-over: below everything.
lookout_add_core_layer(NAME util
  PUBLIC_LINK ${OpenCV_LIBS} Eigen3::Eigen Threads::Threads yaml-cpp)
target_include_directories(lookout_util SYSTEM PUBLIC ${OpenCV_INCLUDE_DIRS})
target_compile_definitions(lookout_util PRIVATE
  LOOKOUT_SOURCE_DATA_DIR="${PROJECT_SOURCE_DIR}/resources"
  LOOKOUT_INSTALL_DATA_DIR="${LOOKOUT_DATA_DIR}")
