# Benchmarks (Google Benchmark). Speed is measured here, never asserted in unit tests.
function(lookout_add_bench name)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE lookout::core benchmark::benchmark)
  lookout_target_defaults(${name})
endfunction()

lookout_add_bench(sim_bench)
lookout_add_bench(preprocess_bench)
lookout_add_bench(measurement_bench)
