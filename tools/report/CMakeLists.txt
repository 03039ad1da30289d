# pitch::report: the decision report (report data, document, images), the images of runs
# (trajectories, team renders, plots) drawn with pitch::render, and the browser replays
# (tools/report/README.md). Statistics come from pitch::stats.
include(${CMAKE_CURRENT_SOURCE_DIR}/embed_replay_assets.cmake)
pitch_embed_replay_assets(${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp)
add_library(pitch_report STATIC
  report_data.cpp
  png_file.cpp
  report_images.cpp
  report_document.cpp
  report_questions.cpp
  evidence_text.cpp
  report_kinds.cpp
  grid_paths.cpp
  gridworld_drawing.cpp
  run_render.cpp
  confrontation_render.cpp
  keepaway_render.cpp
  replay_data.cpp
  html.cpp
  replay_html.cpp
  report_replays.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/replay_assets.cpp)
add_library(pitch::report ALIAS pitch_report)
target_include_directories(pitch_report PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(pitch_report PUBLIC pitch_runs pitch_stats pitch_render)
