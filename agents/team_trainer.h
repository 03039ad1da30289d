// pitch::agents team training: SARSA or optimized SARSA for every learner of a
// ConfrontationEnv. Each learner robot r has its own dense Q table and Rng seeded
// derive_seed(seed, r); it acts epsilon-greedily on its table. With optimized SARSA every
// transition a learner makes is also applied to its teammates' tables with step alpha * beta
// (learning::optimized_sarsa_update); head to head, each team can use its own algorithm.
#pragma once

#include <cstdint>
#include <vector>

#include "agents/confrontation.h"
#include "learning/q_table.h"
#include "learning/rng.h"
#include "learning/schedule.h"

namespace pitch::agents {

/// Hyperparameters of a team trainer.
struct TeamLearnerConfig {
  std::array<bool, 2> share{false, false};  ///< optimized SARSA for home / away learners
  double alpha = 0.2;
  double gamma = 0.95;
  learning::EpsilonSchedule epsilon = learning::EpsilonSchedule::constant(0.1);
  double beta = 1.0;
  float initial_q = 0.0f;
};

/// Figures of one training episode.
struct TeamEpisodeRecord {
  std::uint64_t episode = 0;  ///< 0-based
  double possession_ratio_home = 0, possession_ratio_away = 0;
  double steal_ratio_home = 0, steal_ratio_away = 0;
  int goals_home = 0, goals_away = 0, role_switches_home = 0;
  double return_home = 0;
  std::uint64_t physics_steps = 0;
};

/// Owns the environment, one table and Rng per learner, and the episode counter.
class TeamTrainer {
 public:
  /// A trainer over `env` (kept by reference) seeded with `seed`.
  TeamTrainer(ConfrontationEnv& env, TeamLearnerConfig config, std::uint64_t seed);
  /// Runs one training episode.
  TeamEpisodeRecord run_episode();
  /// Starts an episode: resets the environment, observes and chooses the first actions.
  void begin_episode();
  /// Runs one decision epoch for every learner (physics, observations, SARSA updates, sharing),
  /// starting an episode first if none is running; returns true when the episode ended.
  bool step_epoch();
  /// Runs one episode with greedy actions and no updates (evaluation), from `rng`.
  TeamEpisodeRecord evaluate_episode(learning::Rng& rng);
  /// Learner k's table (learners() order of the environment).
  learning::QTable& q(std::size_t k) { return q_[k]; }
  /// Learner k's Rng.
  learning::Rng& rng(std::size_t k) { return rngs_[k]; }
  /// Episodes done.
  std::uint64_t episode() const { return episode_; }
  /// Restores the episode counter (with tables and Rngs, for checkpoints).
  void set_episode(std::uint64_t e) { episode_ = e; }

 private:
  TeamEpisodeRecord record() const;
  std::uint32_t act(std::size_t k, std::uint32_t s);

  ConfrontationEnv& env_;
  TeamLearnerConfig config_;
  std::vector<learning::QTable> q_;
  std::vector<learning::Rng> rngs_;
  learning::Rng env_rng_;
  std::uint64_t episode_ = 0;
  bool in_episode_ = false;
  double epsilon_ = 0.0;
  std::vector<std::uint32_t> s_, a_, s2_, a2_;
  std::vector<double> rewards_;
  std::vector<learning::QTable*> peers_;
};

}  // namespace pitch::agents
