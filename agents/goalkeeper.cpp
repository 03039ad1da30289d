#include "agents/goalkeeper.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "agents/drive_controller.h"

namespace pitch::agents {
namespace {

double wrap(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

}  // namespace

void validate(const GoalkeeperDef& d) {
  if (!(d.speed >= 0) || !(d.reaction_delay >= 0) || !(d.line_offset >= 0) || !(d.gain > 0))
    throw std::invalid_argument(
        "goalkeeper: speed, reaction_delay and line_offset must be >= 0 and gain > 0");
}

Goalkeeper::Goalkeeper(const sim::WorldDef& world, int robot, int team, const GoalkeeperDef& def)
    : def_(def), robot_(robot) {
  validate(def);
  const int per_home = static_cast<int>(world.teams[0].robots.size());
  robot_def_ =
      team == 0 ? world.teams[0].robots.at(robot) : world.teams[1].robots.at(robot - per_home);
  const double sign = team == 0 ? -1.0 : 1.0;
  line_x_ = sign * (world.field.length / 2 - def.line_offset);
  max_y_ = std::max(0.0, world.field.goal.width / 2 - robot_def_.size / 2);
  delay_ticks_ = static_cast<std::size_t>(std::lround(def.reaction_delay / world.physics.dt));
  history_.assign(delay_ticks_ + 1, 0.0);
}

void Goalkeeper::reset() {
  seen_ = 0;
}

sim::Pose Goalkeeper::start_pose(double ball_y) const {
  return {line_x_, std::clamp(ball_y, -max_y_, max_y_), std::numbers::pi / 2};
}

sim::WheelCommand Goalkeeper::command(const sim::MatchState& state) {
  const double ball_y = state.ball.position.y;
  if (seen_ == 0) std::fill(history_.begin(), history_.end(), ball_y);
  history_[seen_ % history_.size()] = ball_y;
  ++seen_;
  // The oldest entry of the ring is the ball's y delay_ticks_ steps ago.
  const double seen_y = history_[seen_ % history_.size()];
  const double target_y = std::clamp(seen_y, -max_y_, max_y_);

  const sim::RobotState& me = state.robots[robot_];
  const double ex = me.pose.x - line_x_;
  if (std::abs(ex) > 0.08)  // pushed off its line: drive back first
    return drive_to(me.pose, {line_x_, target_y}, robot_def_);

  // Face +y or -y (whichever is nearer) and drive along the line.
  double err = wrap(me.pose.heading - std::numbers::pi / 2);
  double forward = 1.0;
  if (std::abs(err) > std::numbers::pi / 2) {
    err = wrap(err + std::numbers::pi);
    forward = -1.0;
  }
  const double v_y = std::clamp(def_.gain * (target_y - me.pose.y), -def_.speed, def_.speed);
  const double v = forward * v_y;  // wheel speed along the heading
  // Steer back to the line: a small heading offset in the direction that reduces |ex|.
  const double offset = std::clamp(8.0 * ex, -0.4, 0.4) * (v >= 0 ? 1.0 : -1.0);
  const double w = -10.0 * (err - offset * forward);
  const double half = robot_def_.wheel_base / 2;
  const double cap = robot_def_.max_wheel_speed;
  return {std::clamp(v - w * half, -cap, cap), std::clamp(v + w * half, -cap, cap), false};
}

}  // namespace pitch::agents
