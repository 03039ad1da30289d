#include "sim/match.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include "sim/ball.h"
#include "sim/field.h"
#include "sim/physics.h"
#include "sim/robot.h"
#include "sim/scale.h"

namespace pitch::sim {
namespace {

using detail::to_metres;
using detail::to_units;

const WorldDef& validated(const WorldDef& def) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw std::invalid_argument("pitch::sim::Match: " + what);
  };
  require(def.physics.dt > 0.0, "physics.dt must be positive");
  require(def.ball.radius > 0.0 && def.ball.mass > 0.0, "ball radius and mass must be positive");
  require(def.field.length > 0.0 && def.field.width > 0.0, "field size must be positive");
  require(std::isfinite(def.noise.kickoff_jitter) && def.noise.kickoff_jitter >= 0.0 &&
              std::isfinite(def.noise.wheel_jitter) && def.noise.wheel_jitter >= 0.0,
          "noise amplitudes must be finite and not negative");
  for (int t = 0; t < 2; ++t) {
    require(def.teams[t].robots.size() <= static_cast<std::size_t>(kMaxRobotsPerTeam),
            "a team has more than " + std::to_string(kMaxRobotsPerTeam) + " robots");
    for (const RobotDef& r : def.teams[t].robots) {
      require(r.size > 0.0 && r.mass > 0.0 && r.wheel_base > 0.0,
              "robot size, mass and wheel_base must be positive");
      const DribblerDef& d = r.dribbler;
      require(std::isfinite(d.hold_force) && d.hold_force >= 0.0 && std::isfinite(d.reach) &&
                  d.reach >= 0.0 && std::isfinite(d.release_time) && d.release_time >= 0.0,
              "dribbler hold_force, reach and release_time must be finite and not negative");
    }
  }
  return def;
}

double wrap_angle(double a) {
  return std::remainder(a, 2.0 * std::numbers::pi);
}

// Headings of bodies are kept within (-2 pi, 2 pi) by apply_commands: one turn of wrapping
// does, without the cost of std::remainder on every robot every step.
double wrap_small_angle(double a) {
  constexpr double kPi = std::numbers::pi;
  if (a > kPi) return a - 2.0 * kPi;
  if (a < -kPi) return a + 2.0 * kPi;
  return a;
}

bool finite(b2Vec2 v) {
  return std::isfinite(v.x) && std::isfinite(v.y);
}

}  // namespace

Match::Match(const WorldDef& def) : def_(validated(def)), referee_(def_) {
  robot_defs_ = detail::flatten_robots(def_);
  reset();
}

Match::~Match() = default;
Match::Match(Match&&) noexcept = default;
Match& Match::operator=(Match&&) noexcept = default;

void Match::reset() {
  reset(def_.seed);
}

void Match::reset(std::uint64_t noise_seed) {
  // A rebuilt world rather than repositioned bodies: Box2D's broad-phase tree and contact list
  // keep their history, which changes the solver's contact order and so the float results.
  // Building a world this small costs about as much as a few steps.
  physics_.reset();
  physics_ = detail::build_physics(def_);
  wheels_.assign(robot_defs_.size(), {});
  release_ticks_.assign(robot_defs_.size(), 0);
  referee_.reset();
  noise_ = NoiseRng(noise_seed);
  placed_ = false;
  state_ = {};
  state_.robot_count = static_cast<int>(robot_defs_.size());
  for (int i = 0; i < state_.robot_count; ++i)
    state_.robots[i].team = i < static_cast<int>(def_.teams[0].robots.size()) ? 0 : 1;
  read_bodies();
  // The world is built at the exact kick-off positions; jitter moves the bodies before any step.
  if (def_.noise.kickoff_jitter > 0.0) kick_off();
}

const MatchState& Match::step(std::span<const WheelCommand> commands) {
  if (commands.size() != robot_defs_.size())
    throw std::invalid_argument("pitch::sim::Match::step: expected " +
                                std::to_string(robot_defs_.size()) + " commands, got " +
                                std::to_string(commands.size()));
  if (state_.fault != Fault::kNone) return state_;
  state_.events = {};
  if (!apply_commands(commands)) return state_;
  world_step();
  read_sensors();
  if (state_.fault != Fault::kNone) return state_;
  run_referee();
  snapshot();
  return state_;
}

bool Match::apply_commands(std::span<const WheelCommand> commands) {
  for (const WheelCommand& c : commands) {
    if (!std::isfinite(c.left) || !std::isfinite(c.right)) {
      fail(Fault::kNanCommand);
      return false;
    }
  }
  // Bodies placed by set_ball/set_robot_pose since the last step are checked before Box2D
  // sees them (it caps speeds at b2_maxTranslation per step, hiding an absurd velocity).
  if (placed_) {
    placed_ = false;
    if (const Fault f = check_bodies(); f != Fault::kNone) {
      fail(f);
      return false;
    }
  }
  const double dt = def_.physics.dt;
  b2Body& ball = *physics_->ball;
  for (std::size_t i = 0; i < commands.size(); ++i) {
    b2Body& body = *physics_->robots[i];
    const RobotDef& robot = *robot_defs_[i];
    // Keep Box2D's float angle small: it accumulates without bound while a robot spins.
    if (std::abs(body.GetAngle()) > 2.0 * std::numbers::pi)
      body.SetTransform(body.GetPosition(), static_cast<float>(wrap_angle(body.GetAngle())));
    WheelCommand command = commands[i];
    if (def_.noise.wheel_jitter > 0.0) {
      command.left += noise_.symmetric(def_.noise.wheel_jitter);
      command.right += noise_.symmetric(def_.noise.wheel_jitter);
    }
    wheels_[i] = detail::slew_wheels(robot, wheels_[i], command, dt);
    detail::apply_drive(body, robot, wheels_[i], dt);
    bool kicked = false;
    if (commands[i].kick && robot.kicker.enabled &&
        detail::ball_at_front(body, robot, ball.GetPosition(), def_.ball.radius)) {
      detail::kick(body, robot, ball, commands[i].kick_power);
      kicked = true;
    }
    state_.robots[i].holding = false;
    if (!robot.dribbler.enabled) continue;
    if (kicked)
      release_ticks_[i] = static_cast<int>(std::ceil(robot.dribbler.release_time / dt - 1e-9));
    if (release_ticks_[i] > 0) {
      --release_ticks_[i];
    } else if (commands[i].dribble) {
      state_.robots[i].holding = detail::dribble(body, robot, ball, def_.ball.radius, dt);
    }
  }
  detail::apply_rolling_resistance(ball, def_.ball, dt);
  return true;
}

