// Helpers shared by the sim tests: small worlds and stepping loops.
#pragma once

#include <functional>
#include <vector>

#include "sim/match.h"
#include "sim/world_def.h"

namespace pitch::sim::testing {

/// The platform world (4 x 2.8 m, 60 Hz) with the given robot start poses per team.
inline WorldDef make_world(std::vector<Pose> home = {}, std::vector<Pose> away = {}) {
  WorldDef def;
  def.name = "test";
  for (int team = 0; team < 2; ++team) {
    for (const Pose& p : team == 0 ? home : away) {
      RobotDef robot;
      robot.start = p;
      def.teams[team].robots.push_back(robot);
    }
  }
  return def;
}

/// Steps match n times with the same commands for every step.
inline const MatchState& run(Match& match, int n, std::vector<WheelCommand> commands) {
  for (int i = 0; i < n; ++i) match.step(commands);
  return match.state();
}

/// Steps match n times, asking `commands` for each step's commands.
inline const MatchState& run_with(
    Match& match, int n,
    const std::function<std::vector<WheelCommand>(const MatchState&)>& commands) {
  for (int i = 0; i < n; ++i) match.step(commands(match.state()));
  return match.state();
}

/// Steps of dt in t seconds.
inline int steps(const WorldDef& def, double seconds) {
  return static_cast<int>(seconds / def.physics.dt + 0.5);
}

}  // namespace pitch::sim::testing
