#include "agents/scripted_drivers.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "agents/drive_controller.h"
#include "learning/rng.h"
#include "learning/seed_streams.h"
#include "sim/field.h"

namespace pitch::agents {
namespace {

using sim::MatchState;
using sim::Vec2;
using sim::WheelCommand;

constexpr std::array<std::string_view, 3> kNames = {"idle", "random", "chase"};

std::vector<sim::RobotDef> flatten(const sim::WorldDef& def) {
  std::vector<sim::RobotDef> out;
  for (const sim::TeamDef& team : def.teams)
    out.insert(out.end(), team.robots.begin(), team.robots.end());
  return out;
}

class IdleDriver final : public Driver {
 public:
  void commands(const MatchState&, std::span<WheelCommand> out) override {
    std::fill(out.begin(), out.end(), WheelCommand{});
  }
};

class RandomDriver final : public Driver {
 public:
  // How long a random command is held: long enough to go somewhere.
  static constexpr double kHoldSeconds = 0.5;

  RandomDriver(const sim::WorldDef& def, std::uint64_t seed)
      : robots_(flatten(def)),
        seed_(seed),
        hold_ticks_(std::max<std::int64_t>(1, std::llround(kHoldSeconds / def.physics.dt))) {
    reset();
  }

  void reset() override {
    rngs_.clear();
    // One stream per robot, so adding a robot does not change the others' drive.
    for (std::size_t i = 0; i < robots_.size(); ++i)
      rngs_.emplace_back(learning::derive_seed(seed_, learning::kFirstRobotStream + i));
    current_.assign(robots_.size(), {});
    drawn_ = false;
  }

  void commands(const MatchState& state, std::span<WheelCommand> out) override {
    if (!drawn_ || state.tick % hold_ticks_ == 0) {
      for (std::size_t i = 0; i < robots_.size(); ++i) {
        const double v = robots_[i].max_wheel_speed;
        current_[i] = {rngs_[i].uniform(-v, v), rngs_[i].uniform(-v, v)};
      }
      drawn_ = true;
    }
    std::copy_n(current_.begin(), std::min(out.size(), current_.size()), out.begin());
  }

 private:
  std::vector<sim::RobotDef> robots_;
  std::uint64_t seed_;
  std::int64_t hold_ticks_;
  std::vector<learning::Rng> rngs_;
  std::vector<WheelCommand> current_;
  bool drawn_ = false;
};

class ChaseDriver final : public Driver {
 public:
  ChaseDriver(const sim::WorldDef& def, ChaseStyle style)
      : field_(def.field), ball_radius_(def.ball.radius), robots_(flatten(def)), style_(style) {}

  void commands(const MatchState& state, std::span<WheelCommand> out) override {
    for (std::size_t i = 0; i < robots_.size() && i < out.size(); ++i)
      out[i] = chase(state.robots[i], robots_[i], state.ball.position);
  }

 private:
  static Vec2 unit(Vec2 v) {
    const double n = v.norm();
    return n > 0.0 ? (1.0 / n) * v : Vec2{1.0, 0.0};
  }

  WheelCommand chase(const sim::RobotState& me, const sim::RobotDef& robot, Vec2 ball) const {
    const Vec2 goal = sim::attacked_goal(field_, me.team);
    const Vec2 u = unit(goal - ball);  // the way the ball should go
    const Vec2 n{-u.y, u.x};
    const double touch = ball_radius_ + robot.size / 2;  // centre distance at contact
    const Vec2 rel = me.pose.position() - ball;
    const double along = rel.dot(u), across = rel.dot(n);

    DriveParams params;
    params.stop_radius = 0.0;
    if (along < 0.0 && along > -(touch + 0.1) && std::abs(across) < robot.size * 0.3) {
      if (style_ == ChaseStyle::kCollect) {
        // Behind the ball and lined up: close in slowly and stop with the front touching it.
        const Vec2 contact = ball - (touch + kCollectGap) * u;
        if ((me.pose.position() - contact).norm() < 0.01) return {};
        params.allow_reverse = false;
        params.max_speed = kCollectSpeed;
        return drive_to(me.pose, contact, robot, params);
      }
      // Behind the ball and lined up: push through it toward the goal.
      params.allow_reverse = false;
      params.max_speed = 0.8;
      WheelCommand c = drive_to(me.pose, ball + 0.3 * u, robot, params);
      const Vec2 heading{std::cos(me.pose.heading), std::sin(me.pose.heading)};
      c.kick = robot.kicker.enabled && heading.dot(u) > 0.95;
      return c;
    }
    // Get behind the ball; go round it rather than through it when on the wrong side.
    const double clearance = touch + 0.06;
    Vec2 target = ball - clearance * u;
    if (along > -touch) {
      const double side = across >= 0.0 ? 1.0 : -1.0;
      target = ball + clearance * (side * n - 0.5 * u);
    }
    return drive_to(me.pose, target, robot, params);
  }

  static constexpr double kCollectGap = 0.004;  // gap left between front and ball, m
  static constexpr double kCollectSpeed = 0.3;  // closing speed when collecting, m/s

  sim::FieldDef field_;
  double ball_radius_;
  std::vector<sim::RobotDef> robots_;
  ChaseStyle style_;
};

}  // namespace

std::span<const std::string_view> driver_names() {
  return kNames;
}

std::unique_ptr<Driver> make_driver(std::string_view name, const sim::WorldDef& def,
                                    std::uint64_t seed) {
  if (name == "idle") return std::make_unique<IdleDriver>();
  if (name == "random") return std::make_unique<RandomDriver>(def, seed);
  if (name == "chase") return std::make_unique<ChaseDriver>(def, ChaseStyle::kPush);
  throw std::invalid_argument("unknown driver '" + std::string(name) +
                              "' (expected idle, random or chase)");
}

std::unique_ptr<Driver> make_chase_driver(const sim::WorldDef& def, ChaseStyle style) {
  return std::make_unique<ChaseDriver>(def, style);
}

}  // namespace pitch::agents
