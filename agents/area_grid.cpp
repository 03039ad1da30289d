#include "agents/area_grid.h"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <string>

namespace pitch::agents {
namespace {

// The index k of the cell [edge(k), edge(k+1)) holding v, for n cells. The floor estimate can be
// off by one next to an edge through rounding; correcting it against edge() itself keeps
// area_of() exactly consistent with col_edge() / row_edge().
template <class Edge>
int locate(double v, int n, double lo, double extent, Edge edge) {
  int k = static_cast<int>(std::floor((v - lo) * n / extent));
  k = std::clamp(k, 0, n - 1);
  if (k > 0 && v < edge(k)) --k;
  if (k < n - 1 && v >= edge(k + 1)) ++k;
  return k;
}

}  // namespace

AreaGrid make_area_grid(const sim::FieldDef& field, int cols, int rows) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("pitch::agents::make_area_grid: " + what);
  };
  require(cols > 0 && rows > 0, "grid cols and rows must be positive (got " + std::to_string(cols) +
                                    " x " + std::to_string(rows) + ")");
  require(field.length > 0.0 && field.width > 0.0, "field length and width must be positive");
  require(field.goal.width >= 0.0 && field.goal.depth >= 0.0,
          "goal width and depth must not be negative");
  // (areas)^2 states must fit the 32-bit state index.
  require(static_cast<std::uint64_t>(cols) * static_cast<std::uint64_t>(rows) + 2 <= 65535,
          "grid " + std::to_string(cols) + " x " + std::to_string(rows) +
              " has too many areas for a 32-bit (agent, ball) state index");
  AreaGrid g;
  g.cols = cols;
  g.rows = rows;
  g.length = field.length;
  g.width = field.width;
  g.goal_width = field.goal.width;
  g.goal_depth = field.goal.depth;
  g.cell_length = field.length / cols;
  g.cell_width = field.width / rows;
  g.mouth_row_begin = rows;
  g.mouth_row_end = rows;
  for (int r = 0; r < rows; ++r) {
    const double centre = (row_edge(g, r) + row_edge(g, r + 1)) / 2;
    if (std::abs(centre) < g.goal_width / 2) {
      if (g.mouth_row_begin == rows) g.mouth_row_begin = r;
      g.mouth_row_end = r + 1;
    }
  }
  if (g.mouth_row_begin == rows) g.mouth_row_begin = g.mouth_row_end = rows / 2;
  return g;
}

AreaGrid make_area_grid(const sim::FieldDef& field, const GridDef& grid) {
  return make_area_grid(field, grid.cols, grid.rows);
}

double col_edge(const AreaGrid& grid, int k) {
  return -grid.length / 2 + grid.length * k / grid.cols;
}

double row_edge(const AreaGrid& grid, int k) {
  return -grid.width / 2 + grid.width * k / grid.rows;
}

int cell_area(const AreaGrid& grid, int col, int row) {
  return row * grid.cols + col;
}

int area_col(const AreaGrid& grid, int area) {
  if (area == grid.home_goal()) return -1;
  if (area == grid.away_goal()) return grid.cols;
  return area % grid.cols;
}

int area_row(const AreaGrid& grid, int area) {
  if (grid.is_goal(area)) return grid.rows / 2;
  return area / grid.cols;
}

bool is_mouth_row(const AreaGrid& grid, int row) {
  return row >= grid.mouth_row_begin && row < grid.mouth_row_end;
}

int area_of(const AreaGrid& grid, sim::Vec2 p) {
  const double hx = grid.length / 2;
  if (std::abs(p.y) <= grid.goal_width / 2) {
    if (p.x < -hx) return grid.home_goal();
    if (p.x > hx) return grid.away_goal();
  }
  const int col =
      locate(p.x, grid.cols, -hx, grid.length, [&](int k) { return col_edge(grid, k); });
  const int row =
      locate(p.y, grid.rows, -grid.width / 2, grid.width, [&](int k) { return row_edge(grid, k); });
  return cell_area(grid, col, row);
}

sim::Vec2 area_centre(const AreaGrid& grid, int area) {
  const double hx = grid.length / 2;
  if (area == grid.home_goal()) return {-hx - grid.goal_depth / 2, 0.0};
  if (area == grid.away_goal()) return {hx + grid.goal_depth / 2, 0.0};
  const int col = area_col(grid, area), row = area_row(grid, area);
  return {(col_edge(grid, col) + col_edge(grid, col + 1)) / 2,
          (row_edge(grid, row) + row_edge(grid, row + 1)) / 2};
}

int neighbour_area(const AreaGrid& grid, int area, GridAction action) {
  if (area == grid.home_goal())
    return action == GridAction::kRight ? cell_area(grid, 0, grid.rows / 2) : area;
  if (area == grid.away_goal())
    return action == GridAction::kLeft ? cell_area(grid, grid.cols - 1, grid.rows / 2) : area;
  const int col = area_col(grid, area), row = area_row(grid, area);
  switch (action) {
    case GridAction::kStay:
      return area;
    case GridAction::kUp:
      return row + 1 < grid.rows ? cell_area(grid, col, row + 1) : area;
    case GridAction::kDown:
      return row > 0 ? cell_area(grid, col, row - 1) : area;
    case GridAction::kLeft:
      if (col > 0) return cell_area(grid, col - 1, row);
      return is_mouth_row(grid, row) ? grid.home_goal() : area;
    case GridAction::kRight:
      if (col + 1 < grid.cols) return cell_area(grid, col + 1, row);
      return is_mouth_row(grid, row) ? grid.away_goal() : area;
  }
  return area;
}

int manhattan_distance(const AreaGrid& grid, int from, int to) {
  if (from == to) return 0;
  if (grid.is_goal(from)) {
    const GridAction out = from == grid.home_goal() ? GridAction::kRight : GridAction::kLeft;
    const int rest = manhattan_distance(grid, neighbour_area(grid, from, out), to);
    return rest < 0 ? -1 : 1 + rest;
  }
  const int col = area_col(grid, from), row = area_row(grid, from);
  if (grid.is_goal(to)) {
    if (grid.mouth_row_begin == grid.mouth_row_end) return -1;  // no cell faces the mouth
    const int end_col = to == grid.home_goal() ? 0 : grid.cols - 1;
    const int mouth_row = std::clamp(row, grid.mouth_row_begin, grid.mouth_row_end - 1);
    return std::abs(col - end_col) + std::abs(row - mouth_row) + 1;
  }
  return std::abs(col - area_col(grid, to)) + std::abs(row - area_row(grid, to));
}

std::uint32_t num_states(const AreaGrid& grid) {
  const auto n = static_cast<std::uint32_t>(grid.num_areas());
  return n * n;
}

std::uint32_t state_index(const AreaGrid& grid, int agent_area, int ball_area) {
  return static_cast<std::uint32_t>(agent_area) * static_cast<std::uint32_t>(grid.num_areas()) +
         static_cast<std::uint32_t>(ball_area);
}

int agent_area_of_state(const AreaGrid& grid, std::uint32_t state) {
  return static_cast<int>(state / static_cast<std::uint32_t>(grid.num_areas()));
}

int ball_area_of_state(const AreaGrid& grid, std::uint32_t state) {
  return static_cast<int>(state % static_cast<std::uint32_t>(grid.num_areas()));
}

}  // namespace pitch::agents
