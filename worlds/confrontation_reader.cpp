// Reads and checks `experiment` of kind confrontation (two teams; the home team learns).
#include <numbers>
#include <string>

#include "worlds/section_readers.h"

namespace pitch::worlds {

namespace {

// The linear learner's keys (learning.algo sarsa-lambda; key_use.cpp refuses them otherwise):
// `learners: per-robot | shared` and `tiles: {tilings, distance, angle_deg, table_size}`.
void read_team_tiles(MapReader& e, agents::ConfrontationDef& d) {
  d.shared_learner = e.choice("learners", d.shared_learner ? "shared" : "per-robot",
                              {"per-robot", "shared"}) == "shared";
  MapReader tiles = e.child("tiles");
  agents::TeamTiles& t = d.tiles;
  t.tilings = static_cast<int>(tiles.integer("tilings", t.tilings, 1, 256));
  t.distance = tiles.number("distance", t.distance, {0.001, 100.0, false, false});
  const double deg =
      tiles.number("angle_deg", t.angle * 180 / std::numbers::pi, {0.1, 360.0, false, false});
  t.angle = deg * std::numbers::pi / 180;
  t.table_size =
      static_cast<unsigned>(tiles.integer("table_size", t.table_size, 1, std::int64_t{1} << 26));
  tiles.finish();
}

}  // namespace

void read_confrontation(MapReader& e, agents::ConfrontationDef& d) {
  d.team_size = static_cast<int>(e.integer("team_size", d.team_size, 1, 5));
  MapReader grid = e.child("grid");
  d.grid.cols = static_cast<int>(grid.integer("cols", d.grid.cols, 1, 40));
  d.grid.rows = static_cast<int>(grid.integer("rows", d.grid.rows, 1, 40));
  grid.finish();
  MapReader epoch = e.child("epoch");
  read_epoch(epoch, d.epoch);
  d.epoch_time = e.number("epoch_time", d.epoch_time, {0.0, 10.0, true, false});
  d.role_hysteresis = e.number("role_hysteresis", d.role_hysteresis, kNonNegative);
  d.chase = e.choice("chase", d.chase == agents::ChaseStyle::kPush ? "push" : "collect",
                     {"collect", "push"}) == "push"
                ? agents::ChaseStyle::kPush
                : agents::ChaseStyle::kCollect;
  d.guard = e.boolean("guard", d.guard);
  d.max_decisions = static_cast<int>(e.integer("max_decisions", d.max_decisions, 1, 1'000'000));

  MapReader opponent = e.child("opponent");
  d.opponent_learns = opponent.choice("kind", d.opponent_learns ? "learning" : "scripted",
                                      {"scripted", "learning"}) == "learning";
  d.opponent_algo = opponent.choice("algo", d.opponent_algo, learning::algorithm_names());
  d.opponent_skill = opponent.number("skill", d.opponent_skill, {0.0, 1.0, true, false});
  MapReader keeper = opponent.child("keeper");
  read_keeper(keeper, d.keeper);
  opponent.finish();

  MapReader actions = e.child("actions");
  d.actions.approach_speed = actions.number("approach_speed", d.actions.approach_speed, kPositive);
  d.actions.shot_speed = actions.number("shot_speed", d.actions.shot_speed, kPositive);
  d.actions.dribble_speed = actions.number("dribble_speed", d.actions.dribble_speed, kPositive);
  d.actions.dribble_distance =
      actions.number("dribble_distance", d.actions.dribble_distance, kPositive);
  d.actions.timeout = actions.number("timeout", d.actions.timeout, {0.0, 60.0, true, false});
  actions.finish();

  MapReader r = e.child("rewards");
  auto& w = d.rewards;
  w.goal = r.number("goal", w.goal);
  w.conceded = r.number("conceded", w.conceded);
  w.steal = r.number("steal", w.steal);
  w.lost = r.number("lost", w.lost);
  w.attacker_progress = r.number("attacker_progress", w.attacker_progress);
  w.defender_goal_side = r.number("defender_goal_side", w.defender_goal_side);
  w.step = r.number("step", w.step);
  w.possession = r.number("possession", w.possession);
  r.finish();
  read_team_tiles(e, d);
  d.eval_episodes = static_cast<int>(e.integer("eval_episodes", d.eval_episodes, 1, 100'000));
  d.checkpoints = static_cast<int>(e.integer("checkpoints", d.checkpoints, 1, 1000));
}

}  // namespace pitch::worlds
