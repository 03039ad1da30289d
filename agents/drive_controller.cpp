#include "agents/drive_controller.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace pitch::agents {
namespace {

constexpr double kPi = std::numbers::pi;
// Reverse only when the target is clearly behind, so a target abeam does not flip the choice
// from one step to the next.
constexpr double kReverseAngle = kPi / 2 + 0.25;

double wrap(double a) {
  return std::remainder(a, 2 * kPi);
}

}  // namespace

sim::WheelCommand drive_to(const sim::Pose& pose, sim::Vec2 target, const sim::RobotDef& robot,
                           const DriveParams& p) {
  const sim::Vec2 d = target - pose.position();
  const double dist = d.norm();
  if (!(dist > p.stop_radius)) return {};  // also catches NaN

  double error = wrap(std::atan2(d.y, d.x) - pose.heading);
  double direction = 1.0;
  if (p.allow_reverse && std::abs(error) > kReverseAngle) {
    direction = -1.0;
    error = wrap(error + kPi);
  }

  const double vmax =
      p.max_speed > 0.0 ? std::min(p.max_speed, robot.max_wheel_speed) : robot.max_wheel_speed;
  // Fastest speed from which the robot can still brake to rest at the target, and a
  // proportional creep for the last centimetres where the braking curve is too steep.
  const double brake = p.brake_share * robot.max_wheel_accel;
  double speed =
      std::min({vmax, std::sqrt(2 * brake * (dist - p.stop_radius)), p.distance_gain * dist});
  // Drive only as far as the robot faces the target: no forward speed while turning hard is
  // what keeps it from orbiting a close target.
  const double facing =
      std::abs(error) >= p.align_angle ? 0.0 : std::cos(error / p.align_angle * (kPi / 2));
  speed *= facing * facing;

  const double half_base = robot.wheel_base / 2;
  const double turn = std::clamp(p.turn_gain * error, -vmax / half_base, vmax / half_base);
  // Turning has priority: slow down so that neither wheel exceeds vmax.
  const double spin = turn * half_base;
  speed = std::min(speed, std::max(0.0, vmax - std::abs(spin)));
  const double v = direction * speed;
  return {v - spin, v + spin};
}

}  // namespace pitch::agents
