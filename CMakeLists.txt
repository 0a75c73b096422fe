cmake_minimum_required(VERSION 3.22)
# C is needed by find_package(VTK) (GUIDE §4).
project(Lookout VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Stereo-vision lookout assistant for ships")

option(LOOKOUT_BUILD_GUI "Build the Qt/VTK desktop application" ON)
option(LOOKOUT_BUILD_TESTS "Build the unit and integration tests" ON)
option(LOOKOUT_BUILD_BENCH "Build the benchmarks" ON)
option(LOOKOUT_WERROR "Treat compiler warnings as errors on our own targets" ON)
option(LOOKOUT_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(LOOKOUT_TSAN "Build with the thread sanitizer (scripts/test-sanitizers.sh)" OFF)
option(LOOKOUT_FUZZ "Build the parsers' fuzz harnesses for libFuzzer (clang; scripts/fuzz.sh)" OFF)
if(LOOKOUT_FUZZ AND NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "LOOKOUT_FUZZ needs clang (CXX=clang++); libFuzzer is clang's")
endif()
if((LOOKOUT_SANITIZE OR LOOKOUT_FUZZ) AND LOOKOUT_TSAN)
  message(FATAL_ERROR "LOOKOUT_TSAN cannot be combined with the address sanitizer")
endif()

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
  set(CMAKE_C_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH "${CMAKE_CURRENT_SOURCE_DIR}/cmake")
include(Dependencies)
include(Helpers)

# Where the installed program finds its bundled scenarios; the build tree uses the source tree.
set(LOOKOUT_DATA_DIR "${CMAKE_INSTALL_FULL_DATADIR}/lookout")

if(LOOKOUT_BUILD_TESTS)
  enable_testing()
endif()

add_subdirectory(src)
if(LOOKOUT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
if(LOOKOUT_BUILD_BENCH)
  add_subdirectory(bench)
endif()

install(DIRECTORY resources/scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/lookout)
include(Packaging)
