#include "agents/with_ball.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace pitch::agents {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr int kLooseTicks = 12;       // steps without the grip before an action gives up
constexpr int kTrappedTicks = 3;      // steps of grip that make a reception
constexpr double kCreepSpeed = 0.12;  // speed at which a robot closes in on a loose ball, m/s
constexpr double kSettledRate = 0.5;  // turn rate under which a kick goes straight, rad/s
constexpr double kArrived = 0.01;     // a dribble is at its point within this, m

double wrap(double a) {
  return std::remainder(a, 2 * kPi);
}

double approach(double from, double to, double step) {
  return from + std::clamp(to - from, -step, step);
}

const sim::RobotDef& robot_of(const sim::WorldDef& w, int robot) {
  const int home = static_cast<int>(w.teams[0].robots.size());
  return robot < home ? w.teams[0].robots.at(static_cast<std::size_t>(robot))
                      : w.teams[1].robots.at(static_cast<std::size_t>(robot - home));
}

double heading_to(const sim::Pose& p, sim::Vec2 target) {
  const sim::Vec2 d = target - p.position();
  return std::atan2(d.y, d.x);
}

}  // namespace

HoldLimits hold_limits(const sim::RobotDef& robot, const sim::BallDef& ball, double share) {
  const double f = robot.dribbler.hold_force;
  const double d = robot.size / 2 + ball.radius;
  return {share * std::sqrt(f / (ball.mass * d)), share * f / (ball.mass * d),
          share * f / ball.mass};
}

double pass_power(const sim::RobotDef& robot, const sim::BallDef& ball, double distance,
                  double arrival_speed) {
  // v0^2 = va^2 + 2 a d with a = rolling deceleration + damping at about the mean speed.
  double v0 = arrival_speed;
  for (int i = 0; i < 3; ++i) {
    const double a = ball.rolling_deceleration + ball.linear_damping * (v0 + arrival_speed) / 2;
    v0 = std::sqrt(arrival_speed * arrival_speed + 2 * a * std::max(distance, 0.0));
  }
  if (!(robot.kicker.impulse > 0)) return 1.0;
  return std::clamp(ball.mass * v0 / robot.kicker.impulse, 0.0, 1.0);
}

void validate(const WithBallDef& d) {
  if (!(d.limit_share > 0 && d.limit_share <= 1) || !(d.align_angle > 0) ||
      !(d.pass_arrival_speed > 0) || !(d.dribble_speed > 0) || !(d.dribble_distance > 0) ||
      !(d.timeout > 0))
    throw std::invalid_argument(
        "with-ball actions: limit_share in (0, 1], angles, speeds, distance, timeout > 0");
}

WithBallAction::WithBallAction(const sim::WorldDef& world, int robot, WithBallKind kind,
                               sim::Vec2 target, const WithBallDef& def, const sim::MatchState& s)
    : robot_def_(robot_of(world, robot)),
      ball_def_(world.ball),
      robot_(robot),
      kind_(kind),
      def_(def),
      limits_(hold_limits(robot_def_, world.ball, def.limit_share)),
      target_(target),
      start_(s.robots[static_cast<std::size_t>(robot)].pose.position()),
      dt_(world.physics.dt) {
  max_ticks_ = std::max(1, static_cast<int>(std::ceil(def.timeout / dt_)));
  w_ = s.robots[static_cast<std::size_t>(robot)].angular_velocity;
}

sim::WheelCommand WithBallAction::wheels(double v, double w, bool kick, double power) const {
  const double spin = w * robot_def_.wheel_base / 2;
  return {v - spin, v + spin, kick, true, power};
}

double WithBallAction::turn_rate_toward(double error) {
  // A trapezoidal turn: the fastest rate from which the turn can still stop at the heading
  // within the allowed turn acceleration, reached at that acceleration.
  // The error is taken where this step will leave it, or the discrete ramp overshoots.
  const double a = limits_.turn_accel;
  const double ahead = error - w_ * dt_;
  const double wanted =
      std::copysign(std::min(limits_.turn_rate, std::sqrt(2 * a * std::abs(ahead))), ahead);
  w_ = approach(w_, wanted, a * dt_);
  return w_;
}

