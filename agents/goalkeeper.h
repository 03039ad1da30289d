// pitch::agents scripted goalkeeper: stays on its goal line and follows the ball's y within the
// mouth at a limited speed, reacting to where the ball was `reaction_delay` seconds ago.
#pragma once

#include <vector>

#include "sim/command.h"
#include "sim/match_state.h"
#include "sim/world_def.h"

namespace pitch::agents {

/// The keeper's skill, from the world file.
struct GoalkeeperDef {
  double speed = 0.5;           ///< top speed along the line, m/s
  double reaction_delay = 0.2;  ///< the keeper follows the ball's y of this long ago, s
  double line_offset = 0.05;    ///< distance of its centre in front of the goal line, m
  double gain = 8.0;            ///< speed per metre of y error, 1/s

  friend bool operator==(const GoalkeeperDef&, const GoalkeeperDef&) = default;
};

/// Throws std::invalid_argument for a negative speed, delay or offset or a non-positive gain.
void validate(const GoalkeeperDef& def);

/// One keeper robot of one team; call command() once per physics step (it keeps the history of
/// the ball's y that the reaction delay reads).
class Goalkeeper {
 public:
  /// The keeper for robot `robot` (its team defends the goal at x = -length/2 for home, +length/2
  /// for away) of `world`.
  Goalkeeper(const sim::WorldDef& world, int robot, int team, const GoalkeeperDef& def);
  /// Forgets the ball history (episode start).
  void reset();
  /// The wheel command for the next step, from the latest snapshot.
  sim::WheelCommand command(const sim::MatchState& state);
  /// The x of the keeper's line.
  double line_x() const { return line_x_; }
  /// The largest |y| the keeper goes to.
  double max_y() const { return max_y_; }
  /// The pose the keeper starts an episode at for a ball at y (on its line, facing +y).
  sim::Pose start_pose(double ball_y) const;
  /// The robot it drives.
  int robot() const { return robot_; }

 private:
  GoalkeeperDef def_;
  sim::RobotDef robot_def_;
  int robot_ = 0;
  double line_x_ = 0.0;
  double max_y_ = 0.0;
  std::size_t delay_ticks_ = 0;
  std::vector<double> history_;  ///< ring buffer of the ball's y, delay_ticks_ + 1 entries
  std::size_t seen_ = 0;         ///< steps recorded
};

}  // namespace pitch::agents
