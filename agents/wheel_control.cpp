// pitch::agents continuous control: the observation vector and its bounds (wheel_control.h).
#include "agents/wheel_control.h"

#include <algorithm>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "sim/field.h"

namespace pitch::agents {
namespace {

// One body's bounds: x, y, (heading), vx, vy, (angular velocity).
void body_bounds(const sim::WorldDef& w, double margin, bool robot, float*& low, float*& high) {
  const double inf = std::numeric_limits<double>::infinity();
  const double x = w.field.length / 2 + w.field.goal.depth + margin;
  const double y = w.field.width / 2 + margin;
  const double v = w.referee.max_speed;
  const double hi[] = {x, y, std::numbers::pi, v, v, inf};
  const double hi_ball[] = {x, y, v, v};
  const double* h = robot ? hi : hi_ball;
  const int n = robot ? kRobotObservationSize : kBallObservationSize;
  for (int i = 0; i < n; ++i) {
    *high++ = static_cast<float>(h[i]);
    *low++ = static_cast<float>(-h[i]);
  }
}

}  // namespace

void observation_bounds(const sim::WorldDef& world, int robots, float* low, float* high) {
  for (int r = 0; r < robots; ++r) body_bounds(world, sim::kRobotEscapeMargin, true, low, high);
  body_bounds(world, 0.0, false, low, high);
}

void observe(const sim::WorldDef& world, const sim::MatchState& state, std::span<const int> robots,
             float* out) {
  if (robots.size() > static_cast<std::size_t>(sim::kMaxRobots))
    throw std::invalid_argument("pitch::agents::observe: more robots than a match holds");
  float* p = out;
  for (const int r : robots) {
    const sim::RobotState& s = state.robots[static_cast<std::size_t>(r)];
    const double v[] = {s.pose.x,     s.pose.y,     s.pose.heading,
                        s.velocity.x, s.velocity.y, s.angular_velocity};
    for (const double x : v) *p++ = static_cast<float>(x);
  }
  const sim::BallState& b = state.ball;
  for (const double x : {b.position.x, b.position.y, b.velocity.x, b.velocity.y})
    *p++ = static_cast<float>(x);

  const int n = observation_size(static_cast<int>(robots.size()));
  float low[kMaxObservationSize], high[kMaxObservationSize];
  observation_bounds(world, static_cast<int>(robots.size()), low, high);
  for (int i = 0; i < n; ++i) out[i] = std::clamp(out[i], low[i], high[i]);
}

int WheelControl::observation_size() const {
  return agents::observation_size(static_cast<int>(observed_robots().size()));
}

void WheelControl::observe(float* out) const {
  agents::observe(controlled_match().def(), controlled_match().state(), observed_robots(), out);
}

double WheelControl::max_wheel_speed() const {
  return controlled_match().robot_def(observed_robots().front()).max_wheel_speed;
}

}  // namespace pitch::agents
