// The one-screen summary `pitch validate` prints.
#include <cstdio>
#include <sstream>

#include "worlds/world_loader.h"

namespace pitch::worlds {
namespace {

std::string fixed(double x, int digits = 3) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

}  // namespace

std::string describe(const World& w) {
  std::ostringstream o;
  char hash[32];
  std::snprintf(hash, sizeof hash, "%016llx", static_cast<unsigned long long>(w.content_hash));
  o << "world      " << w.name << "  (" << w.path << ", content hash " << hash << ")\n";
  o << "seed       " << w.seed << "\n";
  o << "experiment " << kind_name(w.kind) << "\n";
  if (w.kind == ExperimentKind::kGridworld) {
    const auto& g = w.gridworld;
    int windy = 0;
    for (int x : g.wind) windy += x != 0;
    o << "grid       " << g.rows << " rows x " << g.cols << " cols, start [" << g.start.row << ", "
      << g.start.col << "], goal [" << g.goal.row << ", " << g.goal.col << "]\n";
    o << "           " << windy << " windy columns, " << g.cliff.size()
      << " cliff cells, rewards step " << g.step_reward << " cliff " << g.cliff_reward
      << (g.cliff_returns_to_start ? ", cliff returns to start" : ", cliff ends the episode")
      << ", at most " << g.max_steps << " steps\n";
  } else {
    if (w.kind == ExperimentKind::kBallFinding) {
      const auto& b = w.ball_finding;
      o << "areas      " << b.grid.cols << " x " << b.grid.rows
        << " cells + 2 goals = " << b.grid.cols * b.grid.rows + 2 << " areas, "
        << static_cast<long long>(b.grid.cols * b.grid.rows + 2) * (b.grid.cols * b.grid.rows + 2)
        << " states\n";
      o << "agent      start ";
      if (b.agent_random)
        o << "random";
      else
        o << "[" << fixed(b.agent_start.x, 2) << ", " << fixed(b.agent_start.y, 2) << "]";
      o << ", ball ";
      if (b.ball_random)
        o << "random";
      else
        o << "[" << fixed(b.ball_position.x, 2) << ", " << fixed(b.ball_position.y, 2) << "]";
      o << ", rewards step " << b.step_reward << " found " << b.found_reward << ", at most "
        << b.max_decisions << " decisions\n";
      o << "epoch      tolerance " << b.epoch.tolerance << " of a cell, timeout " << b.epoch.timeout
        << " s\n";
    }
    if (w.kind == ExperimentKind::kKeepaway) {
      const auto& k = w.keepaway;
      o << "keepaway   " << k.keepers << " v " << k.takers << " in a " << fixed(k.region, 2)
        << " m square at [" << fixed(k.centre.x, 2) << ", " << fixed(k.centre.y, 2) << "], passes "
        << k.pass_speed << " m/s, takers " << k.taker_speed << " m/s\n";
      o << "tiles      " << k.tiles.tilings << " tilings per variable, widths " << k.tiles.distance
        << " m and " << fixed(k.tiles.angle * 180 / 3.14159265358979, 1) << " deg, "
        << k.tiles.table_size << " weights\n";
    }
    const auto& s = w.sim;
    o << "field      " << fixed(s.field.length, 2) << " x " << fixed(s.field.width, 2)
      << " m, goals " << fixed(s.field.goal.width, 2) << " m wide, " << fixed(s.field.goal.depth, 2)
      << " m deep, wall restitution " << s.field.wall_restitution << "\n";
    o << "ball       radius " << fixed(s.ball.radius, 4) << " m, mass " << s.ball.mass
      << " kg, rolling deceleration " << s.ball.rolling_deceleration << " m/s^2, at ["
      << fixed(s.ball.position.x, 2) << ", " << fixed(s.ball.position.y, 2) << "]\n";
    const char* names[2] = {"home", "away"};
    for (int t = 0; t < 2; ++t) {
      o << "team " << names[t] << "  " << s.teams[t].robots.size() << " robot(s)";
      for (const auto& r : s.teams[t].robots)
        o << "  [" << fixed(r.start.x, 2) << ", " << fixed(r.start.y, 2) << ", "
          << fixed(r.start.heading, 2) << "]";
      o << "\n";
    }
    if (!s.teams[0].robots.empty() || !s.teams[1].robots.empty()) {
      const auto& r = s.teams[0].robots.empty() ? s.teams[1].robots[0] : s.teams[0].robots[0];
      o << "robot      " << r.size << " m cube, " << r.mass << " kg, wheel base " << r.wheel_base
        << " m, max wheel speed " << r.max_wheel_speed << " m/s, kicker "
        << (r.kicker.enabled ? "on" : "off") << (r.dribbler.enabled ? ", dribbler on" : "") << "\n";
    }
    o << "physics    dt " << fixed(s.physics.dt, 5) << " s, iterations "
      << s.physics.velocity_iterations << "/" << s.physics.position_iterations << "\n";
  }
  const auto& l = w.learning;
  o << "learning   " << learning::to_string(l.algo) << ", alpha "
    << (l.alpha.decay == learning::ScheduleDecay::Visits ? std::string("1/n")
                                                         : fixed(l.alpha.start, 3))
    << ", gamma " << l.gamma << ", epsilon " << l.epsilon.start;
  if (l.epsilon.decay != learning::ScheduleDecay::Constant)
    o << " -> " << l.epsilon.end << " (" << learning::to_string(l.epsilon.decay) << " over "
      << l.epsilon.episodes << " episodes)";
  if (l.algo == learning::Algorithm::SarsaLambda) o << ", lambda " << l.lambda;
  o << "\n";
  o << "training   " << w.training.episodes << " episodes\n";
  return o.str();
}

}  // namespace pitch::worlds
