// `pitch check CHECKS.yaml... [--jobs N] [--junit FILE] [--update-golden] [--out DIR] [--quiet]`:
// trains every check of the check files and prints one line per expectation; exit 0 when all
// hold, 1 when one fails, 2 for bad input (docs/checks.md).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iostream>

#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/check/check_run.h"
#include "tools/check/junit.h"
#include "tools/runs/output_files.h"
#include "worlds/check_loader.h"

namespace pitch::cli {
namespace {

namespace fs = std::filesystem;

struct CheckCliOptions {
  std::vector<std::string> files;
  CheckOptions run;
  std::string out = "runs/check";
  std::string junit;
  bool quiet = false;
};

std::string utc_timestamp() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%S", &tm);
  return buf;
}

std::string hostname() {
  char buf[256] = {};
  if (gethostname(buf, sizeof buf - 1) != 0) return "localhost";
  return buf;
}

void run_check_command(CheckCliOptions& opt, CliContext& ctx) {
  // One sweep after another: MPI can be started once per process, so not under mpirun.
  if (std::getenv("OMPI_COMM_WORLD_SIZE") != nullptr)
    throw UsageError("pitch check runs on one machine (--jobs threads), not under mpirun");
  // Everything is read and checked before the first file is written.
  std::vector<worlds::CheckFile> files;
  for (const auto& f : opt.files) files.push_back(worlds::load_checks(f));
  if (!opt.junit.empty()) {
    const fs::path junit(opt.junit);
    const fs::path dir = junit.parent_path().empty() ? fs::path(".") : junit.parent_path();
    if (fs::is_directory(junit))
      throw UsageError("--junit " + opt.junit + ": is a directory (expected a file name)");
    if (!fs::is_directory(dir))
      throw UsageError("--junit " + opt.junit + ": no such directory " + dir.string());
  }
  opt.run.out = opt.out;
  opt.run.command = ctx.command;
  if (!opt.quiet)
    opt.run.log = [](const std::string& line) { std::cerr << line << "\n" << std::flush; };
  const CheckReport report = run_checks(files, opt.run);
  int failed = 0;
  for (const auto& o : report.outcomes) {
    failed += !o.passed;
    std::cout << outcome_line(o) << "\n";
    if (!o.passed) {
      for (const auto& d : o.details) std::cout << "     " << d << "\n";
      for (const auto& i : o.images) std::cout << "     image: " << i.string() << "\n";
      for (const auto& r : o.replays) std::cout << "     replay: " << r.string() << "\n";
    }
  }
  for (const auto& g : report.updated_goldens)
    std::cout << "golden updated: " << g.string() << "\n";
  if (!opt.junit.empty()) {
    write_file_atomic(opt.junit, junit_xml(report, utc_timestamp(), hostname()));
    std::cout << "JUnit XML written to " << opt.junit << "\n";
  }
  std::cout << report.outcomes.size() - static_cast<std::size_t>(failed) << " of "
            << report.outcomes.size() << " expectations hold (" << failed << " failed) in "
            << format_double(std::round(report.wall_seconds * 10) / 10) << " s; runs in "
            << opt.run.out.string() << "\n";
  ctx.exit_code = failed > 0 ? kExitRuntime : kExitOk;
}

}  // namespace

void add_check(CLI::App& app, CliContext& ctx) {
  auto opt = std::make_shared<CheckCliOptions>();
  CLI::App* sub = app.add_subcommand(
      "check", "Train the checks of check files and test their expectations (exit 1 on a failure)");
  sub->add_option("checks", opt->files, "Check files (YAML)")->required();
  add_jobs_option(sub, opt->run.jobs);
  sub->add_option("--junit", opt->junit, "Write JUnit XML here (one test case per expectation)");
  sub->add_flag("--update-golden", opt->run.update_golden,
                "Rewrite the golden files from today's runs (names the changed files)");
  sub->add_option("--out", opt->out,
                  "Check directory for the runs and images (default runs/check)");
  sub->add_flag("--quiet", opt->quiet, "No progress output");
  sub->callback([opt, &ctx] { run_check_command(*opt, ctx); });
}

}  // namespace pitch::cli
