// pitch::learning: the one episodic training loop, for single-agent and multi-agent
// environments alike.
//
// Actors: every learning agent is an actor with its own table, visit counts, Rng and Learner
// (the update rule, chosen once at construction). A single-agent Environment gives one actor per
// environment copy: OptimizedSarsa trains K = config.entities copies, every other algorithm one;
// actor i's Rng, seeded derive_seed(seed, i), drives both its copy and its policy. A
// MultiAgentEnvironment (team play) is one copy with num_agents() actors: actor k's Rng is seeded
// derive_seed(seed, k) and drives its policy; the environment draws from its own Rng seeded
// derive_seed(seed, kEnvironmentStream). Team 0's actors use config.algo, team 1's
// config.opponent_algo (default: algo).
//
// Behaviour policy: every actor acts epsilon-greedily (Schedule per episode) on its own Q
// table. TD(0) learns V of that behaviour policy: it keeps a Q table learned alongside by plain
// SARSA (same alpha, gamma) to act on. OptimizedSarsa applies every transition of an actor to its
// own table as plain SARSA and to the tables of the other actors of its team with step
// beta * (the peer's own step size; under 1/n its own count) (the K copies of a single-agent
// world are one team). With beta = 1 the team's tables would stay identical, so the team acts on
// and updates one shared table instead (shares_one_table).
//
// Order: the copies step in lockstep (copy 0, 1, ..., then again); within a copy, after the
// environment step, off-policy learners (Q-learning) update, then every actor draws its next
// action, then on-policy learners update. OptimizedSarsa with entities = 1 is exactly Sarsa.
//
// Linear actor: a FeatureEnvironment (real state variables, decisions of any duration) is one
// copy with one actor learning SarsaLambda (LinearSarsaLambda over a TileCoder, its weights
// and traces Eigen vectors; alpha per episode from the schedule, epsilon-greedy on its values,
// Rng derive_seed(seed, kFirstActorStream) for both). It has no Q table (num_tables() 0); a
// truncated decision (time limit, fault) is not learned from, and traces are cut at every end.
//
// Unit-tile actor: the single-agent constructor with algo SarsaLambda runs the linear actor over
// the tabular environment itself (TabularFeatures, unit_tile_coding: one weight per (s, a), so
// it is tabular SARSA(lambda) with replacing traces, and SARSA for lambda = 0). Its Rng, draws
// and order are those of a SARSA actor, a cut decision included (the next action is drawn and
// bootstrapped from, as the tabular actors do). Its weights are kept at float precision
// (LinearSarsaParams::float_weights: computed in double, stored rounded, as a QTable's values),
// so lambda = 0 is the SARSA actor bit for bit; after every episode they are copied (exactly)
// into one dense Q table (q(0), num_tables() 1), which greedy evaluations and table files read:
// the values the learner acted on. environment(0) is the tabular environment.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "learning/algorithm.h"
#include "learning/environment.h"
#include "learning/feature_environment.h"
#include "learning/learner.h"
#include "learning/learner_defaults.h"
#include "learning/linear_sarsa.h"
#include "learning/multi_agent_environment.h"
#include "learning/rng.h"
#include "learning/rollout.h"
#include "learning/schedule.h"
#include "learning/seed_streams.h"
#include "learning/table_errors.h"
#include "learning/table_file.h"
#include "learning/v_table.h"
#include "learning/visit_counts.h"

namespace pitch::learning {

/// Everything a learner needs besides its environment; validate() checks it.
struct LearnerConfig {
  Algorithm algo = LearnerDefaults::kAlgo;
  /// Team 1's algorithm in a multi-agent environment (unset: algo).
  std::optional<Algorithm> opponent_algo;
  Schedule alpha = Schedule::alpha(LearnerDefaults::kAlpha);
  double gamma = LearnerDefaults::kGamma;  ///< in [0, 1]
  Schedule epsilon = Schedule::epsilon(LearnerDefaults::kEpsilon);
  int entities = LearnerDefaults::kEntities;  ///< K, OptimizedSarsa only; >= 1
  double beta = LearnerDefaults::kBeta;       ///< sharing weight, >= 0
  double lambda = LearnerDefaults::kLambda;   ///< trace decay of sarsa-lambda, in [0, 1]
  TableKind table = LearnerDefaults::kTable;
  float initial_q = static_cast<float>(LearnerDefaults::kInitialQ);  ///< initial Q (and V) values
  std::uint64_t max_table_bytes = LearnerDefaults::kMaxTableBytes;   ///< per table
  std::uint64_t max_steps_per_episode = 0;  ///< 0 = the environment decides

