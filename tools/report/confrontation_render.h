// pitch render for team runs (experiment kinds confrontation and shoot): every robot's path in
// its team's colour, the ball's path, possessions won (discs) and steals (stars) along it.
#pragma once

#include <filesystem>
#include <vector>

#include "tools/report/run_render.h"
#include "tools/runs/run_reader.h"

namespace pitch::report {

/// Renders images/episode_<e>.png for the recorded team episodes of the run; runs::InputError for
/// an episode without a trajectories/episode_NNNN_team.csv.
std::vector<std::filesystem::path> render_confrontation(const runs::RunFiles& run,
                                                        const RenderRunOptions& options);

}  // namespace pitch::report
