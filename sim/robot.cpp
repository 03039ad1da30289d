#include "sim/robot.h"

#include <algorithm>
#include <cmath>

#include "sim/scale.h"

namespace pitch::sim::detail {
namespace {

double approach(double from, double to, double max_step) {
  return from + std::clamp(to - from, -max_step, max_step);
}

}  // namespace

WheelState slew_wheels(const RobotDef& robot, WheelState wheels, const WheelCommand& command,
                       double dt) {
  const double vmax = robot.max_wheel_speed;
  const double step = robot.max_wheel_accel * dt;
  return {approach(wheels.left, std::clamp(command.left, -vmax, vmax), step),
          approach(wheels.right, std::clamp(command.right, -vmax, vmax), step)};
}

void apply_drive(b2Body& body, const RobotDef& robot, WheelState wheels, double dt) {
  // Everything below in Box2D units (lengths scaled, kg, s).
  const b2Vec2 forward = body.GetWorldVector(b2Vec2(1.0f, 0.0f));
  const b2Vec2 lateral(-forward.y, forward.x);
  const b2Vec2 v = body.GetLinearVelocity();
  const double mass = body.GetMass();
  const double inertia = body.GetInertia();  // about the centre, which is the body origin
  const double half_base = robot.wheel_base / 2 * kUnitsPerMetre;
  const double wheel_limit = robot.traction * mass * kGravity * kUnitsPerMetre / 2;

  // The wheel forces that would reach the wheel speeds within this step, then cut to traction:
  // F_l + F_r gives the forward push, (F_r - F_l) * half_base the turning torque.
  const double v_target = (wheels.left + wheels.right) / 2 * kUnitsPerMetre;
  const double w_target = (wheels.right - wheels.left) / robot.wheel_base;
  const double push = mass * (v_target - b2Dot(v, forward)) / dt;
  const double torque = inertia * (w_target - body.GetAngularVelocity()) / dt;
  const double f_left = std::clamp(push / 2 - torque / (2 * half_base), -wheel_limit, wheel_limit);
  const double f_right = std::clamp(push / 2 + torque / (2 * half_base), -wheel_limit, wheel_limit);
  body.ApplyForceToCenter(static_cast<float>(f_left + f_right) * forward, true);
  body.ApplyTorque(static_cast<float>((f_right - f_left) * half_base), true);

  // Wheels do not roll sideways: cancel lateral velocity, as far as traction allows.
  const double lateral_limit = 2 * wheel_limit * dt;
  const double slide = std::clamp(-mass * b2Dot(v, lateral), -lateral_limit, lateral_limit);
  body.ApplyLinearImpulseToCenter(static_cast<float>(slide) * lateral, true);
}

bool ball_at_front(const b2Body& body, const RobotDef& robot, b2Vec2 ball_position,
                   double ball_radius) {
  const b2Vec2 local = body.GetLocalPoint(ball_position);
  const double half = robot.size / 2 * kUnitsPerMetre;
  const double gap = local.x - half - ball_radius * kUnitsPerMetre;
  return local.x >= half && std::abs(local.y) <= half && gap <= kKickReach * kUnitsPerMetre;
}

void kick(const b2Body& body, const RobotDef& robot, b2Body& ball, double power) {
  const b2Vec2 forward = body.GetWorldVector(b2Vec2(1.0f, 0.0f));
  // Full power multiplies by exactly 1, so kicks made before the power existed are unchanged.
  const double impulse =
      power >= 1.0 ? robot.kicker.impulse : robot.kicker.impulse * std::max(power, 0.0);
  ball.ApplyLinearImpulseToCenter(to_units(impulse) * forward, true);
}

bool dribble(b2Body& body, const RobotDef& robot, b2Body& ball, double ball_radius, double dt) {
  const b2Vec2 local = body.GetLocalPoint(ball.GetPosition());
  const double half = robot.size / 2 * kUnitsPerMetre;
  const double radius = ball_radius * kUnitsPerMetre;
  const double gap = local.x - half - radius;
  if (local.x < half || std::abs(local.y) > half || gap > robot.dribbler.reach * kUnitsPerMetre)
    return false;
  // A soft constraint (Baumgarte-style, as Box2D's own joints): the velocity change that would
  // carry the ball to the hold point with the face in this step, a fifth of the position error
  // corrected per step, cut to what the bar can give.
  constexpr double kPositionGain = 0.2;
  const b2Vec2 hold = body.GetWorldPoint(b2Vec2(static_cast<float>(half + radius), 0.0f));
  const b2Vec2 hold_velocity = body.GetLinearVelocityFromWorldPoint(hold);
  const b2Vec2 error = hold - ball.GetPosition();
  const double mass = ball.GetMass();
  double jx = mass * (hold_velocity.x - ball.GetLinearVelocity().x + kPositionGain * error.x / dt);
  double jy = mass * (hold_velocity.y - ball.GetLinearVelocity().y + kPositionGain * error.y / dt);
  const double limit = robot.dribbler.hold_force * kUnitsPerMetre * dt;
  const double size = std::hypot(jx, jy);
  if (size > limit) {
    jx *= limit / size;
    jy *= limit / size;
  }
  const b2Vec2 impulse(static_cast<float>(jx), static_cast<float>(jy));
  ball.ApplyLinearImpulseToCenter(impulse, true);
  body.ApplyLinearImpulse(-impulse, hold, true);
  return true;
}

}  // namespace pitch::sim::detail
