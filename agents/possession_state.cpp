#include "agents/possession_state.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pitch::agents {

int bucket_of(const std::vector<double>& edges, double value) {
  return static_cast<int>(std::upper_bound(edges.begin(), edges.end(), value) - edges.begin());
}

int angle_bucket(const PossessionBuckets& b, double a_max_deg) {
  return bucket_of(b.angle_deg, a_max_deg);
}

int distance_bucket(const PossessionBuckets& b, double r_cm) {
  return bucket_of(b.distance_cm, r_cm);
}

int num_angle_buckets(const PossessionBuckets& b) {
  return static_cast<int>(b.angle_deg.size()) + 1;
}

int num_distance_buckets(const PossessionBuckets& b) {
  return static_cast<int>(b.distance_cm.size()) + 1;
}

std::uint32_t num_possession_states(const PossessionBuckets& b) {
  return static_cast<std::uint32_t>(num_angle_buckets(b) * num_distance_buckets(b));
}

void validate(const PossessionBuckets& b) {
  for (const auto* edges : {&b.angle_deg, &b.distance_cm}) {
    if (edges->empty()) throw std::invalid_argument("possession buckets: an edge list is empty");
    for (std::size_t i = 0; i < edges->size(); ++i) {
      const double e = (*edges)[i];
      if (!std::isfinite(e) || e < 0)
        throw std::invalid_argument("possession buckets: edges must be finite and >= 0");
      if (i > 0 && e <= (*edges)[i - 1])
        throw std::invalid_argument("possession buckets: edges must be strictly ascending");
    }
  }
}

double angle_at_deg(sim::Vec2 at, sim::Vec2 p, sim::Vec2 q) {
  const sim::Vec2 u = p - at, v = q - at;
  if (u.norm() == 0.0 || v.norm() == 0.0) return 0.0;
  const double cross = u.x * v.y - u.y * v.x;
  return std::abs(std::atan2(cross, u.dot(v))) * 180.0 / std::numbers::pi;
}

PossessionView possession_view(const PossessionBuckets& b, sim::Vec2 ball, sim::Vec2 keeper,
                               sim::Vec2 goal_centre, double goal_width) {
  PossessionView v;
  const sim::Vec2 low{goal_centre.x, goal_centre.y - goal_width / 2};
  const sim::Vec2 high{goal_centre.x, goal_centre.y + goal_width / 2};
  v.a_low_deg = angle_at_deg(ball, keeper, low);
  v.a_high_deg = angle_at_deg(ball, keeper, high);
  v.a_max_deg = std::max(v.a_low_deg, v.a_high_deg);
  v.open_side = v.a_high_deg >= v.a_low_deg ? 1 : -1;
  v.r_cm = (keeper - ball).norm() * 100.0;
  v.s1 = angle_bucket(b, v.a_max_deg);
  v.s2 = distance_bucket(b, v.r_cm);
  v.index = static_cast<std::uint32_t>(v.s1 * num_distance_buckets(b) + v.s2);
  return v;
}

}  // namespace pitch::agents
