// pitch::sim referee: goals, possession and steals, judged from snapshots alone (no Box2D),
// so it can be tested table-driven as well as through the physics.
#pragma once

#include <array>
#include <vector>

#include "sim/match_state.h"
#include "sim/world_def.h"

namespace pitch::sim {

/// What the referee has counted since the last reset (one episode).
struct RefereeRecord {
  std::array<int, 2> goals{};               ///< per team
  std::array<int, 2> steals{};              ///< per team: possession won from the other team
  std::array<int, 2> possessions{};         ///< per team: spells of team possession begun
  std::array<double, 2> possession_time{};  ///< per team, seconds
  int faults = 0;                           ///< simulator faults (at most one per episode)
};

/// The gap between a ball of radius r at `ball` and the square body of a robot, metres
/// (0 or less when they overlap).
double ball_gap(const Pose& robot, double robot_size, Vec2 ball, double radius);

/// Judges each step. A robot controls the ball after it has stayed within possession_gap for
/// possession_min_time; if both teams are in control range the last owner keeps it, or, with
/// contest_by_dribbler, the robot whose dribbler grips it when only one team's do (else free).
/// Regaining the ball within steal_max_free_time continues the same team possession; taking it from
/// the other team within that time is a steal.
class Referee {
 public:
  /// A referee for def's field, ball, robots and rules.
  explicit Referee(const WorldDef& def);

  /// Clears all counters, timers and possession (episode start).
  void reset();
  /// Clears possession and timers but keeps the counters (kick-off after a goal); writes the
  /// cleared possession into state.
  void kick_off(MatchState& state);
  /// Judges the bodies in state after a step of dt; writes score, possession and events into it.
  void update(MatchState& state, double dt);

  /// The counters of this episode.
  const RefereeRecord& record() const { return record_; }
  /// Counts a simulator fault in the record.
  void count_fault() { ++record_.faults; }

 private:
  int choose_owner(const MatchState& state, int eligible_teams) const;
  int contest_winner(const MatchState& state) const;

  FieldDef field_;
  double ball_radius_;
  RefereeDef rules_;
  std::vector<double> robot_sizes_;
  int min_ticks_ = 1;
  std::vector<int> in_range_ticks_;  ///< consecutive steps each robot had the ball within the gap
  std::vector<double> gaps_;         ///< this step's ball gap per robot
  int owner_ = -1;                   ///< controlling robot or -1
  int team_ = -1;                    ///< team possession or -1
  int last_team_ = -1;               ///< last team that had possession (kept over free gaps)
  int free_ticks_ = 0;               ///< steps the ball has been free since team_ became -1
  bool ball_in_goal_ = false;        ///< a goal is counted once per entry into a pocket
  RefereeRecord record_;
};

}  // namespace pitch::sim
