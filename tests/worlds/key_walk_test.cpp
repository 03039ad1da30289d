// The key walk: every key the world readers accept (worlds::accepted_key_paths), in a world of
// every experiment kind, set to a valid other value, is either refused at load as "not used by"
// with its place, or changes what the run is built from: the effective physics (the Match the
// experiment's environment builds, and its state after reset), the experiment's Def, the
// learner's LearnerConfig, training, seed and name. A key the readers learn without a row here
// fails the walk; so does a key that changes only the resolved YAML.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <map>
#include <optional>
#include <regex>
#include <set>
#include <string>
#include <vector>

#include "agents/ball_finding.h"
#include "agents/confrontation.h"
#include "agents/keepaway.h"
#include "agents/shoot.h"
#include "learning/rng.h"
#include "sim/match_state.h"
#include "worlds/key_use.h"
#include "worlds/learner_config.h"
#include "worlds/world_loader.h"

namespace pitch::worlds {
namespace {

const std::string kSource = PITCH_SOURCE_DIR;

/// How to give one key another valid value. The first candidate that loads (or is refused as
/// "not used by") and changes the resolved YAML is the one walked; `context` overrides go to the
/// base as well (e.g. an empty wind, so that the gridworld's columns can change alone).
struct Row {
  std::vector<std::string> candidates;
  std::vector<std::string> context;
  /// Non-empty: the key is not walked, for this reason.
  std::string skip;
};

Row values(std::vector<std::string> candidates, std::vector<std::string> context = {}) {
  return {std::move(candidates), std::move(context), ""};
}
Row skip(std::string why) {
  return {{}, {}, std::move(why)};
}

/// One row per key path; robot entries `teams.T.robots.N.K` use `teams.T.robots.*.K`, else
/// `robot.K`.
const std::map<std::string, Row>& rows() {
  static const std::map<std::string, Row> r = {
      {"extends", skip("composition, not a setting (cannot be overridden)")},
      {"name", values({"walked"})},
      {"seed", values({"7"})},
      // physics
      {"physics.dt", values({"0.01"})},
      {"physics.velocity_iterations", values({"6"})},
      {"physics.position_iterations", values({"2"})},
      {"field.length", values({"4.2"})},
      {"field.width", values({"3.0"})},
      {"field.wall_restitution", values({"0.3"})},
      {"field.wall_friction", values({"0.1"})},
      {"field.goal.width", values({"0.5"})},
      {"field.goal.depth", values({"0.2"})},
      {"ball.radius", values({"0.025"})},
      {"ball.mass", values({"0.05"})},
      {"ball.rolling_deceleration", values({"0.2"})},
      {"ball.linear_damping", values({"0.1"})},
      {"ball.restitution", values({"0.3"})},
      {"ball.position", values({"[0.1, 0.1]"})},
      {"robot.size", values({"0.08"})},
      {"robot.mass", values({"0.6"})},
      {"robot.wheel_base", values({"0.06"})},
      {"robot.max_wheel_speed", values({"1.2"})},
      {"robot.max_wheel_accel", values({"5.0"})},
      {"robot.traction", values({"0.7"})},
      {"robot.kicker.enabled", values({"true", "false"})},
      {"robot.kicker.impulse", values({"0.08"})},
      {"robot.dribbler.enabled", values({"true", "false"})},
      {"robot.dribbler.hold_force", values({"0.3"})},
      {"robot.dribbler.reach", values({"0.02"})},
      {"robot.dribbler.release_time", values({"0.2"})},
      {"teams.home.robots",
       values({"[{start: [-0.7, 0.3, 0.2], mass: 0.6}]",
               // keepaway: three keepers inside the region
               "[{start: [-0.6, -0.6, 0.78], mass: 0.6}, {start: [0.6, -0.6, 2.36]}, {start: "
               "[0.6, 0.6, -2.36]}]"})},
      {"teams.away.robots",
       values({"[{start: [0.7, -0.3, 3.0], mass: 0.6}]", "[]",
               "[{start: [-0.64, 0.56, -0.71], mass: 0.6}, {start: [-0.56, 0.64, -0.86]}]"})},
      {"teams.home.robots.*.start", values({"[-0.7, 0.3, 0.2]"})},
      {"teams.away.robots.*.start", values({"[0.7, -0.3, 3.0]"})},
      {"referee.possession_gap", values({"0.04"})},
      {"referee.possession_min_time", values({"0.2"})},
      {"referee.steal_max_free_time", values({"0.5"})},
      {"referee.reset_on_goal", values({"false", "true"})},
      {"referee.max_speed", values({"15"})},
      {"referee.contest_by_dribbler", values({"true", "false"})},
      {"noise.kickoff_jitter", values({"0.01", "0.004"})},
      {"noise.wheel_jitter", values({"0.1"})},
      // experiment, every kind
      {"experiment.kind", skip("selects the kind (each kind is walked on its own world)")},
      {"experiment.grid.cols", values({"8"})},
      {"experiment.grid.rows", values({"9"})},
      {"experiment.epoch.tolerance", values({"0.2"})},
      {"experiment.epoch.timeout", values({"2.0"})},
      {"experiment.epoch.stay", values({"0.2"})},
      {"experiment.max_decisions", values({"100"})},
      {"experiment.convergence.window", values({"2"})},
      {"experiment.convergence.tolerance", values({"3"})},
      {"experiment.eval_episodes", values({"7"})},
      {"experiment.rewards.step", values({"-2"})},
      {"experiment.rewards.goal", values({"5"})},
      {"experiment.rewards.lost", values({"-3"})},
      {"experiment.actions.approach_speed", values({"0.7"})},
      {"experiment.actions.shot_speed", values({"1.0"})},
      {"experiment.actions.dribble_speed", values({"0.3"})},
      {"experiment.actions.dribble_distance", values({"0.2"})},
      {"experiment.actions.timeout", values({"2.5"})},
      // gridworld
      {"experiment.rows", values({"8"})},
      {"experiment.cols", values({"13"}, {"experiment.wind=[]"})},
      {"experiment.start", values({"[0, 0]"})},
      {"experiment.goal", values({"[0, 5]"})},
      {"experiment.wind",
       values({"[1, 0, 0, 0, 0, 0, 0, 0, 0, 0]", "[0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 1]"})},
      {"experiment.cliff", values({"[[0, 3]]"})},
      {"experiment.cliff.*.row", values({"2"})},
      {"experiment.cliff.*.cols", values({"[2, 9]"})},
      {"experiment.cliff.*.col",
       skip("the other form of a range (col + rows); walked through experiment.cliff")},
      {"experiment.rewards.cliff", values({"-50"})},
      {"experiment.cliff_returns_to_start", values({"false", "true"})},
      {"experiment.max_steps", values({"500"})},
      // ball_finding
      {"experiment.agent.start", values({"[-1.2, 0.3, 0.5]"})},
      {"experiment.ball.position", values({"[1.2, -0.4]"})},
      {"experiment.rewards.found", values({"20"})},
      {"experiment.rewards.progress", values({"0.5"})},
      // shoot
      {"experiment.buckets.angle_deg", values({"[10, 20]"})},
      {"experiment.buckets.distance_cm", values({"[50, 100]"})},
      {"experiment.keeper.speed", values({"0.4"})},
      {"experiment.keeper.reaction_delay", values({"0.1"})},
      {"experiment.keeper.line_offset", values({"0.04"})},
      {"experiment.keeper.gain", values({"6"})},
      {"experiment.rewards.save", values({"-3"})},
      {"experiment.rewards.timeout", values({"-1"})},
      {"experiment.placement.x", values({"[0.4, 1.2]"})},
      {"experiment.placement.y", values({"[-0.5, 0.5]"})},
      {"experiment.shot_aim", values({"0.05"})},
      // confrontation
      {"experiment.team_size", values({"3", "1"})},
      {"experiment.epoch_time", values({"0.5"})},
      {"experiment.role_hysteresis", values({"0.2"})},
      {"experiment.chase", values({"push", "collect"})},
      {"experiment.guard", values({"true", "false"})},
      {"experiment.opponent.kind", values({"learning", "scripted"})},
      {"experiment.opponent.algo", values({"q-learning"})},
      {"experiment.opponent.skill", values({"0.7"})},
      {"experiment.opponent.keeper.speed", values({"0.3"})},
      {"experiment.opponent.keeper.reaction_delay", values({"0.1"})},
      {"experiment.opponent.keeper.line_offset", values({"0.04"})},
      {"experiment.opponent.keeper.gain", values({"6"})},
      {"experiment.rewards.conceded", values({"-5"})},
      {"experiment.rewards.steal", values({"1"})},
      {"experiment.rewards.attacker_progress", values({"0.5"})},
      {"experiment.rewards.defender_goal_side", values({"0.1"})},
      {"experiment.rewards.possession", values({"0.3"})},
      {"experiment.checkpoints", values({"3"})},
      // learning
      {"learning.algo", values({"q-learning", "optimized-sarsa", "sarsa"})},
      {"learning.alpha", values({"0.3"})},
      {"learning.alpha.decay", values({"exponential", "linear"})},
      {"learning.alpha.start", values({"0.4"})},
      {"learning.alpha.end", values({"0.05"})},
      {"learning.alpha.episodes", values({"20"})},
      {"learning.gamma", values({"0.9"})},
      {"learning.epsilon", values({"0.25"})},
      {"learning.epsilon.decay", values({"linear", "exponential"})},
      {"learning.epsilon.start", values({"0.4"})},
      {"learning.epsilon.end", values({"0.005"})},
      {"learning.epsilon.episodes", values({"20"})},
      {"learning.entities", values({"3"})},
      {"learning.beta", values({"0.5"})},
      {"learning.table", values({"sparse"})},
      {"learning.initial_q", values({"-1", "-2"})},
      {"learning.max_table_mb", values({"2048"})},
      {"learning.lambda", values({"0.3"})},
      // keepaway
      {"experiment.region", values({"1.5"})},
      {"experiment.centre", values({"[0.05, 0.0]"})},
      {"experiment.pass_speed", values({"1.0"})},
      {"experiment.strike_speed", values({"0.4"})},
      {"experiment.hold_time", values({"0.2"})},
      {"experiment.keeper_speed", values({"0.8"})},
      {"experiment.taker_speed", values({"0.5"})},
      {"experiment.control_gap", values({"0.02"})},
      {"experiment.control_speed", values({"0.2"})},
      {"experiment.taker_gap", values({"0.01"})},
      {"experiment.max_time", values({"30"})},
      {"experiment.hand_hold_distance", values({"0.5"})},
      {"experiment.start_jitter", values({"0.02"})},
      {"experiment.start_placement", values({"corners", "random"})},
      {"experiment.actuator_noise", values({"0.05", "0.1"})},
      {"experiment.kick_noise", values({"0.1", "0.05"})},
      {"experiment.learners", values({"per-robot", "shared", "per-keeper"})},
      {"experiment.pass", values({"dribbler", "walk-round"})},
      {"experiment.pass_arrival_speed", values({"0.5"}, {"experiment.pass=dribbler"})},
      // The study's trace rule only matters where traces outlive a decision (lambda > 0).
      {"experiment.clear_unchosen_traces", values({"false", "true"}, {"learning.lambda=0.5"})},
      {"experiment.tiles.tilings", values({"16"})},
      {"experiment.tiles.distance", values({"0.3"})},
      {"experiment.tiles.angle_deg", values({"15"})},
      {"experiment.tiles.table_size", values({"4096"})},
      // training
      {"training.episodes", values({"7"})},
      {"training.checkpoint_every", values({"5"})},
      {"evaluation.placements", values({"5"})},
  };
  return r;
}

/// The row of `path`, or nullptr.
const Row* row_of(const std::string& path) {
  const auto& r = rows();
  if (auto it = r.find(path); it != r.end()) return &it->second;
  static const std::regex robot(R"(^(teams\.(home|away)\.robots)\.\d+\.(.+)$)");
  static const std::regex item(R"(^(experiment\.cliff)\.\d+\.(.+)$)");
  std::smatch m;
  if (std::regex_match(path, m, robot)) {
    if (auto it = r.find(m[1].str() + ".*." + m[3].str()); it != r.end()) return &it->second;
    if (auto it = r.find("robot." + m[3].str()); it != r.end()) return &it->second;
  }
  if (std::regex_match(path, m, item))
    if (auto it = r.find(m[1].str() + ".*." + m[2].str()); it != r.end()) return &it->second;
  return nullptr;
}

/// A key that is accepted in a kind of world but has no effect there, for a reason that needs a
/// larger change than a refusal in worlds/key_use.cpp (the shipped base world sets it). The walk
/// checks that each still has no effect, so a fix shows up here.
struct Gap {
  std::string base;  ///< Base::label
  std::string path;
  const char* why;
};

constexpr const char* kStartWhy = "a required key the experiment overwrites";

const std::vector<Gap>& known_gaps() {
  static const std::vector<Gap> g = {
      // Every robot entry needs `start` (worlds/sim_reader.cpp), but the experiments place
      // their robots themselves: ball finding at experiment.agent.start, shoot the attacker at
      // the ball and the keeper on its line, confrontation in its formation (also at every
      // kick-off). `pitch simulate` of the same world does place the robots there (it runs
      // world.sim as written), so the key cannot be refused at load without knowing the
      // command (docs/world_format.md).
      {"ball_finding", "teams.home.robots.0.start", kStartWhy},
      {"ball_finding+optimized", "teams.home.robots.0.start", kStartWhy},
      {"ball_finding+sarsa-lambda", "teams.home.robots.0.start", kStartWhy},
      {"shoot", "teams.home.robots.0.start", kStartWhy},
      {"shoot", "teams.away.robots.0.start", kStartWhy},
      {"confrontation", "teams.home.robots.0.start", kStartWhy},
      {"confrontation", "teams.away.robots.0.start", kStartWhy},
      {"confrontation+learning", "teams.home.robots.0.start", kStartWhy},
      {"confrontation+learning", "teams.away.robots.0.start", kStartWhy},
  };
  return g;
}

/// A key not walked in one base world (it is walked in another of the same kind).
const std::vector<Gap>& not_walked_here() {
  static const std::vector<Gap> g = {
      {"confrontation+learning", "experiment.opponent.kind",
       "back to scripted, the variant's own experiment.opponent.algo is refused; walked in "
       "'confrontation'"},
  };
  return g;
}

bool not_walked(const std::string& base, const std::string& path) {
  return std::any_of(not_walked_here().begin(), not_walked_here().end(),
                     [&](const Gap& g) { return g.base == base && g.path == path; });
}

/// A world of one kind to walk: a shipped file and overrides that make a variant.
struct Base {
  std::string label;
  std::string file;
  std::vector<std::string> overrides;
};

const std::vector<Base>& bases() {
  static const std::vector<Base> b = {
      {"windy", "worlds/gridworld/windy.yaml", {}},
      {"cliff", "worlds/gridworld/cliff.yaml", {}},
      {"ball_finding", "worlds/ball_finding_402.yaml", {}},
      {"ball_finding+optimized", "worlds/ball_finding_402.yaml", {"learning.algo=optimized-sarsa"}},
      // sarsa-lambda over unit tiles (learning/tabular_features.h)
      {"windy+sarsa-lambda", "worlds/gridworld/windy.yaml", {"learning.algo=sarsa-lambda"}},
      {"ball_finding+sarsa-lambda", "worlds/ball_finding_402.yaml", {"learning.algo=sarsa-lambda"}},
      {"shoot", "worlds/shoot_vs_keeper.yaml", {}},
      {"confrontation", "worlds/confrontation_2v2_tabular.yaml", {}},
      {"confrontation+learning",
       "worlds/confrontation_2v2_tabular.yaml",
       {"experiment.opponent.kind=learning", "experiment.opponent.algo=optimized-sarsa"}},
      // The walk-round variant: the shipped world's dribbler pass refuses dribbler.enabled (the
      // pass sets the keepers' dribblers), so the walk covers the robot keys there.
      {"keepaway", "worlds/keepaway_3v2_walkround.yaml", {}},
  };
  return b;
}

/// What a run is built from: compared field by field (defaulted operator==).
struct RunInputs {
  std::string name;
  std::uint64_t seed = 0;
  ExperimentKind kind = ExperimentKind::kNone;
  learning::GridworldSpec gridworld;
  agents::BallFindingDef ball_finding;
  agents::ShootDef shoot;
  agents::ConfrontationDef confrontation;
  agents::KeepawayDef keepaway;
  /// The physics the environment's Match runs, kick-off placements cleared (see reset_state).
  sim::WorldDef physics;
  /// hash_state of the Match after one reset with a fixed Rng: where ball and robots start.
  std::uint64_t reset_state = 0;
  learning::LearnerConfig learner;
  std::int64_t episodes = 0;
  std::int64_t checkpoint_every = 0;
  std::int64_t placements = 0;

