// pitch::sim snapshots: the plain data every consumer (agents, learners, metrics, renderer)
// reads after each physics step. Trivially copyable; never holds Box2D pointers.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "sim/types.h"

namespace pitch::sim {

/// Most robots per team and in total (the fixed capacity of a snapshot).
inline constexpr int kMaxRobotsPerTeam = 5;
inline constexpr int kMaxRobots = 2 * kMaxRobotsPerTeam;

/// Why an episode was stopped by the simulator. Anything but kNone ends the episode.
enum class Fault : std::uint8_t {
  kNone = 0,
  kNanCommand,    ///< a wheel command was NaN or infinite
  kNonFinite,     ///< a body's position or velocity stopped being finite
  kOverSpeed,     ///< a body moved faster than referee.max_speed
  kBallEscaped,   ///< the ball's centre left the field and goal pockets
  kRobotEscaped,  ///< a robot's centre left the field and goal pockets
};

/// A short stable name of a fault ("none", "nan_command", ...).
const char* to_string(Fault fault);

/// One robot in a snapshot.
struct RobotState {
  int team = 0;  ///< 0 home (attacks +x), 1 away
  Pose pose;     ///< heading wrapped to [-pi, pi]
  Vec2 velocity;
  double angular_velocity = 0.0;  ///< rad/s, counter-clockwise
  bool holding = false;           ///< its dribbler gripped the ball in this step
};

/// The ball in a snapshot.
struct BallState {
  Vec2 position;
  Vec2 velocity;
};

/// Who controls the ball (robot index into MatchState::robots, or -1 when free).
struct Possession {
  int robot = -1;
  int team = -1;
};

/// What happened during the step that produced the snapshot.
struct StepEvents {
  int goal_team = -1;               ///< team that scored this step, or -1
  int steal_team = -1;              ///< team that stole the ball this step, or -1
  bool possession_changed = false;  ///< team possession differs from the previous step
};

/// The state of a match after a step.
struct MatchState {
  std::int64_t tick = 0;  ///< steps since reset
  double time = 0.0;      ///< tick * dt, seconds
  BallState ball;
  int robot_count = 0;  ///< valid entries of robots: home robots first, then away
  std::array<RobotState, kMaxRobots> robots{};
  std::array<int, 2> score{};
  Possession possession;
  StepEvents events;
  Fault fault = Fault::kNone;

  /// The valid robots.
  std::span<const RobotState> robot_span() const {
    return {robots.data(), static_cast<std::size_t>(robot_count)};
  }
};

/// A stable 64-bit hash of a snapshot: fixed field order, doubles hashed by their bits.
std::uint64_t hash_state(const MatchState& state);

}  // namespace pitch::sim
