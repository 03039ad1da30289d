// Reads and checks `experiment` of kind shoot (the paper's section 4.2.1: one attacker against a
// scripted goalkeeper).
#include <string>

#include "worlds/section_readers.h"

namespace pitch::worlds {
namespace {

/// `key: [lo, hi]` with lo <= hi, both inside (-limit, limit).
void read_range(MapReader& r, std::string_view key, double& lo, double& hi, double limit) {
  if (!r.has(key)) return;
  const auto v = r.numbers(key, {lo, hi}, 2);
  if (v[0] > v[1] || v[0] <= -limit || v[1] >= limit)
    throw ConfigError(r.mark_of(key), r.path_of(key),
                      "expected [min, max] with min <= max inside the field (|value| < " +
                          std::to_string(limit) + ")");
  lo = v[0];
  hi = v[1];
}

/// The most edges of one bucket list: (angle edges + 1) x (distance edges + 1) possession states.
constexpr std::size_t kMaxEdges = 64;

/// `key: [e0, e1, ...]`: non-negative, strictly ascending bucket edges.
void read_edges(MapReader& r, std::string_view key, std::vector<double>& edges) {
  if (!r.has(key)) return;
  if (const Value* raw = r.raw(key); raw->is_seq() && raw->seq.size() > kMaxEdges)
    throw ConfigError(
        raw->mark, r.path_of(key),
        "at most " + std::to_string(kMaxEdges) + " edges, got " + std::to_string(raw->seq.size()));
  const auto v = r.numbers(key, edges, 0);
  if (v.empty()) throw ConfigError(r.mark_of(key), r.path_of(key), "expected at least one edge");
  for (std::size_t i = 0; i < v.size(); ++i)
    if (v[i] < 0 || (i > 0 && v[i] <= v[i - 1]))
      throw ConfigError(r.mark_of(key), r.path_of(key),
                        "edges must be non-negative and strictly ascending");
  edges = v;
}

}  // namespace

void read_epoch(MapReader& epoch, agents::EpochDef& d) {
  d.tolerance = epoch.number("tolerance", d.tolerance, {0.0, 0.5, true, false});
  d.timeout = epoch.number("timeout", d.timeout, {0.0, 60.0, true, false});
  d.stay = epoch.number("stay", d.stay, {0.0, 60.0, true, false});
  epoch.finish();
}

void read_possession(MapReader& e, agents::PossessionBuckets& b, agents::BallActionDef& a) {
  MapReader buckets = e.child("buckets");
  read_edges(buckets, "angle_deg", b.angle_deg);
  read_edges(buckets, "distance_cm", b.distance_cm);
  buckets.finish();
  MapReader actions = e.child("actions");
  a.approach_speed = actions.number("approach_speed", a.approach_speed, kPositive);
  a.shot_speed = actions.number("shot_speed", a.shot_speed, kPositive);
  a.dribble_speed = actions.number("dribble_speed", a.dribble_speed, kPositive);
  a.dribble_distance = actions.number("dribble_distance", a.dribble_distance, kPositive);
  a.timeout = actions.number("timeout", a.timeout, {0.0, 60.0, true, false});
  actions.finish();
}

void read_keeper(MapReader& k, agents::GoalkeeperDef& d) {
  d.speed = k.number("speed", d.speed, kNonNegative);
  d.reaction_delay = k.number("reaction_delay", d.reaction_delay, {0.0, 10.0, false, false});
  d.line_offset = k.number("line_offset", d.line_offset, {0.0, 0.5, false, false});
  d.gain = k.number("gain", d.gain, kPositive);
  k.finish();
}

void read_shoot(MapReader& e, const sim::WorldDef& sim, agents::ShootDef& d) {
  MapReader grid = e.child("grid");
  d.grid.cols = static_cast<int>(grid.integer("cols", d.grid.cols, 1, 100));
  d.grid.rows = static_cast<int>(grid.integer("rows", d.grid.rows, 1, 100));
  grid.finish();
  MapReader epoch = e.child("epoch");
  read_epoch(epoch, d.epoch);
  read_possession(e, d.buckets, d.actions);
  MapReader keeper = e.child("keeper");
  read_keeper(keeper, d.keeper);

  MapReader rewards = e.child("rewards");
  d.rewards.goal = rewards.number("goal", d.rewards.goal);
  d.rewards.save = rewards.number("save", d.rewards.save);
  d.rewards.lost = rewards.number("lost", d.rewards.lost);
  d.rewards.timeout = rewards.number("timeout", d.rewards.timeout);
  d.rewards.step = rewards.number("step", d.rewards.step);
  rewards.finish();

  MapReader placement = e.child("placement");
  read_range(placement, "x", d.placement.x_min, d.placement.x_max, sim.field.length / 2);
  read_range(placement, "y", d.placement.y_min, d.placement.y_max, sim.field.width / 2);
  placement.finish();

  d.max_decisions = static_cast<int>(e.integer("max_decisions", d.max_decisions, 1, 100'000));
  d.shot_aim = e.number("shot_aim", d.shot_aim, {0.0, sim.field.goal.width / 2, false, false});
  d.eval_episodes = static_cast<int>(e.integer("eval_episodes", d.eval_episodes, 1, 100'000));
}

}  // namespace pitch::worlds
