// Tests of the scene builders: which primitives they make and where, without GL.
#include "render/scene_builders.h"

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <tuple>

#include "render/palette.h"

namespace pitch::render {
namespace {

sim::WorldDef default_world() {
  sim::WorldDef world;
  world.teams[0].robots.resize(1);
  world.teams[0].robots[0].start = {-1.0, 0.0, 0.0};
  world.teams[1].robots.resize(2);
  return world;
}

template <typename T>
std::vector<T> all_of(const Layer& layer) {
  std::vector<T> out;
  for (const Primitive& p : layer.items) {
    if (const T* t = std::get_if<T>(&p)) out.push_back(*t);
  }
  return out;
}

TEST(FieldSceneTest, DrawsWallsGoalsGrassAndMarkings) {
  const sim::WorldDef world = default_world();
  const Scene scene = field_scene(world);
  // Four wall strips, two pocket walls, two pockets, grass.
  EXPECT_EQ(count_of<FilledRect>(scene.world), 9);
  // Boundary, centre line, centre circle.
  EXPECT_EQ(count_of<Polyline>(scene.world), 3);
  EXPECT_EQ(count_of<Disc>(scene.world), 1);  // centre spot

  const std::vector<FilledRect> rects = all_of<FilledRect>(scene.world);
  const FieldStyle style;
  const FilledRect& home = rects[6];
  const FilledRect& away = rects[7];
  const FilledRect& grass = rects[8];
  EXPECT_EQ(home.fill, style.home_goal);
  EXPECT_EQ(away.fill, style.away_goal);
  EXPECT_DOUBLE_EQ(home.min.x, -2.0 - 0.15);
  EXPECT_DOUBLE_EQ(home.max.x, -2.0);
  EXPECT_DOUBLE_EQ(home.min.y, -0.2);
  EXPECT_DOUBLE_EQ(home.max.y, 0.2);
  EXPECT_DOUBLE_EQ(away.min.x, 2.0);
  EXPECT_DOUBLE_EQ(away.max.x, 2.15);
  EXPECT_DOUBLE_EQ(grass.min.x, -2.0);
  EXPECT_DOUBLE_EQ(grass.max.y, 1.4);
  EXPECT_EQ(grass.fill, style.grass);

  // The whole field, goals and walls included, is inside the image.
  const Vec2 lo =
      world_to_pixel(scene.view, {-2.15 - style.wall_thickness, 1.4 + style.wall_thickness});
  const Vec2 hi =
      world_to_pixel(scene.view, {2.15 + style.wall_thickness, -1.4 - style.wall_thickness});
  EXPECT_GE(lo.x, 0.0);
  EXPECT_GE(lo.y, 0.0);
  EXPECT_LE(hi.x, style.width_px);
  EXPECT_LE(hi.y, style.height_px);
  EXPECT_EQ(scene.view.width_px, 800);
  EXPECT_EQ(scene.view.height_px, 560);
}

TEST(FieldSceneTest, FollowsTheWorldsDimensions) {
  sim::WorldDef world = default_world();
  world.field.length = 6.0;
  world.field.width = 3.0;
  world.field.goal.width = 0.8;
  const std::vector<FilledRect> rects = all_of<FilledRect>(field_scene(world).world);
  EXPECT_DOUBLE_EQ(rects[8].max.x, 3.0);
  EXPECT_DOUBLE_EQ(rects[8].max.y, 1.5);
  EXPECT_DOUBLE_EQ(rects[7].max.y, 0.4);
}

TEST(FieldSceneTest, GridAddsColsPlusOneAndRowsPlusOneLines) {
  const sim::WorldDef world = default_world();
  const int plain = count_of<Polyline>(field_scene(world).world);
  for (const auto& [cols, rows] : {std::pair{40, 40}, std::pair{20, 20}, std::pair{7, 3}}) {
    FieldStyle style;
    style.grid_cols = cols;
    style.grid_rows = rows;
    const Scene scene = field_scene(world, style);
    EXPECT_EQ(count_of<Polyline>(scene.world) - plain, (cols + 1) + (rows + 1));
    // Grid lines in the grid colour: verticals at -L/2 + i L / cols spanning the width.
    std::vector<Polyline> grid;
    for (const Polyline& p : all_of<Polyline>(scene.world)) {
      if (p.color == with_alpha(mix(style.grass, style.grid, style.grid.a), 1.0f))
        grid.push_back(p);
    }
    ASSERT_EQ(static_cast<int>(grid.size()), cols + rows + 2);
    for (int i = 0; i <= cols; ++i) {
      ASSERT_EQ(grid[i].points.size(), 2u);
      EXPECT_NEAR(grid[i].points[0].x, -2.0 + i * 4.0 / cols, 1e-12);
      EXPECT_NEAR(grid[i].points[1].x, -2.0 + i * 4.0 / cols, 1e-12);
      EXPECT_DOUBLE_EQ(grid[i].points[0].y, -1.4);
      EXPECT_DOUBLE_EQ(grid[i].points[1].y, 1.4);
    }
    for (int j = 0; j <= rows; ++j) {
      EXPECT_NEAR(grid[cols + 1 + j].points[0].y, -1.4 + j * 2.8 / rows, 1e-12);
    }
  }
}

TEST(GridLayoutTest, CellCentresForBothRowConventions) {
  const GridLayout field = field_grid(sim::FieldDef{}, 40, 40);
  EXPECT_NEAR(field.cell_size().x, 0.10, 1e-12);
  EXPECT_NEAR(field.cell_size().y, 0.07, 1e-12);
  EXPECT_NEAR(field.cell_centre(0, 0).x, -1.95, 1e-12);
  EXPECT_NEAR(field.cell_centre(0, 0).y, -1.365, 1e-12);  // row 0 at the bottom
  const GridLayout world = grid_world_layout(10, 7);
  EXPECT_DOUBLE_EQ(world.cell_centre(0, 0).x, 0.5);
  EXPECT_DOUBLE_EQ(world.cell_centre(0, 0).y, 6.5);  // row 0 at the top
  EXPECT_DOUBLE_EQ(world.cell_centre(9, 6).y, 0.5);
}

TEST(RobotBallTest, RobotIsAnOrientedBoxWithHeading) {
  Scene scene;
  add_robot(scene, {0.5, -0.2, 1.0}, 0.075, rgb(0x123456));
  add_ball(scene, {0.3, 0.1}, 0.0213);
  const std::vector<OrientedBox> boxes = all_of<OrientedBox>(scene.world);
  ASSERT_EQ(boxes.size(), 1u);
  EXPECT_EQ(boxes[0].pose, (Pose{0.5, -0.2, 1.0}));
  EXPECT_DOUBLE_EQ(boxes[0].length, 0.075);
  EXPECT_GT(boxes[0].heading_px, 0.0);
  const std::vector<Disc> discs = all_of<Disc>(scene.world);
  ASSERT_EQ(discs.size(), 1u);
  EXPECT_EQ(discs[0].centre, (Vec2{0.3, 0.1}));
  EXPECT_DOUBLE_EQ(discs[0].radius, 0.0213);
}

TEST(RobotBallTest, StartRobotsOfBothTeams) {
  Scene scene;
  add_start_robots(scene, default_world());
  EXPECT_EQ(count_of<OrientedBox>(scene.world), 3);
}

TEST(TrajectoryTest, PolylineThroughThePointsWithMarkedEnds) {
  std::vector<Pose> path;
  for (int i = 0; i < 50; ++i) path.push_back({0.02 * i, std::sin(0.1 * i), 0.3});
  Scene scene;
  TrajectoryStyle style;
  style.color = rgb(0xff0000);
  style.width_px = 3.0;
  add_trajectory(scene, std::span<const Pose>(path), style);
  const std::vector<Polyline> lines = all_of<Polyline>(scene.world);
  ASSERT_EQ(lines.size(), 1u);
  ASSERT_EQ(lines[0].points.size(), path.size());
  for (std::size_t i = 0; i < path.size(); ++i) EXPECT_EQ(lines[0].points[i], path[i].position());
  EXPECT_EQ(lines[0].color, style.color);
  EXPECT_DOUBLE_EQ(lines[0].width_px, 3.0);
  const std::vector<Marker> markers = all_of<Marker>(scene.world);
  ASSERT_EQ(markers.size(), 2u);
  EXPECT_EQ(markers[0].at, path.front().position());
  EXPECT_EQ(markers[1].at, path.back().position());
  EXPECT_NE(markers[0].shape, markers[1].shape);  // start and end look different
}

TEST(TrajectoryTest, PointsAndUnmarkedEnds) {
  const std::vector<Vec2> points = {{0, 0}, {1, 0}, {1, 1}};
  Scene scene;
  TrajectoryStyle style;
  style.mark_start = style.mark_end = false;
  add_trajectory(scene, std::span<const Vec2>(points), style);
  EXPECT_EQ(count_of<Polyline>(scene.world), 1);
  EXPECT_EQ(count_of<Marker>(scene.world), 0);
  Scene empty;
  add_trajectory(empty, std::span<const Vec2>(), style);
  EXPECT_TRUE(empty.world.items.empty());
}

TEST(TrajectoryTest, OverlaidRunsGetDistinctColours) {
  std::vector<std::vector<Pose>> runs(6);
  for (int r = 0; r < 6; ++r) runs[r] = {{0.0, 0.1 * r, 0.0}, {1.0, 0.1 * r, 0.0}};
  Scene scene;
  const std::vector<Color> colors = add_trajectories(scene, runs);
  ASSERT_EQ(colors.size(), 6u);
  std::set<std::tuple<float, float, float>> distinct;
  for (const Color& c : colors) distinct.insert({c.r, c.g, c.b});
  EXPECT_EQ(distinct.size(), 6u);
  const std::vector<Polyline> lines = all_of<Polyline>(scene.world);
  ASSERT_EQ(lines.size(), 6u);
  for (int r = 0; r < 6; ++r) EXPECT_EQ(lines[r].color, colors[r]);
}

TEST(PaletteTest, CyclesThroughEightDistinctColours) {
  std::set<std::tuple<float, float, float>> light, field;
  for (int i = 0; i < 8; ++i) {
    light.insert({palette(i).r, palette(i).g, palette(i).b});
    field.insert({field_palette(i).r, field_palette(i).g, field_palette(i).b});
  }
  EXPECT_EQ(light.size(), 8u);
  EXPECT_EQ(field.size(), 8u);
  EXPECT_EQ(palette(8), palette(0));
  EXPECT_EQ(viridis(0.0), rgb(0x440154));
  EXPECT_EQ(viridis(1.0), rgb(0xFDE725));
  EXPECT_EQ(viridis(-3.0), viridis(0.0));
}

TEST(PolicyArrowsTest, OneArrowPerCellPointingTheActionsWay) {
  const GridLayout grid = grid_world_layout(3, 2);  // row 0 on top
  const std::vector<int> actions = {1, 2, 3, 4, 0, -1};
  Scene scene;
  add_policy_arrows(scene, grid, actions);
  const std::vector<Arrow> arrows = all_of<Arrow>(scene.world);
  ASSERT_EQ(arrows.size(), 4u);
  EXPECT_EQ(count_of<Disc>(scene.world), 1);  // the stay action
  auto direction = [](const Arrow& a) { return a.to - a.from; };
  EXPECT_GT(direction(arrows[0]).y, 0.0);  // up is +y (up on screen)
  EXPECT_LT(direction(arrows[1]).y, 0.0);
  EXPECT_LT(direction(arrows[2]).x, 0.0);
  EXPECT_GT(direction(arrows[3]).x, 0.0);
  // Centred on their cells: cell 0 is (col 0, row 0) = top-left.
  const Vec2 mid = 0.5 * (arrows[0].from + arrows[0].to);
  EXPECT_NEAR(mid.x, 0.5, 1e-12);
  EXPECT_NEAR(mid.y, 1.5, 1e-12);
}

TEST(PolicyArrowsTest, RejectsWrongSizesAndActions) {
  const GridLayout grid = grid_world_layout(3, 2);
  Scene scene;
  const std::vector<int> short_table = {1, 2, 3};
  EXPECT_THROW(add_policy_arrows(scene, grid, short_table), std::invalid_argument);
  const std::vector<int> bad_action = {1, 2, 3, 4, 5, 0};
  EXPECT_THROW(add_policy_arrows(scene, grid, bad_action), std::invalid_argument);
}

TEST(HeatMapTest, ColoursCellsByValueAndSkipsNonFinite) {
  const GridLayout grid = field_grid(sim::FieldDef{}, 2, 2);
  const std::vector<double> values = {0.0, 10.0, std::nan(""), 5.0};
  Scene scene;
  HeatMapStyle style;
  style.colorbar = false;
  style.alpha = 1.0f;
  const ValueRange range = add_heat_map(scene, grid, values, style);
  EXPECT_DOUBLE_EQ(range.min, 0.0);
  EXPECT_DOUBLE_EQ(range.max, 10.0);
  const std::vector<FilledRect> cells = all_of<FilledRect>(scene.world);
  ASSERT_EQ(cells.size(), 3u);
  EXPECT_EQ(cells[0].fill, viridis(0.0));
  EXPECT_EQ(cells[1].fill, viridis(1.0));
  EXPECT_EQ(cells[2].fill, viridis(0.5));
  EXPECT_DOUBLE_EQ(cells[1].min.x, 0.0);  // cell 1 = (col 1, row 0)
  EXPECT_DOUBLE_EQ(cells[1].min.y, -1.4);
  EXPECT_TRUE(scene.overlay.items.empty());
  const std::vector<double> wrong(3, 1.0);
  EXPECT_THROW(add_heat_map(scene, grid, wrong), std::invalid_argument);
}

TEST(HeatMapTest, ColourBarWithRangeLabels) {
  const GridLayout grid = field_grid(sim::FieldDef{}, 2, 1);
  Scene scene = field_scene(sim::WorldDef{});
  HeatMapStyle style;
  style.label = "visits";
  style.min = -1.0;
  add_heat_map(scene, grid, std::vector<double>{1.0, 2.0}, style);
  std::vector<std::string> texts;
  for (const Text& t : all_of<Text>(scene.overlay)) texts.push_back(t.text);
  EXPECT_EQ(texts, (std::vector<std::string>{"visits", "-1", "2"}));
}

TEST(MarkerLegendTest, MarkersAndLegendRows) {
  Scene scene = field_scene(sim::WorldDef{});
  add_marker(scene, {0.5, 0.5}, MarkerShape::kStar, rgb(0xF0E442));
  const std::vector<Marker> markers = all_of<Marker>(scene.world);
  ASSERT_EQ(markers.size(), 1u);
  EXPECT_EQ(markers[0].shape, MarkerShape::kStar);
  EXPECT_EQ(markers[0].at, (Vec2{0.5, 0.5}));
  const std::vector<LegendEntry> entries = {
      {rgb(0xE69F00), "run 1"},
      {rgb(0x56B4E9), "run 2"},
      {rgb(0xF0E442), "steal", Swatch::kMarker, MarkerShape::kStar}};
  add_legend(scene, entries, Corner::kTopRight);
  const std::vector<Text> texts = all_of<Text>(scene.overlay);
  ASSERT_EQ(texts.size(), 3u);
  EXPECT_EQ(texts[2].text, "steal");
  // The box lies in the top-right corner, inside the image.
  const FilledRect box = all_of<FilledRect>(scene.overlay).front();
  EXPECT_LE(box.max.x, 800.0);
  EXPECT_GT(box.min.x, 400.0);
  EXPECT_LT(box.max.y, 280.0);
  for (const Text& t : texts) EXPECT_GT(t.at.x, box.min.x);
}

}  // namespace
}  // namespace pitch::render
