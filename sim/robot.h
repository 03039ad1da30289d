// pitch::sim internal: the differential-drive model of a robot and its kicker.
#pragma once

#include <box2d/box2d.h>

#include "sim/command.h"
#include "sim/world_def.h"

namespace pitch::sim::detail {

/// Standard gravity, m/s^2: the normal force that limits wheel traction.
inline constexpr double kGravity = 9.81;
/// Largest gap (m) between ball and front face at which the kicker still reaches the ball.
inline constexpr double kKickReach = 0.005;

/// The wheel speeds a robot is currently driving at (after slew limiting), m/s.
struct WheelState {
  double left = 0.0;
  double right = 0.0;
};

/// Moves the wheel speeds toward the command, at most max_wheel_accel * dt, within
/// +-max_wheel_speed. The command must be finite.
WheelState slew_wheels(const RobotDef& robot, WheelState wheels, const WheelCommand& command,
                       double dt);

/// Applies one step of drive forces to body: each wheel pushes toward its speed with a force
/// bounded by traction (traction * m * g / 2), and a lateral friction impulse, also bounded by
/// traction, stops sideways sliding.
void apply_drive(b2Body& body, const RobotDef& robot, WheelState wheels, double dt);

/// True if a ball of this radius at ball_position (Box2D units) touches robot's front face.
bool ball_at_front(const b2Body& body, const RobotDef& robot, b2Vec2 ball_position,
                   double ball_radius);

/// Gives the ball power (clamped to [0, 1]) times the kicker's impulse along the robot's heading.
void kick(const b2Body& body, const RobotDef& robot, b2Body& ball, double power);

/// One step of the dribbler: if the ball (radius in metres) is within the dribbler's reach of
/// the front face, an impulse of at most hold_force * dt moves it toward the middle of the face
/// at the face's velocity, and the opposite impulse acts on the robot. Returns whether it gripped.
bool dribble(b2Body& body, const RobotDef& robot, b2Body& ball, double ball_radius, double dt);

}  // namespace pitch::sim::detail
