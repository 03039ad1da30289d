// pitch::sim world definition: plain aggregates (Box2D-style "defs") that describe a world.
// worlds/ fills them from YAML and validates them; sim/ builds the physics from them.
// All units SI: metres, seconds, kilograms, radians.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "sim/types.h"

namespace pitch::sim {

/// Fixed-step integration settings.
struct PhysicsDef {
  double dt = 1.0 / 60.0;       ///< step length in seconds
  int velocity_iterations = 8;  ///< Box2D velocity solver iterations
  int position_iterations = 3;  ///< Box2D position solver iterations

  friend bool operator==(const PhysicsDef&, const PhysicsDef&) = default;
};

/// A goal pocket, centred on a short wall.
struct GoalDef {
  double width = 0.40;  ///< mouth width (y extent), metres
  double depth = 0.15;  ///< pocket depth behind the goal line, metres

  friend bool operator==(const GoalDef&, const GoalDef&) = default;
};

/// The playing field: a rectangle with walls and a goal in each short wall.
struct FieldDef {
  double length = 4.00;           ///< x extent, metres
  double width = 2.80;            ///< y extent, metres
  double wall_restitution = 0.5;  ///< ball-wall bounce speed ratio
  double wall_friction = 0.2;     ///< wall friction coefficient
  GoalDef goal;

  friend bool operator==(const FieldDef&, const FieldDef&) = default;
};

/// The ball (a golf ball by default).
struct BallDef {
  double radius = 0.0213;             ///< metres
  double mass = 0.046;                ///< kilograms
  double rolling_deceleration = 0.3;  ///< constant deceleration while rolling, m/s^2
  double linear_damping = 0.05;       ///< extra velocity-proportional damping, 1/s
  double restitution = 0.5;           ///< ball-robot bounce
  Vec2 position{0.0, 0.0};            ///< kick-off position

  friend bool operator==(const BallDef&, const BallDef&) = default;
};

/// The optional kicker on a robot's front face.
struct KickerDef {
  bool enabled = false;
  double impulse = 0.05;  ///< impulse given to a touching ball, N*s

  friend bool operator==(const KickerDef&, const KickerDef&) = default;
};

/// The optional dribbler: a spinning bar on the front face that grips a touching ball and pulls
/// it to the middle of the face. Its one strength, hold_force, fixes every limit: the grip is
/// lost when keeping the ball would need more than hold_force, i.e. when the robot turns faster
/// than sqrt(hold_force / (m_ball * d)) (d = centre-to-ball distance), accelerates the ball
/// sideways or backward by more than hold_force / m_ball, or an opponent pushes the ball with
/// more than hold_force; a kick releases it for release_time (sim/README.md).
struct DribblerDef {
  bool enabled = false;
  double hold_force = 0.15;   ///< most force the bar exerts on the ball, N
  double reach = 0.01;        ///< largest ball-face gap at which the bar grips, m
  double release_time = 0.1;  ///< after the kicker fires, seconds without grip

  friend bool operator==(const DribblerDef&, const DribblerDef&) = default;
};

/// A differential-drive robot (a cube with two wheels).
struct RobotDef {
  double size = 0.075;           ///< side of the square body, metres
  double mass = 0.5;             ///< kilograms
  double wheel_base = 0.065;     ///< distance between the wheels, metres
  double max_wheel_speed = 1.5;  ///< m/s
  double max_wheel_accel = 6.0;  ///< m/s^2, commanded wheel speed slew limit
  double traction = 0.8;         ///< wheel-ground friction coefficient (limits drive force)
  KickerDef kicker;
  DribblerDef dribbler;
  Pose start;  ///< kick-off pose

  friend bool operator==(const RobotDef&, const RobotDef&) = default;
};

/// One team: its robots in order. Team 0 is "home" (attacks +x), team 1 "away".
struct TeamDef {
  std::vector<RobotDef> robots;

  friend bool operator==(const TeamDef&, const TeamDef&) = default;
};

/// Referee rules.
struct RefereeDef {
  double possession_gap = 0.02;      ///< ball-body gap under which a robot may control it, m
  double possession_min_time = 0.1;  ///< time within the gap before control counts, s
  double steal_max_free_time = 1.0;  ///< longest free-ball gap for a change to count as steal, s
  bool reset_on_goal = true;         ///< kick-off reset after a goal
  double max_speed = 20.0;           ///< any body faster than this (m/s) is a fault
  /// Who holds a contested ball (robots of both teams in control range): false keeps it with
  /// its last owner; true gives it to the robot whose dribbler grips it when only one team's
  /// dribblers do, and otherwise leaves it free until the physics separates the robots.
  bool contest_by_dribbler = false;

  friend bool operator==(const RefereeDef&, const RefereeDef&) = default;
};

/// Seeded physics noise (the `noise` section), drawn from a NoiseRng seeded by the world's
/// seed (Match::reset). All zero, the default, is a deterministic world: a run's only
/// randomness is then what its drivers or learners draw.
struct NoiseDef {
  double kickoff_jitter = 0.0;  ///< each kick-off moves ball and robots by U[-j, j) per axis, m
  double wheel_jitter = 0.0;    ///< added to each commanded wheel speed every step, U[-w, w), m/s

  /// True when any noise is on.
  bool any() const { return kickoff_jitter > 0.0 || wheel_jitter > 0.0; }

  friend bool operator==(const NoiseDef&, const NoiseDef&) = default;
};

/// The one default seed: of a world without `seed:` (and so of its noise, drivers and
/// learners) and of an evaluation without `--seed`.
inline constexpr std::uint64_t kDefaultSeed = 1;

/// A whole world: what Match needs to build and run the physics.
struct WorldDef {
  std::string name = "world";
  std::uint64_t seed =
      kDefaultSeed;  ///< seeds the noise (and, in the layers above, drivers and learners)
  PhysicsDef physics;
  FieldDef field;
  BallDef ball;
  std::array<TeamDef, 2> teams;  ///< [0] home, [1] away; 0-5 robots each
  RefereeDef referee;
  NoiseDef noise;

  friend bool operator==(const WorldDef&, const WorldDef&) = default;
};

}  // namespace pitch::sim
