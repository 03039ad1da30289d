// pitch Python module: the vectorised environment core (vector_core.h).
#include "tools/python/vector_core.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace pitch::python {
namespace {

int checked_envs(int num_envs) {
  if (num_envs < 1) throw std::invalid_argument("num_envs must be at least 1");
  return num_envs;
}

}  // namespace

VectorCore::VectorCore(const worlds::World& world, int num_envs, int num_threads,
                       std::uint64_t seed, const EnvOptions& options)
    : slots_(static_cast<std::size_t>(checked_envs(num_envs))), pool_(num_threads) {
  envs_.reserve(static_cast<std::size_t>(num_envs));
  for (int i = 0; i < num_envs; ++i)
    envs_.emplace_back(world, seed + static_cast<std::uint64_t>(i), options);
}

void VectorCore::write_obs(int i, std::uint32_t state, const BatchOut& out) const {
  const EnvCore& env = envs_[static_cast<std::size_t>(i)];
  if (env.observation() == Observation::kIndex) {
    out.obs[i] = state;
  } else if (env.observation() == Observation::kCoordinates) {
    const auto row = env.coordinate_sizes().size();
    env.coordinates(state, out.obs_coords + static_cast<std::size_t>(i) * row);
  } else {
    const auto row = static_cast<std::size_t>(env.observation_size());
    env.observe(out.obs_vec + static_cast<std::size_t>(i) * row);
  }
}

void VectorCore::reset(std::optional<std::uint64_t> seed, const BatchOut& out) {
  pool_.run(num_envs(), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      std::optional<std::uint64_t> s;
      if (seed) s = *seed + static_cast<std::uint64_t>(i);
      write_obs(i, envs_[static_cast<std::size_t>(i)].reset(s), out);
      slots_[static_cast<std::size_t>(i)].autoreset = false;
    }
  });
  started_ = true;
}

void VectorCore::step(const std::int64_t* actions, const double* wheels, const BatchOut& out) {
  if (!started_) throw std::logic_error("step() before reset()");
  // Every action is checked before any environment steps, so a bad one changes nothing.
  const bool discrete = envs_.front().mode() == Mode::kDiscrete;
  const auto num_actions = static_cast<std::int64_t>(envs_.front().num_actions());
  for (int i = 0; i < num_envs(); ++i) {
    if (slots_[static_cast<std::size_t>(i)].autoreset) continue;  // ignored: the env resets
    const auto u = static_cast<std::size_t>(i);
    if (discrete ? (actions[i] < 0 || actions[i] >= num_actions)
                 : !(std::abs(wheels[2 * u]) <= 1.0 && std::abs(wheels[2 * u + 1]) <= 1.0))
      throw std::invalid_argument("actions[" + std::to_string(i) + "]: " +
                                  (discrete ? std::to_string(actions[i]) + " outside Discrete(" +
                                                  std::to_string(num_actions) + ")"
                                            : "[" + std::to_string(wheels[2 * u]) + ", " +
                                                  std::to_string(wheels[2 * u + 1]) +
                                                  "] outside Box(-1.0, 1.0, (2,))"));
  }
  pool_.run(num_envs(), [&](int begin, int end) {
    for (int i = begin; i < end; ++i) {
      const auto u = static_cast<std::size_t>(i);
      EnvCore& env = envs_[u];
      Slot& slot = slots_[u];
      if (slot.autoreset) {
        write_obs(i, env.reset(std::nullopt), out);
        slot = Slot{};
        continue;
      }
      const StepResult r = env.mode() == Mode::kDiscrete
                               ? env.step(actions[i])
                               : env.step_wheels(wheels[2 * u], wheels[2 * u + 1]);
      write_obs(i, r.obs, out);
      slot.reward = r.reward;
      slot.terminated = r.terminated;
      slot.truncated = r.truncated;
      slot.success = r.success;
      slot.autoreset = r.terminated || r.truncated;
    }
  });
  for (int i = 0; i < num_envs(); ++i) {
    const Slot& slot = slots_[static_cast<std::size_t>(i)];
    out.reward[i] = slot.reward;
    out.terminated[i] = slot.terminated;
    out.truncated[i] = slot.truncated;
    out.success[i] = slot.success;
  }
}

}  // namespace pitch::python
