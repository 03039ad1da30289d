# pitch::render — OSMesa off-screen rendering of fields, trajectories, maps and plots to PNG.
# GL comes only from libOSMesa: linking libGL as well turns every GL call into a silent no-op.
add_library(pitch_render
  gl_context.cpp
  palette.cpp
  plot.cpp
  png_io.cpp
  rasterize_gl.cpp
  renderer.cpp
  scene.cpp
  scene_builders.cpp
  tessellate.cpp
  text.cpp
  ticks.cpp)
add_library(pitch::render ALIAS pitch_render)
target_include_directories(pitch_render PUBLIC ${CMAKE_SOURCE_DIR})
target_compile_features(pitch_render PUBLIC cxx_std_20)
target_link_libraries(pitch_render PRIVATE PkgConfig::OSMESA PNG::PNG Freetype::Freetype)
