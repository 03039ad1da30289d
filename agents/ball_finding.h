// pitch::agents ball finding (paper section 4.1): one robot (home robot 0) learns to reach the
// ball's area on the area grid. A thin adapter over sim::Match: each decision is a physics
// macro-action (macro_action.h); the next state is read back from the physics.
//
// State = agent_area * num_areas + ball_area (area_grid.h). Reward: step_reward for every
// decision, found_reward instead for the decision that reaches the ball's area. The episode ends
// as terminal/success when agent and ball share an area (checked after every physics step, so a
// robot that pushes the ball along still finds it), and as truncated after max_decisions
// decisions or on a simulator fault.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "agents/area_grid.h"
#include "agents/ball_finding_def.h"
#include "agents/drive_controller.h"
#include "agents/macro_action.h"
#include "agents/wheel_control.h"
#include "learning/environment.h"
#include "learning/rng.h"
#include "sim/match.h"
#include "sim/world_def.h"

namespace pitch::agents {

/// Counters of one episode (reset by reset()).
struct BallFindingEpisode {
  int start_agent_area = 0;
  int start_ball_area = 0;
  int optimal_steps = 0;                ///< manhattan_distance(start agent area, start ball area)
  std::uint64_t decisions = 0;          ///< decisions taken
  std::uint64_t physics_steps = 0;      ///< physics steps of all its epochs
  std::uint64_t moves = 0;              ///< movement epochs (not stay, not into a wall)
  std::uint64_t moves_reached = 0;      ///< movement epochs that reached their target
  std::uint64_t ball_area_changes = 0;  ///< decisions after which the ball was in another area
  int faults = 0;                       ///< 1 if a simulator fault ended it
  sim::Fault fault = sim::Fault::kNone;
  bool done = false;
  bool success = false;
  bool truncated = false;
};

/// The ball-finding environment over its own sim::Match; also driven by wheel speeds
/// (WheelControl: the continuous mode, with the same rewards, shaping and ends as step()).
class BallFindingEnv : public learning::Environment, public WheelControl {
 public:
  /// Builds the match for `world` (copied; a home robot is added if the home team has none, and
  /// kick-off resets after goals are switched off so a ball pushed into a goal stays there) and
  /// the grid of def.grid over its field. record_every: keep the agent pose and ball position
  /// every that many physics steps (and at each decision's end); 0 keeps only decision ends.
  /// Throws std::invalid_argument for a bad grid, max_decisions < 1, a tolerance outside (0, 0.5],
  /// a non-positive timeout or stay, or a fixed start / ball position outside the field.
  BallFindingEnv(const sim::WorldDef& world, const BallFindingDef& def, int record_every = 1);

  /// num_areas^2.
  std::uint32_t num_states() const override { return num_states_; }
  /// 5: stay, up, down, left, right.
  std::uint32_t num_actions() const override { return kNumGridActions; }
  /// Rebuilds the match and places robot and ball (fixed, or drawn from rng when random).
  std::uint32_t reset(learning::Rng& rng) override;
  /// Runs one macro-action through the physics (rng is not used: physics is deterministic).
  learning::Step step(std::uint32_t action, learning::Rng& rng) override;
  /// One decision of wheel speeds for physics_steps steps (WheelControl); ends early when the
  /// robot reaches the ball's area or on a fault. The state index, the reward (step_reward, or
  /// found_reward, plus the shaping term on the areas before and after) and the ends are
  /// step()'s; the decision is no move (epoch_success_share counts macro moves only) and adds
  /// nothing to action_path().
  learning::Step step_wheels(sim::WheelCommand wheels, int physics_steps) override;
  /// Robot 0 (the learner).
  std::span<const int> observed_robots() const override { return kObserved; }
  /// The match.
  const sim::Match& controlled_match() const override { return match_; }
  /// stay_steps(epoch, dt): the stay epoch's physics steps.
  int default_physics_steps() const override;
  /// optimal_steps, physics_steps, physics_time, epoch_success_share, ball_area_changes, faults.
  void episode_metrics(learning::Metrics& out) const override;
  /// The names episode_metrics() appends.
  std::vector<std::string> metric_names() const override;

  /// The area grid.
  const AreaGrid& grid() const { return grid_; }
  /// The experiment definition.
  const BallFindingDef& def() const { return def_; }
  /// The match (for snapshots and the world definition it runs).
  const sim::Match& match() const { return match_; }
  /// The current state index.
  std::uint32_t state() const;
  /// This episode's counters.
  const BallFindingEpisode& episode() const { return episode_; }

  /// The agent's pose at reset, then every record_every physics steps and at each decision end.
  const std::vector<sim::Pose>& agent_path() const { return agent_path_; }
  /// The ball's position at the same instants as agent_path().
  const std::vector<sim::Vec2>& ball_path() const { return ball_path_; }
  /// The physics tick of each agent_path() / ball_path() entry.
  const std::vector<std::int64_t>& path_ticks() const { return path_ticks_; }
  /// The agent's area at reset and after every decision (decisions + 1 entries).
  const std::vector<int>& area_path() const { return area_path_; }
  /// The ball's area at reset and after every decision.
  const std::vector<int>& ball_area_path() const { return ball_area_path_; }
  /// The action of every macro-action decision.
  const std::vector<GridAction>& action_path() const { return action_path_; }

  /// Decisions since construction (all episodes).
  std::uint64_t total_decisions() const { return total_decisions_; }
  /// Physics steps since construction (all episodes, resets excluded).
  std::uint64_t total_physics_steps() const { return total_physics_steps_; }
  /// Episodes ended by a simulator fault since construction.
  std::uint64_t total_faults() const { return total_faults_; }

 private:
  static constexpr int kObserved[] = {0};

  void place(learning::Rng& rng);
  void record(const sim::MatchState& state);
  void check_running(const char* what) const;
  /// Records every record_every-th step of a decision; true when agent and ball share an area.
  bool after_physics_step(const sim::MatchState& s, int steps_in_epoch);
  /// The bookkeeping, reward and ends of a decision that ran (step and step_wheels).
  learning::Step finish_decision(const EpochOutcome& out);

  BallFindingDef def_;
  sim::Match match_;
  AreaGrid grid_;
  std::uint32_t num_states_ = 0;
  int record_every_ = 1;
  DriveParams drive_;
  BallFindingEpisode episode_;
  int agent_area_ = 0;
  int ball_area_ = 0;
  std::vector<sim::Pose> agent_path_;
  std::vector<sim::Vec2> ball_path_;
  std::vector<std::int64_t> path_ticks_;
  std::vector<int> area_path_;
  std::vector<int> ball_area_path_;
  std::vector<GridAction> action_path_;
  std::vector<sim::WheelCommand> commands_;  ///< step_wheels' commands, one per robot
  std::uint64_t total_decisions_ = 0;
  std::uint64_t total_physics_steps_ = 0;
  std::uint64_t total_faults_ = 0;
};

}  // namespace pitch::agents