  friend bool operator==(const LearnerConfig&, const LearnerConfig&) = default;
};

/// Throws std::invalid_argument naming the parameter and value (gamma outside [0,1], beta < 0
/// or not finite, entities < 1, initial_q not finite, max_table_bytes 0).
void validate(const LearnerConfig& config);

/// The TableInfo to store with tables learned under `config` in a world of hash `world_hash`.
TableInfo make_table_info(const LearnerConfig& config, std::uint64_t world_hash);

/// Number of environment copies the trainer runs for a single-agent environment under `config`
/// (entities for OptimizedSarsa, else 1).
int entity_count(const LearnerConfig& config);

/// Whether the actors of one team (of `team_size` actors, all on `algo`) act on and update one
/// shared Q table: optimized SARSA with beta = 1. Its K per-actor tables would receive the same
/// updates in the same order and stay identical, so one table (K times less memory) gives the
/// same result; under 1/n step sizes its visit counts count every actor's updates.
bool shares_one_table(const LearnerConfig& config, Algorithm algo, int team_size);

/// What one training episode did: actor 0's figures, the means over actors, the env's metrics.
struct EpisodeRecord {
  std::uint64_t episode = 0;  ///< 0-based index of the episode
  std::uint64_t steps = 0;    ///< decisions of actor 0
  double ret = 0.0;           ///< undiscounted return of actor 0
  bool success = false;       ///< actor 0 reached its goal
  bool truncated = false;     ///< actor 0's episode was cut off
  double epsilon = 0.0;       ///< exploration used this episode
  double mean_steps = 0.0;    ///< mean over the actors (== steps when there is one)
  double mean_return = 0.0;   ///< mean over the actors
  double success_rate = 0.0;  ///< fraction of the actors that succeeded
  /// Environment steps charged to actor 0, whose table the greedy evaluation reads: the steps
  /// whose experience reaches that table. Copy 0's always; every other copy's when its actor
  /// shares with actor 0 (OptimizedSarsa, beta > 0: all K copies of a single-agent world count
  /// their decisions); at beta = 0 actor 0 learns from its own copy alone, is SARSA bit for bit,
  /// and is charged as SARSA is. A multi-agent step, one decision epoch of every robot, counts
  /// once.
  std::uint64_t env_steps = 0;
  Metrics extra;       ///< environment copy 0's episode_metrics
  Metrics extra_mean;  ///< the same names, averaged over the copies
};

/// Builds one environment copy; called once per entity by the Trainer's constructor.
using EnvironmentFactory = std::function<std::unique_ptr<Environment>()>;
/// Builds the multi-agent environment; called once by the Trainer's constructor.
using MultiAgentFactory = std::function<std::unique_ptr<MultiAgentEnvironment>()>;
/// Builds the feature environment of a linear actor; called once by the Trainer's constructor.
using FeatureEnvironmentFactory = std::function<std::unique_ptr<FeatureEnvironment>()>;
/// Called after every episode.
using EpisodeCallback = std::function<void(const EpisodeRecord&)>;

/// The restorable scalar state of a Trainer (tables are reached through q()/v()/visits()).
struct TrainerState {
  std::uint64_t episode = 0;      ///< episodes done = schedule position
  std::uint64_t total_steps = 0;  ///< decisions done by all entities
  std::vector<Rng::State> rngs;   ///< one per actor, then one per multi-agent environment
};

/// Owns the environments, and every actor's table, visit counts, Rng and Learner; runs episodes
/// one at a time.
/// Saving state() + every q(i) / v(i) / visits at an episode boundary and restoring them into a
/// Trainer built with the same config and factory continues bit-identically.
class Trainer {
 public:
  /// Validates `config`, builds entity_count(config) environments with `factory` (all must
  /// agree on num_states/num_actions) and their tables; throws TableTooLarge when a table does
  /// not fit max_table_bytes. With config.algo SarsaLambda: one unit-tile actor over one
  /// environment (see above; alpha not 1/n; TableTooLarge when unit_tile_bytes exceeds
  /// max_table_bytes).
  Trainer(const LearnerConfig& config, const EnvironmentFactory& factory, std::uint64_t seed);
  /// Validates `config` and builds one multi-agent environment with one actor per agent
  /// (config.entities does not apply); throws TableTooLarge as above.
  Trainer(const LearnerConfig& config, const MultiAgentFactory& factory, std::uint64_t seed);
  /// Validates `config` (algo must be SarsaLambda; alpha not 1/n) and `coding` (its variables
  /// and actions those of the environment) and builds one linear actor over the environment.
  Trainer(const LearnerConfig& config, const FeatureEnvironmentFactory& factory,
          const TileCodingSpec& coding, std::uint64_t seed);
  /// Validates `config` (algo SarsaLambda; alpha not 1/n; opponent_algo unset or SarsaLambda)
  /// and `coding` (its variables and actions those of the environment) and builds one
  /// multi-agent environment with linear team actors: with `shared` one LinearSarsaLambda per
  /// team (each actor keeps its own traces), else one per actor; each actor's Rng as for the
  /// tabular team actors (trainer_team_linear.cpp).
  Trainer(const LearnerConfig& config, const MultiAgentFactory& factory,
          const TileCodingSpec& coding, bool shared, std::uint64_t seed);
  ~Trainer();
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  /// Runs one episode for every entity and returns its record.
  EpisodeRecord run_episode();
  /// Runs `episodes` more episodes, calling `on_episode` (if set) after each.
  void train(std::uint64_t episodes, const EpisodeCallback& on_episode = {});

