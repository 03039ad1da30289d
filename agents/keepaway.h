// pitch::agents keepaway on the physics (Stone, Sutton and Kuhlmann 2005): N keepers (home
// robots 0..N-1) keep the ball from N-1 takers (away robots) inside a square region.
//
// Decisions: a keeper decides when the ball is within control_gap of its body and slower than
// control_speed (and no HoldBall or PassBall is running). Actions: 0 HoldBall (brake for
// hold_time), k = 1..N-1 PassBall(k) to the k-th nearest teammate: the keeper walks round the
// ball and strikes it toward the teammate, its kicker giving the ball pass_speed (BallAction).
// Between decisions every other keeper follows the study's fixed policy: the receiver of a
// pass in flight (else the keeper nearest the ball) goes to the ball, the others get open (the
// best of a 5 x 5 grid of points in the region by passing-lane safety and distance from the
// takers). Takers: the two nearest the ball go to it, the rest mark the most open keepers.
// An episode ends when a taker touches the ball (gap under taker_gap: terminal), the ball's
// centre leaves the region (terminal), a physics fault, or max_time (both truncated).
// Reward of a decision: the seconds until the next decision (or the end), so the undiscounted
// return is the episode's duration.
//
// State (the study's 13 variables for 3 v 2; N + M + (N-1) + M + 2(N-1) in general), SI
// units, K1 the keeper with the ball, K2.. its teammates by distance to K1, T1.. the takers by
// distance to K1, C the region's centre: dist(Ki, C) for every keeper, dist(Tj, C) for every
// taker, dist(K1, Ki) for i >= 2, dist(K1, Tj) for every taker, min_j dist(Ki, Tj) for i >= 2,
// min_j ang(Ki, K1, Tj) for i >= 2 (radians at K1 between the lane to Ki and the taker).
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "agents/keepaway_def.h"
#include "agents/shoot_actions.h"
#include "agents/with_ball.h"
#include "learning/feature_environment.h"
#include "learning/linear_sarsa.h"
#include "learning/rng.h"
#include "learning/tile_coding.h"
#include "sim/match.h"

namespace pitch::agents {

/// Throws std::invalid_argument naming the bad field (keepers < 2, takers != keepers - 1 or
/// more than sim::kMaxRobotsPerTeam, a speed, time, gap or size not positive, ...).
void validate(const KeepawayDef& def);

/// Number of state variables for `keepers` v `takers`: 13 for 3 v 2, 19 for 4 v 3.
int keepaway_state_size(int keepers, int takers);

/// The state variables of the positions given (keepers[holder] has the ball) into `out`
/// (keepaway_state_size values); `teammates`, if given, receives the keeper indices of
/// K2, K3, ... (PassBall(k) passes to teammates[k - 1]).
void keepaway_state(sim::Vec2 centre, std::span<const sim::Vec2> keepers,
                    std::span<const sim::Vec2> takers, int holder, std::span<double> out,
                    std::vector<int>* teammates = nullptr);

/// How an episode ended.
enum class KeepawayEnd : std::uint8_t { kNone = 0, kTaker, kOut, kTimeout, kFault };

/// One pass of an episode (for renders).
struct KeepawayPass {
  std::int64_t tick = 0;     ///< tick of the decision
  int from = 0, to = 0;      ///< keeper indices
  sim::Vec2 from_at, to_at;  ///< their positions at the decision
};

/// What one episode did.
struct KeepawayEpisode {
  double duration = 0.0;  ///< seconds of play from kick-off to the end
  int decisions = 0, holds = 0, passes = 0;
  KeepawayEnd end = KeepawayEnd::kNone;
  int ending_taker = -1;  ///< the taker (0-based among the takers) that got the ball
  std::uint64_t physics_steps = 0;
  bool done = false;
};

/// A fixed keeper policy of the study's benchmarks.
enum class KeepawayPolicy { kLearned, kRandom, kHold, kHandCoded };

/// The keepaway environment over its own sim::Match.
class KeepawayEnv : public learning::FeatureEnvironment {
 public:
  /// Builds the match for `world` (copied), whose home robots are the keepers and away robots
  /// the takers (def.keepers and def.takers of them); keepers' kickers on with impulse ball
  /// mass x pass_speed, takers' off; goals do not reset. record_every: keep poses every that
  /// many physics steps (0: none). Throws std::invalid_argument for a bad def, other team
  /// sizes or a region outside the field.
  KeepawayEnv(const sim::WorldDef& world, const KeepawayDef& def, int record_every = 0);

  /// The state variables, then (per_keeper) the index of the keeper deciding.
  int num_variables() const override { return state_size_ + (def_.per_keeper ? 1 : 0); }
  std::uint32_t num_actions() const override { return static_cast<std::uint32_t>(def_.keepers); }
  /// Every robot at its kick-off pose (RobotDef::start) moved by U[-start_jitter,
  /// start_jitter) per axis (start kRandom: the keepers uniformly in the disc of radius
  /// region / 4 about their kick-off points instead, 0.2 m inside the region's edge, at least
  /// 0.35 m apart and 0.6 m from the takers' kick-off corner, facing the centre); the ball at the
  /// front of keeper 0: the first decision is at the first tick. The episode's noise stream
  /// (actuator and kick noise) is seeded from one draw of `rng`, so an episode is a function of its
  /// kick-off draws whatever the policy.
  void reset(learning::Rng& rng, std::span<double> state) override;
  /// One decision of the keeper with the ball, then the physics until the next decision or
  /// the end.
  learning::FeatureStep step(std::uint32_t action, learning::Rng& rng,
                             std::span<double> next) override;
  /// episode_duration, passes, holds, end_taker, end_out, end_timeout, physics_steps.
  void episode_metrics(learning::Metrics& out) const override;
  std::vector<std::string> metric_names() const override;

