// pitch training jobs: train one loaded world into one run directory. The unit of work of
// `pitch train` and of every (configuration, seed) job of `pitch sweep`; safe to run several
// at once on different threads (nothing global, one world and run directory each).
#pragma once

#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "tools/pitch/experiment.h"
#include "worlds/world.h"

namespace pitch::cli {

/// Where and how one training job runs.
struct TrainJob {
  std::filesystem::path out;     ///< the run directory (prepared by train_world)
  ExperimentOptions experiment;  ///< recorded episodes, evaluation placements
  std::string command;           ///< recorded in manifest.json
  bool quiet = true;             ///< no progress output
};

/// Trains `world` as its `learning` and `training` sections say and writes the run directory
/// (docs/file_formats.md); returns summary.json. UsageError for a bad configuration (before
/// anything is written), std::runtime_error for I/O failures.
nlohmann::json train_world(const worlds::World& world, const TrainJob& job);

}  // namespace pitch::cli
