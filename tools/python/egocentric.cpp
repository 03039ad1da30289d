// pitch Python module: the egocentric observation (egocentric.h).
#include "tools/python/egocentric.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "sim/field.h"

namespace pitch::python {
namespace {

/// Writes v / scale clamped to [-1, 1].
void put(float*& p, double v, double scale) {
  *p++ = static_cast<float>(std::clamp(v / scale, -1.0, 1.0));
}

}  // namespace

void observe_egocentric(const sim::Match& match, std::span<const int> robots, float* out) {
  if (robots.empty()) throw std::invalid_argument("observe_egocentric: no robot observed");
  const sim::WorldDef& w = match.def();
  const sim::MatchState& state = match.state();
  const sim::RobotState& me = state.robots[static_cast<std::size_t>(robots.front())];
  const sim::RobotDef& def = match.robot_def(robots.front());
  const double half_x = w.field.length / 2 + w.field.goal.depth + sim::kRobotEscapeMargin;
  const double half_y = w.field.width / 2 + sim::kRobotEscapeMargin;
  const double range = w.field.length + 2 * w.field.goal.depth;
  const double speed = def.max_wheel_speed;
  const double spin = 2 * def.max_wheel_speed / def.wheel_base;
  const double c = std::cos(me.pose.heading), s = std::sin(me.pose.heading);
  // A world-frame vector in the robot's frame: (ahead, left).
  const auto ahead = [&](double dx, double dy) { return c * dx + s * dy; };
  const auto left = [&](double dx, double dy) { return -s * dx + c * dy; };

  float* p = out;
  put(p, me.pose.x, half_x);
  put(p, me.pose.y, half_y);
  *p++ = static_cast<float>(s);
  *p++ = static_cast<float>(c);
  put(p, ahead(me.velocity.x, me.velocity.y), speed);
  put(p, left(me.velocity.x, me.velocity.y), speed);
  put(p, me.angular_velocity, spin);

  const double bx = state.ball.position.x - me.pose.x, by = state.ball.position.y - me.pose.y;
  put(p, ahead(bx, by), range);
  put(p, left(bx, by), range);
  put(p, std::hypot(bx, by), range);
  const double bvx = state.ball.velocity.x - me.velocity.x;
  const double bvy = state.ball.velocity.y - me.velocity.y;
  put(p, ahead(bvx, bvy), 2 * speed);
  put(p, left(bvx, bvy), 2 * speed);

  for (const double goal_x : {w.field.length / 2, -w.field.length / 2}) {
    const double gx = goal_x - me.pose.x, gy = -me.pose.y;
    put(p, ahead(gx, gy), range);
    put(p, left(gx, gy), range);
  }

  for (std::size_t k = 1; k < robots.size(); ++k) {
    const sim::RobotState& o = state.robots[static_cast<std::size_t>(robots[k])];
    const double ox = o.pose.x - me.pose.x, oy = o.pose.y - me.pose.y;
    put(p, ahead(ox, oy), range);
    put(p, left(ox, oy), range);
    *p++ = static_cast<float>(std::sin(o.pose.heading - me.pose.heading));
    *p++ = static_cast<float>(std::cos(o.pose.heading - me.pose.heading));
    const double vx = o.velocity.x - me.velocity.x, vy = o.velocity.y - me.velocity.y;
    put(p, ahead(vx, vy), 2 * speed);
    put(p, left(vx, vy), 2 * speed);
  }
}

}  // namespace pitch::python
