# The `pitch` program: one binary, one subcommand per file.
add_executable(pitch
  main.cpp
  output_files.cpp
  progress.cpp
  run_files.cpp
  experiment.cpp
  gridworld_experiment.cpp
  ball_finding_experiment.cpp
  shoot_experiment.cpp
  confrontation_job.cpp
  confrontation_render.cpp
  confrontation_eval.cpp
  trajectory_file.cpp
  run_reader.cpp
  run_render.cpp
  cmd_validate.cpp
  cmd_simulate.cpp
  checkpoint.cpp
  signals.cpp
  train_job.cpp
  cmd_train.cpp
  cmd_eval.cpp
  cmd_render.cpp
  sweep_cluster.cpp
  sweep_run.cpp
  cmd_sweep.cpp
  report_data.cpp
  report_images.cpp
  report_document.cpp
  cmd_report.cpp
  cmd_reproduce.cpp)
target_include_directories(pitch PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(pitch PRIVATE PITCH_VERSION="${PROJECT_VERSION}"
                                         PITCH_GIT_REVISION="${PITCH_GIT_REVISION}")
target_link_libraries(pitch PRIVATE pitch_worlds pitch_agents pitch_sim pitch_learning pitch_render
                                    CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(pitch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
# Sweeps and the decision report (docs/sweep_and_report.md); MPI when OpenMPI is installed.
add_subdirectory(${CMAKE_CURRENT_SOURCE_DIR}/../report ${CMAKE_BINARY_DIR}/tools/report)
target_link_libraries(pitch PRIVATE pitch_report)
target_compile_definitions(pitch PRIVATE PITCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
if(MPI_FOUND)
  target_link_libraries(pitch PRIVATE MPI::MPI_CXX)
  target_compile_definitions(pitch PRIVATE PITCH_HAVE_MPI=1)
endif()
