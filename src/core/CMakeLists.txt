# lookout_core: C++17, OpenCV, Eigen. No Qt at all (GUIDE §1); .ci/run proves it by building
# these libraries and their tests with LOOKOUT_BUILD_GUI=OFF, where Qt is never searched for.
#
# One static library per folder, lower layers first; each links only the layers named in its
# folder's CMakeLists.txt, and sees only their headers (cmake/Helpers.cmake, include roots), so
# an upward #include does not compile. docs/ARCHITECTURE.md lists the layers in this order.
set(LOOKOUT_CORE_LAYERS
    util geometry image detect stereo calib io nav horizon sim live track fusion alert bridge pipeline eval)
# tests/core builds a test binary per layer, in the same order.
set_property(GLOBAL PROPERTY LOOKOUT_CORE_LAYERS ${LOOKOUT_CORE_LAYERS})
foreach(layer ${LOOKOUT_CORE_LAYERS})
  add_subdirectory(${layer})
endforeach()

# The umbrella the CLI, the GUI, the tests and the benchmarks link.
add_library(lookout_core INTERFACE)
add_library(lookout::core ALIAS lookout_core)
list(TRANSFORM LOOKOUT_CORE_LAYERS PREPEND lookout_ OUTPUT_VARIABLE layer_targets)
target_link_libraries(lookout_core INTERFACE ${layer_targets})
