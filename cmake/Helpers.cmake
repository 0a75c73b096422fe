# Target helpers in the manner of COLMAP's CMakeHelper.cmake: one place sets warnings,
# sanitizers and include paths for every target of ours.

function(lookout_target_defaults target)
  target_compile_features(${target} PUBLIC cxx_std_17)
  if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
    if(LOOKOUT_WERROR)
      target_compile_options(${target} PRIVATE -Werror)
    endif()
  endif()
  if(LOOKOUT_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# lookout_add_library(NAME name ALIAS alias SRCS ... PUBLIC_LINK ... PRIVATE_LINK ...)
function(lookout_add_library)
  cmake_parse_arguments(ARG "" "NAME;ALIAS" "SRCS;PUBLIC_LINK;PRIVATE_LINK" ${ARGN})
  add_library(${ARG_NAME} ${ARG_SRCS})
  add_library(${ARG_ALIAS} ALIAS ${ARG_NAME})
  target_include_directories(${ARG_NAME} PUBLIC ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${ARG_NAME} PUBLIC ${ARG_PUBLIC_LINK} PRIVATE ${ARG_PRIVATE_LINK})
  set_target_properties(${ARG_NAME} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  lookout_target_defaults(${ARG_NAME})
endfunction()

# lookout_add_test(NAME name SRCS ... LINK ...): one gtest binary, tests discovered by CTest.
function(lookout_add_test)
  cmake_parse_arguments(ARG "" "NAME" "SRCS;LINK" ${ARGN})
  add_executable(${ARG_NAME} ${ARG_SRCS})
  target_link_libraries(${ARG_NAME} PRIVATE ${ARG_LINK} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${ARG_NAME} PRIVATE
    LOOKOUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    LOOKOUT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  lookout_target_defaults(${ARG_NAME})
  gtest_discover_tests(${ARG_NAME} DISCOVERY_TIMEOUT 60
    PROPERTIES ENVIRONMENT "LOOKOUT_TEST_OUTPUT=${PROJECT_BINARY_DIR}/test-output")
endfunction()
