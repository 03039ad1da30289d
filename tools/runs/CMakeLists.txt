# pitch::runs: the run engine as a library (train, evaluate, simulate, checkpoints, run
# directories, sweeps over threads and MPI ranks). No CLI11, no stdout, no exit codes: the
# `pitch` command line and other front ends link it.
add_library(pitch_runs STATIC
  output_files.cpp
  run_files.cpp
  results.cpp
  run_reader.cpp
  trajectory_file.cpp
  experiment.cpp
  kinds.cpp
  figure_values.cpp
  gridworld_experiment.cpp
  ball_finding_experiment.cpp
  shoot_experiment.cpp
  confrontation_experiment.cpp
  confrontation_eval.cpp
  keepaway_experiment.cpp
  keepaway_weights.cpp
  checkpoint.cpp
  train_job.cpp
  simulate.cpp
  sweep_cluster.cpp
  sweep_run.cpp
  sweep_questions.cpp
  state_visits_file.cpp
  run_eval.cpp
  request.cpp
  reproduce.cpp)
add_library(pitch::runs ALIAS pitch_runs)
target_include_directories(pitch_runs PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_definitions(pitch_runs PRIVATE PITCH_VERSION="${PROJECT_VERSION}"
                                              PITCH_GIT_REVISION="${PITCH_GIT_REVISION}"
                                              PITCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(pitch_runs PUBLIC pitch_worlds pitch_agents pitch_sim pitch_learning
                                        nlohmann_json::nlohmann_json)
if(MPI_FOUND)
  target_link_libraries(pitch_runs PRIVATE MPI::MPI_CXX)
  target_compile_definitions(pitch_runs PRIVATE PITCH_HAVE_MPI=1)
endif()
