# The Python module `pitch` (docs/python.md): the extension pitch._pitch over pitch::runs,
# pitch::report and the module libraries (never the `pitch` binary), and the pure-Python
# package around it, both in ${CMAKE_CURRENT_BINARY_DIR}/pitch so that
# PYTHONPATH=<build>/tools/python makes `import pitch` work from the build tree.
# NO_EXTRAS: no LTO (its serial-LTRANS linker warning), no strip. Debian's interpreter by
# default: another python3 first on PATH (pyenv) has no numpy.
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python the module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG REQUIRED)

pybind11_add_module(pitch_python MODULE NO_EXTRAS
  module.cpp
  world_args.cpp
  env_table.cpp
  env_table_api.cpp
  env_binding.cpp
  env_core.cpp
  egocentric.cpp
  render_state.cpp
  single_env.cpp
  thread_pool.cpp
  vector_core.cpp
  vector_env.cpp
  multi_env_core.cpp
  parallel_env.cpp
  keepaway_core.cpp
  keepaway_env.cpp
  runs.cpp
  tools_api.cpp
  bench_loop.cpp
  loop_input.cpp
  vector_loop.cpp)
set_target_properties(pitch_python PROPERTIES
  OUTPUT_NAME _pitch
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/pitch
  POSITION_INDEPENDENT_CODE ON)
target_include_directories(pitch_python PRIVATE ${CMAKE_SOURCE_DIR})
target_link_libraries(pitch_python PRIVATE pitch_runs pitch_report pitch_check pitch_render)

# The package's Python files beside the extension (configure_file: re-copied when they change).
foreach(f __init__.py spaces.py envs.py parallel.py registration.py tables.py tools.py
    keepaway.py keepaway_parallel.py team.py)
  configure_file(pitch/${f} ${CMAKE_CURRENT_BINARY_DIR}/pitch/${f} COPYONLY)
endforeach()
configure_file(pitch/_build_info.py.in ${CMAKE_CURRENT_BINARY_DIR}/pitch/_build_info.py @ONLY)
