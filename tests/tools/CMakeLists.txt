# Command-line tests: run the real `pitch` binary and check exit codes, messages and files.
add_executable(cli_test cli_test.cpp cli_runner.cpp)
target_link_libraries(cli_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE PITCH_BINARY="$<TARGET_FILE:pitch>")
add_dependencies(cli_test pitch)
gtest_discover_tests(cli_test PROPERTIES TIMEOUT 600)
# Crash-safe training: SIGKILL / SIGINT / SIGTERM and resume, full disk (docs/reliability.md).
add_executable(resume_test resume_test.cpp cli_runner.cpp)
target_link_libraries(resume_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(resume_test PRIVATE PITCH_BINARY="$<TARGET_FILE:pitch>")
add_dependencies(resume_test pitch)
gtest_discover_tests(resume_test PROPERTIES TIMEOUT 600)
