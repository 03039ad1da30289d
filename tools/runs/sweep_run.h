// pitch sweeps: every (configuration, seed) job of a sweep file trained into one sweep
// directory (runs/<job>/ per job, index.csv and index.json), on a thread pool and over MPI ranks.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "worlds/sweep_loader.h"

namespace pitch::runs {

/// One (configuration, seed) job.
struct SweepJob {
  std::string id;      ///< "<label>_<label>_s<seed>": the run directory's name
  std::string config;  ///< "<label>_<label>" ("default" without factors)
  std::vector<std::pair<std::string, std::string>> values;  ///< factor -> label, in order
  std::uint64_t seed = 0;
  std::vector<std::string> overrides;  ///< set, factor values, then seed
};

/// The jobs of a sweep: configurations in factor order (the first factor varies slowest),
/// seeds innermost.
std::vector<SweepJob> plan_jobs(const worlds::Sweep& sweep);

/// How to run a sweep.
struct SweepOptions {
  std::filesystem::path out;  ///< the sweep directory
  int jobs = 0;               ///< worker threads per process; 0: the number of cores
  /// Receives one line per event (plan, each finished job); unset: silent. Only rank 0 calls
  /// it for the plan; every rank for its own jobs.
  std::function<void(const std::string&)> log;
  bool resume = false;  ///< continue a sweep directory, skipping finished jobs
  std::string command;  ///< recorded in every job's manifest.json
};

/// What happened.
struct SweepOutcome {
  int total = 0;
  int ran = 0;
  int skipped = 0;  ///< finished before (--resume)
  int failed = 0;   ///< jobs not verifiably complete at the end (failed, or left broken)
  double wall_seconds = 0.0;
  bool writer = true;  ///< this process wrote the index (rank 0)
};

/// Why a job's run directory is not verifiably complete ("" when it is): read_run's checks
/// (a valid manifest, summary.json and metrics.csv that agree, the recorded trajectories).
std::string job_problem(const std::filesystem::path& sweep_dir, const SweepJob& job);

/// A job is finished when job_problem finds nothing; anything else is rerun by --resume.
bool job_finished(const std::filesystem::path& sweep_dir, const SweepJob& job);

/// InputError when the sweep's name or a job id cannot name a directory (check_path_name);
/// worlds::ConfigError when a declared question does not fit the kind (check_questions).
void check_sweep_names(const worlds::Sweep& sweep);

/// Runs the sweep (locally, or split over MPI ranks under mpirun) and writes the index.
/// InputError when `out` holds another sweep or an unfinished one without `resume`.
SweepOutcome run_sweep(const worlds::Sweep& sweep, const SweepOptions& options);

/// Runs several sweeps in this process, every job of every sweep on one pool of `jobs` threads
/// (0: the number of cores), in order (the first sweep's jobs first): `pitch check` with a sweep
/// per check. Each sweep directory is prepared first (InputError as run_sweep, before anything
/// is trained) and gets its index; an outcome's wall_seconds is the time from the start to its
/// sweep's last finished job. Not under MPI; `resume` is not supported (fresh directories).
std::vector<SweepOutcome> run_sweeps_locally(const std::vector<worlds::Sweep>& sweeps,
                                             const std::vector<SweepOptions>& options, int jobs);

/// Builds index.json from the run directories on disk (`errors`: job id -> failure message).
nlohmann::json build_index(const worlds::Sweep& sweep, const std::filesystem::path& dir,
                           const std::map<std::string, std::string>& errors);

/// Writes index.json and index.csv for `index` into `dir`, atomically.
void write_index(const std::filesystem::path& dir, const nlohmann::json& index);

}  // namespace pitch::runs
