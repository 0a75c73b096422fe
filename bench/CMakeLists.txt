# Benchmarks (Google Benchmark). Speed is measured here, never asserted in unit tests.
function(lookout_add_bench name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE lookout::core benchmark::benchmark)
  lookout_target_defaults(${name})
endfunction()

lookout_add_bench(sim_bench)
lookout_add_bench(preprocess_bench)
lookout_add_bench(measurement_bench)
lookout_add_bench(tracker_bench)
lookout_add_bench(horizon_bench)

# Accuracy against ground truth: a plain program printing tables (not a timing benchmark).
add_executable(measurement_accuracy measurement_accuracy.cc)
target_link_libraries(measurement_accuracy PRIVATE lookout::core nlohmann_json::nlohmann_json)
target_compile_definitions(measurement_accuracy PRIVATE
  LOOKOUT_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
lookout_target_defaults(measurement_accuracy)

# Plan view render time and the display while playing: need the GUI and an X server (xvfb-run).
if(LOOKOUT_BUILD_GUI)
  foreach(name plan_view_bench display_bench)
    add_executable(${name} ${name}.cc)
    target_link_libraries(${name} PRIVATE lookout::gui)
    lookout_target_defaults(${name})
  endforeach()
endif()
