// pitch::learning: a tabular Environment seen as a FeatureEnvironment, so that the linear
// learner (LinearSarsaLambda) trains the gridworlds and ball finding: one state variable, the
// state index, coded by one tiling of unit-width tiles over [0, num_states) (unit_tile_coding).
// One tile per (state, action) makes the weights the Q table itself: linear SARSA(lambda) over
// it is tabular SARSA(lambda) with replacing traces, and with lambda = 0 it is SARSA.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "learning/environment.h"
#include "learning/feature_environment.h"
#include "learning/tile_coding.h"

namespace pitch::learning {

/// Bytes the linear actor of a tabular world of `states` x `actions` needs: the weights and the
/// traces (doubles) and the float Q table they are copied into after every episode
/// (Trainer::q), 20 bytes per (state, action); UINT64_MAX on overflow.
std::uint64_t unit_tile_bytes(std::uint64_t states, std::uint64_t actions);

/// One group over variable 0, one tiling of width 1, counts {states}: dense, collision free,
/// tile (s, a) at index a * states + s, table_size states * actions. std::invalid_argument when
/// states * actions does not fit the 32-bit tile index (or states an int tile count).
TileCodingSpec unit_tile_coding(std::uint32_t states, std::uint32_t actions);

/// The weight index of (state, action) under unit_tile_coding(states, ...).
inline std::uint64_t unit_tile_index(std::uint32_t states, std::uint32_t s, std::uint32_t a) {
  return static_cast<std::uint64_t>(a) * states + s;
}

/// Presents `env` (not owned; it must outlive the adapter) as a FeatureEnvironment whose one
/// state variable is the state index as a double (exact: indices are below 2^32). Steps,
/// rewards, ends and metrics are the environment's; every decision lasts 1.
class TabularFeatures : public FeatureEnvironment {
 public:
  explicit TabularFeatures(Environment& env) : env_(&env) {}
  int num_variables() const override { return 1; }
  std::uint32_t num_actions() const override { return env_->num_actions(); }
  void reset(Rng& rng, std::span<double> state) override {
    state[0] = static_cast<double>(env_->reset(rng));
  }
  FeatureStep step(std::uint32_t action, Rng& rng, std::span<double> next) override;
  void episode_metrics(Metrics& out) const override { env_->episode_metrics(out); }
  std::vector<std::string> metric_names() const override { return env_->metric_names(); }
  /// The tabular environment.
  Environment& environment() const { return *env_; }

 private:
  Environment* env_;
};

}  // namespace pitch::learning
