# pitch::check: regression checks of runs (`pitch check`, `pitch diff`): check files over a
# sweep, golden files and path comparison, a table's greedy policy, JUnit XML, run differences
# and their overlay images (tools/check/README.md, docs/checks.md).
add_library(pitch_check STATIC
  file_guard.cpp
  name_filter.cpp
  golden_file.cpp
  path_compare.cpp
  table_policy.cpp
  path_overlay.cpp
  greedy_policy.cpp
  check_run.cpp
  junit.cpp
  run_diff.cpp)
add_library(pitch::check ALIAS pitch_check)
target_include_directories(pitch_check PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(pitch_check PUBLIC pitch_report pitch_stats pitch_runs pitch_render)
