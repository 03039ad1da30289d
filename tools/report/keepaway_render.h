// pitch render for keepaway runs: evaluation kick-offs replayed on the physics by the greedy
// learned keepers and by the hand-coded benchmark, drawn with the region, every robot's path,
// the ball's path, passes as arrows and the taker that ended the episode marked.
#pragma once

#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "agents/keepaway.h"
#include "tools/report/replay_data.h"
#include "tools/report/run_render.h"
#include "tools/runs/run_reader.h"

namespace pitch::report {

/// Plays each evaluation kick-off k of `episodes` ("1,3" style, 1-based; empty: "1"; at most
/// experiment.eval_episodes) on the physics, with the run's greedy learned keepers and then
/// with the hand-coded benchmark (the kick-offs of its summary.json, same seed stream);
/// `visit(k, policy, env)` sees the environment after each episode ("learned", "hand_coded").
/// runs::InputError for a run without a readable weights.lweights or a bad list.
void play_keepaway_kickoffs(
    const runs::RunFiles& run, const std::string& episodes,
    const std::function<void(std::uint64_t, const char*, const agents::KeepawayEnv&)>& visit);

/// The same kick-offs as a replay for the HTML player: keepers team 0, takers team 1, every
/// physics step of the episode a row; a pass is a possession event of the keepers, the taker
/// that ended the episode a steal of the takers.
Replay keepaway_replay(const runs::RunFiles& run, const std::string& episodes);

/// Renders images/keepaway_<policy>_<k>.png (policy learned and hand_coded) for the
/// evaluation kick-offs k of `options.episodes` (1-based, default "1"; at most
/// experiment.eval_episodes). runs::InputError for a run without weights.lweights.
std::vector<std::filesystem::path> render_keepaway(const runs::RunFiles& run,
                                                   const RenderRunOptions& options);

}  // namespace pitch::report
