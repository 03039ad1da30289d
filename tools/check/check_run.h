// pitch::check checks (`pitch check`): every check of some check files trained through the
// sweep machinery (one sweep directory per check, its seeds on threads), then every expectation
// decided on the runs: figure bounds over seeds, intervals of the mean, convergence, golden
// paths, trajectories and tables (with an overlay PNG of every failed path expectation), and
// goldens rewritten only when asked (docs/checks.md).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "worlds/check_loader.h"

namespace pitch::check {

/// How to run checks.
struct CheckOptions {
  std::filesystem::path out;   ///< the check directory: <check>/ sweep directories, images/
  int jobs = 0;                ///< worker threads (0: the number of cores)
  bool update_golden = false;  ///< write goldens from today's runs instead of comparing
  std::string command;         ///< recorded in every run's manifest.json
  std::function<void(const std::string&)> log;  ///< progress lines; unset: silent
};

/// The verdict on one expectation.
struct ExpectationOutcome {
  std::string file;       ///< the check file
  std::string check;      ///< the check's name
  std::string statement;  ///< "greedy_steps <= optimal_steps in every seed"
  bool passed = false;
  /// Passed at the `allow: equal_cost` tier: today's path differs from the golden but is no
  /// worse (printed as DRIFT with its first difference and overlay, not a failure).
  bool drift = false;
  std::string measured;              ///< what was measured ("9 of 10 seeds", "Frechet 0.012 m")
  std::string bound;                 ///< what it had to be
  std::vector<std::string> details;  ///< e.g. the seeds where it failed
  std::vector<std::filesystem::path> images;   ///< overlays of failed path expectations
  std::vector<std::filesystem::path> replays;  ///< replay.html pages of their runs
  /// Its share of the check's training time (the check's time over its outcomes) plus the
  /// time its own decision took: the outcomes of a check add up to the check's time.
  double seconds = 0.0;
};

/// What a `pitch check` found.
struct CheckReport {
  std::vector<ExpectationOutcome> outcomes;            ///< in file, check and expectation order
  std::vector<std::filesystem::path> updated_goldens;  ///< rewritten (changed or new) files
  double wall_seconds = 0.0;
  int failed_jobs = 0;  ///< trainings that did not finish (their expectations fail)
};

/// Everything that can be checked before training: each expectation's figure is one its
/// world's kind reports and not a machine-dependent one (FigureSpec::wall_clock), golden files
/// (unless `update_golden`) exist, are regular files, parse, are of the world's kind and were
/// made from the same world content (hash) and seed; with `update_golden`, every golden to
/// write lies in its check file's folder and is absent or a pitch golden (file_guard.h).
/// runs::InputError naming the file (and the check file's line for an expectation) otherwise.
void validate_checks(const std::vector<worlds::CheckFile>& files, bool update_golden);

/// Validates, prepares `options.out` (the output-directory rule, kind "check"), trains every
/// check and decides every expectation. runs::InputError for bad input (nothing trained).
CheckReport run_checks(const std::vector<worlds::CheckFile>& files, const CheckOptions& options);

/// One line per outcome: "PASS|DRIFT|FAIL <check>: <statement>: <measured> (bound <bound>)".
std::string outcome_line(const ExpectationOutcome& outcome);

}  // namespace pitch::check
