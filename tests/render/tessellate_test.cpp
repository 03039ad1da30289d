// Tests of tessellation: primitives become pixel-space triangles in drawing order.
#include "render/tessellate.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pitch::render {
namespace {

Scene empty_scene() {
  Scene scene;
  scene.view = {{-2.0, -1.0}, {2.0, 1.0}, 400, 200};
  return scene;
}

TEST(TessellateTest, RectBecomesTwoTrianglesAtItsPixelCorners) {
  Scene scene = empty_scene();
  scene.world.add(FilledRect{{-2.0, 0.0}, {0.0, 1.0}, rgb(0xff0000)});
  const DrawList list = tessellate(scene);
  ASSERT_EQ(list.vertices.size(), 6u);
  ASSERT_EQ(list.batches.size(), 1u);
  float min_x = 1e9, max_x = -1e9, min_y = 1e9, max_y = -1e9;
  for (const Vertex& v : list.vertices) {
    min_x = std::min(min_x, v.x), max_x = std::max(max_x, v.x);
    min_y = std::min(min_y, v.y), max_y = std::max(max_y, v.y);
    EXPECT_EQ(v.r, 255);
    EXPECT_EQ(v.g, 0);
    EXPECT_EQ(v.a, 255);
  }
  // The world's top-left quarter is the image's top-left quarter.
  EXPECT_FLOAT_EQ(min_x, 0.0f);
  EXPECT_FLOAT_EQ(max_x, 200.0f);
  EXPECT_FLOAT_EQ(min_y, 0.0f);
  EXPECT_FLOAT_EQ(max_y, 100.0f);
}

TEST(TessellateTest, OverlayIsInPixelsAndDrawnAfterTheWorld) {
  Scene scene = empty_scene();
  scene.overlay.add(FilledRect{{10.0, 20.0}, {30.0, 40.0}, rgb(0x00ff00)});
  scene.world.add(FilledRect{{-1.0, -1.0}, {1.0, 1.0}, rgb(0x0000ff)});
  const DrawList list = tessellate(scene);
  ASSERT_EQ(list.vertices.size(), 12u);
  EXPECT_EQ(list.vertices[0].b, 255);  // world first
  EXPECT_EQ(list.vertices[6].g, 255);
  float min_x = 1e9, min_y = 1e9;
  for (std::size_t i = 6; i < 12; ++i) {
    min_x = std::min(min_x, list.vertices[i].x);
    min_y = std::min(min_y, list.vertices[i].y);
  }
  EXPECT_FLOAT_EQ(min_x, 10.0f);
  EXPECT_FLOAT_EQ(min_y, 20.0f);
}

TEST(TessellateTest, TextSplitsTriangleBatches) {
  Scene scene = empty_scene();
  scene.world.add(FilledRect{{-1.0, -1.0}, {1.0, 1.0}, rgb(0x0000ff)});
  scene.world.add(Text{{0.0, 0.0}, "hi", 12.0, rgb(0x000000)});
  scene.world.add(Disc{{0.0, 0.0}, 0.5, rgb(0xffffff)});
  const DrawList list = tessellate(scene);
  // Rect, text, the disc's opaque core, the disc's blended fringe.
  ASSERT_EQ(list.batches.size(), 4u);
  EXPECT_EQ(list.batches[0].text, nullptr);
  EXPECT_FALSE(list.batches[0].blend);
  ASSERT_NE(list.batches[1].text, nullptr);
  EXPECT_EQ(list.batches[1].text->text, "hi");
  EXPECT_FLOAT_EQ(list.batches[1].text_anchor_px.x, 200.0f);
  EXPECT_FLOAT_EQ(list.batches[1].text_anchor_px.y, 100.0f);
  EXPECT_EQ(list.batches[2].first_vertex, 6);
  EXPECT_GT(list.batches[2].vertex_count, 0);
  EXPECT_FALSE(list.batches[2].blend);
  EXPECT_TRUE(list.batches[3].blend);
}

TEST(TessellateTest, FringeFadesToTransparentOutsideTheShape) {
  Scene scene = empty_scene();
  scene.overlay.add(Disc{{100, 100}, 10.0, rgb(0xffffff)});
  const DrawList list = tessellate(scene);
  for (const Vertex& v : list.vertices) {
    const double r = std::hypot(v.x - 100.0, v.y - 100.0);
    if (v.a == 0) {
      EXPECT_NEAR(r, 10.5, 1e-3);
    } else {
      EXPECT_EQ(v.a, 255);
      EXPECT_LE(r, 9.5 + 1e-3);
    }
  }
}

TEST(TessellateTest, TransparentPrimitivesMakeNoTriangles) {
  Scene scene = empty_scene();
  scene.world.add(FilledRect{{-1.0, -1.0}, {1.0, 1.0}, rgb(0x0000ff, 0.0f)});
  scene.world.add(Polyline{{{0, 0}, {1, 1}}, rgb(0xff0000, 0.0f), 2.0, false});
  EXPECT_TRUE(tessellate(scene).vertices.empty());
}

TEST(TessellateTest, PolylineCoversItsSegmentsWithTheGivenWidth) {
  Scene scene = empty_scene();
  scene.overlay.add(Polyline{{{10, 50}, {110, 50}}, rgb(0xff0000), 4.0, false});
  const DrawList list = tessellate(scene);
  ASSERT_GE(list.vertices.size(), 6u);
  // The first quad spans y = 48..52 along x = 10..110.
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(std::abs(list.vertices[i].y - 50.0f), 2.0f, 1e-4);
    EXPECT_TRUE(list.vertices[i].x == 10.0f || list.vertices[i].x == 110.0f);
  }
}

