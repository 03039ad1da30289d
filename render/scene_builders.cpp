// pitch::render scene builders.
#include "render/scene_builders.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <stdexcept>

#include "render/palette.h"
#include "render/text.h"

namespace pitch::render {
namespace {

constexpr Color kOutline = rgb(0x111111);
constexpr Color kLegendBack = rgb(0xffffff, 0.88);
constexpr Color kLegendText = rgb(0x111111);

void check_cells(const GridLayout& grid, std::size_t n, const char* what) {
  if (grid.cols <= 0 || grid.rows <= 0)
    throw std::invalid_argument(std::string(what) + ": empty grid");
  if (n != static_cast<std::size_t>(grid.cols) * grid.rows) {
    throw std::invalid_argument(std::string(what) + ": " + std::to_string(n) + " values for a " +
                                std::to_string(grid.cols) + " x " + std::to_string(grid.rows) +
                                " grid (need " + std::to_string(grid.cols * grid.rows) + ")");
  }
}

std::vector<Vec2> circle_points(Vec2 c, double r, int n) {
  std::vector<Vec2> pts;
  pts.reserve(n);
  for (int i = 0; i < n; ++i) {
    const double t = 2.0 * std::numbers::pi * i / n;
    pts.push_back({c.x + r * std::cos(t), c.y + r * std::sin(t)});
  }
  return pts;
}

void add_path(Scene& scene, std::vector<Vec2> points, const TrajectoryStyle& style) {
  if (points.empty()) return;
  const Vec2 first = points.front(), last = points.back();
  if (points.size() >= 2) {
    scene.world.add(Polyline{std::move(points), style.color, style.width_px, false});
  }
  if (style.mark_start) {
    scene.world.add(Marker{first, MarkerShape::kRing, style.color, style.marker_px, 2.5, kOutline});
  }
  if (style.mark_end) {
    scene.world.add(
        Marker{last, MarkerShape::kSquare, style.color, 0.8 * style.marker_px, 1.5, kOutline});
  }
}

// Corner placement of a w x h box inside [lo, hi] with an inset.
Vec2 corner_origin(Vec2 lo, Vec2 hi, double w, double h, Corner corner, double inset) {
  const bool left = corner == Corner::kTopLeft || corner == Corner::kBottomLeft;
  const bool top = corner == Corner::kTopLeft || corner == Corner::kTopRight;
  return {left ? lo.x + inset : hi.x - inset - w, top ? lo.y + inset : hi.y - inset - h};
}

}  // namespace

GridLayout field_grid(const sim::FieldDef& field, int cols, int rows) {
  return {{-0.5 * field.length, -0.5 * field.width},
          {0.5 * field.length, 0.5 * field.width},
          cols,
          rows,
          false};
}

GridLayout grid_world_layout(int cols, int rows) {
  return {{0.0, 0.0}, {static_cast<double>(cols), static_cast<double>(rows)}, cols, rows, true};
}

Scene field_scene(const sim::WorldDef& world, const FieldStyle& style) {
  const sim::FieldDef& f = world.field;
  const double hl = 0.5 * f.length, hw = 0.5 * f.width;
  const double gw = 0.5 * f.goal.width, gd = f.goal.depth, t = style.wall_thickness;
  const double outer_x = hl + std::max(gd, 0.0) + t;
  Scene scene;
  scene.view = fit_view({-outer_x, -hw - t}, {outer_x, hw + t}, style.width_px, style.height_px,
                        style.margin_px);
  scene.background = style.background;
  Layer& w = scene.world;

  // Walls as a frame around the grass, goal pockets with their own walls behind each goal line.
  // The frame as four strips: a full rectangle under the grass would cost a second fill.
  w.add(FilledRect{{-hl - t, hw}, {hl + t, hw + t}, style.walls});
  w.add(FilledRect{{-hl - t, -hw - t}, {hl + t, -hw}, style.walls});
  w.add(FilledRect{{-hl - t, -hw}, {-hl, hw}, style.walls});
  w.add(FilledRect{{hl, -hw}, {hl + t, hw}, style.walls});
  w.add(FilledRect{{-hl - gd - t, -gw - t}, {-hl, gw + t}, style.walls});
  w.add(FilledRect{{hl, -gw - t}, {hl + gd + t, gw + t}, style.walls});
  w.add(FilledRect{{-hl - gd, -gw}, {-hl, gw}, style.home_goal});
  w.add(FilledRect{{hl, -gw}, {hl + gd, gw}, style.away_goal});
  w.add(FilledRect{{-hl, -hw}, {hl, hw}, style.grass});

  if (style.grid_cols > 0 && style.grid_rows > 0) {
    // Straight on the grass, so the blend can be done here: opaque lines draw faster.
    const Color grid = with_alpha(mix(style.grass, style.grid, style.grid.a), style.grass.a);
    add_grid(scene, field_grid(f, style.grid_cols, style.grid_rows), grid, style.grid_px);
  }

  w.add(Polyline{{{-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}}, style.lines, style.line_px, true});
  w.add(Polyline{{{0.0, -hw}, {0.0, hw}}, style.lines, style.line_px, false});
  w.add(Polyline{circle_points({0.0, 0.0}, style.centre_circle_radius, 96), style.lines,
                 style.line_px, true});
  w.add(Disc{{0.0, 0.0}, 0.02, style.lines});
  return scene;
}

Scene grid_world_scene(int cols, int rows, int cell_px) {
  if (cols <= 0 || rows <= 0 || cell_px <= 0) {
    throw std::invalid_argument("grid_world_scene: cols, rows and cell_px must be positive");
  }
  const GridLayout grid = grid_world_layout(cols, rows);
  constexpr double kMargin = 8.0;
  Scene scene;
  scene.view = fit_view(grid.min, grid.max, cols * cell_px + 2 * static_cast<int>(kMargin),
                        rows * cell_px + 2 * static_cast<int>(kMargin), kMargin);
  scene.background = rgb(0xffffff);
  scene.world.add(FilledRect{grid.min, grid.max, rgb(0xf4f4f0)});
  add_grid(scene, grid, rgb(0x9a9a9a), 1.0);
  return scene;
}

void add_grid(Scene& scene, const GridLayout& grid, Color color, double width_px) {
  const Vec2 s = grid.cell_size();
  for (int c = 0; c <= grid.cols; ++c) {
    const double x = grid.min.x + c * s.x;
    scene.world.add(Polyline{{{x, grid.min.y}, {x, grid.max.y}}, color, width_px, false});
  }
  for (int r = 0; r <= grid.rows; ++r) {
    const double y = grid.min.y + r * s.y;
    scene.world.add(Polyline{{{grid.min.x, y}, {grid.max.x, y}}, color, width_px, false});
  }
}

void add_cells(Scene& scene, const GridLayout& grid, std::span<const int> cells, Color color) {
  for (int cell : cells) {
    if (cell < 0 || cell >= grid.cols * grid.rows) {
      throw std::invalid_argument("add_cells: cell " + std::to_string(cell) + " outside the grid");
    }
    const Vec2 lo = grid.cell_min(cell % grid.cols, cell / grid.cols);
    scene.world.add(FilledRect{lo, lo + grid.cell_size(), color});
  }
}

void add_robot(Scene& scene, Pose pose, double size, Color fill, bool dribbler) {
  scene.world.add(OrientedBox{pose, size, size, fill, kOutline, 1.5, kOutline, 2.0});
  if (!dribbler) return;
  // A bar a sixth of the body deep across 80% of the front face, just inside it.
  const double depth = size / 6;
  const double inset = size / 2 - depth / 2;
  const Pose bar{pose.x + inset * std::cos(pose.heading), pose.y + inset * std::sin(pose.heading),
                 pose.heading};
  scene.world.add(OrientedBox{bar, depth, 0.8 * size, kOutline, kOutline, 0.0, kOutline, 0.0});
}

void add_start_robots(Scene& scene, const sim::WorldDef& world, const FieldStyle& style) {
  for (int team = 0; team < 2; ++team) {
    for (const sim::RobotDef& robot : world.teams[team].robots) {
      add_robot(scene, robot.start, robot.size, team == 0 ? style.home_goal : style.away_goal,
                robot.dribbler.enabled);
    }
  }
}

void add_ball(Scene& scene, Vec2 position, double radius) {
  scene.world.add(Disc{position, radius, rgb(0xffffff), kOutline, 1.0});
}

void add_trajectory(Scene& scene, std::span<const Pose> path, const TrajectoryStyle& style) {
  std::vector<Vec2> points;
  points.reserve(path.size());
  for (const Pose& p : path) points.push_back(p.position());
  add_path(scene, std::move(points), style);
}

void add_trajectory(Scene& scene, std::span<const Vec2> path, const TrajectoryStyle& style) {
  add_path(scene, {path.begin(), path.end()}, style);
}

std::vector<Color> add_trajectories(Scene& scene, std::span<const std::vector<Pose>> runs,
                                    double width_px) {
  std::vector<Color> colors;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    TrajectoryStyle style;
    style.color = field_palette(static_cast<int>(i));
    style.width_px = width_px;
    add_trajectory(scene, std::span<const Pose>(runs[i]), style);
    colors.push_back(style.color);
  }
  return colors;
}

