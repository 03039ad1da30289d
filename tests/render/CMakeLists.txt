# pitch::render tests. The golden images live in tests/golden/render/; regenerate them with
#   PITCH_UPDATE_GOLDEN=1 ./pitch_render_tests --gtest_filter='Golden*'
add_executable(pitch_render_tests
  png_io_test.cpp
  plot_test.cpp
  render_test.cpp
  scene_builders_test.cpp
  scene_test.cpp
  tessellate_test.cpp
  text_test.cpp
  ticks_test.cpp)
# pitch::learning for the one atomic writer only (render itself writes no files).
target_link_libraries(pitch_render_tests PRIVATE pitch::render pitch::learning GTest::gtest_main)
# LeakSanitizer (asan preset): ignore Mesa's process-lifetime framebuffer records.
gtest_discover_tests(pitch_render_tests PROPERTIES
  ENVIRONMENT "LSAN_OPTIONS=suppressions=${CMAKE_SOURCE_DIR}/tests/lsan.supp")
