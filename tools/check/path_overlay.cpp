#include "tools/check/path_overlay.h"

#include <algorithm>
#include <stdexcept>

#include "agents/area_grid.h"
#include "render/render.h"
#include "tools/report/png_file.h"

namespace pitch::report {

std::pair<int, int> area_grid_of(const worlds::World& w) {
  if (w.kind == worlds::ExperimentKind::kGridworld) return {w.gridworld.cols, w.gridworld.rows};
  if (w.kind == worlds::ExperimentKind::kBallFinding)
    return {w.ball_finding.grid.cols, w.ball_finding.grid.rows};
  return {0, 0};
}

std::vector<sim::Vec2> area_centres(const worlds::World& w,
                                    const std::vector<std::int64_t>& areas) {
  const auto [cols, rows] = area_grid_of(w);
  return area_centres(w, areas, cols, rows);
}

std::vector<sim::Vec2> area_centres(const worlds::World& w, const std::vector<std::int64_t>& areas,
                                    int cols, int rows) {
  std::vector<sim::Vec2> out;
  if (cols < 1 || rows < 1) return out;
  if (w.kind == worlds::ExperimentKind::kGridworld) {
    const auto& g = w.gridworld;
    const render::GridLayout layout = render::grid_world_layout(g.cols, g.rows);
    for (auto a : areas)
      if (a >= 0 && a < static_cast<std::int64_t>(cols) * rows)
        out.push_back(layout.cell_centre(static_cast<int>(a % cols), static_cast<int>(a / cols)));
    return out;
  }
  if (w.kind != worlds::ExperimentKind::kBallFinding) return out;
  agents::AreaGrid grid;
  try {
    grid = agents::make_area_grid(w.sim.field, cols, rows);
  } catch (const std::invalid_argument&) {
    return out;  // a grid no world could have (a crafted golden): nothing to draw
  }
  for (auto a : areas)
    if (a >= 0 && a < grid.num_areas())
      out.push_back(agents::area_centre(grid, static_cast<int>(a)));
  return out;
}

void write_path_overlay(const worlds::World& w, const OverlayPath& first, const OverlayPath& second,
                        const std::string& title, const std::filesystem::path& file) {
  render::Scene scene;
  if (w.kind == worlds::ExperimentKind::kGridworld) {
    const auto& g = w.gridworld;
    scene = render::grid_world_scene(g.cols, g.rows, std::max(16, std::min(48, 800 / g.cols)));
  } else {
    render::FieldStyle style;
    style.width_px = 800;
    style.height_px = 560;
    if (w.kind == worlds::ExperimentKind::kBallFinding) {
      style.grid_cols = w.ball_finding.grid.cols;
      style.grid_rows = w.ball_finding.grid.rows;
    }
    scene = render::field_scene(w.sim, style);
  }
  render::TrajectoryStyle a;
  a.color = render::rgb(0x56B4E9);
  a.width_px = 4.0;
  render::TrajectoryStyle b;
  b.color = render::rgb(0xE69F00);
  b.width_px = 2.0;
  render::add_trajectory(scene, first.points, a);
  render::add_trajectory(scene, second.points, b);
  if (w.kind == worlds::ExperimentKind::kBallFinding)
    render::add_ball(scene, w.ball_finding.ball_position, w.sim.ball.radius);
  // The markers add_trajectory puts at both ends of each path, explained beside the paths.
  const render::Color grey = render::rgb(0x404040);
  const render::LegendEntry legend[] = {
      {a.color, first.label},
      {b.color, second.label},
      {grey, "ring: where a path starts", render::Swatch::kMarker, render::MarkerShape::kRing},
      {grey, "square: where it ends", render::Swatch::kMarker, render::MarkerShape::kSquare}};
  render::add_legend(scene, legend, render::Corner::kBottomRight);
  render::add_title(scene, title);
  render::Renderer renderer;
  std::filesystem::create_directories(file.parent_path());
  render_png(renderer, scene, file);
}

}  // namespace pitch::report
