// pitch::agents possession actions on the physics (DESIGN.md section 3): shots and dribbles as
// per-step controllers. A shot walks round the ball to stand behind it on the line to the
// target, then drives through it firing the kicker (or just pushing, without one) and brakes;
// a dribble pushes the ball a set distance along a direction at a walking pace and settles
// behind it again. Nothing is teleported: the ball moves only by contact.
#pragma once

#include <vector>

#include "agents/area_grid.h"
#include "agents/ball_finding_def.h"
#include "agents/grid_action.h"

#include "sim/command.h"
#include "sim/match_state.h"
#include "sim/world_def.h"

namespace pitch::agents {

/// Tuning of the possession actions (world file: experiment.actions).
struct BallActionDef {
  double approach_speed = 0.8;     ///< speed while walking round the ball, m/s
  double shot_speed = 1.2;         ///< speed of the strike, m/s
  double dribble_speed = 0.35;     ///< pushing speed of a dribble, m/s
  double dribble_distance = 0.25;  ///< how far a dribble takes the ball, m
  double timeout = 3.0;            ///< longest epoch of a possession action, s

  friend bool operator==(const BallActionDef&, const BallActionDef&) = default;
};

/// Throws std::invalid_argument for a non-positive speed, distance or timeout.
void validate(const BallActionDef& def);

/// Shot (strike through the ball, kicker fired) or dribble (push and settle).
enum class BallActionKind { kShot, kDribble };

/// One possession action of one robot, as a state machine stepped once per physics step.
class BallAction {
 public:
  /// A shot at `target` or a dribble along `target - ball` (a point; a dribble goes
  /// def.dribble_distance toward it) by robot `robot`, starting from `state`.
  BallAction(const sim::WorldDef& world, int robot, BallActionKind kind, sim::Vec2 target,
             const BallActionDef& def, const sim::MatchState& state);
  /// The command for the next step, from the latest snapshot.
  sim::WheelCommand command(const sim::MatchState& state);
  /// True once the action has finished (the epoch may end).
  bool done() const { return phase_ == Phase::kDone; }
  /// True once the strike phase has begun (a shot was taken).
  bool struck() const { return struck_; }

 private:
  enum class Phase { kWaypoints, kAlign, kStrike, kPush, kFollow, kSettle, kDone };

  sim::Vec2 contact_point(const sim::MatchState& s) const;
  void enter(Phase next);
  sim::WheelCommand phase_command(const sim::MatchState& s);
  sim::WheelCommand walk_round(const sim::MatchState& s);
  sim::WheelCommand align(const sim::MatchState& s);
  sim::WheelCommand strike(const sim::MatchState& s);
  sim::WheelCommand push(const sim::MatchState& s);
  sim::WheelCommand settle(const sim::MatchState& s);

  sim::RobotDef robot_def_;
  double ball_radius_ = 0.0;
  int robot_ = 0;
  BallActionKind kind_;
  BallActionDef def_;
  sim::Vec2 dir_;  ///< unit direction of the shot / dribble
  sim::Vec2 target_;
  sim::Vec2 ball_start_;
  std::vector<sim::Vec2> waypoints_;
  std::size_t next_waypoint_ = 0;
  Phase phase_ = Phase::kWaypoints;
  int ticks_ = 0;
  int phase_ticks_ = 0;
  int max_ticks_ = 0;
  double dt_ = 0.0;
  bool struck_ = false;
};

/// One grid move (ball finding's macro-action) as a per-step controller, for epochs in which
/// other robots move too: drives to the centre of the neighbouring area, done within the
/// epoch tolerance or at the timeout; stay and moves into a wall brake for the stay time.
class GridMove {
 public:
  /// The move of robot `robot` by `action` from where `state` has it.
  GridMove(const sim::WorldDef& world, const AreaGrid& grid, const EpochDef& epoch, int robot,
           GridAction action, const sim::MatchState& state);
  /// The command for the next step.
  sim::WheelCommand command(const sim::MatchState& state);
  /// True once the move has finished.
  bool done() const { return done_; }
  /// The target area.
  int target_area() const { return target_area_; }

 private:
  sim::RobotDef robot_def_;
  const AreaGrid* grid_;
  EpochDef epoch_;
  int robot_ = 0;
  int target_area_ = 0;
  sim::Vec2 target_;
  bool moving_ = false;
  int ticks_ = 0;
  int max_ticks_ = 0;
  bool done_ = false;
};

}  // namespace pitch::agents
