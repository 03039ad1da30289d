// pitch::worlds check files: the checks of a `pitch check` (each a world with overrides, seeds
// and expectations on the runs' figures, greedy paths, trajectories and tables), read strictly
// (every error a ConfigError naming file, line, column and key path; docs/checks.md).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "worlds/config_error.h"
#include "worlds/sweep_loader.h"

namespace pitch::worlds {

/// The most checks of one check file, and expectations of one check.
inline constexpr std::size_t kMaxChecks = 1000;
inline constexpr std::size_t kMaxExpectations = 1000;

/// What an expectation states.
enum class ExpectKind {
  kFigure,            ///< a summary.json figure against a bound (number or another figure)
  kConverged,         ///< converged_episode is set and at most `episode`
  kGoldenPath,        ///< the greedy area path equals a golden one
  kGoldenTrajectory,  ///< the greedy trajectory is within `within` metres (Frechet) of a golden
  kGoldenTable,       ///< at most `max_differing` states' greedy action differs from a golden
                      ///< (or they hold at most `max_visit_share` of the run's decisions)
};

/// How a figure is compared with its bound.
enum class Comparison { kAtLeast, kAtMost, kEquals };

/// How the seeds of a check decide a per-seed statement.
enum class AcrossSeeds {
  kEvery,         ///< it holds in every seed (the default)
  kAtLeast,       ///< it holds in at least `seeds_at_least` seeds
  kIntervalLow,   ///< the lower end of the `level` interval of the mean is at least `bound`
  kIntervalHigh,  ///< the upper end of the `level` interval of the mean is at most `bound`
};

/// One expectation of a check.
struct Expectation {
  ExpectKind kind = ExpectKind::kFigure;
  Mark mark;         ///< where it stands in the check file
  std::string path;  ///< its key path (checks.0.expect.1)
  // Figures.
  std::string figure;
  Comparison comparison = Comparison::kAtLeast;
  double bound = 0.0;
  std::string bound_figure;  ///< non-empty: the bound is this figure of the same run
  AcrossSeeds across = AcrossSeeds::kEvery;
  std::int64_t seeds_at_least = 0;
  double level = 0.95;
  // Convergence.
  std::int64_t episode = 0;
  // Goldens.
  std::string golden;  ///< resolved against the check file's folder; may hold "{seed}"
  Mark golden_mark;    ///< where the golden's file name stands
  std::vector<std::uint64_t> golden_seeds;  ///< the seeds it is compared in
  double within = 0.0;                      ///< metres (trajectories)
  std::int64_t max_differing = 0;           ///< states (tables)
  /// Tables: when >= 0, the bound is instead on the share of the run's decisions made in
  /// states whose greedy action differs (max_visit_share, in [0, 1]); -1: not given.
  double max_visit_share = -1.0;
  /// Paths and trajectories (`allow: equal_cost`): a differing path or trajectory passes as
  /// DRIFT when today's greedy path is no worse (docs/checks.md, "Drift"); false: exact.
  bool allow_equal_cost = false;
};

/// One check: a sweep without factors (one configuration, its seeds) and its expectations.
struct Check {
  std::string name;  ///< names its directory and its JUnit test suite
  Mark mark;
  Sweep sweep;  ///< name, world, set and seeds; no factors
  std::vector<Expectation> expect;
};

/// A check file.
struct CheckFile {
  std::string path;
  std::vector<Check> checks;
};

/// The file name of a golden for `seed` ("{seed}" replaced).
std::string golden_file_for(const Expectation& e, std::uint64_t seed);

/// Reads and validates a check file: every check's world is loaded with its overrides for every
/// seed, so a bad value fails at its line. Throws ConfigError.
CheckFile load_checks(const std::string& path);

/// Reads a check file from YAML text; `name` labels errors and `base_dir` resolves paths.
CheckFile load_checks_text(const std::string& text, const std::string& name,
                           const std::string& base_dir);

/// The `--set key.path=value` flags of `pitch check` as overrides blamed on `--set:N:1` (N
/// counts the flags from 1); `seed` and `extends` are refused. Throws ConfigError.
std::vector<SweepOverride> command_line_set(const std::vector<std::string>& assignments);

/// Appends `extra` to the `set` of every check of `files` (after each check's own) and loads
/// every check's world for every seed again, so that a bad value fails at its `--set`. Throws
/// ConfigError.
void add_overrides(std::vector<CheckFile>& files, const std::vector<SweepOverride>& extra);

}  // namespace pitch::worlds
