// pitch Python module: drawing an environment's current state (render_state.h).
#include "tools/python/render_state.h"

#include <vector>

#include "render/scene_builders.h"

namespace pitch::python {

render::Scene match_scene(const sim::Match& match, int grid_cols, int grid_rows) {
  render::FieldStyle style;
  style.width_px = kRenderWidth;
  style.height_px = kRenderHeight;
  style.grid_cols = grid_cols;
  style.grid_rows = grid_rows;
  render::Scene scene = render::field_scene(match.def(), style);
  const sim::MatchState& s = match.state();
  const auto robots = s.robot_span();
  int index[2] = {0, 0};
  for (const auto& r : robots) {
    const auto& team = match.def().teams[static_cast<std::size_t>(r.team)];
    const int i = index[r.team]++;
    const double size = i < static_cast<int>(team.robots.size())
                            ? team.robots[static_cast<std::size_t>(i)].size
                            : sim::RobotDef{}.size;
    render::add_robot(scene, r.pose, size, r.team == 0 ? style.home_goal : style.away_goal);
  }
  render::add_ball(scene, s.ball.position, match.def().ball.radius);
  return scene;
}

render::Scene gridworld_scene(const learning::Gridworld& g) {
  const auto& spec = g.spec();
  render::Scene scene = render::grid_world_scene(spec.cols, spec.rows);
  const render::GridLayout layout = render::grid_world_layout(spec.cols, spec.rows);
  std::vector<int> cliff;
  for (const auto& c : spec.cliff) cliff.push_back(static_cast<int>(g.state_of(c)));
  render::add_cells(scene, layout, cliff, render::rgb(0x7a2e2e));
  const int goal[] = {static_cast<int>(g.state_of(spec.goal))};
  render::add_cells(scene, layout, goal, render::rgb(0x2f6f3e));
  const learning::Cell p = g.position();
  render::add_marker(scene, layout.cell_centre(p.col, p.row), render::MarkerShape::kDisc,
                     render::rgb(0xE69F00), 30.0);
  return scene;
}

void copy_rgb(const render::Image& image, std::uint8_t* rgb) {
  const std::uint8_t* p = image.rgba.data();
  const std::size_t pixels = static_cast<std::size_t>(image.width) * image.height;
  for (std::size_t i = 0; i < pixels; ++i, p += 4, rgb += 3) {
    rgb[0] = p[0];
    rgb[1] = p[1];
    rgb[2] = p[2];
  }
}

}  // namespace pitch::python
