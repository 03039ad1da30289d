// pitch::report kind table: everything the report, the run images, the replays and the checks
// draw or compare differently per experiment kind, one entry per kind (report_kinds.cpp; the
// kinds' functions in the report's per-kind files, declared in kind_parts.h). Callers look a
// world's kind up here instead of switching on it.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <utility>
#include <vector>

#include "render/scene.h"
#include "sim/types.h"
#include "tools/report/replay_data.h"
#include "tools/report/run_render.h"
#include "tools/runs/run_reader.h"
#include "worlds/world.h"

namespace pitch::report {

/// A kind whose greedy policy is a path over numbered areas (gridworld: its cells; ball finding:
/// the areas of its field grid): golden paths, path overlays, path differences.
struct GridPaths {
  const char* unit;    ///< the unit of a distance between paths (" cells", " m")
  const char* target;  ///< where a successful path ends ("the goal", "the ball")
  /// The greedy path is a physical trajectory (trajectories/greedy.csv) and the run records
  /// training episodes to replay; otherwise the path is the areas' centres.
  bool physical = false;
  /// The path has a return of its own, compared by `allow: equal_cost` (gridworld).
  bool path_return = false;
  /// The cols x rows grid the world's areas number.
  std::pair<int, int> (*grid)(const worlds::World& w) = nullptr;
  /// The centres of `areas` numbered on a cols x rows grid, in the overlay's coordinates.
  std::vector<sim::Vec2> (*centres)(const worlds::World& w, const std::vector<std::int64_t>& areas,
                                    int cols, int rows) = nullptr;
  /// The overlay's picture under the paths, `width` pixels wide.
  render::Scene (*background)(const worlds::World& w, int width) = nullptr;
  /// What the overlay draws over the paths (ball finding: the ball); null: nothing.
  void (*foreground)(const worlds::World& w, render::Scene& scene) = nullptr;
};

/// The robots of a kind's match: the home team's and all of them, home first.
struct MatchRobots {
  int home = 0;
  int all = 0;
};

/// What pitch::report and pitch::check know of one experiment kind.
struct ReportKind {
  /// `pitch render`: the images of a finished run; null: nothing to render.
  std::vector<std::filesystem::path> (*render)(const runs::RunFiles& run,
                                               const RenderRunOptions& options) = nullptr;
  /// `pitch replay`: the browser replay of a finished run; null: none.
  Replay (*replay)(const runs::RunFiles& run, const std::string& episodes) = nullptr;
  /// The robots of its match (shooting: the world's teams; team play: experiment.team_size).
  MatchRobots (*robots)(const worlds::World& w) = nullptr;
  /// Its greedy path over areas; null: the kind has none.
  const GridPaths* paths = nullptr;
  /// The report draws its maps over the field's area grid (the greedy action per cell, the
  /// visits heat map) and the run's trajectory images (ball finding).
  bool area_maps = false;
  /// Its runs keep one Q table (q.qtable) unless td0 (not team play: one table per learner).
  bool one_table = true;
};

/// The entry of the world's kind.
const ReportKind& report_kind(const worlds::World& w);

/// Every entry, in the order of the world's kinds (kind none first).
const std::vector<ReportKind>& report_kinds();

}  // namespace pitch::report
