// pitch Python module, the vectorised environment core: N EnvCores of one world stepped on a
// ThreadPool into caller-provided arrays (no Python here; vector_env.cpp binds it with the GIL
// released). Environment i is seeded S + i. Finished environments auto-reset in Gymnasium 1.0's
// NEXT_STEP mode: the step after the one that ended an episode ignores that environment's action,
// resets it and returns its first observation with reward 0, terminated and truncated false.
// Both modes (env_core.h): state indices and macro-actions, or float32 observation rows and
// wheel-speed pairs.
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
  std::uint32_t* obs = nullptr;        ///< discrete mode, observation "index": the state indices
  std::int64_t* obs_coords = nullptr;  ///< "coordinates": num_envs x coordinates, row-major
  float* obs_vec = nullptr;            ///< continuous mode: num_envs x observation_size, row-major
  double* reward = nullptr;
  bool* terminated = nullptr;
  bool* truncated = nullptr;
  bool* success = nullptr;
};

/// N environments of one world.
class VectorCore {
 public:
  /// num_envs >= 1, num_threads >= 1 (std::invalid_argument otherwise); environment i's first
  /// reset without a seed uses seed + i. Every environment gets `options`.
  VectorCore(const worlds::World& world, int num_envs, int num_threads, std::uint64_t seed,
             const EnvOptions& options = {});

  /// Resets every environment (i with seed + i when a seed is given) into out.obs (discrete)
  /// or out.obs_vec (continuous); the other outputs are not written.
  void reset(std::optional<std::uint64_t> seed, const BatchOut& out);
  /// One step of every environment (auto-reset as above): discrete, actions[i] for environment
  /// i; continuous, wheels[2i], wheels[2i + 1] (left, right, fractions of max_wheel_speed in
  /// [-1, 1]). std::logic_error before reset(); std::invalid_argument for an action out of range
  /// (checked before any environment steps: nothing changes).
  void step(const std::int64_t* actions, const double* wheels, const BatchOut& out);

  /// Environments.
  int num_envs() const { return static_cast<int>(envs_.size()); }
  /// Threads.
  int num_threads() const { return pool_.threads(); }
  /// Environment i.
  const EnvCore& env(int i) const { return envs_[static_cast<std::size_t>(i)]; }

 private:
  /// Environment i's observation after a reset or step that gave state index `state`.
  void write_obs(int i, std::uint32_t state, const BatchOut& out) const;

  /// Environment i's step outputs besides the observation, and whether its next step resets
  /// it: 16 bytes, four environments to a cache line. Written straight into the batch arrays (a
  /// bool per environment: 64 environments' flags on one line) every step of every environment
  /// would take that line from the other core, which steps their neighbours at the same time;
  /// here only environments in adjacent blocks of different threads share a line. The caller
  /// copies them into the arrays after the threads are done.
  struct Slot {
    double reward = 0.0;
    bool terminated = false;
    bool truncated = false;
    bool success = false;
    bool autoreset = false;
  };

  std::vector<EnvCore> envs_;
  std::vector<Slot> slots_;
  ThreadPool pool_;
  bool started_ = false;
};

}  // namespace pitch::python
