// pitch replay data: the recorded episodes of a run directory (ball finding, shooting, team play;
// keepaway's evaluation kick-offs played again) or of a `pitch simulate` directory, read into one
// shape for the HTML replay player: every robot's pose and the ball per recorded tick, possession,
// and the goals, steals and possession changes as events.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "sim/world_def.h"

namespace pitch::report {

/// What happened at a recorded row.
enum class ReplayEventKind { kGoal, kSteal, kPossession };

/// One event: the row it happened at and the team it is for (the scoring team of a goal, the
/// team that won the ball of a steal or possession change).
struct ReplayEvent {
  std::size_t row = 0;
  ReplayEventKind kind = ReplayEventKind::kPossession;
  int team = 0;
};

/// One robot as the replay draws it.
struct ReplayRobot {
  std::string id;         ///< the label drawn beside it: "r0", "r1", ... as in the files
  int team = 0;           ///< 0 home, 1 away
  double size = 0.075;    ///< side of the square body, metres
  std::uint32_t rgb = 0;  ///< body colour, as the PNGs of the same kind draw it
  bool dribbler = false;  ///< drawn with the dribbler's bar on its front face
};

/// One recorded episode: parallel arrays, one entry per recorded row.
struct ReplayEpisode {
  std::uint64_t episode = 0;  ///< 1-based (0 for a simulation)
  std::string caption;
  std::vector<std::int64_t> ticks;
  std::vector<sim::Vec2> ball;
  std::vector<std::vector<sim::Pose>> robots;  ///< [robot][row]
  std::vector<int> possession;                 ///< team per row, -1 none; empty: not recorded
  std::vector<int> holder;                     ///< robot per row holding the ball, -1 none
  std::vector<ReplayEvent> events;             ///< in row order
};

/// The replay of one directory.
struct Replay {
  std::string title;  ///< world name and what was recorded
  std::string kind;   ///< "ball_finding", "shoot", "confrontation", "keepaway" or "simulate"
  sim::WorldDef world;
  int grid_cols = 0;  ///< the agent's area grid (ball finding); 0: none
  int grid_rows = 0;
  std::vector<ReplayRobot> robots;
  std::vector<ReplayEpisode> episodes;
  std::vector<sim::Vec2> ghost;  ///< the greedy path after training (ball finding); may be empty
};

/// Reads the replay of `dir`: a run directory of `pitch train` (its recorded episodes named by
/// `episodes`, "1,10,20,last" style, empty for every recorded one) or of `pitch simulate`
/// (snapshots.csv; `episodes` must be empty). runs::InputError naming the file for anything
/// malformed, for episodes that were not recorded and for kinds without trajectories.
Replay read_replay(const std::filesystem::path& dir, const std::string& episodes);

}  // namespace pitch::report
