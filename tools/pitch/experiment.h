// pitch CLI experiments: what `pitch train` needs to know of a world's experiment kind —
// how to build its environment, and what it adds to summary.json after training.
#pragma once

#include <filesystem>
#include <memory>

#include <nlohmann/json.hpp>

#include "learning/trainer.h"
#include "worlds/world.h"

namespace pitch::cli {

/// One experiment kind as the CLI drives it.
class Experiment {
 public:
  virtual ~Experiment() = default;
  /// Builds one environment copy (one per learning entity).
  virtual learning::EnvironmentFactory factory() const = 0;
  /// Adds the experiment's own final figures to summary.json after training
  /// (e.g. the greedy path); may write files into `run_dir`.
  virtual void finish(learning::Trainer& trainer, nlohmann::json& summary,
                      const std::filesystem::path& run_dir) const = 0;
};

/// The experiment of `world`; UsageError when the world has none the CLI can train.
std::unique_ptr<Experiment> make_experiment(const worlds::World& world);

}  // namespace pitch::cli
