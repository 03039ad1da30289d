# `pitch check` through the binary: bad input is exit 2 (docs/checks.md).
add_executable(check_cli_test check_cli_test.cpp ${CMAKE_SOURCE_DIR}/tests/cli/cli_runner.cpp)
target_link_libraries(check_cli_test PRIVATE GTest::gtest_main)
target_include_directories(check_cli_test PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(check_cli_test PRIVATE PITCH_BINARY="$<TARGET_FILE:pitch>")
add_dependencies(check_cli_test pitch)
gtest_discover_tests(check_cli_test PROPERTIES TIMEOUT 300)
# `pitch check` in a CI pipeline: drift tiers, --set, -k, machine-dependent figures, device
# nodes never replaced, pitch diff writing nothing before it has read everything.
add_executable(check_ci_test check_ci_test.cpp ${CMAKE_SOURCE_DIR}/tests/cli/cli_runner.cpp)
target_link_libraries(check_ci_test PRIVATE GTest::gtest_main)
target_include_directories(check_ci_test PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(check_ci_test PRIVATE PITCH_BINARY="$<TARGET_FILE:pitch>")
add_dependencies(check_ci_test pitch)
gtest_discover_tests(check_ci_test PROPERTIES TIMEOUT 300)
# In process: golden files and path comparison (first divergence, edit and Frechet distances),
# the kind tables, and `pitch check` / `pitch diff` through check::run_checks and diff_runs.
add_executable(pitch_check_tests path_compare_test.cpp kind_tables_test.cpp
  check_goldens_test.cpp)
target_link_libraries(pitch_check_tests PRIVATE pitch::check GTest::gtest_main)
target_include_directories(pitch_check_tests PRIVATE ${CMAKE_SOURCE_DIR})
gtest_discover_tests(pitch_check_tests PROPERTIES TIMEOUT 300)
