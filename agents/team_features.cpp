#include "agents/team_features.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <vector>

#include "sim/field.h"

namespace pitch::agents {
namespace {

// Angle of `to` seen from pose `p`, in p's frame, in (-pi, pi].
double bearing(const sim::Pose& p, sim::Vec2 to) {
  const sim::Vec2 d = to - p.position();
  const double c = std::cos(p.heading), sn = std::sin(p.heading);
  return std::atan2(-sn * d.x + c * d.y, c * d.x + sn * d.y);
}

// Distances and angles to `robots` (indices into s.robots), nearest first, into out[0..].
void write_sorted(const sim::MatchState& s, const sim::Pose& me, std::vector<int>& robots,
                  double* out) {
  const auto dist = [&](int i) {
    return (s.robots[static_cast<std::size_t>(i)].pose.position() - me.position()).norm();
  };
  // Ties (never on the physics) keep the robot order: stable and deterministic.
  std::stable_sort(robots.begin(), robots.end(), [&](int a, int b) { return dist(a) < dist(b); });
  for (std::size_t k = 0; k < robots.size(); ++k) {
    out[2 * k] = dist(robots[k]);
    out[2 * k + 1] = bearing(me, s.robots[static_cast<std::size_t>(robots[k])].pose.position());
  }
}

}  // namespace

void validate(const TeamTiles& t) {
  if (t.tilings < 1 || !(t.distance > 0) || !std::isfinite(t.distance) || !(t.angle > 0) ||
      !std::isfinite(t.angle) || t.table_size == 0)
    throw std::invalid_argument(
        "tiles: tilings >= 1, distance and angle widths > 0, table_size >= 1");
}

int team_feature_count(int team_size) {
  return kFirstMate + 2 * (team_size - 1) + 2 * team_size;
}

void team_features(const sim::MatchState& s, const sim::FieldDef& field, int n, int robot, int flag,
                   int role_slot, std::span<double> out) {
  if (static_cast<int>(out.size()) != team_feature_count(n) || robot < 0 || robot >= 2 * n)
    throw std::invalid_argument("team_features: wrong size or robot");
  const int team = robot < n ? 0 : 1;
  const sim::Pose me = s.robots[static_cast<std::size_t>(robot)].pose;
  const sim::Vec2 ball = s.ball.position;
  const sim::Vec2 goal = sim::attacked_goal(field, team), own = sim::attacked_goal(field, 1 - team);
  const double mirror = team == 0 ? 1.0 : -1.0;
  out[kHasBall] = s.possession.robot == robot ? 1.0 : 0.0;
  out[kFlag] = flag;
  out[kRoleSlot] = role_slot;
  out[kBallDistance] = (ball - me.position()).norm();
  out[kBallAngle] = bearing(me, ball);
  out[kGoalDistance] = (goal - me.position()).norm();
  out[kGoalAngle] = bearing(me, goal);
  out[kOwnGoalDistance] = (own - me.position()).norm();
  out[kOwnGoalAngle] = bearing(me, own);
  out[kBallX] = mirror * ball.x;
  out[kBallY] = mirror * ball.y;
  std::vector<int> mates, opponents;
  double nearest_opponent = 1e9;
  for (int i = 0; i < 2 * n; ++i) {
    if (i == robot) continue;
    if ((i < n) == (robot < n)) {
      mates.push_back(i);
    } else {
      opponents.push_back(i);
      nearest_opponent = std::min(
          nearest_opponent, (s.robots[static_cast<std::size_t>(i)].pose.position() - ball).norm());
    }
  }
  out[kRace] = nearest_opponent - out[kBallDistance];
  write_sorted(s, me, mates, out.data() + kFirstMate);
  write_sorted(s, me, opponents, out.data() + kFirstMate + 2 * (n - 1));
}

learning::TileCodingSpec team_tile_coding(int n, std::uint32_t actions, const TeamTiles& t) {
  validate(t);
  learning::TileCodingSpec c;
  c.num_variables = team_feature_count(n);
  c.num_actions = static_cast<int>(actions);
  c.table_size = t.table_size;
  // Offsets t / tilings < 1 of a unit width: a categorical variable is its own tile.
  c.groups.push_back({{kFlag, kRoleSlot}, {1.0, 1.0}, t.tilings, {}});
  for (int v = kBallDistance; v < c.num_variables; ++v) {
    const bool angle = v == kBallAngle || v == kGoalAngle || v == kOwnGoalAngle ||
                       (v >= kFirstMate && (v - kFirstMate) % 2 == 1);
    c.groups.push_back(
        {{kHasBall, kRoleSlot, v}, {1.0, 1.0, angle ? t.angle : t.distance}, t.tilings, {}});
  }
  return c;
}

}  // namespace pitch::agents
