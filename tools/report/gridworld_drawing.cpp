#include "tools/report/gridworld_drawing.h"

#include <algorithm>
#include <vector>

namespace pitch::report {

render::Scene gridworld_scene(const learning::GridworldSpec& g, int width) {
  render::Scene scene =
      render::grid_world_scene(g.cols, g.rows, std::max(16, std::min(48, width / g.cols)));
  const render::GridLayout layout = gridworld_layout(g);
  std::vector<int> cliff;
  for (const auto& c : g.cliff) cliff.push_back(c.row * g.cols + c.col);
  render::add_cells(scene, layout, cliff, render::rgb(0x555555));
  const int start[] = {g.start.row * g.cols + g.start.col};
  const int goal[] = {g.goal.row * g.cols + g.goal.col};
  render::add_cells(scene, layout, start, render::rgb(0x56B4E9));
  render::add_cells(scene, layout, goal, render::rgb(0x009E73));
  return scene;
}

render::GridLayout gridworld_layout(const learning::GridworldSpec& g) {
  return render::grid_world_layout(g.cols, g.rows);
}

}  // namespace pitch::report
