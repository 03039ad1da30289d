# pitch::report: statistics (Boost.Math distributions), report data and documents, and the
# images of runs (trajectories, team renders, plots) drawn with pitch::render.
add_library(pitch_report STATIC
  stats.cpp
  bootstrap.cpp
  survival.cpp
  comparisons.cpp
  report_data.cpp
  png_file.cpp
  report_images.cpp
  report_document.cpp
  run_render.cpp
  confrontation_render.cpp)
add_library(pitch::report ALIAS pitch_report)
target_include_directories(pitch_report PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(pitch_report PUBLIC pitch_runs pitch_render Boost::headers)