void add_marker(Scene& scene, Vec2 position, MarkerShape shape, Color color, double size_px) {
  scene.world.add(Marker{position, shape, color, size_px, 2.5, kOutline});
}

void add_label(Scene& scene, Vec2 position, std::string text, Color color, double size_px,
               Anchor anchor) {
  scene.world.add(Text{position, std::move(text), size_px, color, anchor, false});
}

void add_title(Scene& scene, std::string text, double size_px) {
  const double w = text_width(text, size_px) + 16.0, h = text_height(size_px) + 6.0;
  const double cx = 0.5 * scene.view.width_px;
  scene.overlay.add(FilledRect{{cx - 0.5 * w, 2.0}, {cx + 0.5 * w, 2.0 + h}, rgb(0x000000, 0.55)});
  scene.overlay.add(Text{{cx, 5.0}, std::move(text), size_px, rgb(0xffffff), Anchor::kTop, false});
}

void add_policy_arrows(Scene& scene, const GridLayout& grid, std::span<const int> actions,
                       const PolicyStyle& style) {
  check_cells(grid, actions.size(), "add_policy_arrows");
  const Vec2 s = grid.cell_size();
  const double half = 0.5 * style.length;
  const double dot = 0.12 * std::min(s.x, s.y);
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      const int action = actions[static_cast<std::size_t>(row) * grid.cols + col];
      if (action < -1 || action > 4) {
        throw std::invalid_argument("add_policy_arrows: action " + std::to_string(action) +
                                    " at cell " + std::to_string(row * grid.cols + col) +
                                    " (expected -1..4)");
      }
      if (action < 0) continue;
      const Vec2 c = grid.cell_centre(col, row);
      if (action == 0) {
        scene.world.add(Disc{c, dot, style.stay, kOutline, 1.0});
        continue;
      }
      // Directions on screen: up is +y in the world for both grid conventions.
      const Vec2 d = action == 1   ? Vec2{0.0, half * s.y}
                     : action == 2 ? Vec2{0.0, -half * s.y}
                     : action == 3 ? Vec2{-half * s.x, 0.0}
                                   : Vec2{half * s.x, 0.0};
      scene.world.add(Arrow{c - d, c + d, style.arrow, style.width_px, 0.45});
    }
  }
}

