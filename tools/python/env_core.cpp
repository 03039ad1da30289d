// pitch Python module: the environment core (env_core.h).
#include "tools/python/env_core.h"

#include <stdexcept>

#include "tools/runs/errors.h"
#include "tools/runs/experiment.h"

namespace pitch::python {

EnvCore::EnvCore(const worlds::World& world, std::uint64_t seed)
    : world_(world), default_seed_(seed) {
  if (world.kind == worlds::ExperimentKind::kConfrontation)
    throw runs::InputError(world.path + ": experiment.kind: " + worlds::kind_name(world.kind) +
                           " has several agents: use pitch.parallel_env");
  if (world.kind == worlds::ExperimentKind::kKeepaway)
    throw runs::InputError(world.path + ": experiment.kind: " + worlds::kind_name(world.kind) +
                           " has a real-valued state (tile coding): the Python environment offers "
                           "tabular worlds only");
  if (world.kind == worlds::ExperimentKind::kNone)
    throw runs::InputError(world.path +
                           ": experiment.kind: the world has no experiment (no environment)");
  env_ = runs::make_experiment(world_)->factory()();
}

std::uint32_t EnvCore::reset(std::optional<std::uint64_t> seed) {
  if (seed || !seeded_) {
    rng_.seed(seed.value_or(default_seed_));
    seeded_ = true;
  }
  obs_ = env_->reset(rng_);
  needs_reset_ = false;
  episode_steps_ = 0;
  return obs_;
}

StepResult EnvCore::step(std::int64_t action) {
  if (needs_reset_)
    throw std::logic_error(episode_steps_ == 0 ? "step() before reset()"
                                               : "step() after the episode ended: call reset()");
  if (action < 0 || action >= static_cast<std::int64_t>(env_->num_actions()))
    throw std::invalid_argument("action " + std::to_string(action) + " outside Discrete(" +
                                std::to_string(env_->num_actions()) + ")");
  const learning::Step s = env_->step(static_cast<std::uint32_t>(action), rng_);
  ++episode_steps_;
  obs_ = s.next_state;
  needs_reset_ = s.terminal || s.truncated;
  return {s.next_state, s.reward, s.terminal, s.truncated && !s.terminal, s.success};
}

learning::Metrics EnvCore::episode_metrics() const {
  learning::Metrics m;
  env_->episode_metrics(m);
  return m;
}

}  // namespace pitch::python
