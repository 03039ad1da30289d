// `pitch simulate WORLD.yaml [--seconds T] [--seed S] [--drive idle|random|chase] [--out DIR]`
// Steps the physics alone with scripted drivers (runs::simulate_world), prints the final hash.
#include <iostream>
#include <optional>

#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/pitch/progress.h"
#include "tools/runs/output_files.h"
#include "tools/runs/request.h"

namespace pitch::cli {
namespace {

struct SimulateFlags {
  std::string world;
  std::int64_t seed = -1;
  std::string out;
  bool quiet = false;
  SimulateRequest request;
};

void run_simulate(const SimulateFlags& opt, CliContext& ctx) {
  SimulateRequest request = opt.request;
  request.world.world = opt.world;
  if (opt.seed >= 0) request.world.seed = opt.seed;
  request.options.out = opt.out;
  request.options.command = ctx.command;
  const worlds::World world = plan_simulate(request);
  std::optional<Progress> progress;  // made at the first report, which gives the total
  request.options.progress = [&](std::int64_t done, std::int64_t total) {
    if (!progress) progress.emplace("simulate " + world.name, total, "steps", opt.quiet);
    progress->update(done);
  };
  const SimulateResult result = runs::run_simulate(world, request);
  if (progress) progress->finish();
  if (!opt.quiet) std::cout << "snapshots written to " << result.dir.string() << "\n";
  std::cout << hex64(result.final_hash) << "\n";
  ctx.exit_code = kExitOk;
}

}  // namespace

void add_simulate(CLI::App& app, CliContext& ctx) {
  auto opt = std::make_shared<SimulateFlags>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "Step the physics with scripted robots; print the final state hash");
  sub->add_option("world", opt->world, "World file (YAML)")->required();
  sub->add_option("--seconds", opt->request.options.seconds, "Simulated time (default 10)")
      ->check(CLI::Range(1e-3, 1e6));
  sub->add_option("--seed", opt->seed,
                  "Seed (overrides seed); refused when the run has no randomness (noise.*, "
                  "--drive random)")
      ->check(kDecimal)
      ->check(CLI::Range(std::int64_t{0}, INT64_MAX));
  sub->add_option("--drive", opt->request.options.drive,
                  "Scripted drivers: idle, random or chase (default chase)")
      ->check(CLI::IsMember({"idle", "random", "chase"}));
  sub->add_option("--format", opt->request.options.format,
                  "Snapshot file format: csv or jsonl (default csv)")
      ->check(CLI::IsMember({"csv", "jsonl"}));
  sub->add_option("--every", opt->request.options.every,
                  "Write every N-th snapshot (default 1: all)")
      ->check(kDecimal)
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000}));
  sub->add_option("--set", opt->request.world.sets,
                  "Override a key: key.path=value (value as YAML)");
  sub->add_option("--out", opt->out, "Output directory (default runs/<world>-simulate-<seed>)");
  sub->add_flag("--quiet", opt->quiet, "No progress output");
  sub->callback([opt, &ctx] { run_simulate(*opt, ctx); });
}

}  // namespace pitch::cli
