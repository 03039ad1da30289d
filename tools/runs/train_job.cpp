// One training job: a loaded world trained into a run directory (used by `pitch train` and
// `pitch sweep`). Everything is validated before the run directory is touched.
#include "tools/runs/train_job.h"

#include <chrono>
#include <csignal>

#include "learning/format_value.h"
#include "learning/table_file.h"
#include "tools/runs/checkpoint.h"
#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_files.h"
#include "tools/runs/state_visits_file.h"
#include "worlds/learner_config.h"

namespace pitch::runs {
namespace {

namespace fs = std::filesystem;

/// The metrics text of a resumed run: the checkpoint's rows, then the rows trained since.
std::string joined_metrics(const std::string& before, MetricsTable& since) {
  if (since.rows() == 0) return before;
  const std::string& now = since.csv();
  if (before.empty()) return now;
  const std::size_t header_end = now.find('\n');
  return before + now.substr(header_end == std::string::npos ? now.size() : header_end + 1);
}

/// A checkpoint's /options: the recorded episodes and, for the checkpoint format, the
/// evaluation's placements (the world's `evaluation.placements`; config.yaml decides them).
nlohmann::json options_json(const ExperimentOptions& o, const worlds::World& world) {
  return {{"record_episodes", o.record_episodes},
          {"record_strict", o.record_strict},
          {"placements", world.evaluation.placements}};
}

ExperimentOptions options_of(const nlohmann::json& j) {
  ExperimentOptions o;
  o.record_episodes = j.at("record_episodes").get<std::string>();
  o.record_strict = j.at("record_strict").get<bool>();
  return o;
}

/// SIGINT, SIGTERM, or "stop request N" for another code.
std::string stop_name(int code) {
  if (code == SIGINT) return "SIGINT";
  if (code == SIGTERM) return "SIGTERM";
  return "stop request " + std::to_string(code);
}

/// The run directory must still be pitch's: a resume into a directory whose manifest.json was
/// emptied or replaced would train on and leave a run that eval refuses.
void check_resumable(const fs::path& dir) {
  if (!has_checkpoint(dir))
    throw InputError(
        dir.string() + ": no checkpoint to resume from (" +
        (fs::exists(dir / "summary.json") ? "the run is finished" : "checkpoint.json missing") +
        ")");
  const fs::path manifest = dir / kManifestFile;
  nlohmann::json m;
  try {
    m = nlohmann::json::parse(read_file(manifest, 1 << 20));
  } catch (const nlohmann::json::exception&) {
    throw InputError(manifest.string() + ": cannot resume: not JSON (empty or damaged)");
  }
  if (const std::string why = manifest_problem(m, "run"); !why.empty())
    throw InputError(manifest.string() + ": cannot resume: " + why);
}

/// One training job from its first check to summary.json, as named phases: open (resume or
/// fresh), build (experiment, learner, trainer), start (restore the checkpoint or prepare the
/// run directory), train (the episodes, checkpoints and stop requests), write (metrics, tables,
/// visits) and finish (the experiment's final figures and evaluation, summary.json).
class TrainSession {
 public:
  TrainSession(const worlds::World& world, const TrainJob& job)
      : world_(world), job_(job), dir_(job.out) {}

  RunResult run() {
    open();
    build();
    start();
    const double wall = train();
    write_files();
    return finish(wall);
  }

 private:
  /// A resume reads and checks the checkpoint and takes its options; then the checkpoint
  /// interval is settled.
  void open() {
    if (job_.resume) {
      check_resumable(dir_);
      resumed_ = read_checkpoint(dir_);
      if (resumed_.meta.world_hash != world_.content_hash)
        throw InputError((dir_ / "config.yaml").string() +
                         ": does not match the checkpoint (world hash differs)");
      try {
        job_.experiment = options_of(resumed_.meta.options);
      } catch (const nlohmann::json::exception& e) {
        throw InputError((dir_ / kCheckpointFile).string() + ": bad options: " + e.what());
      }
      if (job_.checkpoint_every < 0)
        job_.checkpoint_every = static_cast<std::int64_t>(resumed_.meta.checkpoint_every);
    }
    if (job_.checkpoint_every < 0) job_.checkpoint_every = world_.training.checkpoint_every;
    // The final evaluation polls the same stop request as the episodes.
    job_.experiment.stop = [this] { return stop_code() != 0; };
    episodes_ = static_cast<std::uint64_t>(world_.training.episodes);
  }

