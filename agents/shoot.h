// pitch::agents shooting against a goalkeeper (the paper's section 4.2.1). A learning attacker
// (home robot 0) and a scripted keeper (away robot 0) on the physics. Without the ball the
// attacker's state and actions are ball finding's (agent area x ball area on def.grid, the five
// grid moves); with the ball (the referee's possession) its state is the possession view
// (s1, s2) of possession_state.h and the same five action slots are shoot at the open side,
// shoot at the other side, dribble toward goal, dribble up, dribble down.
//
// State index: ball-finding states first (num_areas^2), then the possession states.
// Events: goal (terminal), save = keeper possession (terminal), own goal (terminal, counted as
// lost), lost = possession at the start of a decision but not at its end, timeout after
// max_decisions (truncated), simulator fault (truncated). Rewards per event from ShootDef.
#pragma once

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "agents/area_grid.h"
#include "agents/goalkeeper.h"
#include "agents/shoot_def.h"
#include "agents/wheel_control.h"
#include "learning/environment.h"
#include "learning/rng.h"
#include "sim/match.h"

namespace pitch::agents {

/// The possession action slots.
enum class ShootAction : std::uint8_t {
  kShootOpen = 0,
  kShootOther = 1,
  kDribbleGoal = 2,
  kDribbleUp = 3,
  kDribbleDown = 4
};

/// Counters and reward terms of one episode.
struct ShootEpisode {
  int goal = 0, save = 0, own_goal = 0, lost = 0, timeout = 0, fault = 0;
  int shots = 0, dribbles = 0, moves = 0;
  std::uint64_t decisions = 0;
  std::uint64_t physics_steps = 0;
  double time = 0.0;  ///< physics time of the episode, s
  double reward_goal = 0.0, reward_save = 0.0, reward_lost = 0.0, reward_timeout = 0.0,
         reward_step = 0.0;
  bool done = false;
};

/// The shooting environment over its own sim::Match; also driven by wheel speeds
/// (WheelControl: the continuous mode, with step()'s events, rewards and ends).
class ShootEnv : public learning::Environment, public WheelControl {
 public:
  /// Builds the match for `world` (copied; a home attacker and an away keeper are added if
  /// missing, goals do not reset the field). record_every: keep the poses every that many
  /// physics steps (0: only at decision ends). Throws std::invalid_argument for a bad def.
  ShootEnv(const sim::WorldDef& world, const ShootDef& def, int record_every = 1);

  /// Ball-finding states plus possession states.
  std::uint32_t num_states() const override { return num_states_; }
  /// 5.
  std::uint32_t num_actions() const override { return 5; }
  /// Places ball, attacker and keeper (from rng) and waits until the referee gives the attacker
  /// the ball (at most 0.5 s).
  std::uint32_t reset(learning::Rng& rng) override;
  /// One decision epoch on the physics.
  learning::Step step(std::uint32_t action, learning::Rng& rng) override;
  /// One decision of the attacker's wheel speeds (no kick) for physics_steps steps while the
  /// keeper plays on (WheelControl); ends early on a goal, own goal, save or fault. Events,
  /// rewards (lost: possession at the start but not at the end), the timeout after
  /// max_decisions and the metrics are step()'s (the decision counts as no shot, dribble or move).
  learning::Step step_wheels(sim::WheelCommand wheels, int physics_steps) override;
  /// The attacker, then the keeper.
  std::span<const int> observed_robots() const override { return kObserved; }
  /// The match.
  const sim::Match& controlled_match() const override { return match_; }
  /// stay_steps(epoch, dt): the stay epoch's physics steps.
  int default_physics_steps() const override;
  /// goal, save, lost, timeout, shots, dribbles, time_to_goal, ... and the reward terms.
  void episode_metrics(learning::Metrics& out) const override;
  /// The names episode_metrics() appends.
  std::vector<std::string> metric_names() const override;

  /// True if the attacker controls the ball now.
  bool has_ball() const;
  /// The current state index.
  std::uint32_t state() const;
  /// The possession view from the current ball and keeper positions.
  PossessionView view() const;
  /// The first possession state index.
  std::uint32_t possession_base() const { return base_; }
  /// A simple scripted attacker: with the ball shoot at the open side; without it move one cell
  /// toward the ball's area (column first).
  std::uint32_t scripted_action() const;

  /// The grid.
  const AreaGrid& grid() const { return grid_; }
  /// The match.
  const sim::Match& match() const { return match_; }
  /// This episode's counters.
  const ShootEpisode& episode() const { return episode_; }
  /// Physics steps since construction.
  std::uint64_t total_physics_steps() const { return total_physics_steps_; }

  /// Attacker poses at reset, every record_every steps and at decision ends.
  const std::vector<sim::Pose>& agent_path() const { return agent_path_; }
  /// Keeper poses at the same instants.
  const std::vector<sim::Pose>& keeper_path() const { return keeper_path_; }
  /// Ball positions at the same instants.
  const std::vector<sim::Vec2>& ball_path() const { return ball_path_; }
  /// Physics ticks of the same instants.
  const std::vector<std::int64_t>& path_ticks() const { return path_ticks_; }

 private:
  static constexpr int kObserved[] = {0, 1};
  using AttackerCommand = std::function<sim::WheelCommand(const sim::MatchState&)>;
  /// True when the decision's epoch is over (after the n-th physics step of it).
  using EpochDone = std::function<bool(const sim::MatchState&, int n)>;

  void record(const sim::MatchState& s);
  sim::Vec2 shot_target(int side) const;
  void check_running(const char* what) const;
  /// Runs one decision (the attacker's commands against the keeper until an event or done)
  /// and books its events, rewards and ends.
  learning::Step run_decision(const AttackerCommand& attacker, const EpochDone& done);

  ShootDef def_;
  sim::Match match_;
  AreaGrid grid_;
  Goalkeeper keeper_;
  std::uint32_t base_ = 0;
  std::uint32_t num_states_ = 0;
  int record_every_ = 1;
  int keeper_robot_ = 1;
  ShootEpisode episode_;
  std::vector<sim::Pose> agent_path_, keeper_path_;
  std::vector<sim::Vec2> ball_path_;
  std::vector<std::int64_t> path_ticks_;
  std::uint64_t total_physics_steps_ = 0;
};

}  // namespace pitch::agents
