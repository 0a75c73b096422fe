# The build enforces the layers (GUIDE §1): a core layer compiles against the headers of the
# layers it links and no others (cmake/Helpers.cmake, include roots). Two probes in the track
# layer, built only by these tests: one includes a layer below (stereo) and must compile, one
# includes a layer above (pipeline, the cycle issue 17 removed) and must fail on that include.
foreach(probe allowed upward)
  add_library(track_probe_${probe} OBJECT EXCLUDE_FROM_ALL track_${probe}_include.cc)
  target_link_libraries(track_probe_${probe} PRIVATE lookout::track)
  lookout_target_defaults(track_probe_${probe})
  add_test(NAME structure_track_${probe}_include
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target track_probe_${probe})
  # Both build in the one build tree: never two at a time.
  set_tests_properties(structure_track_${probe}_include PROPERTIES RESOURCE_LOCK build_tree)
endforeach()
# gcc says "No such file or directory", clang "file not found".
set_tests_properties(structure_track_upward_include PROPERTIES
  PASS_REGULAR_EXPRESSION "core/pipeline/frame_result.h'?:? (No such file or directory|file not found)")