  friend bool operator==(const RunInputs&, const RunInputs&) = default;
};

template <class Env>
void read_match(const Env& env, RunInputs& in) {
  in.physics = env.match().def();
  // The environment places ball and robots at every reset (seen in reset_state); the kick-off
  // spots of the Def matter only when a goal resets the field to them.
  if (!in.physics.referee.reset_on_goal) {
    in.physics.ball.position = {};
    for (auto& team : in.physics.teams)
      for (auto& robot : team.robots) robot.start = {};
  }
  in.reset_state = sim::hash_state(env.match().state());
}

RunInputs run_inputs(const World& w) {
  RunInputs in;
  in.name = w.name;
  in.seed = w.seed;
  in.kind = w.kind;
  in.learner = to_learner_config(w.learning);
  // What learning/ reads of it: K copies (entities) only in a single-agent optimized-SARSA run
  // (Trainer: one actor per learning robot in team play), beta only in optimized SARSA's update
  // (of either team).
  const bool team_play = w.kind == ExperimentKind::kConfrontation;
  const bool home_shares = in.learner.algo == learning::Algorithm::OptimizedSarsa;
  const bool away_shares = team_play && w.confrontation.opponent_learns &&
                           w.confrontation.opponent_algo == learning::Algorithm::OptimizedSarsa;
  if (team_play || !home_shares) in.learner.entities = 0;
  if (!home_shares && !away_shares) in.learner.beta = 0.0;
  in.episodes = w.training.episodes;
  in.checkpoint_every = w.training.checkpoint_every;
  in.placements = w.evaluation.placements;
  learning::Rng rng(12345);
  switch (w.kind) {
    case ExperimentKind::kGridworld:
      in.gridworld = w.gridworld;
      break;
    case ExperimentKind::kBallFinding: {
      in.ball_finding = w.ball_finding;
      agents::BallFindingEnv env(w.sim, w.ball_finding);
      env.reset(rng);
      read_match(env, in);
      break;
    }
    case ExperimentKind::kShoot: {
      in.shoot = w.shoot;
      agents::ShootEnv env(w.sim, w.shoot);
      env.reset(rng);
      read_match(env, in);
      break;
    }
    case ExperimentKind::kConfrontation: {
      in.confrontation = w.confrontation;
      agents::ConfrontationEnv env(w.sim, w.confrontation);
      std::vector<std::uint32_t> states(static_cast<std::size_t>(env.num_agents()));
      env.reset(rng, states);
      read_match(env, in);
      break;
    }
    case ExperimentKind::kKeepaway: {
      in.keepaway = w.keepaway;
      agents::KeepawayEnv env(w.sim, w.keepaway);
      std::vector<double> state(static_cast<std::size_t>(env.num_variables()));
      env.reset(rng, state);
      read_match(env, in);
      break;
    }
    case ExperimentKind::kNone:
      in.physics = w.sim;
      break;
  }
  return in;
}

std::vector<Override> as_overrides(const std::vector<std::string>& sets) {
  std::vector<Override> out;
  for (const auto& s : sets) out.push_back(Override::set(s));
  return out;
}

enum class Outcome { kRefused, kEffective, kNoEffect, kInvalid, kUnchanged };

/// What setting `path` to `value` over `base_sets` does, against the base world `base`.
Outcome try_value(const Base& b, const std::vector<std::string>& base_sets, const World& base,
                  const RunInputs& base_in, const std::string& path, const std::string& value,
                  std::string& detail) {
  std::vector<std::string> sets = base_sets;
  sets.push_back(path + "=" + value);
  const int index = static_cast<int>(sets.size());
  World w;
  try {
    w = load_world_labelled(kSource + "/" + b.file, as_overrides(sets));
  } catch (const ConfigError& e) {
    detail = e.what();
    const bool not_used = e.message().rfind("not used by", 0) == 0;
    if (!not_used) return Outcome::kInvalid;
    // Located: at the --set that named the key (or at the key in the file), under its path.
    const bool located = e.mark().line > 0 && e.mark().column > 0 &&
                         (e.mark().file != "--set" || e.mark().line == index);
    const bool at_key = e.path() == path || path.rfind(e.path() + ".", 0) == 0;
    return located && at_key ? Outcome::kRefused : Outcome::kInvalid;
  }
  if (w.resolved_yaml == base.resolved_yaml) return Outcome::kUnchanged;
  EXPECT_NE(w.content_hash, base.content_hash) << "resolved YAML differs, content hash does not";
  try {
    return run_inputs(w) == base_in ? Outcome::kNoEffect : Outcome::kEffective;
  } catch (const std::exception& e) {
    detail = std::string("the environment refuses a world the loader accepted: ") + e.what();
    return Outcome::kInvalid;
  }
}

const Gap* gap_of(const std::string& base, const std::string& path) {
  for (const Gap& g : known_gaps())
    if (g.base == base && g.path == path) return &g;
  return nullptr;
}

TEST(KeyWalk, EveryAcceptedKeyOfEveryKindIsUsedOrRefused) {
  std::set<std::string> walked_kinds;
  std::set<std::string> every_key;
  int walked = 0;
  for (const Base& b : bases()) {
    SCOPED_TRACE("world " + b.label + " (" + b.file + ")");
    const std::vector<std::string> keys =
        accepted_key_paths(kSource + "/" + b.file, as_overrides(b.overrides));
    ASSERT_GT(keys.size(), 10u);
    for (const std::string& path : keys) {
      SCOPED_TRACE("key " + path);
      every_key.insert(path);
      const Row* row = row_of(path);
      if (row == nullptr) {
        ADD_FAILURE() << "the readers accept " << path
                      << " but key_walk_test.cpp has no row for it: add one (a valid value)";
        continue;
      }
      if (!row->skip.empty() || not_walked(b.label, path)) continue;
      std::vector<std::string> base_sets = b.overrides;
      for (const auto& c : row->context) base_sets.push_back(c);
      const World base = load_world_labelled(kSource + "/" + b.file, as_overrides(base_sets));
      const RunInputs base_in = run_inputs(base);
      // The first candidate that is refused or takes effect decides; one that loads without
      // effect (e.g. the value a robot inherits anyway) lets the next one try.
      std::optional<Outcome> outcome;
      std::string details, used;
      for (const std::string& value : row->candidates) {
        std::string detail;
        const Outcome o = try_value(b, base_sets, base, base_in, path, value, detail);
        if (o == Outcome::kInvalid || o == Outcome::kUnchanged) {
          details += "\n  " + value + ": " + (o == Outcome::kUnchanged ? "same YAML" : detail);
          continue;
        }
        if (!outcome || *outcome == Outcome::kNoEffect) {
          outcome = o;
          used = value;
        }
        if (o != Outcome::kNoEffect) break;
      }
      if (!outcome) {
        ADD_FAILURE() << "no candidate value of the row both loads and differs:" << details;
        continue;
      }
      ++walked;
      walked_kinds.insert(kind_name(base.kind));
      const Gap* gap = gap_of(b.label, path);
      if (gap != nullptr) {
        EXPECT_EQ(*outcome, Outcome::kNoEffect)
            << "known gap fixed (" << gap->why << "): remove it from known_gaps()";
        continue;
      }
      EXPECT_NE(*outcome, Outcome::kNoEffect)
          << path << "=" << used << " is accepted by kind '" << kind_name(base.kind)
          << "' but changes nothing the run is built from: refuse it in worlds/key_use.cpp or "
             "make it take effect";
    }
  }
  EXPECT_EQ(walked_kinds, (std::set<std::string>{"gridworld", "ball_finding", "shoot",
                                                 "confrontation", "keepaway"}));
  // Every row of the table is a key some reader accepts (no stale rows).
  for (const auto& [key, row] : rows()) {
    SCOPED_TRACE("row " + key);
    const bool used = std::any_of(every_key.begin(), every_key.end(),
                                  [&](const std::string& k) { return row_of(k) == &row; });
    EXPECT_TRUE(used) << "no world walked accepts this key: a stale row";
  }
  EXPECT_GT(walked, 300);
}

/// The keys docs/world_format.md documents in its key tables: per scope ("" for the keys of
/// every world, else the experiment kind), each with whether it came from the top-level table
/// (which names whole sections).
struct DocKey {
  std::string scope;
  std::string path;
  bool top_level = false;
};

std::vector<DocKey> documented_keys() {
  std::ifstream in(kSource + "/docs/world_format.md");
  EXPECT_TRUE(in) << "cannot read docs/world_format.md";
  std::vector<DocKey> keys;
  std::string line, prefix, scope;
  bool in_table_section = false, top = false;
  static const std::regex section(R"(^##+ (.*)$)");
  static const std::regex kind(R"(^### `kind: (\w+)`)");
  static const std::regex first_word(R"(^## `(\w+)`)");
  static const std::regex tick("`([^`]+)`");
  while (std::getline(in, line)) {
    std::smatch m;
    if (std::regex_match(line, m, section)) {
      in_table_section = true;
      top = false;
      scope.clear();
      if (line == "## Top level") {
        prefix.clear();
        top = true;
      } else if (std::regex_search(line, m, kind)) {
        prefix = "experiment.";
        scope = m[1].str();
      } else if (std::regex_search(line, m, first_word) && m[1].str() != "experiment") {
        prefix = m[1].str() + ".";
      } else {
        in_table_section = false;  // prose, limits, shipped worlds
      }
      continue;
    }
    if (!in_table_section || line.rfind("| `", 0) != 0) continue;
    const std::string cell = line.substr(1, line.find('|', 1) - 1);
    std::string last;
    for (auto it = std::sregex_iterator(cell.begin(), cell.end(), tick);
         it != std::sregex_iterator(); ++it) {
      std::string key = (*it)[1].str();
      // `rewards.goal`, `.save`: a leading dot continues the previous key's map.
      if (key[0] == '.') key = last.substr(0, last.rfind('.')) + key;
      last = key;
      keys.push_back({scope, prefix + key, top});
    }
  }
  return keys;
}

TEST(KeyWalk, TheDocumentedKeysAreTheAcceptedKeys) {
  // Accepted keys per kind (every base of the kind), robot entries and cliff ranges aside
  // (documented as "any robot key" and as the forms of `cliff`).
  std::map<std::string, std::set<std::string>> accepted;
  static const std::regex entry(R"(^(teams\.(home|away)\.robots|experiment\.cliff)\.\d+\..*$)");
  for (const Base& b : bases()) {
    const World w = load_world_labelled(kSource + "/" + b.file, as_overrides(b.overrides));
    for (const std::string& k :
         accepted_key_paths(kSource + "/" + b.file, as_overrides(b.overrides)))
      if (!std::regex_match(k, entry)) accepted[kind_name(w.kind)].insert(k);
  }
  const std::vector<DocKey> doc = documented_keys();
  std::ifstream file(kSource + "/docs/world_format.md");
  const std::string text{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
  ASSERT_GT(doc.size(), 60u) << "the key tables of docs/world_format.md were not found";
  auto covers = [](const std::string& section, const std::string& key) {
    return key == section || key.rfind(section + ".", 0) == 0;
  };
  // Every documented key is accepted (or, in the top-level table, a section with keys).
  for (const DocKey& d : doc) {
    SCOPED_TRACE("docs/world_format.md key " + d.path + (d.scope.empty() ? "" : " of " + d.scope));
    bool found = false;
    for (const auto& [kind, keys] : accepted) {
      if (!d.scope.empty() && kind != d.scope) continue;
      for (const std::string& k : keys)
        found = found || (d.top_level ? covers(d.path, k) : k == d.path);
    }
    EXPECT_TRUE(found) << "documented but accepted by no reader";
  }
  // Every accepted key of a kind with a key table is documented (a documented key that takes a
  // map, such as learning.alpha, covers its keys); confrontation's keys are a list in prose.
  for (const auto& [kind, keys] : accepted) {
    for (const std::string& k : keys) {
      if (kind == std::string("confrontation") && k.rfind("experiment.", 0) == 0) continue;
      SCOPED_TRACE("key " + k + " of " + kind);
      const bool found = std::any_of(doc.begin(), doc.end(), [&](const DocKey& d) {
        if (!d.scope.empty() && d.scope != kind) return false;
        return d.top_level ? d.path == k : covers(d.path, k);
      });
      // A full path in backticks elsewhere documents a key too (`teams.home.robots`).
      const bool named = text.find("`" + k + "`") != std::string::npos;
      EXPECT_TRUE(found || named) << "accepted but not in docs/world_format.md";
    }
  }
}

}  // namespace
}  // namespace pitch::worlds