TEST(TessellateTest, ASteepSpikeIsDrawnAtFullWidth) {
  // A learning curve's one-episode spike: up 140 px and down again over 4 px. The mitred strip
  // used to narrow to nothing at the tip, leaving both flanks faint and dotted; now every
  // flank keeps its opaque core (2 px line: a 1 px core, 140 px long, on each side).
  Scene scene = empty_scene();
  scene.overlay.add(Polyline{{{10, 150}, {12, 10}, {14, 150}}, rgb(0xff0000), 2.0, false});
  const DrawList list = tessellate(scene);
  double opaque = 0.0;
  for (std::size_t i = 0; i + 2 < list.vertices.size(); i += 3) {
    const Vertex &a = list.vertices[i], &b = list.vertices[i + 1], &c = list.vertices[i + 2];
    if (a.a != 255 || b.a != 255 || c.a != 255) continue;
    opaque += 0.5 * std::abs((b.x - a.x) * (c.y - a.y) - (c.x - a.x) * (b.y - a.y));
  }
  EXPECT_GT(opaque, 0.9 * 2 * 140.0) << "the flanks lost their core";
}

TEST(TessellateTest, EveryShapeProducesTriangles) {
  Scene scene = empty_scene();
  scene.world.add(OrientedBox{{0, 0, 0.5}, 0.2, 0.2, rgb(0x00ff00), rgb(0), 1.0, rgb(0), 2.0});
  scene.world.add(Arrow{{0, 0}, {1, 0}, rgb(0xffffff)});
  scene.world.add(Triangles{{{0, 0}, {1, 0}, {0, 1}}, rgb(0xffffff)});
  for (MarkerShape shape : {MarkerShape::kDisc, MarkerShape::kRing, MarkerShape::kSquare,
                            MarkerShape::kCross, MarkerShape::kStar, MarkerShape::kDiamond}) {
    scene.world.add(Marker{{0, 0}, shape, rgb(0xffffff), 10.0, 2.0});
  }
  const DrawList list = tessellate(scene);
  EXPECT_EQ(list.vertices.size() % 3, 0u);
  EXPECT_GT(list.vertices.size(), 100u);
}

}  // namespace
}  // namespace pitch::render
