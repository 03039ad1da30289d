// pitch::sim match: one physics world (field, ball, robots), stepped with wheel commands and
// judged by the referee; a MatchState snapshot after every step. The only public sim type that
// owns Box2D objects, and it keeps them behind a pointer.
#pragma once

#include <memory>
#include <span>
#include <vector>

#include "sim/command.h"
#include "sim/match_state.h"
#include "sim/noise.h"
#include "sim/referee.h"
#include "sim/world_def.h"

namespace pitch::sim {

namespace detail {
struct Physics;
struct WheelState;
}  // namespace detail

/// A match. Robot i is the i-th of the home robots followed by the away robots.
class Match {
 public:
  /// Builds the world for def (copied) and kicks off, as reset(). Throws std::invalid_argument
  /// if a team has more than kMaxRobotsPerTeam robots, a size, mass or dt is not positive or a
  /// noise amplitude is negative or not finite.
  explicit Match(const WorldDef& def);
  ~Match();
  Match(Match&&) noexcept;
  Match& operator=(Match&&) noexcept;

  /// Starts a new episode from kick-off: a freshly built world, zero tick, cleared referee, the
  /// noise (def.noise) drawn afresh from def.seed. A match after reset() steps bit-identically
  /// to a newly constructed one.
  void reset();
  /// As reset(), but the episode's noise is drawn from a generator seeded with noise_seed
  /// (give each episode its own). Without noise (def.noise all zero) the same as reset().
  void reset(std::uint64_t noise_seed);
  /// Advances one step; commands holds one entry per robot. After a fault it does nothing
  /// until reset(). Throws std::invalid_argument if commands.size() != robot_count().
  const MatchState& step(std::span<const WheelCommand> commands);

  /// The snapshot after the last step (or reset).
  const MatchState& state() const { return state_; }
  /// The number of robots (home then away).
  int robot_count() const { return state_.robot_count; }
  /// Places robot at pose at rest (velocity and wheel speeds zeroed).
  void set_robot_pose(int robot, Pose pose);
  /// Places the ball; a velocity over referee.max_speed or a point off the field faults the
  /// next step.
  void set_ball(Vec2 position, Vec2 velocity = {});
  /// The world this match was built from.
  const WorldDef& def() const { return def_; }
  /// The definition of robot i of the flattened list.
  const RobotDef& robot_def(int robot) const { return *robot_defs_[robot]; }
  /// The referee's counters for this episode.
  const RefereeRecord& record() const { return referee_.record(); }

 private:
  // The phases of step().
  bool apply_commands(std::span<const WheelCommand> commands);
  void world_step();
  void read_sensors();
  void run_referee();
  void snapshot();

  void kick_off();
  Vec2 jittered(Vec2 position);
  void read_bodies();
  Fault check_bodies() const;
  void fail(Fault fault);

  WorldDef def_;
  std::vector<const RobotDef*> robot_defs_;  ///< point into def_
  std::unique_ptr<detail::Physics> physics_;
  std::vector<detail::WheelState> wheels_;
  std::vector<int> release_ticks_;  ///< per robot: steps left before its dribbler grips again
  Referee referee_;
  NoiseRng noise_;
  MatchState state_;
  bool placed_ = false;  ///< set_ball/set_robot_pose since the last step: check before stepping
};

}  // namespace pitch::sim
