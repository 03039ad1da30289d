// The one-screen summary `pitch validate` prints: the world, its kind's lines
// (KindEntry::describe), the physics, the learner, the training.
#include <cstdio>
#include <sstream>

#include "worlds/kind_table.h"
#include "worlds/world_loader.h"

namespace pitch::worlds {
namespace {

void describe_world(const World& w, std::ostream& o) {
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(w.content_hash));
  o << "world      " << w.name << "  (" << w.path << ", content hash " << hash << ")\n";
  o << "seed       " << w.seed << "\n";
  o << "experiment " << kind_name(w.kind) << "\n";
}

void describe_physics(const World& w, std::ostream& o) {
  const auto& s = w.sim;
  o << "field      " << fixed_digits(s.field.length, 2) << " x " << fixed_digits(s.field.width, 2)
    << " m, goals " << fixed_digits(s.field.goal.width, 2) << " m wide, "
    << fixed_digits(s.field.goal.depth, 2) << " m deep, wall restitution "
    << s.field.wall_restitution << "\n";
  o << "ball       radius " << fixed_digits(s.ball.radius, 4) << " m, mass " << s.ball.mass
    << " kg, rolling deceleration " << s.ball.rolling_deceleration << " m/s^2, at ["
    << fixed_digits(s.ball.position.x, 2) << ", " << fixed_digits(s.ball.position.y, 2) << "]\n";
  const char* names[2] = {"home", "away"};
  for (int t = 0; t < 2; ++t) {
    o << "team " << names[t] << "  " << s.teams[t].robots.size() << " robot(s)";
    for (const auto& r : s.teams[t].robots)
      o << "  [" << fixed_digits(r.start.x, 2) << ", " << fixed_digits(r.start.y, 2) << ", "
        << fixed_digits(r.start.heading, 2) << "]";
    o << "\n";
  }
  if (!s.teams[0].robots.empty() || !s.teams[1].robots.empty()) {
    const auto& r = s.teams[0].robots.empty() ? s.teams[1].robots[0] : s.teams[0].robots[0];
    o << "robot      " << r.size << " m cube, " << r.mass << " kg, wheel base " << r.wheel_base
      << " m, max wheel speed " << r.max_wheel_speed << " m/s, kicker "
      << (r.kicker.enabled ? "on" : "off") << (r.dribbler.enabled ? ", dribbler on" : "") << "\n";
  }
  o << "physics    dt " << fixed_digits(s.physics.dt, 5) << " s, iterations "
    << s.physics.velocity_iterations << "/" << s.physics.position_iterations << "\n";
}

void describe_learning(const World& w, std::ostream& o) {
  const auto& l = w.learning;
  o << "learning   " << learning::to_string(l.algo) << ", alpha "
    << (l.alpha.decay == learning::ScheduleDecay::Visits ? std::string("1/n")
                                                         : fixed_digits(l.alpha.start, 3))
    << ", gamma " << l.gamma << ", epsilon " << l.epsilon.start;
  if (l.epsilon.decay != learning::ScheduleDecay::Constant)
    o << " -> " << l.epsilon.end << " (" << learning::to_string(l.epsilon.decay) << " over "
      << l.epsilon.episodes << " episodes)";
  if (l.algo == learning::Algorithm::SarsaLambda) o << ", lambda " << l.lambda;
  o << "\n";
}

}  // namespace

std::string describe(const World& w) {
  std::ostringstream o;
  describe_world(w, o);
  const KindEntry& kind = kind_entry(w);
  if (kind.describe) kind.describe(w, o);
  if (kind.physics) describe_physics(w, o);
  describe_learning(w, o);
  o << "training   " << w.training.episodes << " episodes\n";
  return o.str();
}

}  // namespace pitch::worlds
