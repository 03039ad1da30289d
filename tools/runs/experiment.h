// pitch CLI experiments: what `pitch train` needs to know of a world's experiment kind —
// how to build its environment, and its typed final figures (tools/runs/results.h).
#pragma once

#include <filesystem>
#include <functional>
#include <memory>

#include <nlohmann/json.hpp>

#include "learning/trainer.h"
#include "tools/runs/errors.h"
#include "tools/runs/results.h"
#include "worlds/world.h"

namespace pitch::runs {

/// One experiment kind as the CLI drives it.
class Experiment {
 public:
  virtual ~Experiment() = default;
  /// Builds one environment copy (one per learning entity) of a single-agent experiment.
  virtual learning::EnvironmentFactory factory() const = 0;
  /// The trainer of this experiment under `config` (the default: a single-agent Trainer over
  /// factory(), which with sarsa-lambda is the unit-tile linear actor; learning/trainer.h);
  /// throws learning::TableTooLarge when a table does not fit.
  virtual std::unique_ptr<learning::Trainer> make_trainer(const learning::LearnerConfig& config,
                                                          std::uint64_t seed) const {
    return std::make_unique<learning::Trainer>(config, factory(), seed);
  }
  /// The run directory's file name of actor i's Q table (q.qtable, q_entity<i>.qtable).
  virtual std::string table_name(int actor) const {
    return actor == 0 ? std::string("q.qtable") : "q_entity" + std::to_string(actor) + ".qtable";
  }
  /// Called before every training episode (1-based `episode`), e.g. to turn recording on.
  virtual void before_episode(learning::Trainer&, std::uint64_t episode) { (void)episode; }
  /// Called after every training episode (before the record is stored): may add columns to
  /// `record.extra` and write files (recorded trajectories) into `run_dir`.
  virtual void on_episode(learning::Trainer&, learning::EpisodeRecord&,
                          const std::filesystem::path&) {}
  /// After training: sets the experiment's own final figures (`result.kind`, e.g. the greedy
  /// path) and `result.physics_steps` in a result whose common figures are filled in; may
  /// write files into `run_dir`.
  virtual void finish(learning::Trainer& trainer, RunResult& result,
                      const std::filesystem::path& run_dir) const = 0;
  /// The experiment's own state at an episode boundary, for a checkpoint (restore_state of it
  /// into a fresh experiment of the same world continues identically). The default throws
  /// InputError "checkpointing not supported for this experiment".
  virtual nlohmann::json save_state(learning::Trainer&) const {
    throw InputError("checkpointing not supported for this experiment");
  }
  /// Restores a save_state() into a fresh experiment; InputError when it does not fit.
  virtual void restore_state(const nlohmann::json&) {
    throw InputError("checkpointing not supported for this experiment");
  }
};

/// What the command line asks of an experiment besides the world.
struct ExperimentOptions {
  std::string record_episodes = "1,10,20,last";  ///< episodes whose trajectories are written
  bool record_strict = false;  ///< refuse (not drop) listed episodes past the last one
  /// Polled during the final evaluation (finish); true ends it early, and train_world then
  /// stops the run without its summary. The evaluation's size is the world's
  /// `evaluation.placements`.
  std::function<bool()> stop;
};

/// The experiment of `world`; InputError when the world has none the CLI can train.
std::unique_ptr<Experiment> make_experiment(const worlds::World& world,
                                            const ExperimentOptions& options = {});

/// The textbook gridworld experiment.
std::unique_ptr<Experiment> make_gridworld_experiment(const worlds::World& world);
/// The ball-finding experiment on the physics.
std::unique_ptr<Experiment> make_ball_finding_experiment(const worlds::World& world,
                                                         const ExperimentOptions& options);

/// Team play (2v2, 3v3) on the physics.
std::unique_ptr<Experiment> make_confrontation_experiment(const worlds::World& world,
                                                          const ExperimentOptions& options);

/// Shooting against a scripted goalkeeper on the physics.
std::unique_ptr<Experiment> make_shoot_experiment(const worlds::World& world,
                                                  const ExperimentOptions& options);

/// Keepaway N v N-1 (linear SARSA(lambda) over tile coding) on the physics.
std::unique_ptr<Experiment> make_keepaway_experiment(const worlds::World& world,
                                                     const ExperimentOptions& options);

/// The 1-based episodes named by a list like "1,10,20,last" or "all" (with `total`
/// episodes); InputError for anything else, and for episodes past `total` unless
/// `drop_past_end` (then they are left out).
std::vector<std::uint64_t> parse_episode_list(const std::string& list, std::uint64_t total,
                                              bool drop_past_end = false);

/// A whole count (episodes, goals, physics steps) of an experiment's checkpoint state: InputError
/// "/experiment/<key>: ..." when it is missing, negative, not a whole number or past 2^53 (a
/// forged checkpoint would resume into a different result). Train_world adds the file.
std::uint64_t state_count(const nlohmann::json& state, const char* key);

}  // namespace pitch::runs
