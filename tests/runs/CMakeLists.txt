# In-process tests of the run engine (pitch::runs): no binary spawned.
add_executable(pitch_runs_tests simulate_test.cpp)
target_link_libraries(pitch_runs_tests PRIVATE pitch::runs GTest::gtest_main)
target_include_directories(pitch_runs_tests PRIVATE ${CMAKE_SOURCE_DIR})
gtest_discover_tests(pitch_runs_tests PROPERTIES TIMEOUT 300)