sim::WheelCommand WithBallAction::receive(const sim::MatchState& s) {
  const sim::RobotState& me = s.robots[static_cast<std::size_t>(robot_)];
  held_ticks_ = me.holding ? held_ticks_ + 1 : 0;
  if (held_ticks_ >= kTrappedTicks) {
    done_ = true;
    return wheels(0.0, 0.0);
  }
  // Face the ball (no ball held yet, so the robot's own limits apply) and wait for it; a slow
  // or resting ball is met at a creep.
  const double error = wrap(heading_to(me.pose, s.ball.position) - me.pose.heading);
  const double w = std::clamp(8.0 * error, -10.0, 10.0);
  const bool slow = s.ball.velocity.norm() < 0.15;
  const double v = slow && std::abs(error) < 0.3 ? kCreepSpeed : 0.0;
  return wheels(v, w);
}

sim::WheelCommand WithBallAction::command(const sim::MatchState& s) {
  if (done_) return wheels(0.0, 0.0);
  if (++ticks_ > max_ticks_) {
    done_ = true;
    return wheels(0.0, 0.0);
  }
  if (kind_ == WithBallKind::kReceive) return receive(s);
  const sim::RobotState& me = s.robots[static_cast<std::size_t>(robot_)];
  if (kicked_) {
    done_ = true;
    return wheels(0.0, 0.0);
  }
  loose_ticks_ = me.holding ? 0 : loose_ticks_ + 1;
  if (loose_ticks_ > kLooseTicks) {
    done_ = true;
    return wheels(0.0, 0.0);
  }
  if (!me.holding) {
    // Not gripped (yet): close in on the ball straight ahead, or stop.
    const double error = wrap(heading_to(me.pose, s.ball.position) - me.pose.heading);
    w_ = 0.0;
    v_ = 0.0;
    return wheels(std::abs(error) < 0.5 ? kCreepSpeed : 0.0, std::clamp(4.0 * error, -3.0, 3.0));
  }
  if (kind_ == WithBallKind::kHold) return wheels(0.0, turn_rate_toward(0.0));

  const double error = wrap(heading_to(me.pose, target_) - me.pose.heading);
  if (!turned_) {
    const double w = turn_rate_toward(error);
    if (std::abs(error) > def_.align_angle || std::abs(me.angular_velocity) > kSettledRate)
      return wheels(0.0, w);
    turned_ = true;
    w_ = 0.0;
  }
  switch (kind_) {
    case WithBallKind::kTurn:
      done_ = true;
      return wheels(0.0, 0.0);
    case WithBallKind::kPass:
    case WithBallKind::kShoot: {
      const double distance = (target_ - s.ball.position).norm();
      const double power =
          kind_ == WithBallKind::kPass
              ? pass_power(robot_def_, ball_def_, distance, def_.pass_arrival_speed)
              : 1.0;
      kicked_ = true;
      return wheels(0.0, 0.0, true, power);
    }
    case WithBallKind::kDribble: {
      if (!dribbling_) {
        dribbling_ = true;
        const sim::Vec2 d = target_ - me.pose.position();
        const double n = d.norm();
        dir_ = n > 1e-9 ? (1.0 / n) * d
                        : sim::Vec2{std::cos(me.pose.heading), std::sin(me.pose.heading)};
        end_ = me.pose.position() + std::min(n, def_.dribble_distance) * dir_;
      }
      // Along the line fixed when the turn ended: brake within the held acceleration to stop
      // at its end, steering gently back onto it on the way.
      const double left = (end_ - me.pose.position()).dot(dir_);
      if (left <= kArrived) {
        done_ = true;
        return wheels(0.0, 0.0);
      }
      const double wanted = std::min(def_.dribble_speed, std::sqrt(2 * limits_.accel * left));
      v_ = approach(v_, wanted, limits_.accel * dt_);
      const double along = left > 0.05 ? wrap(heading_to(me.pose, end_) - me.pose.heading) : 0.0;
      const double w = std::clamp(4.0 * along, -limits_.turn_rate / 2, limits_.turn_rate / 2);
      return wheels(v_, w);
    }
    default:
      return wheels(0.0, 0.0);
  }
}

}  // namespace pitch::agents
