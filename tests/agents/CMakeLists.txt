add_executable(pitch_agents_tests
  area_grid_test.cpp
  ball_finding_test.cpp
  drivers_test.cpp
  macro_action_test.cpp
  shoot_test.cpp
  confrontation_test.cpp
  wheel_control_test.cpp keepaway_test.cpp with_ball_test.cpp team_dribbler_test.cpp
  team_features_test.cpp)
target_link_libraries(pitch_agents_tests PRIVATE pitch::agents GTest::gtest_main)
gtest_discover_tests(pitch_agents_tests)
