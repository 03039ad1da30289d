add_executable(worlds_test world_loader_test.cpp yaml_tree_test.cpp typed_learning_test.cpp
  hostile_input_test.cpp key_walk_test.cpp check_loader_test.cpp keepaway_world_test.cpp
  kind_table_test.cpp)
target_link_libraries(worlds_test PRIVATE pitch_worlds pitch_agents GTest::gtest_main)
gtest_discover_tests(worlds_test)