void Match::world_step() {
  physics_->world.Step(static_cast<float>(def_.physics.dt), def_.physics.velocity_iterations,
                       def_.physics.position_iterations);
}

void Match::read_sensors() {
  if (const Fault f = check_bodies(); f != Fault::kNone) {
    fail(f);
    return;
  }
  read_bodies();
}

void Match::run_referee() {
  referee_.update(state_, def_.physics.dt);
  if (state_.events.goal_team >= 0 && def_.referee.reset_on_goal) kick_off();
}

void Match::snapshot() {
  ++state_.tick;
  state_.time = static_cast<double>(state_.tick) * def_.physics.dt;
}

void Match::kick_off() {
  const b2Vec2 ball = to_units(jittered(def_.ball.position));
  physics_->ball->SetTransform(ball, 0.0f);
  physics_->ball->SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  for (int i = 0; i < state_.robot_count; ++i) {
    Pose start = robot_defs_[i]->start;
    const Vec2 p = jittered(start.position());
    start.x = p.x;
    start.y = p.y;
    set_robot_pose(i, start);
  }
  referee_.kick_off(state_);
  read_bodies();
}

// Without kick-off jitter the position is returned untouched (not even + 0.0, which would turn
// a -0.0 into +0.0) and nothing is drawn, so noise-free worlds step exactly as before.
Vec2 Match::jittered(Vec2 position) {
  const double a = def_.noise.kickoff_jitter;
  if (a <= 0.0) return position;
  const double dx = noise_.symmetric(a);
  const double dy = noise_.symmetric(a);
  return {position.x + dx, position.y + dy};
}

void Match::read_bodies() {
  const b2Body& ball = *physics_->ball;
  state_.ball = {to_metres(ball.GetPosition()), to_metres(ball.GetLinearVelocity())};
  for (int i = 0; i < state_.robot_count; ++i) {
    const b2Body& body = *physics_->robots[i];
    RobotState& r = state_.robots[i];
    const b2Vec2 p = body.GetPosition();
    r.pose = {to_metres(p.x), to_metres(p.y), wrap_small_angle(body.GetAngle())};
    r.velocity = to_metres(body.GetLinearVelocity());
    r.angular_velocity = body.GetAngularVelocity();
  }
}

Fault Match::check_bodies() const {
  const b2Body& ball = *physics_->ball;
  const double max_speed = to_units(def_.referee.max_speed);
  const double max_speed_sq = max_speed * max_speed;
  const auto check = [&](const b2Body& body) {
    const b2Vec2 p = body.GetPosition(), v = body.GetLinearVelocity();
    if (!finite(p) || !finite(v) || !std::isfinite(body.GetAngularVelocity()))
      return Fault::kNonFinite;
    if (static_cast<double>(v.x) * v.x + static_cast<double>(v.y) * v.y > max_speed_sq)
      return Fault::kOverSpeed;
    return Fault::kNone;
  };
  if (const Fault f = check(ball); f != Fault::kNone) return f;
  if (!inside_field(def_.field, to_metres(ball.GetPosition()))) return Fault::kBallEscaped;
  for (int i = 0; i < state_.robot_count; ++i) {
    const b2Body& body = *physics_->robots[i];
    if (const Fault f = check(body); f != Fault::kNone) return f;
    if (!inside_field(def_.field, to_metres(body.GetPosition()), kRobotEscapeMargin))
      return Fault::kRobotEscaped;
  }
  return Fault::kNone;
}

void Match::fail(Fault fault) {
  if (state_.fault != Fault::kNone) return;
  state_.fault = fault;
  referee_.count_fault();
}

void Match::set_robot_pose(int robot, Pose pose) {
  b2Body& body = *physics_->robots.at(robot);
  // Box2D's broad phase must never see a NaN; a bad pose is a fault like a NaN command.
  if (!std::isfinite(pose.x) || !std::isfinite(pose.y) || !std::isfinite(pose.heading)) {
    fail(Fault::kNonFinite);
    return;
  }
  body.SetTransform(to_units(pose.position()), static_cast<float>(wrap_angle(pose.heading)));
  body.SetLinearVelocity(b2Vec2(0.0f, 0.0f));
  body.SetAngularVelocity(0.0f);
  wheels_[robot] = {};
  placed_ = true;
  read_bodies();
}

void Match::set_ball(Vec2 position, Vec2 velocity) {
  b2Body& ball = *physics_->ball;
  if (!std::isfinite(position.x) || !std::isfinite(position.y) || !std::isfinite(velocity.x) ||
      !std::isfinite(velocity.y)) {
    fail(Fault::kNonFinite);
    return;
  }
  ball.SetTransform(to_units(position), 0.0f);
  ball.SetLinearVelocity(to_units(velocity));
  placed_ = true;
  read_bodies();
}

}  // namespace pitch::sim
