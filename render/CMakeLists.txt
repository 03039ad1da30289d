# pitch::render — OSMesa off-screen rendering of fields, trajectories, maps and plots to PNG.
# GL comes only from libOSMesa: linking libGL as well turns every GL call into a silent no-op.
add_library(pitch_render
  gl_context.cpp
  gl_loader.cpp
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
# OSMesa is opened with dlopen on first use (gl_loader.cpp), so only its headers are needed here.
find_library(PITCH_OSMESA_PATH NAMES OSMesa HINTS ${OSMESA_LIBRARY_DIRS} REQUIRED)
get_filename_component(PITCH_OSMESA_REAL ${PITCH_OSMESA_PATH} REALPATH)
get_filename_component(PITCH_OSMESA_FILE ${PITCH_OSMESA_REAL} NAME)
string(REGEX MATCH "^lib[A-Za-z]+\\.so\\.[0-9]+" PITCH_OSMESA_SONAME ${PITCH_OSMESA_FILE})
target_compile_definitions(pitch_render PRIVATE PITCH_OSMESA_LIBRARY="${PITCH_OSMESA_SONAME}")
target_include_directories(pitch_render PRIVATE ${OSMESA_INCLUDE_DIRS})
target_link_libraries(pitch_render PUBLIC pitch_sim PRIVATE ${CMAKE_DL_LIBS} PNG::PNG Freetype::Freetype)
