// pitch::render scene builders: pure functions that turn worlds, trajectories, policies and value
// tables into Scene primitives. No GL; test them by inspecting the Scene.
#pragma once

#include <limits>
#include <span>
#include <string>
#include <vector>

#include "render/scene.h"
#include "sim/world_def.h"

namespace pitch::render {

/// Colours and sizes of the field drawing. Lengths in metres, widths in pixels.
struct FieldStyle {
  int width_px = 800;
  int height_px = 560;
  double margin_px = 10.0;           ///< free pixels around the walls
  Color background = rgb(0x20262b);  ///< around the field
  Color grass = rgb(0x2f6f3e);
  Color lines = rgb(0xffffff, 0.85);  ///< boundary, centre line, centre circle
  double line_px = 2.0;
  Color walls = rgb(0x5c5f63);
  double wall_thickness = 0.04;     ///< drawn thickness of the walls, metres
  Color home_goal = rgb(0x56B4E9);  ///< pocket behind the goal line at -x (team 0 defends)
  Color away_goal = rgb(0xE69F00);  ///< pocket at +x (team 1 defends)
  double centre_circle_radius = 0.25;
  int grid_cols = 0;  ///< area grid columns; 0 draws no grid
  int grid_rows = 0;
  Color grid = rgb(0xffffff, 0.22);  ///< blended onto the grass
  double grid_px = 1.0;
};

/// A cols x rows grid of cells over a rectangle. Cell index = row * cols + col; col 0 at min.x;
/// row 0 at min.y (the field's convention) or at max.y when row0_top (textbook grid worlds).
struct GridLayout {
  Vec2 min;
  Vec2 max;
  int cols = 1;
  int rows = 1;
  bool row0_top = false;

