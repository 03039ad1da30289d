# The run engine and report libraries, the `pitch` command line, the Python module and the
# `pitch-bench` benchmark program.
add_subdirectory(runs)
add_subdirectory(report)
add_subdirectory(pitch)
if(PITCH_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(PITCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
