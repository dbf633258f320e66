# End-to-end tests of the `tras` command (exit codes, outputs).
tras_add_test(cli_test_cli test_cli.cpp)
target_link_libraries(cli_test_cli PRIVATE tras_util)
add_dependencies(cli_test_cli tras)
target_compile_definitions(cli_test_cli PRIVATE TRAS_BINARY="$<TARGET_FILE:tras>")
tras_add_test(cli_test_bad_input test_bad_input.cpp)
target_link_libraries(cli_test_bad_input PRIVATE tras_util)
add_dependencies(cli_test_bad_input tras)
target_compile_definitions(cli_test_bad_input PRIVATE TRAS_BINARY="$<TARGET_FILE:tras>")