  /// The config.
  const LearnerConfig& config() const { return config_; }
  /// The seed entity streams derive from.
  std::uint64_t seed() const { return seed_; }
  /// Number of actors (K for a single-agent environment, its agents for a multi-agent one).
  int num_entities() const {
    if (linear_) return 1;
    return static_cast<int>(team_linear_.empty() ? table_of_.size() : linear_of_.size());
  }
  /// Whether the environment is a multi-agent one.
  bool multi_agent() const { return multi_ != nullptr; }
  /// States of the environment.
  std::uint32_t num_states() const { return states_; }
  /// Actions of the environment.
  std::uint32_t num_actions() const { return actions_; }
  /// Episodes done (the next episode's 0-based index).
  std::uint64_t episode() const { return episode_; }
  /// Decisions made by all actors so far.
  std::uint64_t total_steps() const { return total_steps_; }
  /// Epsilon of the next episode.
  double epsilon() const { return config_.epsilon.at(episode_); }

  /// Entity i's Q table (the acting table; for Td0 the SARSA table learned alongside V). Actors
  /// that share one table (shares_one_table) return the same table.
  AnyQTable& q(int entity) { return q_[table_of(entity)]; }
  /// Entity i's Q table.
  const AnyQTable& q(int entity) const { return q_[table_of(entity)]; }
  /// Number of distinct Q tables (num_entities(), less the sharing of shares_one_table).
  int num_tables() const { return static_cast<int>(q_.size()); }
  /// Q table t (0 <= t < num_tables()).
  AnyQTable& table(int t) { return q_[static_cast<std::size_t>(t)]; }
  /// Q table t.
  const AnyQTable& table(int t) const { return q_[static_cast<std::size_t>(t)]; }
  /// Q table t's visit counts.
  VisitCounts& table_visits(int t) { return q_visits_[static_cast<std::size_t>(t)]; }
  /// Decisions made in each state by the actors on table t (key s; counted always, whatever
  /// the step-size schedule; dense or hashed like the table). A run writes them beside its
  /// tables, so table comparisons can weight states by how often they were acted in.
  VisitCounts& state_visits(int t) { return state_visits_[static_cast<std::size_t>(t)]; }
  /// Table t's state visits.
  const VisitCounts& state_visits(int t) const {
    return state_visits_[static_cast<std::size_t>(t)];
  }
  /// How many actors act on and update table t (1, or the team's size when it shares one).
  int table_actors(int t) const;
  /// The first actor on table t (its files are named after it).
  int table_owner(int t) const;
  /// The table actor i acts on and updates.
  int table_of(int entity) const { return table_of_[static_cast<std::size_t>(entity)]; }
  /// Entity i's V table; only for Td0 (std::logic_error otherwise).
  VTable& v(int entity);
  /// Entity i's V table; only for Td0.
  const VTable& v(int entity) const;
  /// Whether there are V tables (Td0).
  bool has_v() const { return !v_.empty(); }
  /// Entity i's Q visit counts (key s * actions + a; empty unless alpha is 1/n).
  VisitCounts& q_visits(int entity) { return q_visits_[table_of(entity)]; }
  /// Entity i's V visit counts (key s; empty unless Td0 with alpha 1/n).
  VisitCounts& v_visits(int entity) { return v_visits_[entity]; }
  /// Entity i's Rng (drives its environment and its policy).
  Rng& rng(int entity) { return rngs_[entity]; }
  /// Copy i's single-agent environment (std::logic_error for a multi-agent trainer).
  Environment& environment(int entity);
  /// The multi-agent environment (std::logic_error for a single-agent trainer).
  MultiAgentEnvironment& multi_environment();
  /// Whether the one actor is the linear learner over a feature environment.
  bool linear() const { return linear_ != nullptr; }
  /// Whether the linear actor learns a tabular environment through unit tiles (its float-valued
  /// weights are q(0) after every episode).
  bool unit_tiles() const { return linear_ != nullptr && !q_.empty(); }
  /// The linear learner (std::logic_error unless linear()).
  LinearSarsaLambda& linear_learner();
  /// The linear learner.
  const LinearSarsaLambda& linear_learner() const;
  /// The feature environment (std::logic_error unless linear(); TabularFeatures for
  /// unit_tiles()).
  FeatureEnvironment& feature_environment();
  /// Whether the actors are linear team actors over a multi-agent environment.
  bool team_linear() const { return !team_linear_.empty(); }
  /// Number of linear team learners (one per team when shared, else one per actor).
  int num_team_learners() const { return static_cast<int>(team_linear_.size()); }
  /// Linear team learner i (std::out_of_range past num_team_learners()).
  const LinearSarsaLambda& team_learner(int i) const { return *team_linear_.at(i); }
  /// Linear team learner i, writable (a loaded policy).
  LinearSarsaLambda& team_learner(int i) { return *team_linear_.at(i); }
  /// The linear team learner actor `entity` acts on and updates.
  int team_learner_of(int entity) const { return linear_of_.at(entity); }
  /// Actor i's algorithm.
  Algorithm algorithm(int entity) const;

