# pitch_report: the statistics of the decision report (Boost.Math distributions).
add_library(pitch_report STATIC stats.cpp)
target_include_directories(pitch_report PUBLIC ${CMAKE_SOURCE_DIR})
target_link_libraries(pitch_report PUBLIC Boost::headers)
