// `pitch reproduce [--quick] [--out DIR] [--quiet] [--jobs N]`: the paper's experiments, one
// sweep file each under worlds/sweeps/, then the decision report over all of them.
#include <chrono>
#include <filesystem>
#include <iostream>
#include <map>
#include <vector>

#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/report/report_document.h"
#include "tools/runs/output_files.h"
#include "tools/runs/sweep_run.h"
#include "worlds/sweep_loader.h"

namespace pitch::cli {
namespace {

namespace fs = std::filesystem;

/// The paper's experiments: one sweep file each (worlds/sweeps/), in report order. A sweep
/// whose file is missing (an experiment not yet written) is skipped with a note.
const char* const kReproduceSweeps[] = {
    "ball_finding.yaml",           // section 4.1: 402 vs 1602 areas, SARSA vs optimized SARSA
    "ball_finding_unshaped.yaml",  // section 4.1 with the paper's rewards alone (SARSA)
    "shoot_vs_keeper.yaml",        // section 4.2: single-agent confrontation
    "confrontation_2v2.yaml",      // section 4.3: SARSA vs optimized SARSA in team play
    "keepaway_3v2.yaml",           // the keepaway task the paper builds on (SARSA(lambda))
};

struct ReproduceOptions {
  bool quick = false;
  std::string out = "runs/reproduce";
  std::string sweeps;  ///< the folder of sweep files
  bool quiet = false;
  int jobs = 0;
};

fs::path sweeps_dir(const ReproduceOptions& o) {
  if (!o.sweeps.empty()) return o.sweeps;
  if (fs::is_directory("worlds/sweeps")) return "worlds/sweeps";
  return fs::path(PITCH_SOURCE_DIR) / "worlds" / "sweeps";
}

void run_reproduce(const ReproduceOptions& o, CliContext& ctx) {
  const auto start = std::chrono::steady_clock::now();
  const fs::path dir = sweeps_dir(o);
  std::error_code ec;
  const fs::file_status dir_status = fs::status(dir, ec);  // a symlink loop: an error code
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw UsageError(dir.string() + ": cannot read the sweep folder: " + ec.message());
  if (!fs::is_directory(dir_status))
    throw UsageError(dir.string() + ": no sweep folder (use --sweeps)");
  const fs::path out(o.out);
  ReportOptions report;
  report.out = out / "report";
  report.quiet = o.quiet;
  report.quick = o.quick;
  // Every sweep file is loaded and checked before anything is written.
  std::vector<worlds::Sweep> sweeps;
  for (const char* name : kReproduceSweeps) {
    const fs::path file = dir / name;
    const fs::file_status st = fs::status(file, ec);
    if (ec && ec != std::errc::no_such_file_or_directory)
      throw UsageError(file.string() + ": cannot read the sweep file: " + ec.message());
    if (fs::exists(st) && !fs::is_regular_file(st))
      throw UsageError(file.string() + ": not a regular file (a sweep file is needed)");
    if (!fs::exists(st)) {
      if (!o.quiet) std::cout << "reproduce: " << file.string() << " not found, skipped\n";
      continue;
    }
    worlds::Sweep sweep = worlds::load_sweep(file.string());
    if (o.quick) sweep = worlds::quick_variant(sweep);
    check_sweep_names(sweep);
    sweeps.push_back(std::move(sweep));
  }
  if (sweeps.empty()) throw UsageError(dir.string() + ": none of the paper's sweep files");
  // Every output name found before the first job runs: two sweeps of one name would share a
  // folder, and one named like the report's folder would collide with it.
  std::map<std::string, std::string> folder_of;  // output folder name -> sweep file
  for (const worlds::Sweep& sweep : sweeps) {
    const std::string folder = sweep.name + (o.quick ? "-quick" : "");
    if (folder == report.out.filename().string())
      throw UsageError(sweep.path + ": name '" + sweep.name + "' would write into " +
                       (out / folder).string() + ", the report's folder; rename the sweep");
    const auto [it, fresh] = folder_of.emplace(folder, sweep.path);
    if (!fresh)
      throw UsageError(sweep.path + ": name '" + sweep.name + "' is also the name of " +
                       it->second + " (both would write into " + (out / folder).string() +
                       "); rename one");
  }
  for (const worlds::Sweep& sweep : sweeps) {
    const fs::path sweep_out = out / (sweep.name + (o.quick ? "-quick" : ""));
    const std::string why = output_dir_problem(sweep_out, "sweep");
    if (!why.empty() && !fs::exists(sweep_out / "sweep.json"))
      throw UsageError(sweep_out.string() + ": " + why);
  }
  {
    const std::string why = output_dir_problem(report.out, "report");
    if (!why.empty()) throw UsageError(report.out.string() + ": " + why);
  }
  int failed = 0;
  for (const worlds::Sweep& sweep : sweeps) {
    SweepOptions so;
    so.out = out / (sweep.name + (o.quick ? "-quick" : ""));
    so.jobs = o.jobs;
    if (!o.quiet) so.log = [](const std::string& line) { std::cout << line << "\n" << std::flush; };
    so.resume = true;  // a rerun continues where an interrupted one stopped
    so.command = ctx.command;
    const SweepOutcome r = run_sweep(sweep, so);
    if (!r.writer) {
      ctx.exit_code = kExitOk;
      return;  // an MPI rank other than 0: rank 0 writes the report
    }
    failed += r.failed;
    report.inputs.push_back(so.out);
  }
  if (report.inputs.empty()) throw UsageError(dir.string() + ": none of the paper's sweep files");
  write_report(report);
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.quiet)
    std::cout << "reproduce: report written to " << (report.out / "report.md").string() << " in "
              << format_double(secs) << " s\n";
  ctx.exit_code = failed > 0 ? kExitRuntime : kExitOk;
}

}  // namespace

void add_reproduce(CLI::App& app, CliContext& ctx) {
  auto opt = std::make_shared<ReproduceOptions>();
  CLI::App* sub = app.add_subcommand(
      "reproduce", "Run the paper's experiments (one sweep each) and write the decision report");
  sub->add_flag("--quick", opt->quick, "Fewer seeds and episodes (each sweep's quick: section)");
  sub->add_option("--out", opt->out, "Output folder (sweeps and report/)")->capture_default_str();
  sub->add_option("--sweeps", opt->sweeps, "Folder of the sweep files (default worlds/sweeps)");
  add_jobs_option(sub, opt->jobs);
  sub->add_flag("--quiet", opt->quiet, "No progress output");
  sub->callback([opt, &ctx] { run_reproduce(*opt, ctx); });
}

}  // namespace pitch::cli
