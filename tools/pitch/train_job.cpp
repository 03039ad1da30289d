// One training job: a loaded world trained into a run directory (used by `pitch train` and
// `pitch sweep`). Everything is validated before the run directory is touched.
#include "tools/pitch/train_job.h"

#include <chrono>

#include "learning/table_file.h"
#include "tools/pitch/cli_error.h"
#include "tools/pitch/output_files.h"
#include "tools/pitch/progress.h"
#include "tools/pitch/run_files.h"
#include "worlds/learner_config.h"

namespace pitch::cli {
namespace {

std::string table_name(int entity) {
  return entity == 0 ? std::string("q.qtable") : "q_entity" + std::to_string(entity) + ".qtable";
}

learning::TableInfo table_info(const learning::LearnerConfig& c, const worlds::World& w) {
  learning::TableInfo info;
  info.algorithm = c.algo;
  info.alpha = c.alpha.start();
  info.gamma = c.gamma;
  info.epsilon = c.epsilon.start();
  info.beta = c.beta;
  info.world_hash = w.content_hash;
  return info;
}

}  // namespace

nlohmann::json train_world(const worlds::World& world, const TrainJob& opt) {
  const auto experiment = make_experiment(world, opt.experiment);
  parse_episode_list(opt.experiment.record_episodes,
                     static_cast<std::uint64_t>(world.training.episodes),
                     !opt.experiment.record_strict);  // fail before writing anything
  learning::LearnerConfig config;
  try {
    config = worlds::to_learner_config(world.learning);
    learning::validate(config);
  } catch (const std::invalid_argument& e) {
    throw UsageError(world.path + ": learning: " + e.what());
  }
  std::unique_ptr<learning::Trainer> trainer;
  try {
    trainer = std::make_unique<learning::Trainer>(config, experiment->factory(), world.seed);
  } catch (const learning::TableTooLarge& e) {
    throw UsageError(world.path + ": learning.max_table_mb: " + e.what());
  }

  const std::filesystem::path& dir = opt.out;
  prepare_run_dir(dir);
  write_file_atomic(dir / "config.yaml", world.resolved_yaml);
  write_json(dir / "manifest.json", make_manifest(world, opt.command, "train"));

  const auto episodes = static_cast<std::uint64_t>(world.training.episodes);
  MetricsTable metrics(trainer->num_entities() > 1);
  Progress progress("train " + world.name, static_cast<std::int64_t>(episodes), "episodes",
                    opt.quiet);
  std::uint64_t successes = 0;
  const auto start = std::chrono::steady_clock::now();
  trainer->train(episodes, [&](const learning::EpisodeRecord& record) {
    learning::EpisodeRecord r = record;
    experiment->on_episode(*trainer, r, dir);
    metrics.add(r);
    successes += r.success;
    progress.update(static_cast<std::int64_t>(r.episode + 1),
                    "steps " + std::to_string(r.steps) + " return " + format_double(r.ret));
  });
  progress.finish();
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  write_file_atomic(dir / "metrics.csv", metrics.csv());
  const learning::TableInfo info = table_info(config, world);
  for (int i = 0; i < trainer->num_entities(); ++i)
    learning::save_table(dir / table_name(i), trainer->q(i), info);
  if (trainer->has_v()) learning::save_table(dir / "v.vtable", trainer->v(0), info);

  nlohmann::json summary = {
      {"world", world.name},
      {"algo", world.learning.algo},
      {"seed", world.seed},
      {"episodes", episodes},
      {"entities", trainer->num_entities()},
      {"decisions", trainer->total_steps()},
      {"physics_steps", 0},
      {"successes", successes},
      {"wall_seconds", wall},
      {"decisions_per_second", wall > 0 ? trainer->total_steps() / wall : 0.0},
      {"states", trainer->num_states()},
      {"actions", trainer->num_actions()},
      {"table_bytes", std::visit([](const auto& q) { return q.memory_bytes(); }, trainer->q(0))}};
  experiment->finish(*trainer, summary, dir);
  write_json(dir / "summary.json", summary);
  return summary;
}

}  // namespace pitch::cli
