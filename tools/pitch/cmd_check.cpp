// `pitch check CHECKS.yaml... [--set k=v].. [-k PATTERN] [--jobs N] [--junit FILE]
// [--update-golden] [--out DIR] [--quiet]`: trains every (selected) check of the check files and
// prints one line per expectation; exit 0 when all hold (or drift at an allowed tier), 1 when
// one fails, 2 for bad input (docs/checks.md).
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <ctime>
#include <iostream>

#include "tools/check/check_run.h"
#include "tools/check/file_guard.h"
#include "tools/check/junit.h"
#include "tools/check/name_filter.h"
#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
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
  std::vector<std::string> set;
  std::string select;
  bool select_given = false;
  bool quiet = false;
};

/// Seconds as the summary line gives them: tenths, hundredths below a second.
std::string seconds_text(double s) {
  return format_double(s >= 1.0 ? std::round(s * 10) / 10 : std::round(s * 100) / 100);
}

/// Keeps the checks whose name `filter` selects; UsageError when none is left.
void select_checks(std::vector<worlds::CheckFile>& files, const std::string& expression) {
  const NameFilter filter(expression);
  std::size_t kept = 0;
  std::string names;
  for (auto& f : files) {
    std::vector<worlds::Check> selected;
    for (auto& c : f.checks) {
      names += (names.empty() ? "" : ", ") + c.name;
      if (filter.matches(c.name)) selected.push_back(std::move(c));
    }
    kept += selected.size();
    f.checks = std::move(selected);
  }
  if (kept == 0)
    throw UsageError("-k '" + expression + "' selects none of the checks (" + names + ")");
  std::erase_if(files, [](const worlds::CheckFile& f) { return f.checks.empty(); });
}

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
  if (opt.select_given) select_checks(files, opt.select);
  worlds::add_overrides(files, worlds::command_line_set(opt.set));
  if (!opt.junit.empty()) {
    const fs::path junit(opt.junit);
    const fs::path dir = junit.parent_path().empty() ? fs::path(".") : junit.parent_path();
    if (fs::is_directory(junit))
      throw UsageError("--junit " + opt.junit + ": is a directory (expected a file name)");
    if (!fs::is_directory(dir))
      throw UsageError("--junit " + opt.junit + ": no such directory " + dir.string());
    std::vector<fs::path> check_files(opt.files.begin(), opt.files.end());
    if (const std::string p =
            replace_problem(junit, {kJunitMarker, "<testsuites name=\"pitch check\""},
                            "a JUnit file of pitch check", check_files);
        !p.empty())
      throw UsageError("--junit " + opt.junit + ": " + p);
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
    if (!o.passed || o.drift) {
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
  std::size_t drifted = 0;
  for (const auto& o : report.outcomes) drifted += o.drift;
  std::cout << report.outcomes.size() - static_cast<std::size_t>(failed) << " of "
            << report.outcomes.size() << " expectations hold (" << failed << " failed"
            << (drifted ? ", " + std::to_string(drifted) + " of those holding drifted" : "")
            << ") in " << seconds_text(report.wall_seconds) << " s; runs in "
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
  sub->add_option("--set", opt->set,
                  "Override a key of every check's world: key.path=value (value as YAML), after "
                  "each check's own set; recorded in the runs' hashes");
  sub->add_option("-k", opt->select,
                  "Run only the checks whose name matches PATTERN (pytest-style: words matched "
                  "in the name, ignoring case, joined by and, or, not, parentheses)")
      ->each([opt](const std::string&) { opt->select_given = true; });
  sub->add_option("--junit", opt->junit, "Write JUnit XML here (one test case per expectation)");
  sub->add_flag("--update-golden", opt->run.update_golden,
                "Rewrite the golden files from today's runs (names the changed files)");
  sub->add_option("--out", opt->out,
                  "Check directory for the runs and images (default runs/check)");
  sub->add_flag("--quiet", opt->quiet, "No progress output");
  sub->callback([opt, &ctx] { run_check_command(*opt, ctx); });
}

}  // namespace pitch::cli
