// pitch::agents drive controller: the low-level "go to this point" of every macro-action.
// A pure function from the robot's pose and a target to wheel commands.
#pragma once

#include "sim/command.h"
#include "sim/types.h"
#include "sim/world_def.h"

namespace pitch::agents {

/// Tuning of drive_to. The defaults reach a point 10-20 cm away in well under a second and stop
/// within a few millimetres without orbiting.
struct DriveParams {
  double stop_radius = 0.004;   ///< closer than this to the target the robot stops, m
  double max_speed = 0.0;       ///< forward speed cap, m/s (0: the robot's max_wheel_speed)
  double turn_gain = 10.0;      ///< turn rate per radian of heading error, 1/s
  double brake_share = 0.5;     ///< share of max_wheel_accel planned for braking into the target
  double distance_gain = 10.0;  ///< forward speed per metre still to go, 1/s (final creep)
  double align_angle = 1.0;     ///< heading error (rad) from which the robot only turns
  bool allow_reverse = true;    ///< drive backwards when the target is behind the robot
};

/// Wheel commands that drive a differential-drive robot at pose toward target: turn toward it
/// (in place when far off), drive with a speed that brakes into the target, stop inside
/// stop_radius. Backwards when allowed and the target is behind.
sim::WheelCommand drive_to(const sim::Pose& pose, sim::Vec2 target, const sim::RobotDef& robot,
                           const DriveParams& params = {});

}  // namespace pitch::agents
