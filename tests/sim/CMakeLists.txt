add_executable(pitch_sim_tests
  ball_test.cpp
  box2d_timer_test.cpp
  determinism_test.cpp
  dribbler_test.cpp
  drive_test.cpp
  fault_test.cpp
  field_test.cpp
  match_state_test.cpp
  noise_test.cpp
  referee_test.cpp)
target_link_libraries(pitch_sim_tests PRIVATE pitch::sim box2d::box2d GTest::gtest_main)
target_include_directories(pitch_sim_tests PRIVATE ${CMAKE_SOURCE_DIR})
gtest_discover_tests(pitch_sim_tests)
