# pitch::stats: summaries, rank tests, Holm, power, bootstrap, Kaplan-Meier, comparisons.
add_executable(stats_tests stats_test.cpp robust_stats_test.cpp comparisons_test.cpp)
target_link_libraries(stats_tests PRIVATE pitch::stats GTest::gtest_main)
gtest_discover_tests(stats_tests PROPERTIES TIMEOUT 120)
