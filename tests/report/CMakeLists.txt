# pitch::report in process: the PNG writer, curve bands, evidence text, HTML escaping.
add_executable(report_tests png_file_test.cpp curve_bands_test.cpp evidence_text_test.cpp
  html_test.cpp)
target_link_libraries(report_tests PRIVATE pitch_report GTest::gtest_main)
gtest_discover_tests(report_tests PROPERTIES TIMEOUT 120)
# The decision report of real sweeps, in process (runs::run_sweep_request, report::write_report).
add_executable(report_sweeps_tests report_sweeps_test.cpp)
target_link_libraries(report_sweeps_tests PRIVATE pitch_report GTest::gtest_main)
target_include_directories(report_sweeps_tests PRIVATE ${CMAKE_SOURCE_DIR})
gtest_discover_tests(report_sweeps_tests PROPERTIES TIMEOUT 120)
# `pitch report` through the binary: its exit codes (docs/sweep_and_report.md).
add_executable(report_cli_tests report_cli_test.cpp ${CMAKE_SOURCE_DIR}/tests/cli/cli_runner.cpp)
target_link_libraries(report_cli_tests PRIVATE GTest::gtest_main)
target_include_directories(report_cli_tests PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(report_cli_tests PRIVATE PITCH_BINARY="$<TARGET_FILE:pitch>")
add_dependencies(report_cli_tests pitch)
gtest_discover_tests(report_cli_tests PROPERTIES TIMEOUT 120)
