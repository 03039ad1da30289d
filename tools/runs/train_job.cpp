// One training job: a loaded world trained into a run directory (used by `pitch train` and
// `pitch sweep`). Everything is validated before the run directory is touched.
#include "tools/runs/train_job.h"

#include "learning/format_value.h"

#include <chrono>
#include <csignal>

#include "learning/table_file.h"
#include "tools/runs/checkpoint.h"
#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_files.h"
#include "tools/runs/state_visits_file.h"
#include "worlds/learner_config.h"

namespace pitch::runs {
namespace {

/// The metrics text of a resumed run: the checkpoint's rows, then the rows trained since.
std::string joined_metrics(const std::string& before, MetricsTable& since) {
  if (since.rows() == 0) return before;
  const std::string& now = since.csv();
  if (before.empty()) return now;
  const std::size_t header_end = now.find('\n');
  return before + now.substr(header_end == std::string::npos ? now.size() : header_end + 1);
}

nlohmann::json options_json(const ExperimentOptions& o) {
  return {{"record_episodes", o.record_episodes},
          {"record_strict", o.record_strict},
          {"placements", o.placements}};
}

ExperimentOptions options_of(const nlohmann::json& j) {
  ExperimentOptions o;
  o.record_episodes = j.at("record_episodes").get<std::string>();
  o.record_strict = j.at("record_strict").get<bool>();
  o.placements = j.at("placements").get<int>();
  return o;
}

/// SIGINT, SIGTERM, or "stop request N" for another code.
std::string stop_name(int code) {
  if (code == SIGINT) return "SIGINT";
  if (code == SIGTERM) return "SIGTERM";
  return "stop request " + std::to_string(code);
}

}  // namespace

RunResult train_world(const worlds::World& world, const TrainJob& job) {
  const std::filesystem::path& dir = job.out;
  TrainJob opt = job;
  Checkpoint resumed;
  if (opt.resume) {
    if (!has_checkpoint(dir))
      throw InputError(dir.string() + ": no checkpoint to resume from (" +
                       (std::filesystem::exists(dir / "summary.json") ? "the run is finished"
                                                                      : "checkpoint.json missing") +
                       ")");
    // The run directory must still be pitch's: a resume into a directory whose manifest.json was
    // emptied or replaced would train on and leave a run that eval refuses.
    {
      const std::filesystem::path manifest = dir / kManifestFile;
      nlohmann::json m;
      try {
        m = nlohmann::json::parse(read_file(manifest, 1 << 20));
      } catch (const nlohmann::json::exception&) {
        throw InputError(manifest.string() + ": cannot resume: not JSON (empty or damaged)");
      }
      if (const std::string why = manifest_problem(m, "run"); !why.empty())
        throw InputError(manifest.string() + ": cannot resume: " + why);
    }
    resumed = read_checkpoint(dir);
    if (resumed.meta.world_hash != world.content_hash)
      throw InputError((dir / "config.yaml").string() +
                       ": does not match the checkpoint (world hash differs)");
    try {
      opt.experiment = options_of(resumed.meta.options);
    } catch (const nlohmann::json::exception& e) {
      throw InputError((dir / kCheckpointFile).string() + ": bad options: " + e.what());
    }
    if (opt.checkpoint_every < 0)
      opt.checkpoint_every = static_cast<std::int64_t>(resumed.meta.checkpoint_every);
  }
  if (opt.checkpoint_every < 0) opt.checkpoint_every = world.training.checkpoint_every;

  const auto experiment = make_experiment(world, opt.experiment);
  parse_episode_list(opt.experiment.record_episodes,
                     static_cast<std::uint64_t>(world.training.episodes),
                     !opt.experiment.record_strict);  // fail before writing anything
  learning::LearnerConfig config;
  try {
    config = worlds::to_learner_config(world.learning);
    learning::validate(config);
  } catch (const std::invalid_argument& e) {
    throw InputError(world.path + ": learning: " + e.what());
  }
  std::unique_ptr<learning::Trainer> trainer;
  try {
    trainer = experiment->make_trainer(config, world.seed);
  } catch (const learning::TableTooLarge& e) {
    throw InputError(world.path + ": learning.max_table_mb: " + e.what());
  }

  const auto episodes = static_cast<std::uint64_t>(world.training.episodes);
  const learning::TableInfo info = learning::make_table_info(config, world.content_hash);
  std::uint64_t successes = 0;
  if (opt.resume) {
    if (resumed.meta.episodes != episodes || resumed.trainer.episode > episodes)
      throw InputError((dir / kCheckpointFile).string() + ": checkpoint of a run of " +
                       std::to_string(resumed.meta.episodes) + " episodes, config.yaml says " +
                       std::to_string(episodes));
    restore_checkpoint(dir, resumed, *trainer);
    try {
      experiment->restore_state(resumed.meta.experiment);
    } catch (const InputError& e) {
      // The experiments say which key (a JSON pointer); the file is the checkpoint's.
      throw InputError((dir / kCheckpointFile).string() + ": " + e.what());
    }
    successes = resumed.meta.successes;
    remove_checkpoint_files(dir, true);  // half-written files of the interrupted run
  } else {
    prepare_run_dir(dir);
    write_file_atomic(dir / "config.yaml", world.resolved_yaml);
    write_json(dir / "manifest.json", make_manifest(world, opt.command, "train"));
  }

  MetricsTable metrics(trainer->num_entities() > 1 && !trainer->multi_agent());
  auto checkpoint = [&] {
    CheckpointMeta meta;
    meta.episodes = episodes;
    meta.world_hash = world.content_hash;
    meta.successes = successes;
    meta.checkpoint_every = static_cast<std::uint64_t>(opt.checkpoint_every);
    meta.options = options_json(opt.experiment);
    meta.experiment = experiment->save_state(*trainer);
    write_checkpoint(dir, *trainer, info, meta, joined_metrics(resumed.metrics_csv, metrics));
  };
  // A first checkpoint at once, so that a run killed before its first interval resumes too.
  if (opt.checkpoint_every > 0 && !opt.resume) checkpoint();

  const auto start = std::chrono::steady_clock::now();
  const auto every = static_cast<std::uint64_t>(opt.checkpoint_every);
  while (trainer->episode() < episodes) {
    experiment->before_episode(*trainer, trainer->episode() + 1);
    learning::EpisodeRecord r = trainer->run_episode();
    experiment->on_episode(*trainer, r, dir);
    metrics.add(r);
    successes += r.success;
    if (opt.progress)
      opt.progress(
          static_cast<std::int64_t>(r.episode + 1), static_cast<std::int64_t>(episodes),
          "steps " + std::to_string(r.steps) + " return " + learning::format_figure(r.ret));
    const std::uint64_t done = trainer->episode();
    const int sig = opt.stop ? opt.stop() : 0;
    if (sig != 0 && done < episodes) {
      checkpoint();
      throw Interrupted(sig, "stopped by " + stop_name(sig) + " after episode " +
                                 std::to_string(done) + " of " + std::to_string(episodes) +
                                 "; checkpoint written, continue with: pitch train --resume " +
                                 dir.string());
    }
    if (every > 0 && done % every == 0 && done < episodes) checkpoint();
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  write_file_atomic(dir / "metrics.csv", joined_metrics(resumed.metrics_csv, metrics));
  // One file per table, named after its first actor: a table shared by K actors (optimized
  // SARSA with beta = 1) is written once, its header saying how many acted on it; beside it,
  // the decisions made in each of its states.
  for (int t = 0; t < trainer->num_tables(); ++t) {
    learning::TableInfo table_info = info;
    table_info.actors = static_cast<std::uint32_t>(trainer->table_actors(t));
    const std::string name = experiment->table_name(trainer->table_owner(t));
    learning::save_table(dir / name, trainer->table(t), table_info);
    write_file_atomic(dir / state_visits_name(name), state_visits_text(trainer->state_visits(t)));
  }
  if (trainer->has_v()) learning::save_table(dir / "v.vtable", trainer->v(0), info);

  RunResult result;
  result.world = world.name;
  result.algo = learning::to_string(world.learning.algo);
  result.seed = world.seed;
  result.episodes = episodes;
  result.entities = static_cast<std::uint64_t>(trainer->num_entities());
  result.decisions = trainer->total_steps();
  result.successes = successes;
  result.wall_seconds = wall;
  result.decisions_per_second = wall > 0 ? static_cast<double>(trainer->total_steps()) / wall : 0.0;
  result.states = trainer->num_states();
  result.actions = trainer->num_actions();
  // A linear trainer has no table: its experiment sets table_bytes (weights and traces).
  if (trainer->num_tables() > 0)
    result.table_bytes = std::visit([](const auto& q) { return q.memory_bytes(); }, trainer->q(0));
  if (trainer->unit_tiles()) result.table_bytes += trainer->linear_learner().memory_bytes();
  experiment->finish(*trainer, result, dir);
  write_json(dir / "summary.json", to_json(result));
  remove_checkpoint_files(dir, false);  // the run is complete: summary.json is its mark
  return result;
}

}  // namespace pitch::runs
