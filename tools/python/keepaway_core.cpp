// pitch Python module: the keepaway core (keepaway_core.h).
#include "tools/python/keepaway_core.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "sim/field.h"
#include "tools/python/env_table.h"

namespace pitch::python {
KeepawayObservation keepaway_observation(const std::optional<std::string>& name) {
  const std::string n = name.value_or("normalised");
  if (n == "normalised") return KeepawayObservation::kNormalised;
  if (n == "raw") return KeepawayObservation::kRaw;
  throw std::invalid_argument("observation '" + n + "': expected 'normalised' or 'raw'");
}

KeepawayCore::KeepawayCore(const worlds::World& world, std::uint64_t seed,
                           KeepawayObservation observation)
    : world_(world),
      env_(make_keepaway_env(world_)),
      observation_(observation),
      state_(static_cast<std::size_t>(env_->num_variables())),
      default_seed_(seed) {
  // Every body stays inside the arena's walls, so no distance exceeds its diagonal.
  const sim::FieldDef& f = world_.sim.field;
  const double arena = std::hypot(f.length + 2 * f.goal.depth + 2 * sim::kRobotEscapeMargin,
                                  f.width + 2 * sim::kRobotEscapeMargin);
  // The study's variables end with the angles; per-keeper learners add the deciding keeper's
  // index (0 .. keepers - 1) after them.
  const int angles = world_.keepaway.keepers - 1;
  const bool index = world_.keepaway.per_keeper;
  const auto vars = static_cast<std::ptrdiff_t>(state_.size()) - (index ? 1 : 0);
  high_.assign(state_.size(), static_cast<float>(arena));
  std::fill(high_.begin() + (vars - angles), high_.begin() + vars,
            static_cast<float>(std::numbers::pi));
  if (index) high_.back() = static_cast<float>(std::max(1, world_.keepaway.keepers - 1));
}

void KeepawayCore::reset(std::optional<std::uint64_t> seed, float* out) {
  if (seed || !seeded_) {
    rng_.seed(seed.value_or(default_seed_));
    seeded_ = true;
  }
  env_->reset(rng_, state_);
  needs_reset_ = false;
  observe(out);
}

learning::FeatureStep KeepawayCore::step(std::int64_t action, float* out) {
  if (needs_reset_) throw std::logic_error("step() before reset() or after the episode ended");
  if (action < 0 || action >= static_cast<std::int64_t>(env_->num_actions()))
    throw std::invalid_argument("action " + std::to_string(action) + " outside Discrete(" +
                                std::to_string(env_->num_actions()) + ")");
  learning::FeatureStep s = env_->step(static_cast<std::uint32_t>(action), rng_, state_);
  if (s.terminal) s.truncated = false;
  if (s.terminal || s.truncated) needs_reset_ = true;
  // KeepawayEnv computes a state only when a keeper has the ball: an ended episode's final
  // observation is the state of its last decision.
  observe(out);
  return s;
}

std::uint32_t KeepawayCore::benchmark_action(const std::string& policy) {
  if (needs_reset_) throw std::logic_error("benchmark_action() when no episode runs");
  using P = agents::KeepawayPolicy;
  P p;
  if (policy == "random")
    p = P::kRandom;
  else if (policy == "hold")
    p = P::kHold;
  else if (policy == "hand_coded")
    p = P::kHandCoded;
  else
    throw std::invalid_argument("policy '" + policy +
                                "': expected 'random', 'hold' or 'hand_coded'");
  return env_->benchmark_action(p, rng_);
}

void KeepawayCore::observation_bounds(float* low, float* high) const {
  for (std::size_t i = 0; i < high_.size(); ++i) {
    low[i] = 0.0f;
    high[i] = observation_ == KeepawayObservation::kRaw ? high_[i] : 1.0f;
  }
}

std::vector<std::string> KeepawayCore::variable_names() const {
  const int n = world_.keepaway.keepers, m = world_.keepaway.takers;
  std::vector<std::string> names;
  const auto k = [](int i) { return "K" + std::to_string(i); };
  const auto t = [](int j) { return "T" + std::to_string(j); };
  for (int i = 1; i <= n; ++i) names.push_back("dist_" + k(i) + "_C");
  for (int j = 1; j <= m; ++j) names.push_back("dist_" + t(j) + "_C");
  for (int i = 2; i <= n; ++i) names.push_back("dist_K1_" + k(i));
  for (int j = 1; j <= m; ++j) names.push_back("dist_K1_" + t(j));
  for (int i = 2; i <= n; ++i) names.push_back("min_dist_" + k(i) + "_T");
  for (int i = 2; i <= n; ++i) names.push_back("min_ang_" + k(i) + "_K1_T");
  if (world_.keepaway.per_keeper) names.push_back("keeper");  // the deciding keeper's index
  return names;
}

learning::Metrics KeepawayCore::episode_metrics() const {
  learning::Metrics m;
  env_->episode_metrics(m);
  return m;
}

void KeepawayCore::observe(float* out) const {
  const int angles = world_.keepaway.keepers - 1;
  const double diagonal = world_.keepaway.region * std::numbers::sqrt2;
  const std::size_t first_angle = state_.size() - static_cast<std::size_t>(angles);
  for (std::size_t i = 0; i < state_.size(); ++i) {
    const double v = std::clamp(state_[i], 0.0, static_cast<double>(high_[i]));
    if (observation_ == KeepawayObservation::kRaw)
      out[i] = static_cast<float>(v);
    else
      out[i] =
          static_cast<float>(std::min(1.0, i >= first_angle ? v / std::numbers::pi : v / diagonal));
  }
}

}  // namespace pitch::python
