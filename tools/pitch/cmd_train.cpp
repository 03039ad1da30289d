// `pitch train WORLD.yaml [--algo A] [--episodes N] [--seed S] [--set k=v].. [--out DIR] [--quiet]`
// Trains the world's learner episode by episode and writes the run directory.
#include <chrono>
#include <iostream>

#include "learning/table_file.h"
#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/pitch/experiment.h"
#include "tools/pitch/output_files.h"
#include "tools/pitch/progress.h"
#include "tools/pitch/run_files.h"
#include "tools/pitch/run_render.h"
#include "worlds/learner_config.h"
#include "worlds/world_loader.h"

namespace pitch::cli {
namespace {

struct TrainOptions {
  std::string world;
  std::string algo;
  std::int64_t episodes = 0;
  std::int64_t seed = -1;
  std::vector<std::string> overrides;
  std::string out;
  bool quiet = false;
  bool render = false;
  ExperimentOptions experiment;
};

/// Command-line flags become overrides, so config.yaml and error messages see them too.
std::vector<std::string> overrides_of(const TrainOptions& o) {
  std::vector<std::string> all = o.overrides;
  if (!o.algo.empty()) all.push_back("learning.algo=" + o.algo);
  if (o.episodes > 0) all.push_back("training.episodes=" + std::to_string(o.episodes));
  if (o.seed >= 0) all.push_back("seed=" + std::to_string(o.seed));
  return all;
}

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

void run_train(const TrainOptions& opt, CliContext& ctx) {
  const worlds::World world = worlds::load_world(opt.world, overrides_of(opt));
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

  const std::filesystem::path dir =
      opt.out.empty() ? default_run_dir(world.name, world.learning.algo, world.seed)
                      : std::filesystem::path(opt.out);
  prepare_run_dir(dir);
  write_file_atomic(dir / "config.yaml", world.resolved_yaml);
  write_json(dir / "manifest.json", make_manifest(world, ctx.command, "train"));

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
  if (!opt.quiet) std::cout << "run written to " << dir.string() << "\n";
  if (opt.render) {
    const auto images = render_run(dir, {});
    if (!opt.quiet) {
      std::cout << "images:\n";
      for (const auto& f : images) std::cout << "  " << f.string() << "\n";
    }
  }
  ctx.exit_code = kExitOk;
}

}  // namespace

void add_train(CLI::App& app, CliContext& ctx) {
  auto opt = std::make_shared<TrainOptions>();
  CLI::App* sub =
      app.add_subcommand("train", "Train a learner on a world and write a run directory");
  sub->add_option("world", opt->world, "World file (YAML)")->required();
  sub->add_option("--algo", opt->algo, "Learning algorithm (overrides learning.algo)")
      ->check(CLI::IsMember({"sarsa", "q-learning", "optimized-sarsa", "td0"}));
  sub->add_option("--episodes", opt->episodes, "Training episodes (overrides training.episodes)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{100'000'000}));
  sub->add_option("--seed", opt->seed, "Seed (overrides seed)")
      ->check(CLI::Range(std::int64_t{0}, INT64_MAX));
  sub->add_option("--set", opt->overrides, "Override a key: key.path=value (value as YAML)");
  sub->add_option("--out", opt->out, "Run directory (default runs/<world>-<algo>-<seed>)");
  sub->add_option("--record-episodes", opt->experiment.record_episodes,
                  "Episodes whose trajectories are written: e.g. 1,10,20,last, all or none")
      ->capture_default_str();
  sub->add_option("--placements", opt->experiment.placements,
                  "Also evaluate the greedy policy from K random placements")
      ->check(CLI::Range(0, 100000));
  sub->add_flag("--render", opt->render, "Draw the trajectories to RUN/images when done");
  sub->add_flag("--quiet", opt->quiet, "No progress output");
  sub->callback([opt, sub, &ctx] {
    opt->experiment.record_strict = sub->count("--record-episodes") > 0;
    run_train(*opt, ctx);
  });
}

}  // namespace pitch::cli
