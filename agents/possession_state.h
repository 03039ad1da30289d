// pitch::agents possession state (the paper's tables 1 and 2, DESIGN.md section 3): when a robot
// controls the ball its state is (s1, s2), s1 the bucket of a_max (the larger of the two angles,
// seen from the ball, between the goalkeeper and each goalpost), s2 the bucket of the
// ball-goalkeeper distance. Pure functions, table-testable.
#pragma once

#include <cstdint>
#include <vector>

#include "sim/types.h"
#include "sim/world_def.h"

namespace pitch::agents {

/// Bucket edges (ascending). A value v falls in bucket k = number of edges <= v, so the first
/// bucket is [0, edge0) and the last is [last edge, infinity).
struct PossessionBuckets {
  std::vector<double> angle_deg{15, 30, 45, 60, 75};  ///< s1 edges; >= 75 (also >= 90) -> 5
  std::vector<double> distance_cm{40, 80, 120, 160, 200, 240, 300, 400};  ///< s2 edges

  friend bool operator==(const PossessionBuckets&, const PossessionBuckets&) = default;
};

/// The bucket of `value` over ascending `edges`: the number of edges <= value (0 .. size).
int bucket_of(const std::vector<double>& edges, double value);
/// s1: the bucket of a_max in degrees (6 buckets with the default edges).
int angle_bucket(const PossessionBuckets& b, double a_max_deg);
/// s2: the bucket of the ball-keeper distance in centimetres (9 with the default edges).
int distance_bucket(const PossessionBuckets& b, double r_cm);
/// Number of s1 values.
int num_angle_buckets(const PossessionBuckets& b);
/// Number of s2 values.
int num_distance_buckets(const PossessionBuckets& b);
/// Number of (s1, s2) states.
std::uint32_t num_possession_states(const PossessionBuckets& b);
/// Throws std::invalid_argument unless both edge lists are non-empty, finite, non-negative and
/// strictly ascending.
void validate(const PossessionBuckets& b);

/// What a ball holder sees of the goal it attacks and its goalkeeper.
struct PossessionView {
  double a_low_deg = 0.0;   ///< angle at the ball between the keeper and the lower (-y) post
  double a_high_deg = 0.0;  ///< angle at the ball between the keeper and the upper (+y) post
  double a_max_deg = 0.0;   ///< max of the two
  int open_side = 1;        ///< +1 if the upper post's angle is the larger (ties: +1), else -1
  double r_cm = 0.0;        ///< ball-keeper distance, cm
  int s1 = 0;               ///< angle_bucket(a_max)
  int s2 = 0;               ///< distance_bucket(r)
  std::uint32_t index = 0;  ///< s1 * num_distance_buckets + s2
};

/// The unsigned angle (degrees, [0, 180]) at `at` between the directions to p and to q; 0 when
/// either point coincides with `at`.
double angle_at_deg(sim::Vec2 at, sim::Vec2 p, sim::Vec2 q);
/// The possession view of a ball at `ball` attacking the goal whose mouth centre is
/// `goal_centre` (posts at goal_centre.y +- goal_width / 2) defended by a keeper at `keeper`.
PossessionView possession_view(const PossessionBuckets& b, sim::Vec2 ball, sim::Vec2 keeper,
                               sim::Vec2 goal_centre, double goal_width);

}  // namespace pitch::agents
