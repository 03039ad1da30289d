// pitch run rendering: the images `pitch render` (and `pitch train --render`) draws from a run
// directory: the recorded training episodes one by one and overlaid, and the greedy path.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace pitch::report {

/// How to draw.
struct RenderRunOptions {
  std::string episodes;       ///< "1,10,20,last" style; empty: every recorded episode
  std::filesystem::path out;  ///< image directory; empty: RUN/images
  int width = 800;
  int height = 560;
  bool grid = true;  ///< draw the area grid
};

/// Renders the images of the run in `dir`; returns the files written. runs::InputError for a run
/// that is not a ball-finding or gridworld run, or episodes that were not recorded.
std::vector<std::filesystem::path> render_run(const std::filesystem::path& dir,
                                              const RenderRunOptions& options);

}  // namespace pitch::report
