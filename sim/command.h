// pitch::sim commands: what a controller sends to one robot for one step.
#pragma once

namespace pitch::sim {

/// Commanded wheel speeds (m/s, + drives forward) and the kicker trigger for one robot.
struct WheelCommand {
  double left = 0.0;
  double right = 0.0;
  bool kick = false;  ///< fire the kicker this step if it is enabled and the ball touches the front
};

}  // namespace pitch::sim
