// The area grid: numbering, edges, corners, goal pockets, neighbours, distances, state index.
#include "agents/area_grid.h"

#include <gtest/gtest.h>

#include <cmath>
#include <deque>
#include <stdexcept>
#include <vector>

namespace pitch::agents {
namespace {

using sim::Vec2;

AreaGrid grid402() {
  return make_area_grid(sim::FieldDef{}, 20, 20);
}
AreaGrid grid1602() {
  return make_area_grid(sim::FieldDef{}, 40, 40);
}

TEST(AreaGrid, SizesOfThePapersGrids) {
  const AreaGrid a = grid402(), b = grid1602();
  EXPECT_EQ(a.num_areas(), 402);
  EXPECT_EQ(b.num_areas(), 1602);
  EXPECT_EQ(num_states(a), 161604u);
  EXPECT_EQ(num_states(b), 2566404u);
  EXPECT_NEAR(a.cell_length, 0.20, 1e-12);
  EXPECT_NEAR(a.cell_width, 0.14, 1e-12);
  EXPECT_NEAR(b.cell_length, 0.10, 1e-12);
  EXPECT_NEAR(b.cell_width, 0.07, 1e-12);
  EXPECT_EQ(a.home_goal(), 400);
  EXPECT_EQ(a.away_goal(), 401);
  EXPECT_EQ(b.home_goal(), 1600);
  EXPECT_EQ(b.away_goal(), 1601);
}

TEST(AreaGrid, RejectsBadSizes) {
  EXPECT_THROW(make_area_grid(sim::FieldDef{}, 0, 20), std::invalid_argument);
  EXPECT_THROW(make_area_grid(sim::FieldDef{}, 20, -1), std::invalid_argument);
  EXPECT_THROW(make_area_grid(sim::FieldDef{}, 300, 300), std::invalid_argument);  // > 2^32 states
  sim::FieldDef flat;
  flat.width = 0.0;
  EXPECT_THROW(make_area_grid(flat, 20, 20), std::invalid_argument);
  EXPECT_NO_THROW(make_area_grid(sim::FieldDef{}, 7, 3));
}

struct PointCase {
  Vec2 p;
  int area;
};

TEST(AreaGrid, AreaOfPoints402) {
  const AreaGrid g = grid402();
  const double eps = 1e-9;
  const std::vector<PointCase> cases = {
      {{-2.0, -1.4}, 0},                     // bottom-left corner
      {{-1.8 - eps, -1.4 + 0.14 - eps}, 0},  // just inside cell 0
      {{col_edge(g, 1), -1.3}, 1},           // a vertical edge belongs to the right cell
      {{-1.9, row_edge(g, 1)}, 20},          // a horizontal edge belongs to the upper cell
      {{2.0, -1.4}, 19},                     // bottom-right corner (on the wall)
      {{-2.0, 1.4}, 380},                    // top-left corner
      {{2.0, 1.4}, 399},                     // top-right corner
      {{1.9999, 1.3999}, 399},
      {{0.0, 0.0}, 10 * 20 + 10},  // centre spot: lower edges belong to the cell
      {{-eps, -eps}, 9 * 20 + 9},
      {{-1.0, -0.5}, 6 * 20 + 5},  // the experiment's start
      {{1.0, 0.5}, 13 * 20 + 15},  // the experiment's ball
      {{-2.05, 0.0}, 400},         // home goal pocket
      {{-2.0 - eps, 0.19}, 400},
      {{-2.14, -0.2}, 400},  // the pocket's corner
      {{2.05, 0.1}, 401},    // away goal pocket
      {{2.0 + eps, -0.19}, 401},
      {{-2.0, 0.0}, 10 * 20 + 0},  // on the goal line: the cell
      {{2.0, 0.0}, 10 * 20 + 19},
      {{-2.05, 0.25}, 11 * 20 + 0},  // behind the wall beside the goal: nearest cell
      {{5.0, -5.0}, 19},             // far outside: clamped
      {{-5.0, 5.0}, 380},
  };
  for (const PointCase& c : cases)
    EXPECT_EQ(area_of(g, c.p), c.area) << "at (" << c.p.x << ", " << c.p.y << ")";
}

TEST(AreaGrid, AreaOfPoints1602) {
  const AreaGrid g = grid1602();
  const std::vector<PointCase> cases = {
      {{-2.0, -1.4}, 0},   {{2.0, 1.4}, 1599},           {{col_edge(g, 1), -1.4}, 1},
      {{-1.95, -1.3}, 40}, {{-1.0, -0.5}, 12 * 40 + 10}, {{1.0, 0.5}, 27 * 40 + 30},
      {{-2.1, 0.0}, 1600}, {{2.1, 0.0}, 1601},
  };
  for (const PointCase& c : cases)
    EXPECT_EQ(area_of(g, c.p), c.area) << "at (" << c.p.x << ", " << c.p.y << ")";
}

TEST(AreaGrid, EveryEdgeBelongsToTheCellAboveOrRight) {
  for (const AreaGrid& g : {grid402(), grid1602(), make_area_grid(sim::FieldDef{}, 13, 7)}) {
    const double y = (row_edge(g, 0) + row_edge(g, 1)) / 2;
    for (int k = 0; k < g.cols; ++k) {
      const double x = col_edge(g, k);
      EXPECT_EQ(area_col(g, area_of(g, {x, y})), k) << "col edge " << k;
      if (k > 0) {
        EXPECT_EQ(area_col(g, area_of(g, {std::nextafter(x, -10.0), y})), k - 1);
      }
    }
    const double x = (col_edge(g, 0) + col_edge(g, 1)) / 2;
    for (int k = 0; k < g.rows; ++k) {
      const double e = row_edge(g, k);
      EXPECT_EQ(area_row(g, area_of(g, {x, e})), k) << "row edge " << k;
      if (k > 0) {
        EXPECT_EQ(area_row(g, area_of(g, {x, std::nextafter(e, -10.0)})), k - 1);
      }
    }
  }
}

TEST(AreaGrid, CentresRoundTrip) {
  for (const AreaGrid& g : {grid402(), grid1602(), make_area_grid(sim::FieldDef{}, 13, 7)})
    for (int a = 0; a < g.num_areas(); ++a) EXPECT_EQ(area_of(g, area_centre(g, a)), a);
  const AreaGrid g = grid402();
  EXPECT_NEAR(area_centre(g, 0).x, -1.9, 1e-12);
  EXPECT_NEAR(area_centre(g, 0).y, -1.33, 1e-12);
  EXPECT_NEAR(area_centre(g, 399).x, 1.9, 1e-12);
  EXPECT_NEAR(area_centre(g, 399).y, 1.33, 1e-12);
  EXPECT_NEAR(area_centre(g, g.home_goal()).x, -2.075, 1e-12);
  EXPECT_NEAR(area_centre(g, g.away_goal()).x, 2.075, 1e-12);
  EXPECT_EQ(area_centre(g, g.away_goal()).y, 0.0);
}

TEST(AreaGrid, MouthRowsAreTheRowsWhoseCentreFacesTheMouth) {
  const AreaGrid a = grid402();  // row centres +-0.07 inside the 0.4 m mouth, +-0.21 outside
  EXPECT_EQ(a.mouth_row_begin, 9);
  EXPECT_EQ(a.mouth_row_end, 11);
  const AreaGrid b = grid1602();  // +-0.035, +-0.105, +-0.175
  EXPECT_EQ(b.mouth_row_begin, 17);
  EXPECT_EQ(b.mouth_row_end, 23);
}

struct MoveCase {
  int from;
  GridAction action;
  int to;
};

TEST(AreaGrid, Neighbours402) {
  const AreaGrid g = grid402();
  using A = GridAction;
  const std::vector<MoveCase> cases = {
      {0, A::kStay, 0},      {0, A::kUp, 20},       {0, A::kDown, 0},
      {0, A::kLeft, 0},      {0, A::kRight, 1},     {19, A::kRight, 19},
      {19, A::kDown, 19},    {19, A::kLeft, 18},    {399, A::kUp, 399},
      {399, A::kRight, 399}, {399, A::kDown, 379},  {380, A::kLeft, 380},
      {125, A::kUp, 145},    {125, A::kDown, 105},  {125, A::kLeft, 124},
      {125, A::kRight, 126}, {180, A::kLeft, 400},  // (0, 9): in front of the home goal
      {200, A::kLeft, 400},                         // (0, 10)
      {160, A::kLeft, 160},                         // (0, 8): beside the mouth, a wall
      {220, A::kLeft, 220},                         // (0, 11)
      {199, A::kRight, 401}, {219, A::kRight, 401}, {239, A::kRight, 239},
      {400, A::kRight, 200},  // out of the home goal into the exit cell (0, rows / 2)
      {400, A::kLeft, 400},  {400, A::kUp, 400},    {400, A::kDown, 400},
      {400, A::kStay, 400},  {401, A::kLeft, 219},  {401, A::kRight, 401},
  };
  for (const MoveCase& c : cases)
    EXPECT_EQ(neighbour_area(g, c.from, c.action), c.to) << c.from << " " << to_string(c.action);
}

struct DistanceCase {
  int from;
  int to;
  int distance;
};

TEST(AreaGrid, ManhattanDistance) {
  const AreaGrid g = grid402();
  const std::vector<DistanceCase> cases = {
      {125, 275, 17},  // the experiment: 10 columns, 7 rows
      {275, 125, 17},
      {0, 399, 38},
      {5, 5, 0},
      {180, 400, 1},
      {160, 400, 2},
      {5, 400, 5 + 9 + 1},            // to the nearest mouth cell (0, 9), then in
      {12 * 20 + 3, 400, 3 + 2 + 1},  // (3, 12) -> (0, 10) -> goal
      {400, 200, 1},
      {400, 180, 2},
      {400, 401, 21},
      {401, 400, 21},
      {400, 400, 0},
      {401, 0, 1 + 19 + 10},
  };
  for (const DistanceCase& c : cases)
    EXPECT_EQ(manhattan_distance(g, c.from, c.to), c.distance) << c.from << " -> " << c.to;
  const AreaGrid b = grid1602();
  EXPECT_EQ(manhattan_distance(b, area_of(b, {-1.0, -0.5}), area_of(b, {1.0, 0.5})), 35);
}

// Breadth-first search over neighbour_area from `from`: the true fewest moves.
std::vector<int> bfs(const AreaGrid& g, int from) {
  std::vector<int> dist(g.num_areas(), -1);
  std::deque<int> queue{from};
  dist[from] = 0;
  while (!queue.empty()) {
    const int a = queue.front();
    queue.pop_front();
    for (int k = 0; k < kNumGridActions; ++k) {
      const int b = neighbour_area(g, a, static_cast<GridAction>(k));
      if (dist[b] < 0) {
        dist[b] = dist[a] + 1;
        queue.push_back(b);
      }
    }
  }
  return dist;
}

TEST(AreaGrid, ManhattanDistanceIsTheFewestMoves) {
  for (const AreaGrid& g : {grid402(), make_area_grid(sim::FieldDef{}, 13, 9)}) {
    for (int from = 0; from < g.num_areas(); ++from) {
      const std::vector<int> d = bfs(g, from);
      for (int to = 0; to < g.num_areas(); ++to)
        ASSERT_EQ(manhattan_distance(g, from, to), d[to]) << from << " -> " << to;
    }
  }
}

TEST(AreaGrid, GoalsNoCellFacesAreUnreachable) {
  const AreaGrid g = make_area_grid(sim::FieldDef{}, 10, 2);  // row centres +-0.7, mouth 0.4 m
  EXPECT_EQ(g.mouth_row_begin, g.mouth_row_end);
  EXPECT_EQ(manhattan_distance(g, 0, g.home_goal()), -1);
  EXPECT_EQ(neighbour_area(g, cell_area(g, 0, 1), GridAction::kLeft), cell_area(g, 0, 1));
}

TEST(AreaGrid, StateIndex) {
  const AreaGrid g = grid1602();
  struct Case {
    int agent, ball;
    std::uint32_t state;
  };
  const std::vector<Case> cases = {
      {0, 0, 0u},
      {0, 1, 1u},
      {1, 0, 1602u},
      {1601, 1601, 2566403u},
      {490, 1110, 490u * 1602u + 1110u},
  };
  for (const Case& c : cases) {
    EXPECT_EQ(state_index(g, c.agent, c.ball), c.state);
    EXPECT_EQ(agent_area_of_state(g, c.state), c.agent);
    EXPECT_EQ(ball_area_of_state(g, c.state), c.ball);
  }
}

}  // namespace
}  // namespace pitch::agents
