# In-process tests of pitch::runs (no binary spawned): training jobs of every experiment kind,
# checkpoints, stop requests and resume, key use, typed results, simulation, sarsa-lambda over
# unit tiles and the determinism of training files through the request layer
# (tools/runs/request.h).
add_executable(pitch_runs_tests train_job_test.cpp results_test.cpp simulate_test.cpp
  key_effect_test.cpp sweeps_locally_test.cpp keepaway_train_test.cpp
  unit_tiles_train_test.cpp file_rules_test.cpp sarsa_lambda_train_test.cpp
  train_determinism_test.cpp)
target_link_libraries(pitch_runs_tests PRIVATE pitch::runs pitch::check GTest::gtest_main)
target_include_directories(pitch_runs_tests PRIVATE ${CMAKE_SOURCE_DIR})
gtest_discover_tests(pitch_runs_tests PROPERTIES TIMEOUT 300)
