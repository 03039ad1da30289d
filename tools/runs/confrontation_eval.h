// pitch eval for the confrontation experiments: the greedy policy of a trained shooter (against
// random and scripted shooters) or of a trained team (against a random-action and a scripted
// home team on the same kick-offs), over K seeded episodes.
#pragma once

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

#include "agents/confrontation.h"
#include "tools/runs/results.h"
#include "tools/runs/run_reader.h"

namespace pitch::runs {

/// Mean figures of `episodes` team-play evaluation episodes of `env` with the home team played
/// by `policy`; episode i kicks off from derive_seed(seed, kFirstEpisodeStream + i), whatever
/// the policy, so every policy meets the same kick-offs.
TeamFigures evaluate_team_figures(agents::ConfrontationEnv& env, agents::TeamPolicy policy,
                                  const std::vector<const learning::AnyQTable*>& tables,
                                  int episodes, std::uint64_t seed);

/// evaluate_team_figures with the greedy home team (and away learners) chosen by `greedy`.
TeamFigures evaluate_team_figures(agents::ConfrontationEnv& env, agents::TeamPolicy policy,
                                  const agents::TeamChooser& greedy, int episodes,
                                  std::uint64_t seed);

/// Evaluates a shoot run over `episodes` placements (0: the world's eval_episodes) from `seed`:
/// the greedy, random and scripted shooters' goal rates; returns the figures for eval.json and
/// appends a one-line report.
nlohmann::json evaluate_shoot_run_files(const RunFiles& run, int episodes, std::uint64_t seed,
                                        std::string& report);

/// Evaluates a confrontation run over `episodes` episodes (0: the world's eval_episodes) from
/// `seed`; returns the figures for eval.json and appends a one-line report.
nlohmann::json evaluate_confrontation_run(const RunFiles& run, int episodes, std::uint64_t seed,
                                          std::string& report);

}  // namespace pitch::runs
