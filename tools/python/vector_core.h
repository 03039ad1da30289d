// pitch Python module, the vectorised environment core: N EnvCores of one world stepped on a
// ThreadPool into caller-provided arrays (no Python here; vector_env.cpp binds it with the GIL
// released). Environment i is seeded S + i. Finished environments auto-reset in Gymnasium 1.0's
// NEXT_STEP mode: the step after the one that ended an episode ignores that environment's action,
// resets it and returns its first observation with reward 0, terminated and truncated false.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "tools/python/env_core.h"
#include "tools/python/thread_pool.h"
#include "worlds/world.h"

namespace pitch::python {

/// Where one batched step writes (each array has num_envs() entries).
struct BatchOut {
  std::uint32_t* obs = nullptr;
  double* reward = nullptr;
  bool* terminated = nullptr;
  bool* truncated = nullptr;
  bool* success = nullptr;
};

/// N environments of one world.
class VectorCore {
 public:
  /// num_envs >= 1, num_threads >= 1 (std::invalid_argument otherwise); environment i's first
  /// reset without a seed uses seed + i.
  VectorCore(const worlds::World& world, int num_envs, int num_threads, std::uint64_t seed);

  /// Resets every environment (i with seed + i when a seed is given) into obs.
  void reset(std::optional<std::uint64_t> seed, std::uint32_t* obs);
  /// One step of every environment (actions[i] for environment i; auto-reset as above).
  /// std::logic_error before reset(); std::invalid_argument for an action out of range (the
  /// environments before it in its chunk have stepped: reset() after such an error).
  void step(const std::int64_t* actions, const BatchOut& out);

  /// Environments.
  int num_envs() const { return static_cast<int>(envs_.size()); }
  /// Threads.
  int num_threads() const { return pool_.threads(); }
  /// Environment i.
  const EnvCore& env(int i) const { return envs_[static_cast<std::size_t>(i)]; }

 private:
  std::vector<EnvCore> envs_;
  std::vector<char> autoreset_;
  ThreadPool pool_;
  bool started_ = false;
};

}  // namespace pitch::python