  /// The size of one cell.
  Vec2 cell_size() const { return {(max.x - min.x) / cols, (max.y - min.y) / rows}; }
  /// The lower-left corner of cell (col, row).
  Vec2 cell_min(int col, int row) const {
    const Vec2 s = cell_size();
    const int r = row0_top ? rows - 1 - row : row;
    return {min.x + col * s.x, min.y + r * s.y};
  }
  /// The centre of cell (col, row).
  Vec2 cell_centre(int col, int row) const { return cell_min(col, row) + 0.5 * cell_size(); }
};

/// The area grid over a field: cols x rows cells covering the playing rectangle.
GridLayout field_grid(const sim::FieldDef& field, int cols, int rows);

/// A grid world of cols x rows unit cells, row 0 at the top (as in worlds/gridworld).
GridLayout grid_world_layout(int cols, int rows);

/// The field of a world: surround, walls, goal pockets (home and away colours), grass,
/// optional area grid, boundary, centre line, centre circle and spot. Fits the image.
Scene field_scene(const sim::WorldDef& world, const FieldStyle& style = {});

/// A blank scene for a grid world with square cells of cell_px pixels and its grid lines.
Scene grid_world_scene(int cols, int rows, int cell_px = 48);

/// Grid lines: cols + 1 vertical and rows + 1 horizontal polylines.
void add_grid(Scene& scene, const GridLayout& grid, Color color, double width_px = 1.0);

/// Fills some cells of a grid (e.g. cliffs, goals); cell indices as in GridLayout.
void add_cells(Scene& scene, const GridLayout& grid, std::span<const int> cells, Color color);

/// A robot: a square of side `size` at the pose with an outline and a heading line; with
/// `dribbler`, a dark bar along its front face (the dribbler's mark).
void add_robot(Scene& scene, Pose pose, double size, Color fill, bool dribbler = false);

/// Every robot of the world at its start pose, home team in FieldStyle's home colour.
void add_start_robots(Scene& scene, const sim::WorldDef& world, const FieldStyle& style = {});

/// The ball: a white disc with a dark outline.
void add_ball(Scene& scene, Vec2 position, double radius);

/// How a trajectory is drawn.
struct TrajectoryStyle {
  Color color = rgb(0xE69F00);
  double width_px = 2.5;
  bool mark_start = true;  ///< ring at the first point
  bool mark_end = true;    ///< filled square at the last point
  double marker_px = 11.0;
};

/// A path through the positions of the poses (headings ignored), start and end marked.
void add_trajectory(Scene& scene, std::span<const Pose> path, const TrajectoryStyle& style = {});

/// A path through points, start and end marked.
void add_trajectory(Scene& scene, std::span<const Vec2> path, const TrajectoryStyle& style = {});

/// Several runs overlaid in field_palette colours (run i gets field_palette(i)); returns them.
std::vector<Color> add_trajectories(Scene& scene, std::span<const std::vector<Pose>> runs,
                                    double width_px = 2.5);

/// An event marker at a world position (e.g. a star for a steal, a ring for a possession),
/// outlined in black so it shows on any background.
void add_marker(Scene& scene, Vec2 position, MarkerShape shape, Color color, double size_px = 14.0);

/// A text label at a world position.
void add_label(Scene& scene, Vec2 position, std::string text, Color color = rgb(0xffffff),
               double size_px = 13.0, Anchor anchor = Anchor::kLeft);

/// A title centred at the top of the image (overlay), with a dark backing for contrast.
void add_title(Scene& scene, std::string text, double size_px = 16.0);

/// How a policy map is drawn.
struct PolicyStyle {
  Color arrow = rgb(0xffffff);
  Color stay = rgb(0xffffff);  ///< the dot (outlined in black) for action 0
  double width_px = 1.5;
  double length = 0.7;  ///< arrow length as a share of the cell size
};

/// One arrow per cell for the greedy action (0 stay: a dot, 1 up, 2 down, 3 left, 4 right;
/// negative: nothing, e.g. unvisited). actions.size() must be cols * rows (else
/// std::invalid_argument); actions outside -1..4 are rejected the same way.
void add_policy_arrows(Scene& scene, const GridLayout& grid, std::span<const int> actions,
                       const PolicyStyle& style = {});

/// How a heat map is drawn.
struct HeatMapStyle {
  double min = std::numeric_limits<double>::quiet_NaN();  ///< NaN: the smallest finite value
  double max = std::numeric_limits<double>::quiet_NaN();  ///< NaN: the largest finite value
  float alpha = 0.9f;
  bool colorbar = true;  ///< a viridis colour bar with min/max in the bottom-right corner
  std::string label;     ///< colour bar title
};

/// The value range a heat map used.
struct ValueRange {
  double min = 0.0;
  double max = 0.0;
};

/// Cells coloured by value with viridis; non-finite values are left out. values.size() must be
/// cols * rows (else std::invalid_argument). Draw the grid after it to keep the lines on top.
ValueRange add_heat_map(Scene& scene, const GridLayout& grid, std::span<const double> values,
                        const HeatMapStyle& style = {});

/// What a legend entry shows before its label.
enum class Swatch { kLine, kBox, kMarker };

/// One legend row.
struct LegendEntry {
  Color color;
  std::string label;
  Swatch swatch = Swatch::kLine;
  MarkerShape shape = MarkerShape::kDisc;  ///< for Swatch::kMarker
};

/// Corners of the image (or plot area) a box sits in.
enum class Corner { kTopLeft, kTopRight, kBottomLeft, kBottomRight };

/// A legend box in the overlay, inset in a corner of the pixel rectangle [lo, hi].
void add_legend(Layer& overlay, std::span<const LegendEntry> entries, Vec2 lo, Vec2 hi,
                Corner corner = Corner::kTopRight, double size_px = 13.0);

/// A legend box in a corner of the whole image.
void add_legend(Scene& scene, std::span<const LegendEntry> entries,
                Corner corner = Corner::kTopRight, double size_px = 13.0);

}  // namespace pitch::render
