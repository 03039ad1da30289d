// pitch::runs evaluation of a finished run (`pitch eval`): each experiment kind's evaluator,
// reached through its KindSpec (tools/runs/kinds.h), so the command line and other front ends
// evaluate a run without knowing its kind.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "sim/world_def.h"
#include "tools/runs/run_reader.h"

namespace pitch::runs {

/// What to evaluate: K extra seeded placements or kick-offs (0: the kind's default), the seed
/// of placements and tie-breaking, and a stop request polled between placements.
struct EvalRequest {
  int placements = 0;
  std::uint64_t seed = sim::kDefaultSeed;
  std::function<bool()> stop;
};

/// eval.json's content, the lines for people, and whether a stop request ended it early (then
/// nothing may be written) after `done` placements.
struct EvalOutcome {
  nlohmann::json result;
  std::string report;
  bool stopped = false;
  std::size_t done = 0;
};

/// A kind's evaluator (KindSpec::evaluate); InputError for a table or weights file that is
/// not the run's.
using EvaluateFn = void (*)(const RunFiles& run, const EvalRequest& request, EvalOutcome& out);

void evaluate_gridworld_run(const RunFiles& run, const EvalRequest& request, EvalOutcome& out);
void evaluate_ball_finding_run(const RunFiles& run, const EvalRequest& request, EvalOutcome& out);
/// Shooting (runs::evaluate_shoot_run_files).
void evaluate_shoot_run(const RunFiles& run, const EvalRequest& request, EvalOutcome& out);
/// Team play (runs::evaluate_confrontation_run).
void evaluate_team_run(const RunFiles& run, const EvalRequest& request, EvalOutcome& out);
void evaluate_keepaway_run(const RunFiles& run, const EvalRequest& request, EvalOutcome& out);

/// Evaluates `run` with its kind's evaluator; InputError for a kind with none.
EvalOutcome evaluate_run(const RunFiles& run, const EvalRequest& request);

}  // namespace pitch::runs
