// Tests of GL rendering on OSMesa: a golden image, orientation, several scenes, sizes and
// contexts in one process, text and anti-aliasing.
//
// The golden image is tests/golden/render/field_trajectory.png. After an intended change of
// the drawing, regenerate it and look at it before committing:
//   PITCH_UPDATE_GOLDEN=1 build-render/tests/render/pitch_render_tests --gtest_filter='Golden*'
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <numbers>

#include "learning/atomic_file.h"
#include "render/png_io.h"
#include "render/renderer.h"
#include "render/scene_builders.h"

namespace pitch::render {
namespace {

constexpr Color kTrajectory = rgb(0xE69F00);

Renderer& shared_renderer() {
  static Renderer renderer;  // one context for most tests, as a program would use it
  return renderer;
}

std::vector<Pose> golden_path() {
  std::vector<Pose> path;
  for (int i = 0; i < 120; ++i) {
    const double t = i / 119.0;
    path.push_back({-1.0 + 2.0 * t, -0.5 + t + 0.45 * std::sin(2.0 * std::numbers::pi * t), 0.0});
  }
  return path;
}

// The fixed golden scene: field with a 20 x 20 grid, a robot, the ball and (optionally) a path.
Scene golden_scene(bool with_trajectory) {
  FieldStyle style;
  style.width_px = 480;
  style.height_px = 336;
  style.grid_cols = 20;
  style.grid_rows = 20;
  Scene scene = field_scene(sim::WorldDef{}, style);
  if (with_trajectory) {
    TrajectoryStyle t;
    t.color = kTrajectory;
    t.width_px = 4.0;
    const std::vector<Pose> path = golden_path();
    add_trajectory(scene, std::span<const Pose>(path), t);
  }
  add_robot(scene, {-1.0, -0.5, 0.6}, 0.075, rgb(0x56B4E9));
  add_ball(scene, {1.3, 0.2}, 0.0213);
  return scene;
}

// The share of pixels whose largest channel difference exceeds `tolerance` levels.
double differing_share(const Image& a, const Image& b, int tolerance = 16) {
  if (a.width != b.width || a.height != b.height) return 1.0;
  long differing = 0;
  for (std::size_t i = 0; i < a.rgba.size(); i += 4) {
    int d = 0;
    for (int c = 0; c < 4; ++c) d = std::max(d, std::abs(int(a.rgba[i + c]) - int(b.rgba[i + c])));
    differing += d > tolerance ? 1 : 0;
  }
  return static_cast<double>(differing) / (static_cast<double>(a.width) * a.height);
}

bool near_color(const std::uint8_t* p, Color c, int tolerance) {
  return std::abs(p[0] - std::lround(c.r * 255)) <= tolerance &&
         std::abs(p[1] - std::lround(c.g * 255)) <= tolerance &&
         std::abs(p[2] - std::lround(c.b * 255)) <= tolerance;
}

// How many interior path points show the trajectory colour at their pixel.
int path_points_drawn(const Image& image, const View& view) {
  const std::vector<Pose> path = golden_path();
  int hits = 0;
  for (std::size_t i = 10; i + 10 < path.size(); i += 5) {
    const Vec2 px = world_to_pixel(view, path[i].position());
    hits += near_color(image.at(int(px.x), int(px.y)), kTrajectory, 40) ? 1 : 0;
  }
  return hits;
}

constexpr int kInteriorSamples = 20;  // i = 10, 15, ..., 105
constexpr double kMaxDifferingShare = 0.005;

std::filesystem::path golden_file() {
  return std::filesystem::path(PITCH_SOURCE_DIR) / "tests/golden/render/field_trajectory.png";
}

TEST(GoldenTest, FieldGridRobotBallTrajectoryMatchesStoredImage) {
  const Scene scene = golden_scene(true);
  const Image image = shared_renderer().render(scene);
  if (const char* update = std::getenv("PITCH_UPDATE_GOLDEN"); update && *update == '1') {
    learning::write_file_atomic(golden_file(), encode_png(image));
    std::cout << "updated " << golden_file() << "\n";
  }
  ASSERT_TRUE(std::filesystem::exists(golden_file()))
      << golden_file() << " missing; create it with PITCH_UPDATE_GOLDEN=1";
  const Image golden = read_png(golden_file());
  const double share = differing_share(image, golden);
  if (share > kMaxDifferingShare) {
    const auto actual = std::filesystem::path(testing::TempDir()) / "field_trajectory.actual.png";
    learning::write_file_atomic(actual, encode_png(image));
    ADD_FAILURE() << share * 100 << "% of pixels differ from " << golden_file()
                  << "; this render is in " << actual;
  }
  EXPECT_EQ(path_points_drawn(image, scene.view), kInteriorSamples);
}

TEST(GoldenTest, ComparisonFailsWithoutTheTrajectory) {
  const Scene scene = golden_scene(false);
  const Image image = shared_renderer().render(scene);
  const Image golden = read_png(golden_file());
  EXPECT_GT(differing_share(image, golden), kMaxDifferingShare);
  EXPECT_EQ(path_points_drawn(image, scene.view), 0);
  EXPECT_EQ(path_points_drawn(golden, scene.view), kInteriorSamples);
}

Scene quadrant_scene(int w, int h) {
  Scene scene;
  scene.view = {{-2.0, -1.0}, {2.0, 1.0}, w, h};
  scene.background = rgb(0x000000);
  scene.world.add(FilledRect{{-2.0, 0.0}, {0.0, 1.0}, rgb(0xff0000)});  // world top-left
  scene.overlay.add(FilledRect{{w - 20.0, h - 20.0}, {double(w), double(h)}, rgb(0x00ff00)});
  return scene;
}

TEST(RenderTest, WorldTopLeftIsImageTopLeftAndOverlayIsInPixels) {
  const Image image = shared_renderer().render(quadrant_scene(400, 200));
  ASSERT_EQ(image.width, 400);
  ASSERT_EQ(image.height, 200);
  EXPECT_TRUE(near_color(image.at(5, 5), rgb(0xff0000), 2));
  EXPECT_TRUE(near_color(image.at(195, 95), rgb(0xff0000), 2));
  EXPECT_TRUE(near_color(image.at(5, 195), rgb(0x000000), 2));    // bottom-left: background
  EXPECT_TRUE(near_color(image.at(395, 5), rgb(0x000000), 2));    // top-right: background
  EXPECT_TRUE(near_color(image.at(390, 190), rgb(0x00ff00), 2));  // overlay bottom-right
  EXPECT_EQ(image.at(5, 5)[3], 255);
}

TEST(RenderTest, ManyScenesAndSizesInOneProcess) {
  Renderer& renderer = shared_renderer();
  const Image a1 = renderer.render(quadrant_scene(320, 200));
  Scene other = golden_scene(true);
  other.view = fit_view({-2.3, -1.5}, {2.3, 1.5}, 640, 480);
  const Image b = renderer.render(other);
  const Image a2 = renderer.render(quadrant_scene(320, 200));
  const Image c = renderer.render(quadrant_scene(96, 64));
  EXPECT_EQ(b.width, 640);
  EXPECT_EQ(b.height, 480);
  EXPECT_EQ(a1.rgba, a2.rgba);
  EXPECT_EQ(c.width, 96);
  EXPECT_TRUE(near_color(c.at(2, 2), rgb(0xff0000), 2));
  EXPECT_EQ(path_points_drawn(b, other.view), kInteriorSamples);
}

TEST(RenderTest, SecondContextWorksAlongsideTheFirst) {
  Renderer& first = shared_renderer();
  const Image before = first.render(quadrant_scene(200, 100));
  {
    Renderer second;
    const Image from_second = second.render(quadrant_scene(200, 100));
    EXPECT_EQ(from_second.rgba, before.rgba);
    EXPECT_EQ(first.render(quadrant_scene(200, 100)).rgba, before.rgba);  // interleaved
    EXPECT_EQ(second.render(quadrant_scene(300, 100)).width, 300);
  }
  EXPECT_EQ(first.render(quadrant_scene(200, 100)).rgba, before.rgba);  // after it is gone
  auto third = std::make_unique<GlContext>();
  EXPECT_FALSE(third->description().empty());
}

long dark_pixels(const Image& image, int x0, int y0, int x1, int y1) {
  long n = 0;
  for (int y = y0; y < y1; ++y) {
    for (int x = x0; x < x1; ++x) n += image.at(x, y)[0] < 100 ? 1 : 0;
  }
  return n;
}

TEST(RenderTest, TextIsDrawnAtItsAnchor) {
  Scene scene;
  scene.view = {{0, 0}, {300, 120}, 300, 120};
  scene.overlay.add(Text{{150, 30}, "Hello 123", 20.0, rgb(0x000000), Anchor::kCenter});
  scene.overlay.add(Text{{20, 115}, "up", 16.0, rgb(0x000000), Anchor::kTopLeft, true});
  const Image image = shared_renderer().render(scene);
  // Centred label: ink left and right of the anchor, within its box, none far away.
  const double half_w = 0.5 * text_width("Hello 123", 20.0);
  EXPECT_GT(dark_pixels(image, 150 - int(half_w), 18, 150, 42), 40);
  EXPECT_GT(dark_pixels(image, 150, 18, 150 + int(half_w), 42), 40);
  EXPECT_EQ(dark_pixels(image, 0, 50, 300, 60), 0);
  // Vertical label reads upward from its anchor: ink above (20, 115), right of x = 20.
  EXPECT_GT(dark_pixels(image, 20, 115 - int(text_width("up", 16.0)), 20 + 20, 115), 20);
  EXPECT_EQ(dark_pixels(image, 0, 60, 19, 120), 0);
}

int partial_pixels(const Image& image) {
  int n = 0;
  for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
    n += image.rgba[i] > 20 && image.rgba[i] < 235 ? 1 : 0;
  }
  return n;
}

TEST(RenderTest, LinesAndDiscsAreAntiAliasedWithoutMultisampling) {
  Scene scene;
  scene.view = {{0, 0}, {100, 100}, 100, 100};
  scene.background = rgb(0x000000);
  scene.overlay.add(Polyline{{{5, 5}, {95, 60}}, rgb(0xffffff), 3.0, false});
  scene.overlay.add(Disc{{50, 80}, 12.0, rgb(0xffffff)});
  const Image image = shared_renderer().render(scene);
  EXPECT_GT(partial_pixels(image), 150);  // grey fringe pixels along both edges and the rim
  EXPECT_TRUE(near_color(image.at(50, 80), rgb(0xffffff), 0));  // solid inside
  EXPECT_TRUE(near_color(image.at(95, 5), rgb(0x000000), 0));
}

TEST(RenderTest, MultisamplingSmoothsHardEdges) {
  Scene scene;
  scene.view = {{0, 0}, {100, 100}, 100, 100};
  scene.background = rgb(0x000000);
  scene.overlay.add(Triangles{{{0, 0}, {100, 37}, {0, 100}}, rgb(0xffffff)});
  Renderer multisampled(RenderOptions{.samples = 4});
  const Image smooth = multisampled.render(scene);
  const Image hard = shared_renderer().render(scene);  // free triangles: no fringe
  EXPECT_GT(partial_pixels(smooth), 80);  // one grey pixel per row along both slanted edges
  EXPECT_EQ(partial_pixels(hard), 0);
}

TEST(RenderTest, ARenderEncodesToAPngOfItsSize) {
  const Image back = decode_png(encode_png(shared_renderer().render(golden_scene(true))));
  EXPECT_EQ(back.width, 480);
  EXPECT_EQ(back.height, 336);
}

TEST(RenderTest, BadViewIsRejected) {
  Scene scene;
  scene.view = {{0, 0}, {0, 1}, 10, 10};
  EXPECT_THROW(shared_renderer().render(scene), std::invalid_argument);
  scene.view = {{0, 0}, {1, 1}, 0, 10};
  EXPECT_THROW(shared_renderer().render(scene), std::invalid_argument);
}

}  // namespace
}  // namespace pitch::render
