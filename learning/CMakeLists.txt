# pitch::learning — pure tabular RL: tables, update rules, policies, schedules,
# the episodic environment interface, the trainer, table files, textbook gridworlds.
add_library(pitch_learning
  algorithm.cpp
  atomic_file.cpp
  input_file.cpp
  gridworld.cpp
  schedule.cpp
  table_errors.cpp
  table_file.cpp
  learner.cpp
  linear_sarsa.cpp
  tabular_features.cpp
  tile_coding.cpp
  trainer.cpp
  trainer_team_linear.cpp
  weights_file.cpp)
add_library(pitch::learning ALIAS pitch_learning)
target_include_directories(pitch_learning PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_features(pitch_learning PUBLIC cxx_std_20)
# Eigen: the linear learner's weights and traces (linear_sarsa.h).
target_link_libraries(pitch_learning PUBLIC Eigen3::Eigen)
