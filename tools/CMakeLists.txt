# The run engine, statistics, report and check libraries, the `pitch` command line, the Python module and the
# `pitch-bench` benchmark program.
add_subdirectory(runs)
add_subdirectory(stats)
add_subdirectory(report)
add_subdirectory(check)
add_subdirectory(pitch)
if(PITCH_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(PITCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
