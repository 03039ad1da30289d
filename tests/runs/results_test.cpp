// Typed run results in-process, for every experiment kind: runs::train_world returns figures
// that make sense for the kind, to_json -> result_from_json round-trips them, summary.json and
// the run reader hold exactly them, and a summary with a missing or mistyped key is refused
// with the key named.
#include <gtest/gtest.h>
#include <unistd.h>

#include <fstream>
#include <sstream>

#include "tests/runs/run_test_files.h"
#include "tools/runs/errors.h"
#include "tools/runs/kinds.h"
#include "tools/runs/results.h"
#include "tools/runs/run_reader.h"
#include "tools/runs/train_job.h"
#include "worlds/world_loader.h"

namespace pitch::runs {
namespace {

namespace fs = std::filesystem;
using testing::fresh;
using testing::kWorlds;
using testing::slurp;

struct Trained {
  worlds::World world;
  fs::path dir;
  RunResult result;
};

/// Trains `world` (under kWorlds) for `episodes` into a fresh directory `name`.
Trained train(const std::string& name, const std::string& world, int episodes,
              std::vector<std::string> overrides = {}, int placements = 0) {
  overrides.push_back("training.episodes=" + std::to_string(episodes));
  if (placements > 0) overrides.push_back("evaluation.placements=" + std::to_string(placements));
  Trained t{worlds::load_world(kWorlds + world, overrides), fresh(name), {}};
  TrainJob job;
  job.out = t.dir;
  t.result = train_world(t.world, job);
  return t;
}

/// What every kind's result must satisfy: the common figures, the round trip through JSON,
/// summary.json and the run reader.
void expect_common(const Trained& t, int episodes) {
  const RunResult& r = t.result;
  EXPECT_EQ(kind_of(r), t.world.kind);
  EXPECT_EQ(r.world, t.world.name);
  EXPECT_EQ(r.seed, t.world.seed);
  EXPECT_EQ(r.episodes, static_cast<std::uint64_t>(episodes));
  EXPECT_GE(r.entities, 1u);
  EXPECT_GE(r.decisions, r.episodes);  // at least one decision per episode
  EXPECT_LE(r.successes, r.episodes);
  EXPECT_GE(r.wall_seconds, 0.0);
  EXPECT_GT(r.states, 0u);
  EXPECT_GT(r.actions, 0u);
  EXPECT_GT(r.table_bytes, 0u);

  const fs::path path = t.dir / "summary.json";
  const nlohmann::json written = nlohmann::json::parse(slurp(path));
  EXPECT_EQ(to_json(r), written);
  EXPECT_EQ(result_from_json(to_json(r), path, t.world.kind), r);
  EXPECT_EQ(result_from_json(written, path, t.world.kind), r);
  EXPECT_EQ(read_run(t.dir).result, r);
}

/// The message of the InputError that parsing `summary` as `kind` throws ("" when accepted).
std::string refusal(const nlohmann::json& summary, worlds::ExperimentKind kind) {
  try {
    (void)result_from_json(summary, "run/summary.json", kind);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

/// Every key of the summary is required (but `optional`): without it the refusal names it.
void expect_every_key_required(const RunResult& r, worlds::ExperimentKind kind,
                               const std::vector<std::string>& optional = {}) {
  const nlohmann::json full = to_json(r);
  EXPECT_EQ(refusal(full, kind), "");
  for (const auto& [key, value] : full.items()) {
    nlohmann::json s = full;
    s.erase(key);
    const bool may_go = std::find(optional.begin(), optional.end(), key) != optional.end();
    if (may_go) {
      EXPECT_EQ(refusal(s, kind), "") << key;
    } else {
      EXPECT_EQ(refusal(s, kind), "run/summary.json: /" + key + ": missing") << key;
    }
  }
}

TEST(Results, GridworldFiguresAreSaneAndRoundTrip) {
  const Trained t = train("gridworld", "gridworld/windy.yaml", 30);
  expect_common(t, 30);
  const auto& g = std::get<GridworldResult>(t.result.kind);
  EXPECT_EQ(t.result.physics_steps, 0u);
  EXPECT_EQ(g.greedy_path.size(), g.greedy_steps + 1);  // the start, then one cell per step
  const auto& spec = t.world.gridworld;
  EXPECT_LE(g.greedy_steps, static_cast<std::uint64_t>(spec.rows * spec.cols * 4));
  for (const auto& c : g.greedy_path) {
    EXPECT_TRUE(c[0] >= 0 && c[0] < spec.rows && c[1] >= 0 && c[1] < spec.cols);
  }
  if (g.greedy_success) {
    EXPECT_GE(g.greedy_steps, 7u);  // the goal is 7 columns from the start
  }
  EXPECT_LE(g.greedy_return, 0.0);  // -1 per step
  expect_every_key_required(t.result, t.world.kind);
}

TEST(Results, BallFindingFiguresAreSaneAndRoundTrip) {
  const Trained t = train("ball_finding", "ball_finding_402.yaml", 4, {}, 2);
  expect_common(t, 4);
  const auto& b = std::get<BallFindingResult>(t.result.kind);
  EXPECT_GT(b.optimal_steps, 0);
  if (b.greedy_success) {
    EXPECT_GE(b.greedy_steps, b.optimal_steps);
  }
  EXPECT_EQ(b.greedy_optimal, b.greedy_success && b.greedy_steps == b.optimal_steps);
  if (b.greedy_success) {
    EXPECT_EQ(b.greedy_area_path.size(), static_cast<std::size_t>(b.greedy_steps) + 1);
    EXPECT_FALSE(b.greedy_loop);
  } else {
    EXPECT_EQ(b.greedy_steps, -1);  // no measurement: the path never reaches the ball
  }
  EXPECT_EQ(b.greedy_loop_length > 0, b.greedy_loop);
  EXPECT_TRUE(b.epoch_success_share >= 0.0 && b.epoch_success_share <= 1.0);
  if (b.converged_episode) {
    EXPECT_GE(*b.converged_episode, 1u);
    EXPECT_LE(*b.converged_episode, t.result.episodes);
  }
  EXPECT_GT(t.result.physics_steps, t.result.decisions);  // several physics steps per decision
  EXPECT_DOUBLE_EQ(b.physics_seconds,
                   static_cast<double>(t.result.physics_steps) * t.world.sim.physics.dt);
  ASSERT_TRUE(b.placements.has_value());
  EXPECT_EQ(b.placements->runs, 2u);
  for (double rate : {b.placements->success_rate, b.placements->optimal_rate})
    EXPECT_TRUE(rate >= 0.0 && rate <= 1.0) << rate;
  EXPECT_LE(b.placements->optimal_rate, b.placements->success_rate);
  expect_every_key_required(t.result, t.world.kind, {"placements"});

  // converged_episode is null when the greedy path never was optimal, and reads back so.
  nlohmann::json s = to_json(t.result);
  s["converged_episode"] = nullptr;
  EXPECT_FALSE(std::get<BallFindingResult>(result_from_json(s, "s.json", t.world.kind).kind)
                   .converged_episode.has_value());
  s["converged_episode"] = 3;
  EXPECT_EQ(std::get<BallFindingResult>(result_from_json(s, "s.json", t.world.kind).kind)
                .converged_episode,
            std::optional<std::uint64_t>(3));
  // ... but not outside the run's episodes.
  for (int outside : {0, 5}) {
    s["converged_episode"] = outside;
    EXPECT_EQ(refusal(s, t.world.kind),
              "run/summary.json: /converged_episode: must be between 1 and /episodes");
  }
  s = to_json(t.result);
  s["successes"] = 5;
  EXPECT_EQ(refusal(s, t.world.kind), "run/summary.json: /successes: more than /episodes");
}

TEST(Results, ShootFiguresAreSaneAndRoundTrip) {
  const Trained t = train("shoot", "shoot_vs_keeper.yaml", 8, {"experiment.eval_episodes=3"});
  expect_common(t, 8);
  const auto& s = std::get<ShootResult>(t.result.kind);
  EXPECT_EQ(s.eval_episodes, 3u);
  EXPECT_LE(s.training_goals, t.result.episodes);
  EXPECT_LT(s.possession_states, s.states);
  EXPECT_EQ(s.states, t.result.states);
  for (const ShotEvaluation* e : {&s.greedy, &s.random, &s.scripted}) {
    EXPECT_EQ(e->episodes, 3u);
    EXPECT_EQ(e->goals + e->saves + e->timeouts, e->episodes);
    EXPECT_DOUBLE_EQ(e->goal_rate,
                     static_cast<double>(e->goals) / static_cast<double>(e->episodes));
    EXPECT_GE(e->mean_time_to_goal, 0.0);
  }
  expect_every_key_required(t.result, t.world.kind);
}

TEST(Results, ConfrontationFiguresAreSaneAndRoundTrip) {
  const Trained t =
      train("confrontation", "confrontation_2v2.yaml", 4, {"experiment.eval_episodes=2"});
  expect_common(t, 4);
  const auto& c = std::get<ConfrontationResult>(t.result.kind);
  EXPECT_EQ(c.opponent, "scripted");
  EXPECT_EQ(c.team_size, 2u);
  EXPECT_EQ(c.learners, 2u);
  EXPECT_EQ(c.eval_episodes, 2u);
  EXPECT_GT(c.physics_steps_per_epoch, 0u);
  ASSERT_FALSE(c.curve.empty());
  EXPECT_EQ(c.curve.back().episode, t.result.episodes);
  for (std::size_t i = 0; i < c.curve.size(); ++i) {
    if (i > 0) {
      EXPECT_GT(c.curve[i].episode, c.curve[i - 1].episode);
    }
    const TeamFigures& f = c.curve[i].figures;
    for (double ratio :
         {f.possession_ratio_home, f.possession_ratio_away, f.steal_ratio_home, f.steal_ratio_away})
      EXPECT_TRUE(ratio >= 0.0 && ratio <= 1.0) << ratio;
    EXPECT_LE(f.possession_ratio_home + f.possession_ratio_away, 1.0 + 1e-9);
    EXPECT_GE(f.goals_home, 0.0);
    EXPECT_GE(f.goals_away, 0.0);
  }
  ASSERT_TRUE(c.final_figures.has_value());
  EXPECT_EQ(*c.final_figures, c.curve.back().figures);
  // The baselines sit next to the greedy figures; goal difference is goals home - away.
  ASSERT_TRUE(c.random_figures.has_value());
  ASSERT_TRUE(c.scripted_figures.has_value());
  for (const TeamFigures* f : {&*c.final_figures, &*c.random_figures, &*c.scripted_figures}) {
    EXPECT_DOUBLE_EQ(f->goal_difference, f->goals_home - f->goals_away);
    EXPECT_TRUE(f->with_ball_share >= 0.0 && f->with_ball_share <= 1.0);
  }
  EXPECT_NE(*c.random_figures, *c.scripted_figures);
  // The chase baseline is absent in runs made before it: its first key may go (the rest then
  // go unread).
  expect_every_key_required(t.result, t.world.kind, {"goal_difference_chase"});

  // A curve point without one of its figures is refused with its place.
  nlohmann::json s = to_json(t.result);
  s["curve"][0].erase("steal_ratio_away");
  EXPECT_EQ(refusal(s, t.world.kind), "run/summary.json: /curve/0/steal_ratio_away: missing");
}

TEST(Results, MistypedKeysAreRefusedWithTheirPlace) {
  const Trained t = train("mistyped", "gridworld/windy.yaml", 5);
  const auto kind = worlds::ExperimentKind::kGridworld;
  const nlohmann::json full = to_json(t.result);
  const auto with = [&](const std::string& key, const nlohmann::json& value) {
    nlohmann::json s = full;
    s[key] = value;
    return s;
  };
  EXPECT_EQ(refusal(with("table_bytes", "big"), kind),
            "run/summary.json: /table_bytes: must be a non-negative integer");
  EXPECT_EQ(refusal(with("seed", -1), kind),
            "run/summary.json: /seed: must be a non-negative integer");
  EXPECT_EQ(refusal(with("wall_seconds", "fast"), kind),
            "run/summary.json: /wall_seconds: must be a number");
  EXPECT_EQ(refusal(with("greedy_success", 1), kind),
            "run/summary.json: /greedy_success: must be true or false");
  EXPECT_EQ(refusal(with("algo", 7), kind), "run/summary.json: /algo: must be a string");
  EXPECT_EQ(refusal(with("greedy_path", nlohmann::json::parse("[[0, 1], [2]]")), kind),
            "run/summary.json: /greedy_path/1: must be a [row, col] pair of integers");
  EXPECT_EQ(refusal(nlohmann::json::array(), kind), "run/summary.json: must be a JSON object");
  // A gridworld's summary is not a ball-finding one.
  EXPECT_EQ(refusal(full, worlds::ExperimentKind::kBallFinding),
            "run/summary.json: /faults: missing");

  // Nested objects name their place too.
  const Trained shot =
      train("mistyped_shoot", "shoot_vs_keeper.yaml", 3, {"experiment.eval_episodes=2"});
  nlohmann::json s = to_json(shot.result);
  s["eval_random"]["saves"] = 1.5;
  EXPECT_EQ(refusal(s, worlds::ExperimentKind::kShoot),
            "run/summary.json: /eval_random/saves: must be a non-negative integer");
}

TEST(Results, TheRunReaderRefusesASummaryWithoutAKindFigure) {
  const Trained t = train("reader", "shoot_vs_keeper.yaml", 3, {"experiment.eval_episodes=2"});
  nlohmann::json s = nlohmann::json::parse(slurp(t.dir / "summary.json"));
  s.erase("possession_states");
  std::ofstream(t.dir / "summary.json") << s.dump();
  try {
    (void)read_run(t.dir);
    FAIL() << "accepted a summary.json without possession_states";
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              (t.dir / "summary.json").string() + ": /possession_states: missing");
  }
}

TEST(Results, CurvePointsOfCheckpointsReadBackStrictly) {
  const CurvePoint p{7, {0.25, 0.5, 0.125, 0.0, 1.5, 2.0}};
  EXPECT_EQ(curve_point_from_json(to_json(p), "state"), p);
  nlohmann::json j = to_json(p);
  j["episode"] = "seven";
  EXPECT_THROW(
      {
        try {
          (void)curve_point_from_json(j, "state");
        } catch (const InputError& e) {
          EXPECT_EQ(std::string(e.what()), "state: /episode: must be a non-negative integer");
          throw;
        }
      },
      InputError);
}

}  // namespace
}  // namespace pitch::runs
