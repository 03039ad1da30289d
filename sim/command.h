// pitch::sim commands: what a controller sends to one robot for one step.
#pragma once

namespace pitch::sim {

/// Commanded wheel speeds (m/s, + drives forward) and the kicker trigger for one robot.
struct WheelCommand {
  double left = 0.0;
  double right = 0.0;
  bool kick = false;  ///< fire the kicker this step if it is enabled and the ball touches the front
  bool dribble = false;     ///< spin the dribbler this step (if the robot has one)
  double kick_power = 1.0;  ///< share of the kicker's impulse a kick gives, clamped to [0, 1]
};

}  // namespace pitch::sim
