// pitch training jobs: train one loaded world into one run directory. The unit of work of
// `pitch train` and of every (configuration, seed) job of `pitch sweep`; safe to run several
// at once on different threads (nothing global, one world and run directory each).
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>

#include "tools/runs/experiment.h"
#include "tools/runs/results.h"
#include "worlds/world.h"

namespace pitch::runs {

/// Polled at every episode boundary: 0 to go on, else the stop request's code.
using StopFn = std::function<int()>;
/// Progress of long work: (units done, units in all, a short note).
using ProgressFn = std::function<void(std::int64_t, std::int64_t, const std::string&)>;

/// Where and how one training job runs.
struct TrainJob {
  std::filesystem::path out;     ///< the run directory (prepared by train_world)
  ExperimentOptions experiment;  ///< recorded episodes, evaluation placements
  std::string command;           ///< recorded in manifest.json
  /// Checkpoint every this many episodes (docs/reliability.md); -1: the world's
  /// training.checkpoint_every; 0: none (a stop signal still writes one).
  std::int64_t checkpoint_every = -1;
  /// Continue the run in `out` from its checkpoint instead of starting afresh: `world` must be
  /// loaded from out/config.yaml; `experiment` and `command` are taken from the checkpoint and
  /// manifest. InputError when there is no valid checkpoint.
  bool resume = false;
  /// Polled after every episode: 0 goes on; any other value (the CLI passes the signal number)
  /// writes a checkpoint and throws Interrupted with that code.
  StopFn stop;
  /// Called after every episode with (episodes done, episodes in all, a short note).
  ProgressFn progress;
};

/// Trains `world` as its `learning` and `training` sections say and writes the run directory
/// (docs/file_formats.md); returns the typed figures summary.json holds (to_json of them).
/// InputError for a bad configuration (before
/// anything is written), std::runtime_error for I/O failures, Interrupted after a stop signal.
/// With checkpoints the finished run is byte-identical to an uninterrupted one (metrics.csv,
/// tables, summary.json but wall_seconds and decisions_per_second).
RunResult train_world(const worlds::World& world, const TrainJob& job);

}  // namespace pitch::runs
