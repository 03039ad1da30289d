// pitch CLI subcommands: each registers itself on the app and runs when selected.
#pragma once

#include <CLI/CLI.hpp>

#include <charconv>
#include <cstdint>
#include <string>

namespace pitch::runs {}
namespace pitch::report {}
namespace pitch::check {}

namespace pitch::cli {

// The subcommands are thin front ends over the run engine and the report.
using namespace pitch::runs;    // NOLINT(google-build-using-namespace)
using namespace pitch::report;  // NOLINT(google-build-using-namespace)
using namespace pitch::check;   // NOLINT(google-build-using-namespace)

/// A whole number written in plain decimal digits that fits an int64 (CLI11 2.1 alone takes
/// 0x10 and 010 as 16 and 8, and clamps 2^64 silently).
inline const CLI::Validator kDecimal(
    [](std::string& text) -> std::string {
      std::int64_t value = 0;
      const char* end = text.data() + text.size();
      const auto [ptr, ec] = std::from_chars(text.data(), end, value);
      if (text.empty() || ec != std::errc() || ptr != end || (text.size() > 1 && text[0] == '0') ||
          text[0] == '+')
        return "'" + text + "' is not a whole number in plain decimal digits within [" +
               std::to_string(INT64_MIN) + ", " + std::to_string(INT64_MAX) + "]";
      return "";
    },
    "INT");

/// `--jobs N` (1 to 1024 worker threads) of the commands that run many trainings.
inline CLI::Option* add_jobs_option(CLI::App* sub, int& jobs) {
  return sub->add_option("--jobs", jobs, "Worker threads (default: the number of cores)")
      ->check(kDecimal)
      ->check(CLI::Range(1, 1024));
}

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
/// `pitch check CHECKS.yaml...`: train checks and test their expectations.
void add_check(CLI::App& app, CliContext& ctx);
/// `pitch diff RUN_A RUN_B`: what differs between two runs.
void add_diff(CLI::App& app, CliContext& ctx);
/// `pitch reproduce [--quick]`: the paper's experiments and their report.
void add_reproduce(CLI::App& app, CliContext& ctx);

}  // namespace pitch::cli
