# pitch::stats: pure statistics over vectors of numbers (summaries, rank tests, Holm, power,
# the seeded bootstrap, Kaplan-Meier, which configurations may be compared). Boost.Math
# distributions; no files, no runs (tools/stats/README.md).
add_library(pitch_stats STATIC
  stats.cpp
  bootstrap.cpp
  survival.cpp
  comparisons.cpp
  recommend.cpp)
add_library(pitch::stats ALIAS pitch_stats)
target_include_directories(pitch_stats PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(pitch_stats PUBLIC pitch_learning Boost::headers)
