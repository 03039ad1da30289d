# pitch::agents — the decision layer between sim and learning: controllers, scripted drivers,
# (later) discretizers, macro-actions and experiments.
add_library(pitch_agents
  area_grid.cpp
  ball_finding.cpp
  ball_finding_eval.cpp
  drive_controller.cpp
  goalkeeper.cpp
  possession_state.cpp
  shoot.cpp
  shoot_actions.cpp
  shoot_eval.cpp
  with_ball.cpp
  keepaway.cpp
  confrontation.cpp
  team_features.cpp
  macro_action.cpp
  scripted_drivers.cpp
  wheel_control.cpp)
add_library(pitch::agents ALIAS pitch_agents)
target_include_directories(pitch_agents PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(pitch_agents PUBLIC pitch::sim)
if(TARGET pitch_learning)
  target_link_libraries(pitch_agents PUBLIC pitch::learning)
endif()
target_compile_features(pitch_agents PUBLIC cxx_std_20)
