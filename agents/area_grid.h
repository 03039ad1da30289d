// pitch::agents area grid: the field split into cols x rows cells plus the two goal pockets
// (DESIGN.md section 3). Pure functions of a plain AreaGrid, so everything is table-testable.
//
// Numbering and orientation (x toward the away goal, y up, origin at the centre spot):
//   - cell (col, row) is area row * cols + col (row-major); col 0 touches the home wall
//     (x = -length/2), row 0 touches the bottom wall (y = -width/2); "up" is row + 1.
//   - area cols * rows is the home goal pocket (x < -length/2, the goal the home team defends),
//     area cols * rows + 1 the away goal pocket (x > +length/2).
// A cell holds its lower edges: [x0, x1) x [y0, y1); points on the field's top or right wall
// belong to the last row or column, points outside the field and pockets to the nearest cell.
// The mouth cells of a goal are the cells of its end column whose centre lies within the mouth
// (|y| < goal width / 2); a goal is entered from any of them and left (one "right" from the home
// goal, one "left" from the away goal) into the cell of row rows / 2 in front of it.
#pragma once

#include <cstdint>

#include "agents/ball_finding_def.h"
#include "agents/grid_action.h"
#include "sim/types.h"
#include "sim/world_def.h"

namespace pitch::agents {

/// The geometry of an area grid; make_area_grid() fills and validates it.
struct AreaGrid {
  int cols = 0;              ///< cells along x
  int rows = 0;              ///< cells along y
  double length = 0.0;       ///< field x extent, metres
  double width = 0.0;        ///< field y extent, metres
  double goal_width = 0.0;   ///< goal mouth (y extent), metres
  double goal_depth = 0.0;   ///< goal pocket depth (x extent behind the goal line), metres
  double cell_length = 0.0;  ///< x extent of a cell, metres
  double cell_width = 0.0;   ///< y extent of a cell, metres
  int mouth_row_begin = 0;   ///< first row whose end cells face a goal mouth
  int mouth_row_end = 0;     ///< one past the last such row (== begin when no cell faces it)

  /// cols * rows.
  int num_cells() const { return cols * rows; }
  /// cols * rows + 2 (the goals).
  int num_areas() const { return num_cells() + 2; }
  /// The home goal pocket's area (x < -length/2).
  int home_goal() const { return num_cells(); }
  /// The away goal pocket's area (x > +length/2).
  int away_goal() const { return num_cells() + 1; }
  /// True for the two goal areas.
  bool is_goal(int area) const { return area >= num_cells(); }
};

/// The grid of cols x rows cells over `field`; throws std::invalid_argument if cols or rows is
/// not positive, the field or goal is degenerate, or (cols*rows+2)^2 states overflow 32 bits.
AreaGrid make_area_grid(const sim::FieldDef& field, int cols, int rows);
/// The grid of `grid.cols` x `grid.rows` cells over `field`.
AreaGrid make_area_grid(const sim::FieldDef& field, const GridDef& grid);

/// The area of cell (col, row); both must be in range.
int cell_area(const AreaGrid& grid, int col, int row);
/// The column of a cell area; -1 for the home goal, cols for the away goal.
int area_col(const AreaGrid& grid, int area);
/// The row of a cell area; rows / 2 (the exit row) for a goal.
int area_row(const AreaGrid& grid, int area);
/// True if `row` is a row whose end cells face the goal mouths.
bool is_mouth_row(const AreaGrid& grid, int row);
/// The x of the k-th vertical cell edge, k in [0, cols] (0: the home wall, cols: the away wall).
double col_edge(const AreaGrid& grid, int k);
/// The y of the k-th horizontal cell edge, k in [0, rows] (0: the bottom wall, rows: the top).
double row_edge(const AreaGrid& grid, int k);

/// The area containing point p (a body's centre): a goal if p is behind a goal line within the
/// mouth, else the cell of p (clamped to the grid).
int area_of(const AreaGrid& grid, sim::Vec2 p);
/// The centre of an area (of a goal: the centre of its pocket).
sim::Vec2 area_centre(const AreaGrid& grid, int area);

/// The area `action` leads to from `area`; the same area for kStay and for a move into a wall.
int neighbour_area(const AreaGrid& grid, int area, GridAction action);
/// The fewest moves from area `from` to area `to` (Manhattan distance in cells; a goal is
/// entered from a mouth cell and left to the exit cell, so distances to and from goals differ);
/// -1 if `to` cannot be reached (a goal no cell faces).
int manhattan_distance(const AreaGrid& grid, int from, int to);

/// num_areas()^2: the (agent area, ball area) states.
std::uint32_t num_states(const AreaGrid& grid);
/// The state of agent and ball areas: agent_area * num_areas + ball_area.
std::uint32_t state_index(const AreaGrid& grid, int agent_area, int ball_area);
/// The agent area of a state.
int agent_area_of_state(const AreaGrid& grid, std::uint32_t state);
/// The ball area of a state.
int ball_area_of_state(const AreaGrid& grid, std::uint32_t state);

}  // namespace pitch::agents
