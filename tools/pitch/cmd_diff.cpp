// `pitch diff RUN_A RUN_B [--out DIR]`: what differs between two runs of one kind; exit 0 when
// identical, 1 when they differ, 2 for bad input.
#include <iostream>

#include "tools/check/run_diff.h"
#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"

namespace pitch::cli {

void add_diff(CLI::App& app, CliContext& ctx) {
  auto a = std::make_shared<std::string>();
  auto b = std::make_shared<std::string>();
  auto out = std::make_shared<std::string>();
  CLI::App* sub = app.add_subcommand(
      "diff", "Compare two runs: config keys, per-episode figures, greedy paths, tables");
  sub->add_option("run_a", *a, "Run directory A")->required();
  sub->add_option("run_b", *b, "Run directory B")->required();
  sub->add_option("--out", *out, "Directory for the overlay image of both greedy paths");
  sub->callback([a, b, out, &ctx] {
    const RunDiff d = diff_runs(*a, *b, *out);
    if (d.identical) {
      std::cout << "identical: " << *a << " and " << *b
                << " (config, metrics, figures, greedy path and table; wall-clock figures aside)\n";
    } else {
      for (const auto& line : d.lines) std::cout << line << "\n";
    }
    for (const auto& i : d.images) std::cout << "image: " << i.string() << "\n";
    ctx.exit_code = d.identical ? kExitOk : kExitRuntime;
  });
}

}  // namespace pitch::cli