  /// The experiment, the learner's config and the trainer; all before anything is written.
  void build() {
    experiment_ = make_experiment(world_, job_.experiment);
    parse_episode_list(job_.experiment.record_episodes, episodes_,
                       !job_.experiment.record_strict);  // fail before writing anything
    try {
      config_ = worlds::to_learner_config(world_.learning);
      learning::validate(config_);
    } catch (const std::invalid_argument& e) {
      throw InputError(world_.path + ": learning: " + e.what());
    }
    try {
      trainer_ = experiment_->make_trainer(config_, world_.seed);
    } catch (const learning::TableTooLarge& e) {
      throw InputError(world_.path + ": learning.max_table_mb: " + e.what());
    }
    info_ = learning::make_table_info(config_, world_.content_hash);
    metrics_ =
        std::make_unique<MetricsTable>(trainer_->num_entities() > 1 && !trainer_->multi_agent());
  }

  /// A resume restores the trainer and the experiment from the checkpoint; a fresh run
  /// prepares its directory (config.yaml, manifest.json) and, with checkpoints, writes a first
  /// one at once, so that a run killed before its first interval resumes too.
  void start() {
    if (job_.resume) {
      if (resumed_.meta.episodes != episodes_ || resumed_.trainer.episode > episodes_)
        throw InputError((dir_ / kCheckpointFile).string() + ": checkpoint of a run of " +
                         std::to_string(resumed_.meta.episodes) + " episodes, config.yaml says " +
                         std::to_string(episodes_));
      restore_checkpoint(dir_, resumed_, *trainer_);
      try {
        experiment_->restore_state(resumed_.meta.experiment);
      } catch (const InputError& e) {
        // The experiments say which key (a JSON pointer); the file is the checkpoint's.
        throw InputError((dir_ / kCheckpointFile).string() + ": " + e.what());
      }
      successes_ = resumed_.meta.successes;
      remove_checkpoint_files(dir_, true);  // half-written files of the interrupted run
      return;
    }
    prepare_run_dir(dir_);
    write_file_atomic(dir_ / "config.yaml", world_.resolved_yaml);
    write_json(dir_ / "manifest.json", make_manifest(world_, job_.command, "train"));
    if (job_.checkpoint_every > 0) checkpoint();
  }

  /// The episodes: progress after each, a checkpoint every K, a stop request between two.
  /// Returns the wall time they took.
  double train() {
    const auto start = std::chrono::steady_clock::now();
    const auto every = static_cast<std::uint64_t>(job_.checkpoint_every);
    while (trainer_->episode() < episodes_) {
      experiment_->before_episode(*trainer_, trainer_->episode() + 1);
      learning::EpisodeRecord r = trainer_->run_episode();
      experiment_->on_episode(*trainer_, r, dir_);
      metrics_->add(r);
      successes_ += r.success;
      if (job_.progress)
        job_.progress(
            static_cast<std::int64_t>(r.episode + 1), static_cast<std::int64_t>(episodes_),
            "steps " + std::to_string(r.steps) + " return " + learning::format_figure(r.ret));
      const std::uint64_t done = trainer_->episode();
      const int sig = stop_code();
      if (sig != 0 && done < episodes_) {
        checkpoint();
        throw Interrupted(sig, "stopped by " + stop_name(sig) + " after episode " +
                                   std::to_string(done) + " of " + std::to_string(episodes_) +
                                   "; checkpoint written, continue with: pitch train --resume " +
                                   dir_.string());
      }
      if (every > 0 && done % every == 0 && done < episodes_) checkpoint();
    }
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  }

