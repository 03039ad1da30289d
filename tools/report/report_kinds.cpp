// The kind table of pitch::report, one entry per experiment kind in the order of
// worlds::ExperimentKind. Adding a kind: its functions in the report's files of that kind
// (declared in kind_parts.h) and one entry here (docs/architecture.md, "Adding a kind").
#include "tools/report/report_kinds.h"

#include <stdexcept>

#include "tools/report/confrontation_render.h"
#include "tools/report/keepaway_render.h"
#include "tools/report/kind_parts.h"

namespace pitch::report {
namespace {

using worlds::ExperimentKind;

const GridPaths kGridworldPaths{.unit = " cells",
                                .target = "the goal",
                                .path_return = true,
                                .grid = gridworld_grid,
                                .centres = gridworld_centres,
                                .background = gridworld_background};

const GridPaths kBallFindingPaths{.unit = " m",
                                  .target = "the ball",
                                  .physical = true,
                                  .grid = ball_finding_grid,
                                  .centres = ball_finding_centres,
                                  .background = ball_finding_background,
                                  .foreground = ball_finding_foreground};

/// Shooting: the world's own teams.
MatchRobots shoot_robots(const worlds::World& w) {
  const int home = static_cast<int>(w.sim.teams[0].robots.size());
  return {home, home + static_cast<int>(w.sim.teams[1].robots.size())};
}

/// Team play builds its teams from experiment.team_size: 2 x team_size robots, home first.
MatchRobots confrontation_robots(const worlds::World& w) {
  return {w.confrontation.team_size, 2 * w.confrontation.team_size};
}

}  // namespace

const std::vector<ReportKind>& report_kinds() {
  static const std::vector<ReportKind> kinds = {
      {},  // none
      {.render = render_gridworld, .paths = &kGridworldPaths},
      {.render = render_ball_finding,
       .replay = ball_finding_replay,
       .paths = &kBallFindingPaths,
       .area_maps = true},
      {.render = render_confrontation, .replay = match_replay, .robots = shoot_robots},
      {.render = render_confrontation,
       .replay = match_replay,
       .robots = confrontation_robots,
       .one_table = false},
      {.render = render_keepaway, .replay = keepaway_replay},
  };
  static_assert(static_cast<int>(ExperimentKind::kKeepaway) == 5, "one entry per kind");
  return kinds;
}

const ReportKind& report_kind(const worlds::World& w) {
  const auto i = static_cast<std::size_t>(w.kind);
  if (i >= report_kinds().size()) throw std::logic_error("report_kind: a kind without an entry");
  return report_kinds()[i];
}

}  // namespace pitch::report