  /// The action of a benchmark policy in the current state (`rng` for the random one).
  std::uint32_t benchmark_action(KeepawayPolicy policy, learning::Rng& rng) const;

  /// The keeper deciding now.
  int holder() const { return holder_; }
  /// Hash of this episode's kick-off: every pose, the ball and the noise stream's seed.
  std::uint64_t kickoff_hash() const { return kickoff_hash_; }
  /// The episode's noise stream (seeded at reset).
  const learning::Rng& noise() const { return noise_; }
  /// The keeper index of PassBall(k)'s receiver in the current state (k >= 1).
  int teammate(int k) const { return teammates_[static_cast<std::size_t>(k - 1)]; }
  /// The current state variables.
  const std::vector<double>& state() const { return state_; }
  /// The match.
  const sim::Match& match() const { return match_; }
  /// The definition.
  const KeepawayDef& def() const { return def_; }
  /// This episode.
  const KeepawayEpisode& episode() const { return episode_; }
  /// Physics steps since construction.
  std::uint64_t total_physics_steps() const { return total_physics_steps_; }
  /// Recorded instants: ticks, ball positions, robot poses (robot-major per instant).
  const std::vector<std::int64_t>& path_ticks() const { return path_ticks_; }
  const std::vector<sim::Vec2>& ball_path() const { return ball_path_; }
  const std::vector<sim::Pose>& robot_path() const { return robot_path_; }
  /// This episode's passes.
  const std::vector<KeepawayPass>& passes() const { return passes_; }

 private:
  enum class Doing { kNothing, kHold, kPass };
  void step_physics();
  void compute_state();
  bool in_control(int robot) const;
  bool has_ball(int k) const;
  void count_loose_ticks();
  void start_pass(int to);
  bool pass_over(const sim::MatchState& s, double clear) const;
  sim::WheelCommand face_ball(int k, bool creep) const;
  sim::WheelCommand chase_with_dribbler(int k) const;
  double ball_gap(int robot) const;
  void plan_get_open();
  sim::WheelCommand keeper_command(int k);
  sim::WheelCommand taker_command(int t);
  void record();
  void finish(KeepawayEnd end);
  void place_randomly(learning::Rng& rng);
  void output_state(std::span<double> out) const;

  KeepawayDef def_;
  sim::Match match_;
  int state_size_ = 0;
  int record_every_ = 0;
  std::vector<double> state_;
  std::vector<int> teammates_;
  int holder_ = 0;
  Doing doing_ = Doing::kNothing;
  int doer_ = -1;
  int hold_ticks_ = 0;
  std::unique_ptr<BallAction> pass_;               ///< a walk-round pass being made
  std::unique_ptr<WithBallAction> dribbler_pass_;  ///< a dribbler pass being made
  std::vector<int> loose_ticks_;  ///< dribbler: steps each keeper has had the ball loose at hand
  int receiver_ = -1;             ///< the teammate a pass in flight goes to (-1: none)
  int passer_ = -1;
  std::vector<sim::Vec2> open_targets_;
  int replan_ticks_ = 0;
  std::vector<int> chasing_takers_;
  std::vector<sim::WheelCommand> commands_;
  KeepawayEpisode episode_;
  std::uint64_t total_physics_steps_ = 0;
  std::vector<std::int64_t> path_ticks_;
  std::vector<sim::Vec2> ball_path_;
  std::vector<sim::Pose> robot_path_;
  std::vector<KeepawayPass> passes_;
  learning::Rng noise_;
  std::uint64_t kickoff_hash_ = 0;
};

/// Sizes `world`'s teams to def.keepers home and def.takers away robots (copies of the first
/// home robot) and sets their kick-off poses: keepers at N of N + 1 points spaced along a
/// square 0.2 m inside the region's edge from its bottom-left corner, the takers side by side
/// at the last point, all facing the centre (the layout of worlds/keepaway_3v2.yaml).
void keepaway_kickoff(sim::WorldDef& world, const KeepawayDef& def);

/// The tile coding of a keepaway state: every state variable tiled alone with def.tiles
/// (distances with `distance` widths, angles with `angle`), one weight table. per_keeper: each
/// variable is tiled together with the deciding keeper's index (width 1: every tile belongs to
/// one keeper), so each keeper has its own weights in the table.
learning::TileCodingSpec keepaway_tile_coding(const KeepawayDef& def);

/// Figures of a policy over evaluation kick-offs.
struct KeepawayEvaluation {
  int episodes = 0;
  /// Hash of every kick-off's first state (the same for every policy on the same seed).
  std::uint64_t kickoffs = 0;
  double mean_duration = 0.0;  ///< s
  double sd_duration = 0.0;    ///< s (sample standard deviation)
  double mean_passes = 0.0;
  double taker_rate = 0.0;  ///< share of episodes a taker ended
  double out_rate = 0.0;    ///< share the ball left the region
};

/// Plays evaluation kick-off `index` (as evaluate_keepaway draws it from `seed`) with `policy`;
/// the episode is then env.episode() (and its record, when env records).
void play_keepaway_episode(KeepawayEnv& env, KeepawayPolicy policy,
                           const learning::LinearSarsaLambda* learner, std::uint64_t seed,
                           int index);

/// Runs `policy` (kLearned: greedy on `learner`) on `episodes` kick-offs, kick-off e drawn
/// from Rng(derive_seed(seed, e)) — the same for every policy — and the random policy's and
/// greedy ties' draws from Rng(derive_seed(seed, e) ^ 1).
KeepawayEvaluation evaluate_keepaway(KeepawayEnv& env, KeepawayPolicy policy,
                                     const learning::LinearSarsaLambda* learner, int episodes,
                                     std::uint64_t seed);

}  // namespace pitch::agents
