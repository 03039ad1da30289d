// pitch replay assets: the player's script and style (tools/report/replay_player.js and
// replay_player.css), embedded at build time so replay.html needs no file beside it.
#pragma once

namespace pitch::report {

/// The player's JavaScript (replay_player.js).
extern const char* const kReplayPlayerJs;
/// The player's CSS (replay_player.css).
extern const char* const kReplayPlayerCss;

}  // namespace pitch::report