  /// The scalar state (episode counter, step counter, Rng states).
  TrainerState state() const;
  /// Number of Rng streams in state(): one per actor plus one per multi-agent environment.
  std::size_t num_streams() const { return rngs_.size() + env_rngs_.size(); }
  /// Restores a state() (rngs.size() must equal num_streams(), else std::invalid_argument).
  void set_state(const TrainerState& state);

 private:
  struct Copy {
    MultiAgentEnvironment* env = nullptr;
    int first = 0;   ///< its first actor
    int agents = 1;  ///< its actors
    Rng* rng = nullptr;
  };
  void build_actors(const std::vector<int>& teams);
  template <class Q>
  void build_learners(const std::vector<int>& teams);
  template <class Q>
  struct EpisodeRun;  ///< one episode of the tabular actors, in phases (trainer.cpp)
  template <class Q>
  EpisodeRecord run_episode_with();
  /// Whether copy `copy`'s environment steps are charged to actor 0 (EpisodeRecord::env_steps).
  bool charged_copy(std::size_t copy) const;
  EpisodeRecord run_linear_episode();
  EpisodeRecord run_team_linear_episode();
  double team_linear_update(std::size_t agent, const double* s, std::uint32_t a, const Step& st,
                            const double* s2, std::uint32_t a2);
  void build_linear_learner(const TileCodingSpec& coding, bool float_weights);
  void build_unit_tile_actor(const EnvironmentFactory& factory);
  void copy_weights_to_table();

  LearnerConfig config_;
  std::uint64_t seed_;
  std::uint32_t states_ = 0;
  std::uint32_t actions_ = 0;
  std::vector<std::unique_ptr<Environment>> envs_;                ///< single-agent copies
  std::vector<std::unique_ptr<MultiAgentEnvironment>> adapters_;  ///< one per single copy
  std::unique_ptr<MultiAgentEnvironment> multi_;
  std::vector<Copy> copies_;
  std::vector<Algorithm> algos_;
  std::vector<std::unique_ptr<Learner<QTable>>> dense_learners_;
  std::vector<std::unique_ptr<Learner<SparseQTable>>> sparse_learners_;
  std::vector<Rng> env_rngs_;
  std::vector<AnyQTable> q_;
  std::vector<VTable> v_;
  std::vector<VisitCounts> q_visits_;      ///< one per table
  std::vector<VisitCounts> state_visits_;  ///< one per table: decisions per state
  std::vector<int> table_of_;              ///< actor -> its table
  std::vector<VisitCounts> v_visits_;
  std::vector<Rng> rngs_;
  std::unique_ptr<FeatureEnvironment> feature_env_;
  std::unique_ptr<LinearSarsaLambda> linear_;
  std::vector<std::uint32_t> touched_;  ///< unit tiles: the states decided in this episode
  std::vector<std::unique_ptr<LinearSarsaLambda>> team_linear_;  ///< linear team learners
  std::vector<int> linear_of_;             ///< linear team actor -> its learner
  std::vector<LinearTraces> team_traces_;  ///< shared learners: each actor's own traces
  std::uint64_t episode_ = 0;
  std::uint64_t total_steps_ = 0;
};

}  // namespace pitch::learning
