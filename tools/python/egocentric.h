// pitch Python module, the network-ready observation of the continuous mode
// (observation="egocentric", docs/python.md): the match seen from the learning robot, every
// entry normalised into [-1, 1] (finite bounds), headings as sin/cos so nothing wraps.
//
// Layout (kEgoSelfSize + kEgoOtherSize per other observed robot):
//   0-1   the robot's position x / (length/2 + goal depth + margin), y / (width/2 + margin)
//   2-3   sin, cos of its heading
//   4-5   its velocity in its own frame (forward, left) / max_wheel_speed
//   6     its angular velocity / (2 max_wheel_speed / wheel_base)
//   7-8   the ball in the robot's frame (ahead, left) / kEgoRange (field length + 2 depths)
//   9     the ball's distance / kEgoRange
//   10-11 the ball's velocity relative to the robot, in its frame / (2 max_wheel_speed)
//   12-13 the away goal's centre (the one the robot attacks) in its frame / kEgoRange
//   14-15 the home goal's centre in its frame / kEgoRange
//   then for each other observed robot (match order): its position in the robot's frame /
//   range (2), sin, cos of its heading relative to the robot's (2), its velocity relative to the
//   robot in the robot's frame / (2 max_wheel_speed) (2).
// Every entry is clamped to [-1, 1] (a body pushed faster than the scale saturates).
#pragma once

#include <span>

#include "sim/match.h"

namespace pitch::python {

/// Entries for the learning robot, the ball and the goals.
inline constexpr int kEgoSelfSize = 16;
/// Entries per other observed robot.
inline constexpr int kEgoOtherSize = 6;

/// Observation length with `robots` observed robots (the learning robot first).
constexpr int egocentric_size(int robots) {
  return kEgoSelfSize + (robots - 1) * kEgoOtherSize;
}

/// Writes the egocentric observation of `robots` (indices into the match's robots, the learning
/// robot first; at least one) to out (egocentric_size(robots.size()) floats, each in [-1, 1]).
void observe_egocentric(const sim::Match& match, std::span<const int> robots, float* out);

}  // namespace pitch::python
