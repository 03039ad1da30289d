# One test executable per module; tests/<module>/ mirrors <module>/.
# PITCH_SOURCE_DIR lets tests find the shipped worlds and tests/golden.
add_compile_definitions(PITCH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
foreach(module learning sim render agents worlds runs tools)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
# The hostile-input corpus runs the pitch binary (tests/hostile/README.md).
add_subdirectory(hostile)
# replay.html and report.html in headless Chromium (tests/browser/README.md).
add_subdirectory(browser)