  /// metrics.csv, and one file per table named after its first actor: a table shared by K
  /// actors (optimized SARSA with beta = 1) is written once, its header saying how many acted
  /// on it; beside it, the decisions made in each of its states.
  void write_files() {
    write_file_atomic(dir_ / "metrics.csv", joined_metrics(resumed_.metrics_csv, *metrics_));
    for (int t = 0; t < trainer_->num_tables(); ++t) {
      learning::TableInfo table_info = info_;
      table_info.actors = static_cast<std::uint32_t>(trainer_->table_actors(t));
      const std::string name = experiment_->table_name(trainer_->table_owner(t));
      learning::save_table(dir_ / name, trainer_->table(t), table_info);
      write_file_atomic(dir_ / state_visits_name(name),
                        state_visits_text(trainer_->state_visits(t)));
    }
    if (trainer_->has_v()) learning::save_table(dir_ / "v.vtable", trainer_->v(0), info_);
  }

  /// The common figures, then the experiment's own (its final evaluation included), then
  /// summary.json, the mark of a complete run.
  RunResult finish(double wall) {
    RunResult result;
    result.world = world_.name;
    result.algo = learning::to_string(world_.learning.algo);
    result.seed = world_.seed;
    result.episodes = episodes_;
    result.entities = static_cast<std::uint64_t>(trainer_->num_entities());
    result.decisions = trainer_->total_steps();
    result.successes = successes_;
    result.wall_seconds = wall;
    result.decisions_per_second =
        wall > 0 ? static_cast<double>(trainer_->total_steps()) / wall : 0.0;
    result.states = trainer_->num_states();
    result.actions = trainer_->num_actions();
    // A linear trainer has no table: its experiment sets table_bytes (weights and traces).
    if (trainer_->num_tables() > 0)
      result.table_bytes =
          std::visit([](const auto& q) { return q.memory_bytes(); }, trainer_->q(0));
    if (trainer_->unit_tiles()) result.table_bytes += trainer_->linear_learner().memory_bytes();
    experiment_->finish(*trainer_, result, dir_);
    if (const int sig = stop_code(); sig != 0 && world_.evaluation.placements > 0)
      stop_in_evaluation(sig);
    write_json(dir_ / "summary.json", to_json(result));
    remove_checkpoint_files(dir_, false);  // the run is complete: summary.json is its mark
    return result;
  }

  /// A stop request during the final evaluation (`evaluation.placements`): no summary.json.
  /// With checkpoints (every kind but keepaway) the run is checkpointed after its last episode,
  /// so that `--resume` repeats only the evaluation; else it is left without its summary.
  [[noreturn]] void stop_in_evaluation(int sig) {
    const std::string what = "stopped by " + stop_name(sig) + " during the final evaluation (" +
                             std::to_string(world_.evaluation.placements) +
                             " placements) after episode " + std::to_string(episodes_) +
                             "; no summary.json written";
    try {
      checkpoint();
    } catch (const InputError&) {  // this experiment keeps no checkpoints
      throw Interrupted(sig, what + " (the run is incomplete: train it again)");
    }
    throw Interrupted(sig, what +
                               "; checkpoint written, evaluate again with: pitch train "
                               "--resume " +
                               dir_.string());
  }

  int stop_code() const { return job_.stop ? job_.stop() : 0; }

  void checkpoint() {
    CheckpointMeta meta;
    meta.episodes = episodes_;
    meta.world_hash = world_.content_hash;
    meta.successes = successes_;
    meta.checkpoint_every = static_cast<std::uint64_t>(job_.checkpoint_every);
    meta.options = options_json(job_.experiment, world_);
    meta.experiment = experiment_->save_state(*trainer_);
    write_checkpoint(dir_, *trainer_, info_, meta, joined_metrics(resumed_.metrics_csv, *metrics_));
  }

  const worlds::World& world_;
  TrainJob job_;
  const fs::path dir_;
  Checkpoint resumed_;
  std::uint64_t episodes_ = 0;
  std::unique_ptr<Experiment> experiment_;
  learning::LearnerConfig config_;
  std::unique_ptr<learning::Trainer> trainer_;
  learning::TableInfo info_;
  std::unique_ptr<MetricsTable> metrics_;
  std::uint64_t successes_ = 0;
};

}  // namespace

RunResult train_world(const worlds::World& world, const TrainJob& job) {
  return TrainSession(world, job).run();
}

}  // namespace pitch::runs
