// pitch Python module: the multi-agent environment core (multi_env_core.h).
#include "tools/python/multi_env_core.h"

#include <stdexcept>
#include <string>

namespace pitch::python {

MultiEnvCore::MultiEnvCore(const worlds::World& world, std::uint64_t seed)
    : made_(make_multi_agent_env(world)), default_seed_(seed) {
  const learning::MultiAgentEnvironment& env = *made_.env;
  int count[2] = {0, 0};
  for (int a = 0; a < env.num_agents(); ++a) {
    const int t = env.team(a);
    names_.push_back((t == 0 ? "home_" : "away_") + std::to_string(count[t]++));
  }
  states_.resize(names_.size());
  actions_.resize(names_.size());
  steps_.resize(names_.size());
}

const std::vector<std::uint32_t>& MultiEnvCore::reset(std::optional<std::uint64_t> seed) {
  if (seed || !seeded_) {
    rng_.seed(seed.value_or(default_seed_));
    seeded_ = true;
  }
  made_.env->reset(rng_, states_);
  needs_reset_ = false;
  return states_;
}

const std::vector<learning::Step>& MultiEnvCore::step(const std::vector<std::int64_t>& actions) {
  if (needs_reset_) throw std::logic_error("step() before reset() or after the episode ended");
  if (actions.size() != actions_.size())
    throw std::invalid_argument("expected " + std::to_string(actions_.size()) + " actions");
  for (std::size_t i = 0; i < actions.size(); ++i) {
    if (actions[i] < 0 || actions[i] >= static_cast<std::int64_t>(num_actions()))
      throw std::invalid_argument(names_[i] + ": action " + std::to_string(actions[i]) +
                                  " outside Discrete(" + std::to_string(num_actions()) + ")");
    actions_[i] = static_cast<std::uint32_t>(actions[i]);
  }
  made_.env->step(actions_, rng_, steps_);
  for (auto& s : steps_) {
    if (s.terminal) s.truncated = false;
    if (s.terminal || s.truncated) needs_reset_ = true;
  }
  return steps_;
}

learning::Metrics MultiEnvCore::episode_metrics() const {
  learning::Metrics m;
  made_.env->episode_metrics(m);
  return m;
}

}  // namespace pitch::python
