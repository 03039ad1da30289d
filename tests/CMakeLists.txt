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
# The Python module's pytest suite (tests/python), with Debian's interpreter (docs/python.md).
if(PITCH_BUILD_PYTHON)
  add_test(NAME python_module
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_SOURCE_DIR}/tests/python
           WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(python_module PROPERTIES ENVIRONMENT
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
