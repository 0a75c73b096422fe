# Fuzz harnesses of the parsers of outside input (README.md here). In every build each one is a
# test run over its seeds and kept findings (fuzz_replay_main.cc); with LOOKOUT_FUZZ (clang)
# each is a libFuzzer binary that scripts/fuzz.sh runs.
set(seeds ${CMAKE_CURRENT_SOURCE_DIR}/seeds)
set(findings ${CMAKE_CURRENT_SOURCE_DIR}/findings)
set(scenarios ${PROJECT_SOURCE_DIR}/resources/scenarios)

# lookout_add_fuzzer(NAME name LINK layers... INPUTS files or folders...): <name>_fuzz from
# <name>_fuzz.cc, linking only the layers it parses with, so a fuzz build compiles no more.
function(lookout_add_fuzzer)
  cmake_parse_arguments(ARG "" "NAME" "LINK;INPUTS" ${ARGN})
  set(target ${ARG_NAME}_fuzz)
  add_executable(${target} ${ARG_NAME}_fuzz.cc)
  target_link_libraries(${target} PRIVATE ${ARG_LINK})
  lookout_target_defaults(${target})
  if(LOOKOUT_FUZZ)
    target_link_options(${target} PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${target} PRIVATE fuzz_replay_main.cc)
  endif()
  set(inputs ${ARG_INPUTS})
  if(EXISTS ${findings}/${ARG_NAME})
    list(APPEND inputs ${findings}/${ARG_NAME})
  endif()
  add_test(NAME fuzz_replay.${ARG_NAME} COMMAND ${target} ${inputs})
  # scripts/fuzz.sh reads the same inputs, one per line.
  list(JOIN inputs "\n" lines)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/${target}.inputs "${lines}\n")
  set_tests_properties(fuzz_replay.${ARG_NAME} PROPERTIES LABELS fuzz)
endfunction()

lookout_add_fuzzer(NAME nmea LINK lookout::nav lookout::alert INPUTS ${seeds}/nmea)
lookout_add_fuzzer(NAME rig_yaml LINK lookout::calib
  INPUTS ${seeds}/rig_yaml ${scenarios}/calibration)
lookout_add_fuzzer(NAME options_yaml LINK lookout::pipeline INPUTS ${seeds}/options_yaml)
lookout_add_fuzzer(NAME scenario_yaml LINK lookout::sim INPUTS ${scenarios})
lookout_add_fuzzer(NAME recording_files LINK lookout::io
  INPUTS ${seeds}/recording_yaml ${seeds}/frames_csv)
lookout_add_fuzzer(NAME surveyed_csv LINK lookout::calib INPUTS ${seeds}/surveyed_csv)
lookout_add_fuzzer(NAME source_spec LINK lookout::live lookout::bridge INPUTS ${seeds}/source_spec)
lookout_add_fuzzer(NAME matroska LINK lookout::io INPUTS ${seeds}/matroska)
target_compile_definitions(matroska_fuzz PRIVATE
  LOOKOUT_MATROSKA_RECORDING="${CMAKE_CURRENT_SOURCE_DIR}/matroska_recording")
