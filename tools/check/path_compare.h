// pitch::check path comparisons: how far two greedy paths are apart, as area sequences (first
// divergence, edit distance) and as physical trajectories (the discrete Frechet distance).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "sim/types.h"

namespace pitch::check {

/// The first index at which `a` and `b` differ (the shorter length when one is a prefix of the
/// other); -1 when they are equal.
std::int64_t first_divergence(std::span<const std::int64_t> a, std::span<const std::int64_t> b);

/// The Levenshtein distance between two area sequences (insertions, deletions, substitutions).
std::int64_t edit_distance(std::span<const std::int64_t> a, std::span<const std::int64_t> b);

/// The discrete Frechet distance (metres) between two polylines (Eiter and Mannila, O(n m)
/// time, O(m) memory); 0 when both are empty, +inf when one is.
double frechet_distance(std::span<const sim::Vec2> a, std::span<const sim::Vec2> b);

/// The positions of poses (headings dropped).
std::vector<sim::Vec2> positions(std::span<const sim::Pose> poses);

}  // namespace pitch::check
