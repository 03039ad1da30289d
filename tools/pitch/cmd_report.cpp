// `pitch report RUN_OR_SWEEP... --out DIR [--quiet]`: the decision report of runs and sweeps.
#include <iostream>

#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/report/report_document.h"

namespace pitch::cli {

void add_report(CLI::App& app, CliContext& ctx) {
  auto opt = std::make_shared<ReportOptions>();
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto out = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "report", "Write the decision report (curves, comparisons, tests, recommendation)");
  sub->add_option("inputs", *inputs, "Run or sweep directories")->required();
  sub->add_option("--out", *out, "Report directory")->required();
  sub->add_flag("--quiet", opt->quiet, "No progress output");
  sub->callback([opt, inputs, out, &ctx] {
    opt->inputs.assign(inputs->begin(), inputs->end());
    opt->out = *out;
    write_report(*opt);
    if (!opt->quiet) std::cout << "report written to " << (opt->out / "report.md").string() << "\n";
    ctx.exit_code = kExitOk;
  });
}

}  // namespace pitch::cli
