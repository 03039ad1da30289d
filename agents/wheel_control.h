// pitch::agents continuous control of a physics experiment (the Python module's continuous
// mode, docs/python.md): the learning robot's two wheel speeds held for a number of physics
// steps instead of a macro-action, and the match observed as a float32 vector of poses and
// velocities in SI units. The environments that offer it (BallFindingEnv, ShootEnv) implement
// WheelControl beside learning::Environment; step_wheels shares their step()'s bookkeeping.
//
// Observation: for each observed robot (the learning robot first, then the others in match
// order) x, y (m), heading (rad, [-pi, pi]), vx, vy (m/s), angular velocity (rad/s); then the
// ball's x, y, vx, vy. Bounds: positions inside the walls and goal pockets (robots may be
// kRobotEscapeMargin past them, as the fault check allows), velocity components within
// +-referee.max_speed (a faster body is a fault), angular velocity unbounded. Values are
// clamped to the bounds.
#pragma once

#include <cstdint>
#include <span>

#include "learning/environment.h"
#include "sim/command.h"
#include "sim/match.h"

namespace pitch::agents {

/// Observation entries per robot and for the ball.
inline constexpr int kRobotObservationSize = 6;
inline constexpr int kBallObservationSize = 4;

/// Observation length for `robots` observed robots.
constexpr int observation_size(int robots) {
  return robots * kRobotObservationSize + kBallObservationSize;
}
/// The longest observation (every robot of a match observed).
inline constexpr int kMaxObservationSize = observation_size(sim::kMaxRobots);

/// The observation bounds (observation_size(robots) entries each) for a match of `world`.
void observation_bounds(const sim::WorldDef& world, int robots, float* low, float* high);

/// Writes the observation of `robots` (indices into state.robots) and the ball to out,
/// clamped to observation_bounds.
void observe(const sim::WorldDef& world, const sim::MatchState& state, std::span<const int> robots,
             float* out);

/// A physics environment driven by wheel speeds.
class WheelControl {
 public:
  virtual ~WheelControl() = default;
  /// One decision: the learning robot commands `wheels` (m/s; the physics clamps to the robot's
  /// max_wheel_speed and slews by max_wheel_accel; no kick) for `physics_steps` physics steps,
  /// fewer when the episode ends inside them. Reward, termination, truncation and metrics as
  /// the environment's step(). Throws std::invalid_argument for physics_steps < 1,
  /// std::logic_error after the episode ended.
  virtual learning::Step step_wheels(sim::WheelCommand wheels, int physics_steps) = 0;
  /// The robots observed (learning robot first), indices into the match's robots.
  virtual std::span<const int> observed_robots() const = 0;
  /// The match being driven.
  virtual const sim::Match& controlled_match() const = 0;
  /// The default physics steps per decision: the experiment's stay epoch (epoch.stay / dt).
  virtual int default_physics_steps() const = 0;

  /// observation_size(observed robots).
  int observation_size() const;
  /// The observation now (observation_size() floats).
  void observe(float* out) const;
  /// The learning robot's max_wheel_speed, m/s: the action bounds.
  double max_wheel_speed() const;
};

}  // namespace pitch::agents
