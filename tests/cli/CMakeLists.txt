# Command-line tests: run the real `pitch` binary and check exit codes, messages and files
# (commands whose module has no test folder of its own: train, eval, simulate, render, sweep).
add_executable(cli_test cli_test.cpp simulate_cli_test.cpp team_cli_test.cpp replay_cli_test.cpp
  keepaway_cli_test.cpp
  cli_runner.cpp)
target_link_libraries(cli_test PRIVATE pitch_render GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(cli_test PRIVATE PITCH_BINARY="$<TARGET_FILE:pitch>")
add_dependencies(cli_test pitch)
gtest_discover_tests(cli_test PROPERTIES TIMEOUT 600)
# Crash-safe training: SIGKILL / SIGINT / SIGTERM and resume, full disk (docs/reliability.md).
add_executable(resume_test resume_test.cpp cli_runner.cpp)
target_link_libraries(resume_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(resume_test PRIVATE PITCH_BINARY="$<TARGET_FILE:pitch>")
add_dependencies(resume_test pitch)
gtest_discover_tests(resume_test PROPERTIES TIMEOUT 600)
# The run-directory layer against hostile input: the output-directory rule, escaping names,
# strict cross-checked readers, directories of killed commands (docs/reliability.md).
add_executable(rundir_test rundir_test.cpp cli_runner.cpp)
target_link_libraries(rundir_test PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_compile_definitions(rundir_test PRIVATE PITCH_BINARY="$<TARGET_FILE:pitch>")
add_dependencies(rundir_test pitch)
gtest_discover_tests(rundir_test PROPERTIES TIMEOUT 600)
# `pitch sweep` through the binary (docs/sweep_and_report.md).
add_executable(sweep_cli_tests sweep_cli_test.cpp cli_runner.cpp)
target_link_libraries(sweep_cli_tests PRIVATE GTest::gtest_main nlohmann_json::nlohmann_json)
target_include_directories(sweep_cli_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(sweep_cli_tests PRIVATE PITCH_BINARY="$<TARGET_FILE:pitch>"
                                                   $<$<BOOL:${MPI_FOUND}>:PITCH_TEST_MPI=1>)
add_dependencies(sweep_cli_tests pitch)
gtest_discover_tests(sweep_cli_tests PROPERTIES TIMEOUT 120)
