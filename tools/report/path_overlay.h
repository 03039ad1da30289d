// pitch::report path overlays: one PNG of two greedy paths on the field (a golden one and
// today's for `pitch check`, run A's and run B's for `pitch diff`), so a change is seen at once.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "sim/types.h"
#include "worlds/world.h"

namespace pitch::report {

/// One path of an overlay.
struct OverlayPath {
  std::string label;
  std::vector<sim::Vec2> points;  ///< metres (ball finding) or cell centres (gridworld)
};

/// Draws `first` (blue) and `second` (orange) over the field of `world` (its area grid for ball
/// finding; the grid of a gridworld) with a legend and `title`, and writes `file` atomically.
void write_path_overlay(const worlds::World& world, const OverlayPath& first,
                        const OverlayPath& second, const std::string& title,
                        const std::filesystem::path& file);

/// The centres of `areas` on the world's area grid (ball finding) or cells (gridworld: area
/// row * cols + col), in the coordinates write_path_overlay draws in.
std::vector<sim::Vec2> area_centres(const worlds::World& world,
                                    const std::vector<std::int64_t>& areas);

}  // namespace pitch::report
