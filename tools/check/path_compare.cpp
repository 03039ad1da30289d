#include "tools/check/path_compare.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace pitch::check {

std::int64_t first_divergence(std::span<const std::int64_t> a, std::span<const std::int64_t> b) {
  const std::size_t n = std::min(a.size(), b.size());
  for (std::size_t i = 0; i < n; ++i)
    if (a[i] != b[i]) return static_cast<std::int64_t>(i);
  return a.size() == b.size() ? -1 : static_cast<std::int64_t>(n);
}

std::int64_t edit_distance(std::span<const std::int64_t> a, std::span<const std::int64_t> b) {
  std::vector<std::int64_t> prev(b.size() + 1), cur(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) prev[j] = static_cast<std::int64_t>(j);
  for (std::size_t i = 1; i <= a.size(); ++i) {
    cur[0] = static_cast<std::int64_t>(i);
    for (std::size_t j = 1; j <= b.size(); ++j)
      cur[j] = std::min({prev[j] + 1, cur[j - 1] + 1, prev[j - 1] + (a[i - 1] != b[j - 1])});
    std::swap(prev, cur);
  }
  return prev[b.size()];
}

double frechet_distance(std::span<const sim::Vec2> a, std::span<const sim::Vec2> b) {
  if (a.empty() && b.empty()) return 0.0;
  if (a.empty() || b.empty()) return std::numeric_limits<double>::infinity();
  auto d = [&](std::size_t i, std::size_t j) {
    return std::hypot(a[i].x - b[j].x, a[i].y - b[j].y);
  };
  // ca[i][j] = max(d(i, j), min(ca[i-1][j], ca[i-1][j-1], ca[i][j-1])), one row at a time.
  std::vector<double> prev(b.size()), cur(b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    for (std::size_t j = 0; j < b.size(); ++j) {
      double reach;
      if (i == 0 && j == 0)
        reach = 0.0;
      else if (i == 0)
        reach = cur[j - 1];
      else if (j == 0)
        reach = prev[0];
      else
        reach = std::min({prev[j], prev[j - 1], cur[j - 1]});
      cur[j] = std::max(reach, d(i, j));
    }
    std::swap(prev, cur);
  }
  return prev[b.size() - 1];
}

std::vector<sim::Vec2> positions(std::span<const sim::Pose> poses) {
  std::vector<sim::Vec2> out;
  out.reserve(poses.size());
  for (const auto& p : poses) out.push_back({p.x, p.y});
  return out;
}

}  // namespace pitch::check
