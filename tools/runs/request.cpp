// pitch::runs requests (request.h): a front end's train, simulate, eval and sweep requests
// turned into the run engine's calls, with the flags' overrides, defaults and limits in one
// place.
#include "tools/runs/request.h"

#include <cmath>

#include "learning/algorithm.h"
#include "learning/table_errors.h"
#include "tools/runs/errors.h"
#include "tools/runs/experiment.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_files.h"
#include "tools/runs/run_reader.h"
#include "worlds/config_error.h"

namespace pitch::runs {
namespace {

namespace fs = std::filesystem;

/// InputError "<flag>: <value> is outside [lo, hi]" unless lo <= value <= hi.
void check_limit(const char* flag, std::int64_t value, std::int64_t lo, std::int64_t hi) {
  if (value < lo || value > hi)
    throw InputError(std::string(flag) + ": " + std::to_string(value) + " is outside [" +
                     std::to_string(lo) + ", " + std::to_string(hi) + "]");
}

/// The recorded-episode list checked against the world's episodes, blamed on its flag.
void check_record_episodes(const ExperimentOptions& options, std::int64_t episodes) {
  try {
    parse_episode_list(options.record_episodes, static_cast<std::uint64_t>(episodes),
                       !options.record_strict);
  } catch (const InputError& e) {
    throw InputError(std::string("--record-episodes: ") + e.what());
  }
}

}  // namespace

std::vector<std::string> algorithm_choices() {
  std::vector<std::string> names;
  for (const auto& n : learning::algorithm_names()) names.emplace_back(n.name);
  return names;
}

std::vector<worlds::Override> request_overrides(const WorldRequest& r) {
  std::vector<worlds::Override> all;
  for (const auto& s : r.sets) all.push_back(worlds::Override::set(s));
  if (r.algo) all.push_back(worlds::Override::flag("--algo", "learning.algo=" + *r.algo));
  if (r.episodes)
    all.push_back(
        worlds::Override::flag("--episodes", "training.episodes=" + std::to_string(*r.episodes)));
  if (r.seed) all.push_back(worlds::Override::flag("--seed", "seed=" + std::to_string(*r.seed)));
  if (r.placements)
    all.push_back(worlds::Override::flag("--placements",
                                         "evaluation.placements=" + std::to_string(*r.placements)));
  return all;
}

worlds::World load_request_world(const WorldRequest& r) {
  return worlds::load_world_labelled(r.world.string(), request_overrides(r));
}

std::string validate_world(const WorldRequest& r) {
  return worlds::describe(load_request_world(r));
}

ErrorReport report_error(std::exception_ptr error) {
  if (!error) error = std::current_exception();
  try {
    std::rethrow_exception(error);
  } catch (const worlds::ConfigError& e) {
    return {e.what(), true};
  } catch (const InputError& e) {
    return {std::string("pitch: ") + e.what(), true};
  } catch (const learning::TableFileError& e) {
    return {std::string("pitch: ") + e.what(), true};
  } catch (const std::exception& e) {
    return {std::string("pitch: error: ") + e.what(), false};
  } catch (...) {
    return {"pitch: error: an unknown exception", false};
  }
}

TrainPlan plan_train(const TrainRequest& r) {
  TrainPlan plan;
  if (r.checkpoint_every) {
    check_limit("--checkpoint-every", *r.checkpoint_every, 0, learning::kMaxEpisodes);
    plan.job.checkpoint_every = *r.checkpoint_every;
  }
  plan.job.command = r.command;
  if (!r.resume.empty()) {
    plan.job.out = r.resume;
    plan.job.resume = true;
    plan.world = worlds::load_world((plan.job.out / "config.yaml").string(), {});
    return plan;
  }
  plan.world = load_request_world(r.world);
  plan.job.out = r.out.empty()
                     ? default_run_dir(plan.world.name,
                                       std::string(learning::to_string(plan.world.learning.algo)),
                                       plan.world.seed)
                     : r.out;
  if (r.record_episodes) {
    plan.job.experiment.record_episodes = *r.record_episodes;
    plan.job.experiment.record_strict = true;
  }
  check_record_episodes(plan.job.experiment, plan.world.training.episodes);
  return plan;
}

RunResult run_train(const TrainPlan& plan) {
  return train_world(plan.world, plan.job);
}

worlds::World plan_simulate(const SimulateRequest& r) {
  const double seconds = r.options.seconds;
  if (!(seconds >= 1e-3 && seconds <= 1e6))  // NaN too
    throw InputError("--seconds: " + format_double(seconds) +
                     " is not a number of seconds in [0.001, 1000000]");
  return load_request_world(r.world);
}

SimulateResult run_simulate(const worlds::World& world, const SimulateRequest& r) {
  SimulateOptions options = r.options;
  options.seed_requested = r.world.seed.has_value();
  return simulate_world(world, options);
}

EvaluateOutcome run_evaluate(const EvaluateRequest& r) {
  check_limit("--placements", r.placements, 0, kMaxPlacements);
  if (r.seed > static_cast<std::uint64_t>(worlds::kMaxSeed))
    throw InputError("--seed: " + std::to_string(r.seed) + " is outside [0, " +
                     std::to_string(worlds::kMaxSeed) + "]");
  const RunFiles run = read_run(r.run);
  const fs::path out = r.out.empty() ? run.dir : r.out;
  std::error_code ec;
  const bool into_run = r.out.empty() || fs::equivalent(out, run.dir, ec);
  if (!into_run) {  // checked before the evaluation, which may take minutes
    if (const std::string why = output_dir_problem(out, "eval"); !why.empty())
      throw InputError(out.string() + ": " + why);
  }
  EvalRequest request;
  request.placements = static_cast<int>(r.placements);
  request.seed = r.seed;
  request.stop = r.stop;
  EvaluateOutcome outcome;
  outcome.eval = evaluate_run(run, request);
  // A stop request during any evaluation writes nothing.
  if (outcome.eval.stopped || (r.stop && r.stop())) return outcome;
  // Another directory follows the one output-directory rule (an eval directory of its own).
  if (!into_run) prepare_output_dir(out, "eval");
  write_json(out / "eval.json", outcome.eval.result);
  if (!into_run) {
    nlohmann::json manifest = directory_manifest("eval");
    manifest["run"] = run.dir.string();
    write_json(out / kManifestFile, manifest);
  }
  outcome.written = out / "eval.json";
  return outcome;
}

fs::path default_sweep_dir(const std::string& sweep_name) {
  return fs::path("runs") / ("sweep-" + sweep_name);
}

SweepResult run_sweep_request(const SweepRequest& r) {
  const worlds::Sweep sweep = worlds::load_sweep(r.file.string());
  check_sweep_names(sweep);  // its name becomes the default directory
  SweepOptions options = r.options;
  options.out = r.out.empty() ? default_sweep_dir(sweep.name) : r.out;
  SweepResult result;
  result.dir = options.out;
  result.outcome = run_sweep(sweep, options);
  return result;
}

}  // namespace pitch::runs
