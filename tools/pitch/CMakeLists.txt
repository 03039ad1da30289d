# The `pitch` program: the command line only (one subcommand per file) over pitch::runs,
# pitch::report and pitch::check.
add_executable(pitch
  main.cpp
  progress.cpp
  signals.cpp
  cmd_validate.cpp
  cmd_simulate.cpp
  cmd_train.cpp
  cmd_eval.cpp
  cmd_render.cpp
  cmd_sweep.cpp
  cmd_report.cpp
  cmd_reproduce.cpp
  cmd_check.cpp
  cmd_diff.cpp)
target_include_directories(pitch PRIVATE ${CMAKE_SOURCE_DIR})
target_compile_definitions(pitch PRIVATE PITCH_VERSION="${PROJECT_VERSION}"
                                         PITCH_GIT_REVISION="${PITCH_GIT_REVISION}"
                                         PITCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
target_link_libraries(pitch PRIVATE pitch_runs pitch_report pitch_check CLI11::CLI11)
set_target_properties(pitch PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
