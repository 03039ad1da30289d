// pitch::agents keepaway definition (Stone, Sutton and Kuhlmann 2005): N keepers (home robots)
// keep the ball from N-1 takers (away robots) inside a square region of the field. Plain data
// filled from a world file's `experiment:` section (kind: keepaway) by worlds/.
#pragma once

#include <cstdint>

#include "sim/types.h"

namespace pitch::agents {

/// The tile coding of the keepaway state (the study's: every variable tiled alone, 32 tilings).
struct KeepawayTiles {
  int tilings = 32;                ///< offset tilings per state variable
  double distance = 0.24;          ///< tile width of the distance variables, m
  double angle = 0.1745329252;     ///< tile width of the angle variables, rad (10 degrees)
  unsigned table_size = 1u << 15;  ///< weights (hashed)

  friend bool operator==(const KeepawayTiles&, const KeepawayTiles&) = default;
};

/// Where the keepers start an episode.
enum class KeepawayStart : std::uint8_t {
  kCorners,  ///< their kick-off poses (RobotDef::start), moved by start_jitter
  kRandom,   ///< uniformly in a disc of radius region / 4 about them (apart, away from the takers)
};

/// How a keeper passes (PassBall).
enum class KeepawayPassStyle : std::uint8_t {
  /// Walk round the ball to stand behind it on the line to the teammate, then strike it with
  /// the kicker at pass_speed (agents::BallAction).
  kWalkRound,
  /// Trap the ball on the dribbler, turn with it to face the teammate and kick it with the
  /// power that makes it arrive at pass_arrival_speed (agents::WithBallAction kPass); the
  /// receiver faces the ball and traps it. The keepers' dribblers are on (robot.dribbler's
  /// strength), the takers' off.
  kDribbler,
};

/// The keepaway task.
struct KeepawayDef {
  int keepers = 3;                  ///< N >= 2 (home robots)
  int takers = 2;                   ///< N - 1 (away robots)
  double region = 1.6;              ///< side of the square region, m
  sim::Vec2 centre{0.0, 0.0};       ///< centre of the region
  double pass_speed = 1.2;          ///< ball speed the kicker gives a pass, m/s
  double strike_speed = 0.3;        ///< robot speed while striking a pass, m/s
  double hold_time = 0.1;           ///< how long a HoldBall lasts, s
  double keeper_speed = 0.9;        ///< keepers' speed cap (go to ball, get open), m/s
  double taker_speed = 0.45;        ///< takers' speed cap, m/s
  double control_gap = 0.03;        ///< ball this close to a keeper's body, and slow: it decides
  double control_speed = 0.3;       ///< "slow": ball speed under this, m/s
  double taker_gap = 0.005;         ///< a taker this close to the ball has it: episode ends
  double max_time = 60.0;           ///< episodes are cut (truncated) after this long, s
  double hand_hold_distance = 0.8;  ///< hand-coded policy: hold while no taker is this close, m
  double start_jitter = 0.05;       ///< kick-off positions drawn +- this per axis, m
  int eval_episodes = 50;           ///< evaluation kick-offs of the learned and benchmark policies
  KeepawayStart start = KeepawayStart::kCorners;  ///< keepers' start placement
  double actuator_noise = 0.0;  ///< every wheel command x (1 + U[-this, this)) per tick
  double kick_noise = 0.0;      ///< a pass's aim turned by U[-this, this) rad about the ball
  /// One learner per keeper (the study's): each keeper's own weights (the keeper index is
  /// tiled with every variable); false: one set of weights shared by all keepers.
  bool per_keeper = false;
  /// The study's trace rule (learning::LinearSarsaParams::clear_unchosen_traces).
  bool clear_unchosen_traces = false;
  KeepawayPassStyle pass = KeepawayPassStyle::kWalkRound;  ///< how PassBall moves the ball
  double pass_arrival_speed = 0.35;  ///< dribbler pass: the ball reaches the teammate this fast
  KeepawayTiles tiles;

  friend bool operator==(const KeepawayDef&, const KeepawayDef&) = default;
};

}  // namespace pitch::agents
