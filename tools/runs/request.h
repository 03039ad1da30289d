// pitch::runs requests: what a front end asks for (train, simulate, eval, sweep) as plain
// structs, and the functions that carry them out. The command line (tools/pitch/cmd_*.cpp) and
// the Python module (tools/python) both fill a request and call these, so that flags become
// overrides in one place (request_overrides), the default run and sweep directories are named
// in one place, and every limit is checked once. No stdout, no exit codes: errors are
// worlds::ConfigError (located) or InputError; stop requests and progress are callbacks.
#pragma once

#include <cstdint>
#include <exception>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "learning/learner_defaults.h"
#include "tools/runs/results.h"
#include "tools/runs/run_eval.h"
#include "tools/runs/simulate.h"
#include "tools/runs/sweep_run.h"
#include "tools/runs/train_job.h"
#include "worlds/world.h"
#include "worlds/world_loader.h"

namespace pitch::runs {

/// The one default seed (a world without `seed:`, an evaluation without `--seed`).
inline constexpr std::uint64_t kDefaultSeed = sim::kDefaultSeed;
/// The most placements or kick-offs an evaluation takes (`--placements`).
inline constexpr std::int64_t kMaxPlacements = worlds::kMaxPlacements;
/// The most training episodes (`--episodes`, `--checkpoint-every`).
inline constexpr std::int64_t kMaxEpisodes = learning::kMaxEpisodes;

/// The spellings `--algo` takes (learning's one name table).
std::vector<std::string> algorithm_choices();

/// The flags every command that loads a world shares, each becoming one override of the
/// world (so config.yaml, the run hash and error messages see it): `--set` assignments in
/// order, then `--algo`, `--episodes`, `--seed`, `--placements`, each named after its flag in
/// errors (`--episodes: training.episodes: ...`).
struct WorldRequest {
  std::filesystem::path world;             ///< the world file
  std::vector<std::string> sets;           ///< `--set key.path=value`, in order
  std::optional<std::string> algo;         ///< `--algo`: learning.algo
  std::optional<std::int64_t> episodes;    ///< `--episodes`: training.episodes
  std::optional<std::int64_t> seed;        ///< `--seed`: seed
  std::optional<std::int64_t> placements;  ///< `--placements`: evaluation.placements
};

/// The overrides a WorldRequest stands for, in the order they apply.
std::vector<worlds::Override> request_overrides(const WorldRequest& request);

/// Loads the request's world with its overrides; worlds::ConfigError on bad input.
worlds::World load_request_world(const WorldRequest& request);

/// `pitch validate`: the world's one-screen summary (worlds::describe); ConfigError when it
/// does not load.
std::string validate_world(const WorldRequest& request);

/// How a front end reports an exception of the run engine: the one line to print and whether
/// it is bad input (a located ConfigError, an InputError, a corrupt table or weights file:
/// exit 2) or a runtime failure (exit 1).
struct ErrorReport {
  std::string line;
  bool input = false;
};

/// The ErrorReport of `error` (the exception being handled when null): a ConfigError's line is
/// its located message, every other line starts with "pitch: ".
ErrorReport report_error(std::exception_ptr error = nullptr);

/// `pitch train`: a fresh run of a world, or the resume of a run directory.
struct TrainRequest {
  WorldRequest world;  ///< not with `resume`
  /// `--record-episodes`: episodes whose trajectories are written (strict: an episode past
  /// the last is refused); unset: "1,10,20,last", later episodes dropped.
  std::optional<std::string> record_episodes;
  /// `--checkpoint-every`: the interval (0: none); unset: the world's (on resume: the run's).
  std::optional<std::int64_t> checkpoint_every;
  std::filesystem::path out;     ///< the run directory; empty: runs/<world>-<algo>-<seed>
  std::filesystem::path resume;  ///< non-empty: continue this run (nothing else but the above)
  std::string command;           ///< recorded in manifest.json
};

/// A training ready to run: the loaded world and its job (out, options, checkpoint interval).
/// The front end adds job.stop and job.progress, then calls run_train.
struct TrainPlan {
  worlds::World world;
  TrainJob job;
};

/// Loads and checks everything of `request` before anything is written: the world (or the
/// resumed run's config.yaml), the limits, the recorded episodes (errors name the flag).
/// ConfigError or InputError.
TrainPlan plan_train(const TrainRequest& request);

/// Trains the plan (runs::train_world); Interrupted after a stop request.
RunResult run_train(const TrainPlan& plan);

/// `pitch simulate`: the physics alone with scripted drivers.
struct SimulateRequest {
  WorldRequest world;       ///< `--seed` here is refused for a run without randomness
  SimulateOptions options;  ///< seconds, drive, format, every, out, command, progress
};

/// Loads the world and checks the options (`--seconds` a number in [0.001, 1e6]); ConfigError
/// or InputError.
worlds::World plan_simulate(const SimulateRequest& request);

/// Simulates `world` (plan_simulate's) as the request says and writes the run directory.
SimulateResult run_simulate(const worlds::World& world, const SimulateRequest& request);

/// `pitch eval`: a finished run's greedy policy, evaluated by its kind's evaluator.
struct EvaluateRequest {
  std::filesystem::path run;          ///< the run directory
  std::int64_t placements = 0;        ///< extra seeded placements or kick-offs (0: the kind's own)
  std::uint64_t seed = kDefaultSeed;  ///< of the placements and tie-breaking
  /// Where eval.json goes: empty (the run directory) or an eval directory of its own (absent,
  /// empty or an earlier eval's, by the output-directory rule).
  std::filesystem::path out;
  std::function<bool()> stop;  ///< polled between placements; true ends the evaluation
};

/// What an evaluation gave: eval.json's content, the lines for people (eval.stopped: a stop
/// request ended the placements early), where eval.json was written (empty after any stop
/// request: then nothing was written).
struct EvaluateOutcome {
  EvalOutcome eval;
  std::filesystem::path written;
};

/// Reads the run, evaluates it (runs::evaluate_run) and, unless stopped, writes eval.json
/// (and, in a directory of its own, its manifest). InputError for a bad run, limit or output.
EvaluateOutcome run_evaluate(const EvaluateRequest& request);

/// `pitch sweep`: every (configuration, seed) job of a sweep file.
struct SweepRequest {
  std::filesystem::path file;  ///< the sweep file
  std::filesystem::path out;   ///< the sweep directory; empty: runs/sweep-<name>
  SweepOptions options;        ///< jobs, log, resume, command (its `out` is set here)
};

/// What a sweep did and where.
struct SweepResult {
  SweepOutcome outcome;
  std::filesystem::path dir;
};

/// Loads and checks the sweep file (names included) and runs it.
SweepResult run_sweep_request(const SweepRequest& request);

/// The default sweep directory: runs/sweep-<name>.
std::filesystem::path default_sweep_dir(const std::string& sweep_name);

}  // namespace pitch::runs
