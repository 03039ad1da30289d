// pitch::check path overlays: one PNG of two greedy paths on the field (a golden one and
// today's for `pitch check`, run A's and run B's for `pitch diff`), so a change is seen at once.
#pragma once

#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "sim/types.h"
#include "worlds/world.h"

namespace pitch::check {

/// One path of an overlay.
struct OverlayPath {
  std::string label;
  std::vector<sim::Vec2> points;  ///< metres (ball finding) or cell centres (gridworld)
};

/// Draws `first` (blue) and `second` (orange) over the field of `world` (its area grid for ball
/// finding; the grid of a gridworld) with a legend (both labels, and the start ring and end
/// square of each path) and `title`, and writes `file` atomically.
void write_path_overlay(const worlds::World& world, const OverlayPath& first,
                        const OverlayPath& second, const std::string& title,
                        const std::filesystem::path& file);

/// The cols x rows grid the world's areas number: its area grid (ball finding), its cells
/// (gridworld); 0 x 0 for other kinds.
std::pair<int, int> area_grid_of(const worlds::World& world);

/// The centres of `areas` on the world's area grid (ball finding) or cells (gridworld: area
/// row * cols + col), in the coordinates write_path_overlay draws in.
std::vector<sim::Vec2> area_centres(const worlds::World& world,
                                    const std::vector<std::int64_t>& areas);

/// The centres of `areas` numbered on a `cols` x `rows` grid over the world's field (ball
/// finding) or cell layout (gridworld, cells past the world's own drawn beyond its edge): a
/// path recorded on another grid, drawn where it went.
std::vector<sim::Vec2> area_centres(const worlds::World& world,
                                    const std::vector<std::int64_t>& areas, int cols, int rows);

}  // namespace pitch::check
