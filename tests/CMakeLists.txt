# One test executable per module; tests/<module>/ mirrors <module>/.
# PITCH_SOURCE_DIR lets tests find the shipped worlds and tests/golden.
add_compile_definitions(PITCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
foreach(module learning sim render agents worlds runs stats report check cli)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
# The hostile-input corpus runs the pitch binary (tests/hostile/README.md).
add_subdirectory(hostile)
# Golden-path checks through `pitch check` (tests/checks).
add_subdirectory(checks)
# The Python module's pytest suite (tests/python), with Debian's interpreter (docs/python.md), as
# three tests: the module, the conformance with the real Gymnasium and PettingZoo (the user's or
# ../shared/pydeps, found by tests/python/conftest.py), the examples' smoke runs (PyTorch).
if(PITCH_BUILD_PYTHON)
  set(pitch_py_conformance test_gymnasium.py test_pettingzoo.py)
  set(pitch_py_examples test_examples.py)
  set(pitch_py_ignore)
  foreach(f ${pitch_py_conformance} ${pitch_py_examples})
    list(APPEND pitch_py_ignore --ignore=${CMAKE_SOURCE_DIR}/tests/python/${f})
  endforeach()
  list(TRANSFORM pitch_py_conformance PREPEND ${CMAKE_SOURCE_DIR}/tests/python/)
  list(TRANSFORM pitch_py_examples PREPEND ${CMAKE_SOURCE_DIR}/tests/python/)
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${pitch_py_ignore}
                   ${CMAKE_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  add_test(NAME python_conformance
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${pitch_py_conformance}
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  add_test(NAME python_examples
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${pitch_py_examples}
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(python_module python_conformance python_examples PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/tools/python;PITCH_BIN=$<TARGET_FILE:pitch>;PYTHONDONTWRITEBYTECODE=1")
endif()
# replay.html and report.html in headless Chromium (tests/browser/README.md).
add_subdirectory(browser)
# The include rules of docs/architecture.md, derived from the sources and the CMake links.
find_package(Python3 COMPONENTS Interpreter)
if(Python3_Interpreter_FOUND)
  add_test(NAME include_rules COMMAND ${Python3_EXECUTABLE}
                                      ${CMAKE_CURRENT_SOURCE_DIR}/layers/include_rules.py
                                      ${CMAKE_SOURCE_DIR})
endif()
