# The `pitch` command line and the `pitch-bench` benchmark program.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/pitch/CMakeLists.txt)
  add_subdirectory(pitch)
endif()
if(PITCH_BUILD_BENCH)
  add_subdirectory(bench)
endif()
