# The run engine and report libraries, the `pitch` command line and the `pitch-bench` benchmark
# program.
add_subdirectory(runs)
add_subdirectory(report)
add_subdirectory(pitch)
if(PITCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