ValueRange add_heat_map(Scene& scene, const GridLayout& grid, std::span<const double> values,
                        const HeatMapStyle& style) {
  check_cells(grid, values.size(), "add_heat_map");
  ValueRange range{std::numeric_limits<double>::infinity(),
                   -std::numeric_limits<double>::infinity()};
  for (double v : values) {
    if (std::isfinite(v)) range.min = std::min(range.min, v), range.max = std::max(range.max, v);
  }
  if (!std::isfinite(range.min)) range = {0.0, 1.0};
  if (!std::isnan(style.min)) range.min = style.min;
  if (!std::isnan(style.max)) range.max = style.max;
  const double span = range.max > range.min ? range.max - range.min : 1.0;
  const Vec2 s = grid.cell_size();
  for (int row = 0; row < grid.rows; ++row) {
    for (int col = 0; col < grid.cols; ++col) {
      const double v = values[static_cast<std::size_t>(row) * grid.cols + col];
      if (!std::isfinite(v)) continue;
      const Vec2 lo = grid.cell_min(col, row);
      scene.world.add(
          FilledRect{lo, lo + s, with_alpha(viridis((v - range.min) / span), style.alpha)});
    }
  }
  if (style.colorbar) {
    // A compact horizontal bar in the bottom-right corner of the image.
    constexpr double kBarW = 160.0, kBarH = 10.0, kText = 11.0, kPad = 6.0;
    const double box_w = kBarW + 2 * kPad;
    const double box_h = kBarH + 2 * kPad + 2 * text_height(kText) + 2.0;
    const Vec2 o =
        corner_origin({0.0, 0.0}, {double(scene.view.width_px), double(scene.view.height_px)},
                      box_w, box_h, Corner::kBottomRight, 4.0);
    Layer& ov = scene.overlay;
    ov.add(FilledRect{o, {o.x + box_w, o.y + box_h}, kLegendBack, rgb(0x666666), 1.0});
    double y = o.y + kPad;
    if (!style.label.empty()) {
      ov.add(
          Text{{o.x + 0.5 * box_w, y - 2.0}, style.label, kText, kLegendText, Anchor::kTop, false});
    }
    y += text_height(kText);
    constexpr int kSteps = 48;
    for (int i = 0; i < kSteps; ++i) {
      const double x0 = o.x + kPad + kBarW * i / kSteps, x1 = o.x + kPad + kBarW * (i + 1) / kSteps;
      ov.add(FilledRect{{x0, y}, {x1 + 0.5, y + kBarH}, viridis((i + 0.5) / kSteps)});
    }
    char lo_text[32], hi_text[32];
    std::snprintf(lo_text, sizeof lo_text, "%.3g", range.min == 0.0 ? 0.0 : range.min);  // no "-0"
    std::snprintf(hi_text, sizeof hi_text, "%.3g", range.max == 0.0 ? 0.0 : range.max);
    ov.add(
        Text{{o.x + kPad, y + kBarH + 1.0}, lo_text, kText, kLegendText, Anchor::kTopLeft, false});
    ov.add(Text{{o.x + kPad + kBarW, y + kBarH + 1.0},
                hi_text,
                kText,
                kLegendText,
                Anchor::kTopRight,
                false});
  }
  return range;
}

