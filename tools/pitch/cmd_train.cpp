// `pitch train WORLD.yaml [--algo A] [--episodes N] [--seed S] [--set k=v].. [--out DIR] [--quiet]`
// `pitch train --resume RUN [--checkpoint-every K] [--quiet]`
// Trains the world's learner episode by episode and writes the run directory.
#include <iostream>

#include "learning/algorithm.h"
#include "learning/learner_defaults.h"
#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/pitch/progress.h"
#include "tools/pitch/signals.h"
#include "tools/report/run_render.h"
#include "tools/runs/experiment.h"
#include "tools/runs/output_files.h"
#include "tools/runs/train_job.h"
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
  std::int64_t checkpoint_every = -1;
  std::string resume;
  ExperimentOptions experiment;
};

/// Command-line flags become overrides, so config.yaml and error messages see them too; an error
/// in one names its flag (`--episodes: training.episodes: ...`).
std::vector<worlds::Override> overrides_of(const TrainOptions& o) {
  std::vector<worlds::Override> all;
  for (const auto& s : o.overrides) all.push_back(worlds::Override::set(s));
  if (!o.algo.empty()) all.push_back(worlds::Override::flag("--algo", "learning.algo=" + o.algo));
  if (o.episodes > 0)
    all.push_back(
        worlds::Override::flag("--episodes", "training.episodes=" + std::to_string(o.episodes)));
  if (o.seed >= 0)
    all.push_back(worlds::Override::flag("--seed", "seed=" + std::to_string(o.seed)));
  return all;
}

void run_train(const TrainOptions& opt, CliContext& ctx) {
  TrainJob job;
  worlds::World world;
  if (!opt.resume.empty()) {
    job.out = opt.resume;
    job.resume = true;
    world = worlds::load_world((job.out / "config.yaml").string(), {});
  } else {
    world = worlds::load_world_labelled(opt.world, overrides_of(opt));
    job.out =
        opt.out.empty()
            ? default_run_dir(world.name, std::string(learning::to_string(world.learning.algo)),
                              world.seed)
            : std::filesystem::path(opt.out);
  }
  job.experiment = opt.experiment;
  job.command = ctx.command;
  Progress progress("train " + world.name, world.training.episodes, "episodes", opt.quiet);
  job.progress = [&progress](std::int64_t done, std::int64_t, const std::string& note) {
    progress.update(done, note);
  };
  job.checkpoint_every = opt.checkpoint_every;
  // SIGINT / SIGTERM: finish the episode, checkpoint, exit 130 / 143 (docs/reliability.md).
  install_stop_handlers();
  job.stop = [] { return stop_signal().load(); };
  if (!job.resume) {
    try {  // the flag's own check, before anything is written
      runs::parse_episode_list(job.experiment.record_episodes,
                               static_cast<std::uint64_t>(world.training.episodes),
                               !job.experiment.record_strict);
    } catch (const runs::InputError& e) {
      throw UsageError(std::string("--record-episodes: ") + e.what());
    }
  }
  try {
    train_world(world, job);
  } catch (const runs::Interrupted& e) {
    progress.finish();
    remove_stop_handlers();
    std::cerr << "pitch: " << e.what() << "\n";
    ctx.exit_code = exit_code_for_signal(e.signal());
    return;
  }
  progress.finish();
  remove_stop_handlers();
  if (!opt.quiet) std::cout << "run written to " << job.out.string() << "\n";
  if (opt.render) {
    const auto images = render_run(job.out, {});
    if (!opt.quiet) {
      std::cout << "images:\n";
      for (const auto& f : images) std::cout << "  " << f.string() << "\n";
    }
  }
  ctx.exit_code = kExitOk;
}

/// The spellings --algo takes (learning's one table).
std::vector<std::string> algo_choices() {
  std::vector<std::string> names;
  for (const auto& n : learning::algorithm_names()) names.emplace_back(n.name);
  return names;
}

}  // namespace

void add_train(CLI::App& app, CliContext& ctx) {
  auto opt = std::make_shared<TrainOptions>();
  CLI::App* sub =
      app.add_subcommand("train", "Train a learner on a world and write a run directory");
  sub->add_option("world", opt->world, "World file (YAML); not with --resume");
  sub->add_option("--algo", opt->algo, "Learning algorithm (overrides learning.algo)")
      ->check(CLI::IsMember(algo_choices()));
  sub->add_option("--episodes", opt->episodes, "Training episodes (overrides training.episodes)")
      ->check(kDecimal)
      ->check(CLI::Range(std::int64_t{1}, learning::kMaxEpisodes));
  sub->add_option("--seed", opt->seed, "Seed (overrides seed)")
      ->check(kDecimal)
      ->check(CLI::Range(std::int64_t{0}, INT64_MAX));
  sub->add_option("--set", opt->overrides, "Override a key: key.path=value (value as YAML)");
  sub->add_option("--out", opt->out, "Run directory (default runs/<world>-<algo>-<seed>)");
  sub->add_option("--record-episodes", opt->experiment.record_episodes,
                  "Episodes whose trajectories are written: e.g. 1,10,20,last, all or none")
      ->capture_default_str();
  sub->add_option("--placements", opt->experiment.placements,
                  "Also evaluate the greedy policy from K random placements")
      ->check(kDecimal)
      ->check(CLI::Range(0, 100000));
  sub->add_option("--checkpoint-every", opt->checkpoint_every,
                  "Checkpoint every K episodes (overrides training.checkpoint_every; 0: none)")
      ->check(kDecimal)
      ->check(CLI::Range(std::int64_t{0}, learning::kMaxEpisodes));
  sub->add_option("--resume", opt->resume,
                  "Continue the run directory RUN from its last checkpoint (no world, no options "
                  "but --checkpoint-every, --quiet, --render)");
  sub->add_flag("--render", opt->render, "Draw the trajectories to RUN/images when done");
  sub->add_flag("--quiet", opt->quiet, "No progress output");
  sub->callback([opt, sub, &ctx] {
    opt->experiment.record_strict = sub->count("--record-episodes") > 0;
    if (opt->resume.empty() && opt->world.empty())
      throw UsageError("train: a world file is required (or --resume RUN)");
    if (!opt->resume.empty()) {
      for (const char* o : {"world", "--algo", "--episodes", "--seed", "--set", "--out",
                            "--record-episodes", "--placements"})
        if (sub->count(o) > 0)
          throw UsageError(std::string("train --resume: ") + o +
                           " cannot be changed on resume (the run's config.yaml and checkpoint "
                           "decide)");
    }
    run_train(*opt, ctx);
  });
}

}  // namespace pitch::cli
