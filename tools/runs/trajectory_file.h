// pitch trajectory files (run/trajectories/*.csv): the physical path of the agent and the
// ball during one episode, one row per recorded physics step (docs/file_formats.md).
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "sim/types.h"

namespace pitch::runs {

/// One recorded episode: parallel arrays, one entry per recorded physics step.
struct Trajectory {
  std::vector<std::int64_t> ticks;
  std::vector<sim::Pose> agent;
  std::vector<sim::Vec2> ball;
  std::vector<int> areas;  ///< the agent's area after every decision (may be empty)
};

/// Writes a trajectory as CSV (`tick,agent_x,agent_y,agent_heading,ball_x,ball_y`) atomically,
/// and its decision areas, when any, as a second file `<stem>_areas.csv`.
void write_trajectory(const std::filesystem::path& path, const Trajectory& t);

/// Reads a trajectory CSV written by write_trajectory; InputError naming the file and line
/// for anything malformed.
Trajectory read_trajectory(const std::filesystem::path& path);

/// `trajectories/episode_0001.csv` for 1-based episode 1.
std::string episode_file_name(std::uint64_t episode);

/// The 1-based episodes with a file `trajectories/episode_NNNN<suffix>` in run directory `dir`
/// (".csv": the agent's trajectories, "_team.csv": team play's), ascending.
std::vector<std::uint64_t> recorded_episodes(const std::filesystem::path& dir,
                                             std::string_view suffix = ".csv");

/// "1, 10, 20" (or "none"), for messages that list recorded episodes.
std::string episode_list_text(const std::vector<std::uint64_t>& episodes);

}  // namespace pitch::runs
