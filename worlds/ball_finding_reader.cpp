// Reads and checks `experiment` of kind ball_finding (the paper's section 4.1).
#include <cmath>
#include <string>

#include "worlds/section_readers.h"

namespace pitch::worlds {
namespace {

/// `key: random` or `key: [x, y]` / `[x, y, heading]`; returns true for random.
bool read_place(MapReader& r, std::string_view key, double& x, double& y, double* heading) {
  const Value* v = r.raw(key);
  if (!v) return false;
  if (v->is_scalar() && v->scalar == "random") return true;
  const std::size_t max = heading ? 3 : 2;
  if (!v->is_seq() || v->seq.size() < 2 || v->seq.size() > max)
    throw ConfigError(
        v->mark, r.path_of(key),
        heading ? "expected random, [x, y] or [x, y, heading]" : "expected random or [x, y]");
  const auto xs = r.numbers(key, {}, 0);
  x = xs[0];
  y = xs[1];
  if (heading && xs.size() == 3) *heading = xs[2];
  return false;
}

void check_on_field(const sim::FieldDef& f, double x, double y, const Mark& mark,
                    const std::string& path) {
  if (std::abs(x) >= f.length / 2 || std::abs(y) >= f.width / 2)
    throw ConfigError(mark, path,
                      "outside the field (|x| < " + std::to_string(f.length / 2) + ", |y| < " +
                          std::to_string(f.width / 2) + ")");
}

}  // namespace

void read_ball_finding(MapReader& e, const sim::WorldDef& sim, agents::BallFindingDef& d) {
  MapReader grid = e.child("grid");
  d.grid.cols = static_cast<int>(grid.integer("cols", d.grid.cols, 1, 1000));
  d.grid.rows = static_cast<int>(grid.integer("rows", d.grid.rows, 1, 1000));
  grid.finish();

  MapReader agent = e.child("agent");
  d.agent_random =
      read_place(agent, "start", d.agent_start.x, d.agent_start.y, &d.agent_start.heading);
  if (!d.agent_random)
    check_on_field(sim.field, d.agent_start.x, d.agent_start.y, agent.mark_of("start"),
                   agent.path_of("start"));
  agent.finish();

  MapReader ball = e.child("ball");
  d.ball_random = read_place(ball, "position", d.ball_position.x, d.ball_position.y, nullptr);
  if (!d.ball_random)
    check_on_field(sim.field, d.ball_position.x, d.ball_position.y, ball.mark_of("position"),
                   ball.path_of("position"));
  ball.finish();

  MapReader rewards = e.child("rewards");
  d.step_reward = rewards.number("step", d.step_reward);
  d.found_reward = rewards.number("found", d.found_reward);
  d.progress_reward = rewards.number("progress", d.progress_reward);
  rewards.finish();
  d.max_decisions = static_cast<int>(e.integer("max_decisions", d.max_decisions, 1, 10'000'000));

  MapReader convergence = e.child("convergence");
  d.convergence.window =
      static_cast<int>(convergence.integer("window", d.convergence.window, 1, 1'000'000));
  d.convergence.tolerance =
      static_cast<int>(convergence.integer("tolerance", d.convergence.tolerance, 0, 1'000'000));
  convergence.finish();

  MapReader epoch = e.child("epoch");
  d.epoch.tolerance = epoch.number("tolerance", d.epoch.tolerance, {0.0, 0.5, true, false});
  d.epoch.timeout = epoch.number("timeout", d.epoch.timeout, {0.0, 60.0, true, false});
  d.epoch.stay = epoch.number("stay", d.epoch.stay, {0.0, 60.0, true, false});
  epoch.finish();

  if (sim.teams[0].robots.empty())
    throw ConfigError(e.where(), "teams.home.robots",
                      "ball finding needs one home robot (the learner)");
}

}  // namespace pitch::worlds
