lookout_add_test(NAME cli_test SRCS cli_test.cc LINK lookout::core nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE LOOKOUT_CLI="$<TARGET_FILE:lookout>")
add_dependencies(cli_test lookout)
