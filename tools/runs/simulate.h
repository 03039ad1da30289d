// pitch::runs simulate: the physics alone, stepped with scripted drivers (agents::make_driver),
// every snapshot written to a run directory; the engine of `pitch simulate`. No stdout, no exit
// codes: bad input is an InputError, the figures come back as a SimulateResult.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "worlds/world.h"

namespace pitch::runs {

/// How one simulation runs and where it writes.
struct SimulateOptions {
  double seconds = 10.0;        ///< simulated time; rounded to whole physics steps (at least 1)
  std::string drive = "chase";  ///< scripted drivers: idle, random or chase
  std::string format = "csv";   ///< snapshot file: csv (snapshots.csv) or jsonl (snapshots.jsonl)
  std::int64_t every = 1;       ///< write every N-th snapshot (and always the last)
  std::filesystem::path out;    ///< the run directory; empty: runs/<world>-simulate-<seed>
  std::string command;          ///< recorded in manifest.json
  /// The caller asked for a particular seed (`pitch simulate --seed`). A run without randomness
  /// (simulate_is_random false) then is refused: the seed would silently change nothing.
  bool seed_requested = false;
  /// Called now and then with (physics steps done, physics steps in all).
  std::function<void(std::int64_t done, std::int64_t total)> progress;
};

/// What a simulation did; the same figures as its summary.json.
struct SimulateResult {
  std::filesystem::path dir;        ///< the run directory written
  std::filesystem::path snapshots;  ///< dir / snapshots.csv or snapshots.jsonl
  std::uint64_t seed = 0;           ///< the world's seed
  bool random = false;              ///< whether the seed had anything to decide
  std::int64_t physics_steps = 0;
  double seconds = 0.0;                 ///< physics_steps * dt
  std::array<std::int64_t, 2> goals{};  ///< [home, away]
  std::int64_t faults = 0;              ///< faulted steps (each resets the match)
  std::int64_t snapshots_written = 0;   ///< rows in the snapshot file
  std::uint64_t final_hash = 0;         ///< sim::hash_state of the last snapshot
};

/// True when a simulation of `world` with driver `drive` draws random numbers, so that its
/// seed changes the run: the random driver, or any `noise` (sim::NoiseDef::any).
bool simulate_is_random(const worlds::World& world, std::string_view drive);

/// The one-line reason a seed is refused for `world` with driver `drive` ("" when the run is
/// random): it names the keys that would give the run randomness.
std::string seed_without_randomness(const worlds::World& world, std::string_view drive);

/// Simulates `world` as `options` say and writes the run directory (config.yaml, manifest.json,
/// the snapshots, summary.json; docs/file_formats.md). InputError for bad options (before
/// anything is written), std::runtime_error for I/O failures.
SimulateResult simulate_world(const worlds::World& world, const SimulateOptions& options);

}  // namespace pitch::runs
