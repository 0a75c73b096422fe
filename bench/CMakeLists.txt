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

# Live cameras on loopback: the RTSP test server (tests/live) runs in a child process so that
# live_bench's CPU use is the receiving side's only.
if(TARGET lookout_rtsp_test_server)
  add_executable(rtsp_test_server_main rtsp_test_server_main.cc)
  target_link_libraries(rtsp_test_server_main PRIVATE lookout_rtsp_test_server)
  lookout_target_defaults(rtsp_test_server_main)
  add_executable(live_bench live_bench.cc)
  target_link_libraries(live_bench PRIVATE lookout::core lookout_rtsp_test_server Threads::Threads)
  target_compile_definitions(live_bench PRIVATE
    LOOKOUT_RTSP_SERVER_MAIN="$<TARGET_FILE:rtsp_test_server_main>")
  add_dependencies(live_bench rtsp_test_server_main)
  lookout_target_defaults(live_bench)
endif()
