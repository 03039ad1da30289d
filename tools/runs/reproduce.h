// pitch::runs reproduce: the paper's experiments as a plain list of sweep files (one per
// experiment, in report order), and `pitch reproduce` up to the report: every sweep file loaded
// and every output name checked before the first job runs, then the sweeps. The decision
// report over them is the caller's (pitch::report sits above pitch::runs).
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "tools/runs/sweep_run.h"
#include "worlds/sweep_loader.h"

namespace pitch::runs {

/// One of the paper's experiments: its sweep file (in the sweeps folder) and what it stands for.
struct PaperSweep {
  const char* file;
  const char* what;
};

/// The paper's experiments in report order; a plain list to extend (a sweep whose file is
/// missing is skipped with a note).
inline constexpr PaperSweep kPaperSweeps[] = {
    {"ball_finding.yaml", "section 4.1: 402 vs 1602 areas, SARSA vs optimized SARSA"},
    {"ball_finding_unshaped.yaml", "section 4.1 with the paper's rewards alone (SARSA)"},
    {"shoot_vs_keeper.yaml", "section 4.2: single-agent confrontation"},
    {"confrontation_2v2.yaml", "section 4.3: SARSA vs optimized SARSA in team play"},
    {"keepaway_3v2.yaml", "the keepaway task the paper builds on (SARSA(lambda))"},
};

/// `pitch reproduce`.
struct ReproduceRequest {
  bool quick = false;                            ///< each sweep's quick variant, into <name>-quick
  std::filesystem::path out = "runs/reproduce";  ///< the sweeps and report/
  std::filesystem::path sweeps;                  ///< the sweep folder; empty: default_sweeps_dir()
  int jobs = 0;                                  ///< worker threads (0: the cores)
  std::string command;                           ///< recorded in every job's manifest.json
  std::function<void(const std::string&)> log;   ///< progress lines and notes; unset: silent
};

/// A reproduction checked and ready: the sweeps (quick variants when asked) and their output
/// folders, and the report's folder.
struct ReproducePlan {
  std::vector<worlds::Sweep> sweeps;
  std::vector<std::filesystem::path> dirs;  ///< one per sweep
  std::filesystem::path report;             ///< out/report
};

/// What the sweeps did: their folders (the report's inputs), failed jobs, and whether this
/// process writes the report (MPI rank 0).
struct ReproduceOutcome {
  std::vector<std::filesystem::path> inputs;
  int failed = 0;
  bool writer = true;
};

/// worlds/sweeps when it is a folder here, else the source tree's.
std::filesystem::path default_sweeps_dir();

/// Loads every paper sweep file found, checks names and output folders (two sweeps of one
/// name, one named like the report's folder, a folder pitch may not write) before anything is
/// written; InputError otherwise, or when none of the files is there.
ReproducePlan plan_reproduce(const ReproduceRequest& request);

/// Runs the plan's sweeps in order (resuming interrupted ones).
ReproduceOutcome run_reproduce(const ReproducePlan& plan, const ReproduceRequest& request);

}  // namespace pitch::runs
