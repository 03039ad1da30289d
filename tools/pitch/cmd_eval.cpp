// `pitch eval RUN [--placements K] [--seed S] [--out DIR] [--quiet]`
// Parses the flags, evaluates the run through its kind's evaluator (runs::evaluate_run,
// tools/runs/run_eval.h), prints the report and writes eval.json.
#include <csignal>
#include <iostream>

#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/pitch/signals.h"
#include "tools/runs/request.h"

namespace pitch::cli {
namespace {

struct EvalOptions {
  std::string run, out;
  int placements = 0;
  std::int64_t seed = static_cast<std::int64_t>(kDefaultSeed);
  bool quiet = false;
};

void run_eval(const EvalOptions& opt, CliContext& ctx) {
  EvaluateRequest request;
  request.run = opt.run;
  request.placements = opt.placements;
  request.seed = static_cast<std::uint64_t>(opt.seed);
  request.out = opt.out;
  // SIGINT / SIGTERM end a long evaluation between placements: nothing is written, exit
  // 130 / 143 (docs/cli.md), as a stopped training does.
  request.stop = [] { return stop_signal().load() != 0; };
  install_stop_handlers();
  EvaluateOutcome outcome;
  try {
    outcome = run_evaluate(request);
  } catch (...) {
    remove_stop_handlers();
    throw;
  }
  remove_stop_handlers();
  // A signal during any evaluation writes nothing; one that ended the placements early says
  // how far they got.
  if (const int sig = stop_signal().load(); sig != 0) {
    std::cerr << "pitch: eval stopped by " << (sig == SIGINT ? "SIGINT" : "SIGTERM");
    if (outcome.eval.stopped)
      std::cerr << " after " << outcome.eval.done << " of " << opt.placements << " placements";
    std::cerr << "; nothing written\n";
    ctx.exit_code = exit_code_for_signal(sig);
    return;
  }
  if (!opt.quiet)
    std::cout << outcome.eval.report << "written to " << outcome.written.string() << "\n";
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
      ->check(CLI::Range(0, static_cast<int>(kMaxPlacements)));
  sub->add_option("--seed", opt->seed, "Seed of the placements and tie-breaking (default 1)")
      ->check(kDecimal)
      ->check(CLI::Range(std::int64_t{0}, INT64_MAX));
  sub->add_option("--out", opt->out,
                  "Directory for eval.json (default RUN); absent, empty or an earlier eval's");
  sub->add_flag("--quiet", opt->quiet, "Print nothing");
  sub->callback([opt, &ctx] { run_eval(*opt, ctx); });
}

}  // namespace pitch::cli
