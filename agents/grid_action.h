// pitch::agents grid actions: the five moves of the ball-finding experiment (paper section 4.1).
#pragma once

#include <cstdint>

namespace pitch::agents {

/// One decision on the area grid. "Up" is +y (toward the top wall), "right" is +x (toward the
/// away goal). The numbering is the action index of the Q table.
enum class GridAction : std::uint8_t { kStay = 0, kUp = 1, kDown = 2, kLeft = 3, kRight = 4 };

/// Number of grid actions.
inline constexpr int kNumGridActions = 5;

/// A short stable name ("stay", "up", "down", "left", "right").
constexpr const char* to_string(GridAction action) {
  switch (action) {
    case GridAction::kStay:
      return "stay";
    case GridAction::kUp:
      return "up";
    case GridAction::kDown:
      return "down";
    case GridAction::kLeft:
      return "left";
    case GridAction::kRight:
      return "right";
  }
  return "?";
}

}  // namespace pitch::agents
