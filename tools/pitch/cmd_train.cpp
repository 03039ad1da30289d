// `pitch train WORLD.yaml [--algo A] [--episodes N] [--seed S] [--set k=v].. [--out DIR] [--quiet]`
// `pitch train --resume RUN [--checkpoint-every K] [--quiet]`
// Trains the world's learner episode by episode and writes the run directory.
#include <iostream>

#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/pitch/progress.h"
#include "tools/pitch/signals.h"
#include "tools/report/run_render.h"
#include "tools/runs/request.h"

namespace pitch::cli {
namespace {

/// The flags as parsed; the callback turns those given into the request.
struct TrainOptions {
  TrainRequest request;
  std::string world, algo, out, resume, record_episodes;
  std::int64_t episodes = 0;
  std::int64_t seed = 0;
  std::int64_t placements = 0;
  std::int64_t checkpoint_every = 0;
  bool quiet = false;
  bool render = false;
};

void run_train(const TrainOptions& opt, CliContext& ctx) {
  TrainPlan plan = plan_train(opt.request);
  Progress progress("train " + plan.world.name, plan.world.training.episodes, "episodes",
                    opt.quiet);
  plan.job.progress = [&progress](std::int64_t done, std::int64_t, const std::string& note) {
    progress.update(done, note);
  };
  // SIGINT / SIGTERM: finish the episode (or stop the final evaluation), checkpoint, exit 130 /
  // 143 (docs/reliability.md).
  install_stop_handlers();
  plan.job.stop = [] { return stop_signal().load(); };
  try {
    runs::run_train(plan);
  } catch (const runs::Interrupted& e) {
    progress.finish();
    remove_stop_handlers();
    std::cerr << "pitch: " << e.what() << "\n";
    ctx.exit_code = exit_code_for_signal(e.signal());
    return;
  }
  progress.finish();
  remove_stop_handlers();
  if (!opt.quiet) std::cout << "run written to " << plan.job.out.string() << "\n";
  if (opt.render) {
    const auto images = render_run(plan.job.out, {});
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
  sub->add_option("world", opt->world, "World file (YAML); not with --resume");
  sub->add_option("--algo", opt->algo, "Learning algorithm (overrides learning.algo)")
      ->check(CLI::IsMember(algorithm_choices()));
  sub->add_option("--episodes", opt->episodes, "Training episodes (overrides training.episodes)")
      ->check(kDecimal)
      ->check(CLI::Range(std::int64_t{1}, kMaxEpisodes));
  sub->add_option("--seed", opt->seed, "Seed (overrides seed)")
      ->check(kDecimal)
      ->check(CLI::Range(std::int64_t{0}, INT64_MAX));
  sub->add_option("--set", opt->request.world.sets,
                  "Override a key: key.path=value (value as YAML)");
  sub->add_option("--out", opt->out, "Run directory (default runs/<world>-<algo>-<seed>)");
  sub->add_option("--record-episodes", opt->record_episodes,
                  "Episodes whose trajectories are written: e.g. 1,10,20,last, all or none")
      ->default_str(ExperimentOptions{}.record_episodes);
  sub->add_option("--placements", opt->placements,
                  "Also evaluate the greedy policy from K random placements (overrides "
                  "evaluation.placements)")
      ->check(kDecimal)
      ->check(CLI::Range(std::int64_t{0}, kMaxPlacements));
  sub->add_option("--checkpoint-every", opt->checkpoint_every,
                  "Checkpoint every K episodes (overrides training.checkpoint_every; 0: none)")
      ->check(kDecimal)
      ->check(CLI::Range(std::int64_t{0}, kMaxEpisodes));
  sub->add_option("--resume", opt->resume,
                  "Continue the run directory RUN from its last checkpoint (no world, no options "
                  "but --checkpoint-every, --quiet, --render)");
  sub->add_flag("--render", opt->render, "Draw the trajectories to RUN/images when done");
  sub->add_flag("--quiet", opt->quiet, "No progress output");
  sub->callback([opt, sub, &ctx] {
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
    TrainRequest& r = opt->request;
    r.world.world = opt->world;
    if (sub->count("--algo") > 0) r.world.algo = opt->algo;
    if (sub->count("--episodes") > 0) r.world.episodes = opt->episodes;
    if (sub->count("--seed") > 0) r.world.seed = opt->seed;
    if (sub->count("--placements") > 0) r.world.placements = opt->placements;
    if (sub->count("--record-episodes") > 0) r.record_episodes = opt->record_episodes;
    if (sub->count("--checkpoint-every") > 0) r.checkpoint_every = opt->checkpoint_every;
    r.out = opt->out;
    r.resume = opt->resume;
    r.command = ctx.command;
    run_train(*opt, ctx);
  });
}

}  // namespace pitch::cli
