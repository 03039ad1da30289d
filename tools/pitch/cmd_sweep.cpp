// `pitch sweep SWEEP.yaml [--jobs N] [--out DIR] [--quiet] [--resume]`: every (configuration,
// seed) job of a sweep file into one sweep directory, on threads and, under mpirun, on ranks.
#include <iostream>

#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/runs/output_files.h"
#include "tools/runs/sweep_run.h"
#include "worlds/sweep_loader.h"

namespace pitch::cli {
namespace {

struct SweepCliOptions {
  std::string file;
  SweepOptions run;
  std::string out;
  bool quiet = false;
};

void run_sweep_command(SweepCliOptions& opt, CliContext& ctx) {
  const worlds::Sweep sweep = worlds::load_sweep(opt.file);
  check_sweep_names(sweep);  // its name becomes the default directory
  opt.run.out = opt.out.empty() ? std::filesystem::path("runs") / ("sweep-" + sweep.name)
                                : std::filesystem::path(opt.out);
  opt.run.command = ctx.command;
  if (!opt.quiet)
    opt.run.log = [](const std::string& line) { std::cout << line << "\n" << std::flush; };
  const SweepOutcome r = run_sweep(sweep, opt.run);
  if (!r.writer) {
    ctx.exit_code = kExitOk;
    return;
  }
  if (!opt.quiet)
    std::cout << "sweep written to " << opt.run.out.string() << ": " << r.ran << " ran, "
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
  add_jobs_option(sub, opt->run.jobs);
  sub->add_option("--out", opt->out, "Sweep directory (default runs/sweep-<name>)");
  sub->add_flag("--resume", opt->run.resume,
                "Continue an interrupted sweep, skipping finished jobs");
  sub->add_flag("--quiet", opt->quiet, "No progress output");
  sub->callback([opt, &ctx] { run_sweep_command(*opt, ctx); });
}

}  // namespace pitch::cli
