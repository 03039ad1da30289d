// pitch CLI subcommands: each registers itself on the app and runs when selected.
#pragma once

#include <CLI/CLI.hpp>

#include <string>

namespace pitch::runs {}
namespace pitch::report {}

namespace pitch::cli {

// The subcommands are thin front ends over the run engine and the report.
using namespace pitch::runs;    // NOLINT(google-build-using-namespace)
using namespace pitch::report;  // NOLINT(google-build-using-namespace)

/// What every subcommand shares: the exit code it sets and the command line it records.
struct CliContext {
  int exit_code = 0;
  std::string command;  ///< the whole command line, for manifest.json
};

/// `pitch validate WORLD.yaml`: check a world and print its summary.
void add_validate(CLI::App& app, CliContext& ctx);
/// `pitch simulate WORLD.yaml`: physics alone with scripted drivers.
void add_simulate(CLI::App& app, CliContext& ctx);
/// `pitch train WORLD.yaml`: train a learner and write a run directory.
void add_train(CLI::App& app, CliContext& ctx);
/// `pitch eval RUN`: the greedy policy of a trained run against the optimum.
void add_eval(CLI::App& app, CliContext& ctx);
/// `pitch render RUN`: trajectories and greedy path to PNG.
void add_render(CLI::App& app, CliContext& ctx);
/// `pitch sweep SWEEP.yaml`: every (configuration, seed) job into one sweep directory.
void add_sweep(CLI::App& app, CliContext& ctx);
/// `pitch report RUN_OR_SWEEP.. --out DIR`: the decision report.
void add_report(CLI::App& app, CliContext& ctx);
/// `pitch reproduce [--quick]`: the paper's experiments and their report.
void add_reproduce(CLI::App& app, CliContext& ctx);

}  // namespace pitch::cli
