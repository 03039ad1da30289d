# pitch::worlds — the world-file format: strict YAML loading into plain config structs.
add_library(pitch_worlds
  config_error.cpp
  name_rule.cpp
  yaml_tree.cpp
  map_reader.cpp
  sim_reader.cpp
  gridworld_reader.cpp
  ball_finding_reader.cpp
  shoot_reader.cpp
  confrontation_reader.cpp
  keepaway_reader.cpp
  kind_table.cpp
  gridworld_kind.cpp
  ball_finding_kind.cpp
  shoot_kind.cpp
  confrontation_kind.cpp
  keepaway_kind.cpp
  learning_reader.cpp
  experiment_checks.cpp
  world_loader.cpp
  sweep_loader.cpp
  check_loader.cpp
  describe.cpp
  learner_config.cpp
  key_use.cpp)
add_library(pitch::worlds ALIAS pitch_worlds)
target_include_directories(pitch_worlds PUBLIC ${CMAKE_SOURCE_DIR})
# pitch_agents: the load-time checks use the environments' own geometry (agents/area_grid.h) and
# validators, so that the loader refuses exactly what they would refuse at train time.
target_link_libraries(pitch_worlds PUBLIC pitch_learning pitch_agents PRIVATE yaml-cpp)
