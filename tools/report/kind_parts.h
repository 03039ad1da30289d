// pitch::report kind parts (internal to tools/report): each kind's functions of the report's kind
// table (report_kinds.h), defined in the report's per-kind files.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "tools/report/report_kinds.h"

namespace pitch::report {

// run_render.cpp: the images of ball-finding and gridworld runs.
std::vector<std::filesystem::path> render_ball_finding(const runs::RunFiles& run,
                                                       const RenderRunOptions& options);
std::vector<std::filesystem::path> render_gridworld(const runs::RunFiles& run,
                                                    const RenderRunOptions& options);

// replay_data.cpp: the replays of recorded training episodes.
Replay ball_finding_replay(const runs::RunFiles& run, const std::string& episodes);
/// Shooting and team play: every robot of the match (ReportKind::robots).
Replay match_replay(const runs::RunFiles& run, const std::string& episodes);

// grid_paths.cpp: the greedy paths over areas (GridPaths).
std::pair<int, int> gridworld_grid(const worlds::World& w);
std::vector<sim::Vec2> gridworld_centres(const worlds::World& w,
                                         const std::vector<std::int64_t>& areas, int cols,
                                         int rows);
render::Scene gridworld_background(const worlds::World& w, int width);
std::pair<int, int> ball_finding_grid(const worlds::World& w);
std::vector<sim::Vec2> ball_finding_centres(const worlds::World& w,
                                            const std::vector<std::int64_t>& areas, int cols,
                                            int rows);
render::Scene ball_finding_background(const worlds::World& w, int width);
void ball_finding_foreground(const worlds::World& w, render::Scene& scene);

}  // namespace pitch::report
