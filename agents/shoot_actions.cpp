#include "agents/shoot_actions.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "agents/drive_controller.h"
#include "agents/macro_action.h"

namespace pitch::agents {
namespace {

constexpr double kSwingRadius = 0.13;     // radius of the walk round the ball, m
constexpr double kWaypointReach = 0.025;  // a waypoint counts as reached within this, m
constexpr double kContactGap = 0.006;     // gap left between the robot's front and the ball, m
constexpr double kAlignAngle = 0.08;      // heading error accepted before striking, rad

sim::Vec2 unit(sim::Vec2 v) {
  const double n = v.norm();
  return n > 1e-9 ? (1.0 / n) * v : sim::Vec2{1.0, 0.0};
}

double wrap(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

sim::Vec2 rotate(sim::Vec2 v, double a) {
  return {v.x * std::cos(a) - v.y * std::sin(a), v.x * std::sin(a) + v.y * std::cos(a)};
}

const sim::RobotDef& robot_of(const sim::WorldDef& w, int robot) {
  const int home = static_cast<int>(w.teams[0].robots.size());
  return robot < home ? w.teams[0].robots.at(robot) : w.teams[1].robots.at(robot - home);
}

/// Wheels that turn in place toward `heading`.
sim::WheelCommand turn_to(const sim::Pose& pose, double heading, const sim::RobotDef& r) {
  const double w = std::clamp(8.0 * wrap(heading - pose.heading), -12.0, 12.0);
  const double v = w * r.wheel_base / 2;
  const double cap = r.max_wheel_speed;
  return {std::clamp(-v, -cap, cap), std::clamp(v, -cap, cap), false};
}

}  // namespace

void validate(const BallActionDef& d) {
  if (!(d.approach_speed > 0) || !(d.shot_speed > 0) || !(d.dribble_speed > 0) ||
      !(d.dribble_distance > 0) || !(d.timeout > 0))
    throw std::invalid_argument("ball actions: speeds, dribble_distance and timeout must be > 0");
}

BallAction::BallAction(const sim::WorldDef& world, int robot, BallActionKind kind, sim::Vec2 target,
                       const BallActionDef& def, const sim::MatchState& s)
    : robot_def_(robot_of(world, robot)),
      ball_radius_(world.ball.radius),
      robot_(robot),
      kind_(kind),
      def_(def),
      target_(target),
      ball_start_(s.ball.position),
      dt_(world.physics.dt) {
  validate(def);
  max_ticks_ = std::max(1, static_cast<int>(std::ceil(def.timeout / dt_)));
  dir_ = unit(target - s.ball.position);
  // Walk round the ball on a circle from the side the robot is on to the side behind it.
  const sim::Vec2 ball = s.ball.position;
  const sim::Vec2 from = unit(s.robots[robot].pose.position() - ball);
  const sim::Vec2 behind = -1.0 * dir_;
  const double turn = wrap(std::atan2(behind.y, behind.x) - std::atan2(from.y, from.x));
  if (std::abs(turn) > 0.5) {
    const int pieces = std::abs(turn) > 1.6 ? 3 : 2;
    for (int k = 0; k <= pieces; ++k)
      waypoints_.push_back(ball + kSwingRadius * rotate(from, turn * k / pieces));
  }
}

sim::Vec2 BallAction::contact_point(const sim::MatchState& s) const {
  return s.ball.position - (robot_def_.size / 2 + ball_radius_ + kContactGap) * dir_;
}

// The step is a short list of named phases (walk round the ball, align, strike or push,
// follow or settle); a phase that finishes hands over to the next within the same step through
// command() again (which counts the step again: the action's timing as it always was).
sim::WheelCommand BallAction::command(const sim::MatchState& s) {
  ++ticks_;
  ++phase_ticks_;
  if (ticks_ >= max_ticks_) phase_ = Phase::kDone;
  return phase_command(s);
}

void BallAction::enter(Phase next) {
  phase_ = next;
  phase_ticks_ = 0;
}

sim::WheelCommand BallAction::phase_command(const sim::MatchState& s) {
  switch (phase_) {
    case Phase::kWaypoints:
      return walk_round(s);
    case Phase::kAlign:
      return align(s);
    case Phase::kStrike:
      return strike(s);
    case Phase::kFollow:
      // Brake and watch the shot until the ball is (nearly) at rest.
      if (s.ball.velocity.norm() < 0.05 && phase_ticks_ > 10) phase_ = Phase::kDone;
      return {0.0, 0.0, false};
    case Phase::kPush:
      return push(s);
    case Phase::kSettle:
      return settle(s);
    case Phase::kDone:
      break;
  }
  return {0.0, 0.0, false};
}

// Walk round the ball through the waypoints to the side behind it.
sim::WheelCommand BallAction::walk_round(const sim::MatchState& s) {
  const sim::Pose& pose = s.robots[robot_].pose;
  if (next_waypoint_ >= waypoints_.size()) {
    enter(Phase::kAlign);
    return command(s);
  }
  if ((pose.position() - waypoints_[next_waypoint_]).norm() < kWaypointReach) {
    ++next_waypoint_;
    return command(s);
  }
  DriveParams p;
  p.max_speed = def_.approach_speed;
  p.stop_radius = 0.0;
  return drive_to(pose, waypoints_[next_waypoint_], robot_def_, p);
}

// Stand at the contact point and face the shot's or dribble's direction.
sim::WheelCommand BallAction::align(const sim::MatchState& s) {
  const sim::Pose& pose = s.robots[robot_].pose;
  const double heading = std::atan2(dir_.y, dir_.x);
  DriveParams approach;
  approach.max_speed = def_.approach_speed;
  const sim::Vec2 c = contact_point(s);
  if ((pose.position() - c).norm() > 0.012) return drive_to(pose, c, robot_def_, approach);
  if (std::abs(wrap(heading - pose.heading)) > kAlignAngle && phase_ticks_ < 90)
    return turn_to(pose, heading, robot_def_);
  enter(kind_ == BallActionKind::kShot ? Phase::kStrike : Phase::kPush);
  return command(s);
}

// Drive through the ball; the kicker fires when the ball touches the front.
sim::WheelCommand BallAction::strike(const sim::MatchState& s) {
  const sim::Pose& pose = s.robots[robot_].pose;
  struck_ = true;
  const double gap = (s.ball.position - pose.position()).norm();
  if (gap > robot_def_.size / 2 + ball_radius_ + 0.06 || phase_ticks_ > 45) {
    enter(Phase::kFollow);
    return {0.0, 0.0, false};
  }
  DriveParams p;
  p.max_speed = def_.shot_speed;
  p.stop_radius = 0.0;
  p.allow_reverse = false;
  sim::WheelCommand c = drive_to(pose, s.ball.position + 0.3 * dir_, robot_def_, p);
  c.kick = true;
  return c;
}

// Push the ball dribble_distance along the direction.
sim::WheelCommand BallAction::push(const sim::MatchState& s) {
  const double moved = (s.ball.position - ball_start_).dot(dir_);
  if (moved >= def_.dribble_distance) {
    enter(Phase::kSettle);
    return command(s);
  }
  DriveParams p;
  p.max_speed = def_.dribble_speed;
  p.stop_radius = 0.0;
  p.allow_reverse = false;
  return drive_to(s.robots[robot_].pose, s.ball.position + 0.05 * dir_, robot_def_, p);
}

// Stop behind the ball again, touching it, so the referee sees control.
sim::WheelCommand BallAction::settle(const sim::MatchState& s) {
  const sim::Pose& pose = s.robots[robot_].pose;
  const sim::Vec2 c = contact_point(s);
  if (((pose.position() - c).norm() < 0.01 && s.ball.velocity.norm() < 0.03) || phase_ticks_ > 60) {
    phase_ = Phase::kDone;
    return {0.0, 0.0, false};
  }
  DriveParams p;
  p.max_speed = def_.dribble_speed;
  return drive_to(pose, c, robot_def_, p);
}

GridMove::GridMove(const sim::WorldDef& world, const AreaGrid& grid, const EpochDef& epoch,
                   int robot, GridAction action, const sim::MatchState& s)
    : robot_def_(robot_of(world, robot)), grid_(&grid), epoch_(epoch), robot_(robot) {
  const int start = area_of(grid, s.robots[robot].pose.position());
  target_area_ = neighbour_area(grid, start, action);
  target_ = area_centre(grid, target_area_);
  moving_ = target_area_ != start;
  max_ticks_ =
      moving_ ? timeout_steps(epoch, world.physics.dt) : stay_steps(epoch, world.physics.dt);
}

sim::WheelCommand GridMove::command(const sim::MatchState& s) {
  ++ticks_;
  if (ticks_ >= max_ticks_) done_ = true;
  const sim::Pose& pose = s.robots[robot_].pose;
  if (!moving_) return {0.0, 0.0, false};
  if (within_tolerance(*grid_, epoch_, pose.position(), target_)) {
    done_ = true;
    return {0.0, 0.0, false};
  }
  return drive_to(pose, target_, robot_def_, grid_drive_params());
}

}  // namespace pitch::agents
