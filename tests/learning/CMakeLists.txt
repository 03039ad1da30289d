# Tests of pitch::learning (no physics, no YAML).
file(GLOB PITCH_LEARNING_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp)
add_executable(pitch_learning_tests ${PITCH_LEARNING_TEST_SOURCES})
target_link_libraries(pitch_learning_tests PRIVATE pitch::learning GTest::gtest_main)
gtest_discover_tests(pitch_learning_tests)
