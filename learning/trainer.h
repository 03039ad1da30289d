// pitch::learning: the generic episodic training loop over an Environment.
//
// Behaviour policy: every algorithm acts epsilon-greedily (EpsilonSchedule per episode) on its
// own Q table. TD(0) learns V of that behaviour policy: it keeps a Q table learned alongside by
// plain SARSA (same alpha, gamma) to act on, and applies td0_update to its VTable on every
// transition. With epsilon = 1 the behaviour is the uniform random policy of the book's TD(0)
// prediction examples; with a decaying epsilon V follows the improving SARSA policy.
//
// Entities: OptimizedSarsa trains K = config.entities entities, each on its own environment
// copy (from the factory) with its own Rng seeded derive_seed(seed, i) and its own table; every
// transition of entity i is applied to its table as plain SARSA and to the other K-1 tables with
// step alpha * beta. The entities step in lockstep (entity 0, 1, ..., K-1, then again), so the
// sharing happens as the experience is made. Every other algorithm trains one entity (K = 1)
// seeded derive_seed(seed, 0); OptimizedSarsa with entities = 1 is exactly Sarsa.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "learning/algorithm.h"
#include "learning/environment.h"
#include "learning/rng.h"
#include "learning/rollout.h"
#include "learning/schedule.h"
#include "learning/table_errors.h"
#include "learning/table_file.h"
#include "learning/v_table.h"
#include "learning/visit_counts.h"

namespace pitch::learning {

/// Everything a learner needs besides its environment; validate() checks it.
struct LearnerConfig {
  Algorithm algo = Algorithm::Sarsa;
  AlphaSchedule alpha = AlphaSchedule::constant(0.5);
  double gamma = 1.0;  ///< in [0, 1]
  EpsilonSchedule epsilon = EpsilonSchedule::constant(0.1);
  int entities = 4;   ///< K, OptimizedSarsa only; >= 1
  double beta = 1.0;  ///< sharing weight, >= 0
  TableKind table = TableKind::Dense;
  float initial_q = 0.0f;                                 ///< initial Q (and V) values
  std::uint64_t max_table_bytes = kDefaultMaxTableBytes;  ///< per table
  std::uint64_t max_steps_per_episode = 0;                ///< 0 = the environment decides
};

/// Throws std::invalid_argument naming the parameter and value (gamma outside [0,1], beta < 0
/// or not finite, entities < 1, initial_q not finite, max_table_bytes 0).
void validate(const LearnerConfig& config);

/// The TableInfo to store with tables learned under `config` in a world of hash `world_hash`.
TableInfo make_table_info(const LearnerConfig& config, std::uint64_t world_hash);

/// Number of entities the trainer runs for `config` (entities for OptimizedSarsa, else 1).
int entity_count(const LearnerConfig& config);

/// What one training episode did: entity 0's figures, the group means, the env's metrics.
struct EpisodeRecord {
  std::uint64_t episode = 0;  ///< 0-based index of the episode
  std::uint64_t steps = 0;    ///< decisions of entity 0
  double ret = 0.0;           ///< undiscounted return of entity 0
  bool success = false;       ///< entity 0 reached its goal
  bool truncated = false;     ///< entity 0's episode was cut off
  double epsilon = 0.0;       ///< exploration used this episode
  double mean_steps = 0.0;    ///< mean over the K entities (== steps when K = 1)
  double mean_return = 0.0;   ///< mean over the K entities
  double success_rate = 0.0;  ///< fraction of the K entities that succeeded
  Metrics extra;              ///< entity 0's Environment::episode_metrics
  Metrics extra_mean;         ///< the same names, averaged over the K entities
};

/// Builds one environment copy; called once per entity by the Trainer's constructor.
using EnvironmentFactory = std::function<std::unique_ptr<Environment>()>;
/// Called after every episode.
using EpisodeCallback = std::function<void(const EpisodeRecord&)>;

/// The restorable scalar state of a Trainer (tables are reached through q()/v()/visits()).
struct TrainerState {
  std::uint64_t episode = 0;      ///< episodes done = schedule position
  std::uint64_t total_steps = 0;  ///< decisions done by all entities
  std::vector<Rng::State> rngs;   ///< one per entity
};

/// Owns K environments, tables, visit counts and Rngs; runs episodes one at a time.
/// Saving state() + every q(i) / v(i) / visits at an episode boundary and restoring them into a
/// Trainer built with the same config and factory continues bit-identically.
class Trainer {
 public:
  /// Validates `config`, builds entity_count(config) environments with `factory` (all must
  /// agree on num_states/num_actions) and their tables; throws TableTooLarge when a table does
  /// not fit max_table_bytes.
  Trainer(const LearnerConfig& config, const EnvironmentFactory& factory, std::uint64_t seed);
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
  /// K.
  int num_entities() const { return static_cast<int>(envs_.size()); }
  /// States of the environment.
  std::uint32_t num_states() const { return states_; }
  /// Actions of the environment.
  std::uint32_t num_actions() const { return actions_; }
  /// Episodes done (the next episode's 0-based index).
  std::uint64_t episode() const { return episode_; }
  /// Decisions made by all entities so far.
  std::uint64_t total_steps() const { return total_steps_; }
  /// Epsilon of the next episode.
  double epsilon() const { return config_.epsilon.at(episode_); }

  /// Entity i's Q table (the acting table; for Td0 the SARSA table learned alongside V).
  AnyQTable& q(int entity) { return q_[entity]; }
  /// Entity i's Q table.
  const AnyQTable& q(int entity) const { return q_[entity]; }
  /// Entity i's V table; only for Td0 (std::logic_error otherwise).
  VTable& v(int entity);
  /// Entity i's V table; only for Td0.
  const VTable& v(int entity) const;
  /// Whether there are V tables (Td0).
  bool has_v() const { return !v_.empty(); }
  /// Entity i's Q visit counts (key s * actions + a; empty unless alpha is 1/n).
  VisitCounts& q_visits(int entity) { return q_visits_[entity]; }
  /// Entity i's V visit counts (key s; empty unless Td0 with alpha 1/n).
  VisitCounts& v_visits(int entity) { return v_visits_[entity]; }
  /// Entity i's Rng (drives its environment and its policy).
  Rng& rng(int entity) { return rngs_[entity]; }
  /// Entity i's environment.
  Environment& environment(int entity) { return *envs_[entity]; }

  /// The scalar state (episode counter, step counter, Rng states).
  TrainerState state() const;
  /// Restores a state() (rngs.size() must equal num_entities(), else std::invalid_argument).
  void set_state(const TrainerState& state);

 private:
  template <class Q>
  EpisodeRecord run_episode_with();

  LearnerConfig config_;
  std::uint64_t seed_;
  std::uint32_t states_ = 0;
  std::uint32_t actions_ = 0;
  std::vector<std::unique_ptr<Environment>> envs_;
  std::vector<AnyQTable> q_;
  std::vector<VTable> v_;
  std::vector<VisitCounts> q_visits_;
  std::vector<VisitCounts> v_visits_;
  std::vector<Rng> rngs_;
  std::uint64_t episode_ = 0;
  std::uint64_t total_steps_ = 0;
};

}  // namespace pitch::learning
