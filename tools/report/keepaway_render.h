// pitch render for keepaway runs: evaluation kick-offs replayed on the physics by the greedy
// learned keepers and by the hand-coded benchmark, drawn with the region, every robot's path,
// the ball's path, passes as arrows and the taker that ended the episode marked.
#pragma once

#include <filesystem>
#include <vector>

#include "tools/report/run_render.h"
#include "tools/runs/run_reader.h"

namespace pitch::report {

/// Renders images/keepaway_<policy>_<k>.png (policy learned and hand_coded) for the
/// evaluation kick-offs k of `options.episodes` (1-based, default "1"; at most
/// experiment.eval_episodes). runs::InputError for a run without weights.lweights.
std::vector<std::filesystem::path> render_keepaway(const runs::RunFiles& run,
                                                   const RenderRunOptions& options);

}  // namespace pitch::report
