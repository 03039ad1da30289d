#include "sim/referee.h"

#include <algorithm>
#include <cmath>

#include "sim/field.h"

namespace pitch::sim {

double ball_gap(const Pose& robot, double robot_size, Vec2 ball, double radius) {
  const double c = std::cos(robot.heading), s = std::sin(robot.heading);
  const Vec2 d = ball - robot.position();
  const double half = robot_size / 2;
  const double dx = std::max(std::abs(c * d.x + s * d.y) - half, 0.0);
  const double dy = std::max(std::abs(-s * d.x + c * d.y) - half, 0.0);
  return std::hypot(dx, dy) - radius;
}

Referee::Referee(const WorldDef& def)
    : field_(def.field), ball_radius_(def.ball.radius), rules_(def.referee) {
  for (const TeamDef& team : def.teams)
    for (const RobotDef& r : team.robots) robot_sizes_.push_back(r.size);
  // Counted in whole steps so that the threshold does not depend on float accumulation.
  min_ticks_ =
      std::max(1, static_cast<int>(std::ceil(rules_.possession_min_time / def.physics.dt - 1e-9)));
  in_range_ticks_.assign(robot_sizes_.size(), 0);
  gaps_.assign(robot_sizes_.size(), 0.0);
}

void Referee::reset() {
  record_ = {};
  std::fill(in_range_ticks_.begin(), in_range_ticks_.end(), 0);
  owner_ = team_ = last_team_ = -1;
  free_ticks_ = 0;
  ball_in_goal_ = false;
}

void Referee::kick_off(MatchState& state) {
  std::fill(in_range_ticks_.begin(), in_range_ticks_.end(), 0);
  if (team_ != -1) state.events.possession_changed = true;
  owner_ = team_ = last_team_ = -1;
  free_ticks_ = 0;
  ball_in_goal_ = false;
  state.possession = {};
}

int Referee::choose_owner(const MatchState& state, int eligible_teams) const {
  const auto eligible = [&](int i) { return in_range_ticks_[i] >= min_ticks_; };
  if (eligible_teams == 0) return -1;
  const bool contested = eligible_teams == 3;
  if (contested && rules_.contest_by_dribbler) return contest_winner(state);
  if (owner_ >= 0 && eligible(owner_)) return owner_;
  // Contested: only the owning team may take over (a teammate), otherwise nothing changes.
  if (contested && owner_ < 0) return -1;
  const int team = contested ? state.robots[owner_].team : (eligible_teams == 1 ? 0 : 1);
  int best = -1;
  for (int i = 0; i < state.robot_count; ++i) {
    if (state.robots[i].team != team || !eligible(i)) continue;
    if (best < 0 || gaps_[i] < gaps_[best]) best = i;
  }
  return best;
}

int Referee::contest_winner(const MatchState& state) const {
  // Both teams in range: the ball belongs to the side whose dribbler grips it; when both or
  // neither grip it, nobody holds it (the physics decides who comes away with it).
  int holders = 0;
  for (int i = 0; i < state.robot_count; ++i)
    if (state.robots[i].holding && in_range_ticks_[i] >= min_ticks_)
      holders |= 1 << state.robots[i].team;
  if (holders != 1 && holders != 2) return -1;
  const int team = holders == 1 ? 0 : 1;
  if (owner_ >= 0 && state.robots[owner_].team == team && state.robots[owner_].holding &&
      in_range_ticks_[owner_] >= min_ticks_)
    return owner_;
  int best = -1;
  for (int i = 0; i < state.robot_count; ++i) {
    if (state.robots[i].team != team || !state.robots[i].holding || in_range_ticks_[i] < min_ticks_)
      continue;
    if (best < 0 || gaps_[i] < gaps_[best]) best = i;
  }
  return best;
}

void Referee::update(MatchState& state, double dt) {
  // Goals: counted once when the ball is wholly inside a pocket.
  const int scorer = goal_scored_by(field_, state.ball.position, ball_radius_);
  if (scorer >= 0 && !ball_in_goal_) {
    ++record_.goals[scorer];
    state.events.goal_team = scorer;
  }
  ball_in_goal_ = scorer >= 0;
  state.score = record_.goals;

  // Control range per robot. Robots whose centre is clearly too far skip the exact gap.
  int eligible_teams = 0;
  for (int i = 0; i < state.robot_count; ++i) {
    const RobotState& r = state.robots[i];
    const Vec2 d = state.ball.position - r.pose.position();
    const double reach = robot_sizes_[i] * 0.7072 + ball_radius_ + rules_.possession_gap;
    gaps_[i] = d.dot(d) > reach * reach
                   ? rules_.possession_gap + 1.0
                   : ball_gap(r.pose, robot_sizes_[i], state.ball.position, ball_radius_);
    in_range_ticks_[i] = gaps_[i] <= rules_.possession_gap ? in_range_ticks_[i] + 1 : 0;
    if (in_range_ticks_[i] >= min_ticks_) eligible_teams |= 1 << r.team;
  }

  owner_ = choose_owner(state, eligible_teams);
  const int team = owner_ >= 0 ? state.robots[owner_].team : -1;
  if (team != team_) {
    state.events.possession_changed = true;
    if (team >= 0) {
      const bool short_gap = team_ >= 0 || free_ticks_ * dt <= rules_.steal_max_free_time;
      if (last_team_ != team || !short_gap) ++record_.possessions[team];
      if (last_team_ == 1 - team && short_gap) {
        ++record_.steals[team];
        state.events.steal_team = team;
      }
      last_team_ = team;
    }
    free_ticks_ = 0;
    team_ = team;
  }
  if (team_ < 0) {
    ++free_ticks_;
  } else {
    record_.possession_time[team_] += dt;
  }
  state.possession = {owner_, team_};
}

}  // namespace pitch::sim
