// `pitch sweep SWEEP.yaml [--jobs N] [--out DIR] [--quiet] [--resume]`: every (configuration,
// seed) job of a sweep file into one sweep directory, on threads and, under mpirun, on ranks.
#include <iostream>

#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/runs/output_files.h"
#include "tools/runs/request.h"

namespace pitch::cli {
namespace {

struct SweepCliOptions {
  std::string file, out;
  SweepRequest request;
  bool quiet = false;
};

void run_sweep_command(const SweepCliOptions& opt, CliContext& ctx) {
  SweepRequest request = opt.request;
  request.file = opt.file;
  request.out = opt.out;
  request.options.command = ctx.command;
  if (!opt.quiet)
    request.options.log = [](const std::string& line) { std::cout << line << "\n" << std::flush; };
  const SweepResult result = run_sweep_request(request);
  const SweepOutcome& r = result.outcome;
  if (!r.writer) {
    ctx.exit_code = kExitOk;
    return;
  }
  if (!opt.quiet)
    std::cout << "sweep written to " << result.dir.string() << ": " << r.ran << " ran, "
              << r.skipped << " already finished, " << r.failed << " failed, in "
              << format_double(r.wall_seconds) << " s\n";
  ctx.exit_code = r.failed > 0 ? kExitRuntime : kExitOk;
}

}  // namespace

void add_sweep(CLI::App& app, CliContext& ctx) {
  auto opt = std::make_shared<SweepCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "sweep", "Train every (configuration, seed) job of a sweep file into one sweep directory");
  sub->add_option("sweep", opt->file, "Sweep file (YAML)")->required();
  add_jobs_option(sub, opt->request.options.jobs);
  sub->add_option("--out", opt->out, "Sweep directory (default runs/sweep-<name>)");
  sub->add_flag("--resume", opt->request.options.resume,
                "Continue an interrupted sweep, skipping finished jobs");
  sub->add_flag("--quiet", opt->quiet, "No progress output");
  sub->callback([opt, &ctx] { run_sweep_command(*opt, ctx); });
}

}  // namespace pitch::cli
