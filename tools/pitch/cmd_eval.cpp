// `pitch eval RUN [--placements K] [--seed S] [--out DIR] [--quiet]`
// Parses the flags, evaluates the run through its kind's evaluator (runs::evaluate_run,
// tools/runs/run_eval.h), prints the report and writes eval.json.
#include <csignal>
#include <iostream>

#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/pitch/signals.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_eval.h"
#include "tools/runs/run_files.h"
#include "tools/runs/run_reader.h"

namespace pitch::cli {
namespace {

struct EvalOptions {
  std::string run;
  int placements = 0;
  std::int64_t seed = 1;
  std::string out;
  bool quiet = false;
};

void run_eval(const EvalOptions& opt, CliContext& ctx) {
  const RunFiles run = read_run(opt.run);
  // SIGINT / SIGTERM end a long evaluation between placements: nothing is written, exit
  // 130 / 143 (docs/cli.md), as a stopped training does.
  runs::EvalRequest request;
  request.placements = opt.placements;
  request.seed = static_cast<std::uint64_t>(opt.seed);
  request.stop = [] { return stop_signal().load() != 0; };
  install_stop_handlers();
  runs::EvalOutcome outcome;
  try {
    outcome = runs::evaluate_run(run, request);
  } catch (...) {
    remove_stop_handlers();
    throw;
  }
  remove_stop_handlers();
  // A signal during any evaluation writes nothing; one that ended the placements early says
  // how far they got.
  if (const int sig = stop_signal().load(); sig != 0) {
    std::cerr << "pitch: eval stopped by " << (sig == SIGINT ? "SIGINT" : "SIGTERM");
    if (outcome.stopped)
      std::cerr << " after " << outcome.done << " of " << opt.placements << " placements";
    std::cerr << "; nothing written\n";
    ctx.exit_code = exit_code_for_signal(sig);
    return;
  }
  const nlohmann::json& result = outcome.result;
  const std::string& report = outcome.report;
  namespace fs = std::filesystem;
  const fs::path out = opt.out.empty() ? run.dir : fs::path(opt.out);
  std::error_code ec;
  const bool into_run = opt.out.empty() || fs::equivalent(out, run.dir, ec);
  // Another directory follows the one output-directory rule (an eval directory of its own).
  if (!into_run) prepare_output_dir(out, "eval");
  write_json(out / "eval.json", result);
  if (!into_run) {
    nlohmann::json manifest = directory_manifest("eval");
    manifest["run"] = run.dir.string();
    write_json(out / kManifestFile, manifest);
  }
  if (!opt.quiet) std::cout << report << "written to " << (out / "eval.json").string() << "\n";
  ctx.exit_code = kExitOk;
}

}  // namespace

void add_eval(CLI::App& app, CliContext& ctx) {
  auto opt = std::make_shared<EvalOptions>();
  CLI::App* sub =
      app.add_subcommand("eval", "Follow a run's greedy policy; steps against the optimum");
  sub->add_option("run", opt->run, "Run directory (from pitch train)")->required();
  sub->add_option("--placements", opt->placements, "Also from K seeded random placements")
      ->check(kDecimal)
      ->check(CLI::Range(0, 100000));
  sub->add_option("--seed", opt->seed, "Seed of the placements and tie-breaking (default 1)")
      ->check(kDecimal)
      ->check(CLI::Range(std::int64_t{0}, INT64_MAX));
  sub->add_option("--out", opt->out,
                  "Directory for eval.json (default RUN); absent, empty or an earlier eval's");
  sub->add_flag("--quiet", opt->quiet, "Print nothing");
  sub->callback([opt, &ctx] { run_eval(*opt, ctx); });
}

}  // namespace pitch::cli
