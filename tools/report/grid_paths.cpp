// The kinds whose greedy policy is a path over numbered areas (report_kinds.h, GridPaths):
// gridworld (its cells, drawn by gridworld_drawing) and ball finding (the area grid of its field).
#include <stdexcept>

#include "agents/area_grid.h"
#include "render/scene_builders.h"
#include "tools/report/gridworld_drawing.h"
#include "tools/report/kind_parts.h"

namespace pitch::report {

std::pair<int, int> gridworld_grid(const worlds::World& w) {
  return {w.gridworld.cols, w.gridworld.rows};
}

std::vector<sim::Vec2> gridworld_centres(const worlds::World& w,
                                         const std::vector<std::int64_t>& areas, int cols,
                                         int rows) {
  std::vector<sim::Vec2> out;
  const render::GridLayout layout = gridworld_layout(w.gridworld);
  for (auto a : areas)
    if (a >= 0 && a < static_cast<std::int64_t>(cols) * rows)
      out.push_back(layout.cell_centre(static_cast<int>(a % cols), static_cast<int>(a / cols)));
  return out;
}

render::Scene gridworld_background(const worlds::World& w, int width) {
  return gridworld_scene(w.gridworld, width);
}

std::pair<int, int> ball_finding_grid(const worlds::World& w) {
  return {w.ball_finding.grid.cols, w.ball_finding.grid.rows};
}

std::vector<sim::Vec2> ball_finding_centres(const worlds::World& w,
                                            const std::vector<std::int64_t>& areas, int cols,
                                            int rows) {
  std::vector<sim::Vec2> out;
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

render::Scene ball_finding_background(const worlds::World& w, int width) {
  render::FieldStyle style;
  style.width_px = width;
  style.height_px = width * 7 / 10;
  style.grid_cols = w.ball_finding.grid.cols;
  style.grid_rows = w.ball_finding.grid.rows;
  return render::field_scene(w.sim, style);
}

void ball_finding_foreground(const worlds::World& w, render::Scene& scene) {
  render::add_ball(scene, w.ball_finding.ball_position, w.sim.ball.radius);
}

}  // namespace pitch::report
