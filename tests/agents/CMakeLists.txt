add_executable(pitch_agents_tests
  drivers_test.cpp)
target_link_libraries(pitch_agents_tests PRIVATE pitch::agents GTest::gtest_main)
gtest_discover_tests(pitch_agents_tests)
