// pitch::runs sweep questions: the questions a sweep file declares (worlds::SweepQuestion),
// checked against the kind's figure registry (tools/runs/kinds.h), written into the sweep's
// index.json for `pitch report`, and the default questions of a sweep that declares none.
#pragma once

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/runs/kinds.h"
#include "worlds/sweep_loader.h"
#include "worlds/world.h"

namespace pitch::runs {

/// Checks every declared question of `sweep` against the figure registry of the sweep's kind:
/// the figure is one the kind compares, not a wall-clock or fixed-policy (baseline) figure; a
/// "time to" figure is asked on its own axis (converged_episode per episode,
/// decisions_to_convergence per environment step) with its own direction; any other figure is
/// measured after equal episodes, so it is asked per episode. Throws worlds::ConfigError at
/// the question's line and key path.
void check_questions(const worlds::Sweep& sweep);

/// The questions as index.json carries them: [{figure, factor, against, at, axis,
/// lower_is_better, goal, declared: true}]; each question's direction filled in from the
/// registry when the file leaves it out.
nlohmann::json questions_json(const worlds::Sweep& sweep);

/// The questions a sweep that declares none is asked, about `factor` (the first factor the
/// sweep varies; `algo` for run directories): the kind's "time to" figures on their axes, then
/// its primary figure per episode (the same JSON form, `declared: false`).
nlohmann::json default_questions(const KindSpec& spec, const std::string& factor);

}  // namespace pitch::runs