void add_legend(Layer& overlay, std::span<const LegendEntry> entries, Vec2 lo, Vec2 hi,
                Corner corner, double size_px) {
  if (entries.empty()) return;
  const double row_h = std::max(text_height(size_px), 12.0) + 3.0;
  const double swatch_w = 24.0, pad = 7.0;
  double label_w = 0.0;
  for (const LegendEntry& e : entries) label_w = std::max(label_w, text_width(e.label, size_px));
  const double box_w = pad + swatch_w + 6.0 + label_w + pad;
  const double box_h = 2 * pad + row_h * entries.size() - 3.0;
  const Vec2 o = corner_origin(lo, hi, box_w, box_h, corner, 8.0);
  overlay.add(FilledRect{o, {o.x + box_w, o.y + box_h}, kLegendBack, rgb(0x888888), 1.0});
  for (std::size_t i = 0; i < entries.size(); ++i) {
    const LegendEntry& e = entries[i];
    const double cy = o.y + pad + row_h * i + 0.5 * (row_h - 3.0);
    const double x0 = o.x + pad, x1 = x0 + swatch_w;
    switch (e.swatch) {
      case Swatch::kLine:
        // A dark edge keeps light colours (white, yellow) visible on the light box.
        overlay.add(Polyline{{{x0, cy}, {x1, cy}}, rgb(0x333333), 5.0, false});
        overlay.add(Polyline{{{x0 + 1.0, cy}, {x1 - 1.0, cy}}, e.color, 3.0, false});
        break;
      case Swatch::kBox:
        overlay.add(FilledRect{{x0 + 4.0, cy - 5.0}, {x1 - 4.0, cy + 5.0}, e.color, kOutline, 1.0});
        break;
      case Swatch::kMarker:
        overlay.add(Marker{{0.5 * (x0 + x1), cy}, e.shape, e.color, 11.0, 2.5, kOutline});
        break;
    }
    overlay.add(Text{{x1 + 6.0, cy}, e.label, size_px, kLegendText, Anchor::kLeft, false});
  }
}

void add_legend(Scene& scene, std::span<const LegendEntry> entries, Corner corner, double size_px) {
  add_legend(scene.overlay, entries, {0.0, 0.0},
             {double(scene.view.width_px), double(scene.view.height_px)}, corner, size_px);
}

}  // namespace pitch::render
