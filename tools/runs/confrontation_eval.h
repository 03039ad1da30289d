// pitch eval for the confrontation experiments: the greedy policy of a trained shooter (against
// random and scripted shooters) or of a trained team, over K seeded episodes.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "tools/runs/run_reader.h"

namespace pitch::runs {

/// Evaluates a shoot or confrontation run over `episodes` episodes (0: the world's
/// eval_episodes) from `seed`; returns the figures for eval.json and appends a one-line report.
nlohmann::json evaluate_confrontation_run(const RunFiles& run, int episodes, std::uint64_t seed,
                                          std::string& report);

}  // namespace pitch::runs
