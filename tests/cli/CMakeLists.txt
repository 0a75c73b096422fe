lookout_add_test(NAME cli_test SRCS cli_test.cc LINK lookout::core nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE LOOKOUT_CLI="$<TARGET_FILE:lookout>")
add_dependencies(cli_test lookout)

# Two minutes of live input: alone, as the live cameras' tests are.
lookout_add_test(NAME cli_soak_test SERIAL SRCS soak_test.cc LINK nlohmann_json::nlohmann_json
  LABELS live)
target_compile_definitions(cli_soak_test PRIVATE LOOKOUT_CLI="$<TARGET_FILE:lookout>")
add_dependencies(cli_soak_test lookout)
