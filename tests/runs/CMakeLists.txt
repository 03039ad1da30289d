# In-process tests of pitch::runs: training jobs of every experiment kind, checkpoints, stop
# requests and resume, without spawning the `pitch` binary.
add_executable(pitch_runs_tests train_job_test.cpp)
target_link_libraries(pitch_runs_tests PRIVATE pitch::runs GTest::gtest_main)
gtest_discover_tests(pitch_runs_tests PROPERTIES TIMEOUT 300)
