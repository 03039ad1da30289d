// pitch replay pages: one self-contained replay.html (the player's script and style and the
// recorded episodes inline, no external URL) that plays a run's recorded episodes on a canvas
// at the world's scale, with the field drawn as the PNGs draw it (docs/replays.md).
#pragma once

#include <filesystem>
#include <string>

#include "tools/report/replay_data.h"

namespace pitch::report {

/// How the page is drawn: the canvas size in pixels (the PNGs' default 800 x 560).
struct ReplayPageOptions {
  int width = 800;
  int height = 560;
  bool grid = true;  ///< draw the area grid of a ball-finding run
};

/// The replay's episodes as the page's JSON: positions quantised to `q` metres (1 mm unless the
/// field is larger than 30 m), headings to 1e-4 rad, little-endian integer arrays in base64.
std::string replay_json(const Replay& replay, const ReplayPageOptions& options = {});

/// The whole page for a replay.
std::string replay_html(const Replay& replay, const ReplayPageOptions& options = {});

/// Reads the replay of `dir` (read_replay) and writes it atomically to `file`.
void write_replay(const std::filesystem::path& dir, const std::string& episodes,
                  const std::filesystem::path& file, const ReplayPageOptions& options = {});

}  // namespace pitch::report
