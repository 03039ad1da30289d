// `pitch reproduce [--quick] [--out DIR] [--quiet] [--jobs N]`: the paper's experiments, one
// sweep file each under worlds/sweeps/, then the decision report over all of them.
#include <chrono>
#include <iostream>

#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/report/report_document.h"
#include "tools/runs/output_files.h"
#include "tools/runs/reproduce.h"

namespace pitch::cli {
namespace {

struct ReproduceOptions {
  ReproduceRequest request;
  std::string out = ReproduceRequest{}.out.string();
  std::string sweeps;
  bool quiet = false;
};

/// Plans (everything checked before anything is written), runs the paper's sweeps, then
/// writes the decision report over them.
void run_reproduce_command(const ReproduceOptions& o, CliContext& ctx) {
  const auto start = std::chrono::steady_clock::now();
  ReproduceRequest request = o.request;
  request.out = o.out;
  request.sweeps = o.sweeps;
  request.command = ctx.command;
  if (!o.quiet)
    request.log = [](const std::string& line) { std::cout << line << "\n" << std::flush; };
  const ReproducePlan plan = plan_reproduce(request);
  const ReproduceOutcome outcome = run_reproduce(plan, request);
  if (!outcome.writer) {
    ctx.exit_code = kExitOk;
    return;  // an MPI rank other than 0: rank 0 writes the report
  }
  ReportOptions report;
  report.out = plan.report;
  report.quiet = o.quiet;
  report.quick = request.quick;
  report.inputs = outcome.inputs;
  write_report(report);
  const double secs =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (!o.quiet)
    std::cout << "reproduce: report written to " << (report.out / "report.md").string() << " in "
              << format_double(secs) << " s\n";
  ctx.exit_code = outcome.failed > 0 ? kExitRuntime : kExitOk;
}

}  // namespace

void add_reproduce(CLI::App& app, CliContext& ctx) {
  auto opt = std::make_shared<ReproduceOptions>();
  CLI::App* sub = app.add_subcommand(
      "reproduce", "Run the paper's experiments (one sweep each) and write the decision report");
  sub->add_flag("--quick", opt->request.quick,
                "Fewer seeds and episodes (each sweep's quick: section)");
  sub->add_option("--out", opt->out, "Output folder (sweeps and report/)")->capture_default_str();
  sub->add_option("--sweeps", opt->sweeps, "Folder of the sweep files (default worlds/sweeps)");
  add_jobs_option(sub, opt->request.jobs);
  sub->add_flag("--quiet", opt->quiet, "No progress output");
  sub->callback([opt, &ctx] { run_reproduce_command(*opt, ctx); });
}

}  // namespace pitch::cli
