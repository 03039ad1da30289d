// Tests of the world <-> pixel mapping.
#include "render/scene.h"

#include <gtest/gtest.h>

namespace pitch::render {
namespace {

TEST(ViewTest, MapsWorldCornersToPixelCorners) {
  const View view{{-2.0, -1.0}, {2.0, 1.0}, 400, 200};
  const Vec2 top_left = world_to_pixel(view, {-2.0, 1.0});
  const Vec2 bottom_right = world_to_pixel(view, {2.0, -1.0});
  const Vec2 centre = world_to_pixel(view, {0.0, 0.0});
  EXPECT_DOUBLE_EQ(top_left.x, 0.0);
  EXPECT_DOUBLE_EQ(top_left.y, 0.0);
  EXPECT_DOUBLE_EQ(bottom_right.x, 400.0);
  EXPECT_DOUBLE_EQ(bottom_right.y, 200.0);
  EXPECT_DOUBLE_EQ(centre.x, 200.0);
  EXPECT_DOUBLE_EQ(centre.y, 100.0);
  // World y up is pixel y down.
  EXPECT_LT(world_to_pixel(view, {0.0, 0.5}).y, centre.y);
}

TEST(ViewTest, PixelToWorldInvertsWorldToPixel) {
  const View view{{-2.3, -1.5}, {2.1, 1.7}, 800, 560};
  for (const Vec2 p : {Vec2{0.0, 0.0}, Vec2{1.9, -1.2}, Vec2{-2.0, 1.6}}) {
    const Vec2 back = pixel_to_world(view, world_to_pixel(view, p));
    EXPECT_NEAR(back.x, p.x, 1e-12);
    EXPECT_NEAR(back.y, p.y, 1e-12);
  }
}

TEST(ViewTest, FitViewKeepsOneScaleAndContainsTheRectangle) {
  const View view = fit_view({-2.2, -1.44}, {2.2, 1.44}, 800, 560, 10.0);
  const Vec2 s = pixels_per_unit(view);
  EXPECT_NEAR(s.x, s.y, 1e-9);
  const Vec2 lo = world_to_pixel(view, {-2.2, 1.44});
  const Vec2 hi = world_to_pixel(view, {2.2, -1.44});
  EXPECT_GE(lo.x, 10.0 - 1e-9);
  EXPECT_GE(lo.y, 10.0 - 1e-9);
  EXPECT_LE(hi.x, 790.0 + 1e-9);
  EXPECT_LE(hi.y, 550.0 + 1e-9);
  // Centred: equal room on both sides of the limiting axis.
  EXPECT_NEAR(lo.x, 800.0 - hi.x, 1e-9);
  EXPECT_NEAR(lo.y, 560.0 - hi.y, 1e-9);
}

TEST(ColorTest, HexConversion) {
  const Color c = rgb(0xff8000, 0.5f);
  EXPECT_FLOAT_EQ(c.r, 1.0f);
  EXPECT_NEAR(c.g, 128.0f / 255.0f, 1e-6);
  EXPECT_FLOAT_EQ(c.b, 0.0f);
  EXPECT_FLOAT_EQ(c.a, 0.5f);
}

}  // namespace
}  // namespace pitch::render
