// BallFindingEnv: states, rewards, termination, faults, determinism, reset, recorded paths.
#include "agents/ball_finding.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "learning/rng.h"

namespace pitch::agents {
namespace {

sim::WorldDef platform() {
  sim::WorldDef def;
  def.teams[0].robots.emplace_back();
  return def;
}

BallFindingDef fixed(int cols) {
  BallFindingDef def;
  def.grid = {cols, cols};
  return def;  // start [-1.0, -0.5], ball [1.0, 0.5]
}

BallFindingDef random_placement(int cols) {
  BallFindingDef def = fixed(cols);
  def.agent_random = true;
  def.ball_random = true;
  return def;
}

/// 1602 areas, the agent two cells left of the ball (cells 8 and 10 of row 20).
BallFindingDef two_cells_from_ball() {
  BallFindingDef d = fixed(40);
  const AreaGrid g = make_area_grid(sim::FieldDef{}, d.grid);
  const sim::Vec2 start = area_centre(g, cell_area(g, 8, 20));
  d.agent_start = {start.x, start.y, 0.0};
  d.ball_position = area_centre(g, cell_area(g, 10, 20));
  return d;
}

/// Everything observable about one episode.
struct Trace {
  std::vector<std::uint32_t> states;
  std::vector<double> rewards;
  std::vector<int> areas;
  std::vector<sim::Pose> agent;
  std::vector<sim::Vec2> ball;
  learning::Metrics metrics;
  bool success = false;
  bool truncated = false;
  friend bool operator==(const Trace&, const Trace&) = default;
};

// One episode of random actions (from rng) of at most n decisions.
Trace run_episode(BallFindingEnv& env, learning::Rng& rng, int n) {
  Trace t;
  t.states.push_back(env.reset(rng));
  for (int k = 0; k < n; ++k) {
    const learning::Step s = env.step(rng.below(env.num_actions()), rng);
    t.states.push_back(s.next_state);
    t.rewards.push_back(s.reward);
    t.success = s.success;
    t.truncated = s.truncated;
    if (s.terminal || s.truncated) break;
  }
  t.areas = env.area_path();
  t.agent = env.agent_path();
  t.ball = env.ball_path();
  env.episode_metrics(t.metrics);
  return t;
}

TEST(BallFinding, FixedStartState) {
  BallFindingEnv env(platform(), fixed(20));
  EXPECT_EQ(env.num_states(), 402u * 402u);
  EXPECT_EQ(env.num_actions(), 5u);
  learning::Rng rng(1);
  const std::uint32_t s = env.reset(rng);
  EXPECT_EQ(s, state_index(env.grid(), 125, 275));
  EXPECT_EQ(env.episode().optimal_steps, 17);
  EXPECT_EQ(env.area_path(), std::vector<int>{125});
  EXPECT_EQ(env.agent_path().size(), 1u);
  EXPECT_EQ(env.agent_path()[0], (sim::Pose{-1.0, -0.5, 0.0}));

  BallFindingEnv big(platform(), fixed(40));
  big.reset(rng);
  EXPECT_EQ(big.num_states(), 2566404u);
  EXPECT_EQ(big.episode().optimal_steps, 35);
}

TEST(BallFinding, RejectsBadDefinitions) {
  BallFindingDef d = fixed(20);
  d.max_decisions = 0;
  EXPECT_THROW(BallFindingEnv(platform(), d), std::invalid_argument);
  d = fixed(20);
  d.epoch.tolerance = 0.0;
  EXPECT_THROW(BallFindingEnv(platform(), d), std::invalid_argument);
  d = fixed(20);
  d.ball_position = {3.0, 0.0};
  EXPECT_THROW(BallFindingEnv(platform(), d), std::invalid_argument);
  d = fixed(20);
  d.ball_position = {-0.95, -0.45};  // the start's area
  EXPECT_THROW(BallFindingEnv(platform(), d), std::invalid_argument);
  d = fixed(0);
  EXPECT_THROW(BallFindingEnv(platform(), d), std::invalid_argument);
  EXPECT_NO_THROW(BallFindingEnv(sim::WorldDef{}, fixed(20)));  // a home robot is added
}

TEST(BallFinding, StepRewardTruncationAndMetrics) {
  BallFindingDef d = fixed(20);
  d.max_decisions = 3;
  BallFindingEnv env(platform(), d);
  learning::Rng rng(1);
  env.reset(rng);
  const std::uint32_t start = state_index(env.grid(), 125, 275);
  for (int k = 0; k < 3; ++k) {
    const learning::Step s = env.step(0, rng);  // stay
    EXPECT_EQ(s.next_state, start);
    EXPECT_EQ(s.reward, -1.0);
    EXPECT_FALSE(s.terminal);
    EXPECT_EQ(s.truncated, k == 2);
  }
  EXPECT_THROW(env.step(0, rng), std::logic_error);
  learning::Metrics m;
  env.episode_metrics(m);
  std::vector<std::string> names;
  for (const auto& [name, value] : m) names.push_back(name);
  EXPECT_EQ(names, env.metric_names());
  EXPECT_EQ(m[0].second, 17.0);  // optimal_steps
  EXPECT_EQ(m[1].second, 18.0);  // physics_steps: 3 stays of 6
  EXPECT_EQ(m[3].second, 1.0);   // epoch_success_share: no moves
  EXPECT_EQ(m[5].second, 0.0);   // faults
  EXPECT_EQ(env.total_decisions(), 3u);
  EXPECT_EQ(env.total_physics_steps(), 18u);
  EXPECT_THROW(env.step(5, rng), std::logic_error);  // still ended
  env.reset(rng);
  EXPECT_THROW(env.step(5, rng), std::invalid_argument);
}

TEST(BallFinding, FindingTheBallEndsTheEpisodeWithTheFoundReward) {
  BallFindingDef d = two_cells_from_ball();
  const AreaGrid g = make_area_grid(sim::FieldDef{}, d.grid);
  BallFindingEnv env(platform(), d);
  learning::Rng rng(1);
  env.reset(rng);
  EXPECT_EQ(env.episode().optimal_steps, 2);
  const learning::Step a = env.step(4, rng);
  EXPECT_FALSE(a.terminal);
  EXPECT_EQ(a.reward, -1.0);
  const learning::Step b = env.step(4, rng);
  EXPECT_TRUE(b.terminal);
  EXPECT_TRUE(b.success);
  EXPECT_FALSE(b.truncated);
  EXPECT_EQ(b.reward, 10.0);
  EXPECT_EQ(agent_area_of_state(g, b.next_state), ball_area_of_state(g, b.next_state));
  EXPECT_EQ(env.area_path(),
            (std::vector<int>{cell_area(g, 8, 20), cell_area(g, 9, 20), cell_area(g, 10, 20)}));
  EXPECT_TRUE(env.episode().success);
  EXPECT_EQ(env.episode().moves_reached, 2u);
}

TEST(BallFinding, ShapingIsGammaPhiNextMinusPhi) {
  // Phi(s) = -c * (cells to the ball): two cells away, a move closer earns
  // step + c (2 - gamma * 1), a stay step + c (2 - gamma * 2) < step, finding the ball
  // found + c (1 - 0) (Phi = 0 in the terminal state).
  BallFindingDef d = two_cells_from_ball();
  d.progress_reward = 0.5;
  d.shaping_gamma = 0.9;
  BallFindingEnv env(platform(), d);
  learning::Rng rng(1);
  env.reset(rng);
  EXPECT_DOUBLE_EQ(env.step(0, rng).reward, -1.0 + 0.5 * (2 - 0.9 * 2));  // stay
  EXPECT_DOUBLE_EQ(env.step(4, rng).reward, -1.0 + 0.5 * (2 - 0.9 * 1));  // closer
  const learning::Step found = env.step(4, rng);
  ASSERT_TRUE(found.terminal);
  EXPECT_DOUBLE_EQ(found.reward, 10.0 + 0.5 * 1);
}

TEST(BallFinding, PushingTheBallMovesItToAnotherArea) {
  // Drive past the ball: the robot pushes it along, and the state follows the physics.
  BallFindingDef d = fixed(40);
  const AreaGrid g = make_area_grid(sim::FieldDef{}, d.grid);
  const sim::Vec2 start = area_centre(g, cell_area(g, 8, 20));
  d.agent_start = {start.x, start.y, 0.0};
  d.ball_position = area_centre(g, cell_area(g, 10, 21));  // a row above the path
  d.ball_position.y -= 0.03;                               // within reach of the robot's side
  BallFindingEnv env(platform(), d);
  learning::Rng rng(1);
  env.reset(rng);
  bool changed = false;
  for (int k = 0; k < 4 && !env.episode().done; ++k) {
    env.step(4, rng);
    changed |= env.ball_area_path().back() != env.ball_area_path().front();
  }
  EXPECT_TRUE(changed);
  EXPECT_GT(env.episode().ball_area_changes, 0u);
}

TEST(BallFinding, AFaultTruncatesTheEpisodeAndIsCounted) {
  sim::WorldDef w = platform();
  w.referee.max_speed = 0.05;  // any real move is "over speed"
  BallFindingEnv env(w, fixed(20));
  learning::Rng rng(1);
  env.reset(rng);
  const learning::Step s = env.step(4, rng);
  EXPECT_TRUE(s.truncated);
  EXPECT_FALSE(s.terminal);
  EXPECT_EQ(env.episode().faults, 1);
  EXPECT_EQ(env.episode().fault, sim::Fault::kOverSpeed);
  EXPECT_EQ(env.total_faults(), 1u);
  learning::Metrics m;
  env.episode_metrics(m);
  EXPECT_EQ(m.back(), (std::pair<std::string, double>{"faults", 1.0}));
  // The next episode starts clean.
  env.reset(rng);
  EXPECT_EQ(env.episode().faults, 0);
  EXPECT_EQ(env.match().state().fault, sim::Fault::kNone);
}

TEST(BallFinding, SameSeedSameEpisodeDifferentSeedsDiffer) {
  BallFindingEnv a(platform(), random_placement(40)), b(platform(), random_placement(40));
  learning::Rng r1(42), r2(42), r3(43);
  const Trace t1 = run_episode(a, r1, 40);
  const Trace t2 = run_episode(b, r2, 40);
  EXPECT_EQ(t1, t2);
  const Trace t3 = run_episode(b, r3, 40);
  EXPECT_NE(t1.states.front(), t3.states.front());
  EXPECT_NE(t1.agent, t3.agent);
}

TEST(BallFinding, RandomPlacementsAreSpreadAndValid) {
  BallFindingEnv env(platform(), random_placement(20));
  learning::Rng rng(5);
  std::vector<int> agents, balls;  // 200 uniform draws from 400 cells: about 157 distinct
  for (int k = 0; k < 200; ++k) {
    env.reset(rng);
    const int a = env.episode().start_agent_area, b = env.episode().start_ball_area;
    EXPECT_NE(a, b);
    EXPECT_FALSE(env.grid().is_goal(a));
    // Box2D keeps positions in float.
    EXPECT_NEAR(env.agent_path()[0].x, area_centre(env.grid(), a).x, 1e-6);
    EXPECT_NEAR(env.agent_path()[0].y, area_centre(env.grid(), a).y, 1e-6);
    agents.push_back(a);
    balls.push_back(b);
  }
  std::sort(agents.begin(), agents.end());
  std::sort(balls.begin(), balls.end());
  EXPECT_GT(std::unique(agents.begin(), agents.end()) - agents.begin(), 120);
  EXPECT_GT(std::unique(balls.begin(), balls.end()) - balls.begin(), 120);
}

TEST(BallFinding, ResetLeavesNoState) {
  // The second episode of an env equals the first episode of a fresh env with the same seed.
  for (const BallFindingDef& d : {random_placement(40), fixed(20)}) {
    BallFindingEnv used(platform(), d), fresh(platform(), d);
    learning::Rng first(7);
    run_episode(used, first, 60);
    learning::Rng again(8), same(8);
    const Trace second = run_episode(used, again, 60);
    const Trace clean = run_episode(fresh, same, 60);
    EXPECT_EQ(second, clean);
  }
}

TEST(BallFinding, RecordsTheTrajectory) {
  BallFindingEnv every(platform(), fixed(40), 1), sparse(platform(), fixed(40), 5),
      ends(platform(), fixed(40), 0);
  for (BallFindingEnv* env : {&every, &sparse, &ends}) {
    learning::Rng rng(3);
    env->reset(rng);
    for (std::uint32_t a : {4u, 4u, 1u, 0u, 3u}) env->step(a, rng);
    EXPECT_EQ(env->area_path().size(), 6u);
    EXPECT_EQ(env->ball_area_path().size(), 6u);
    EXPECT_EQ(env->action_path().size(), 5u);
    ASSERT_EQ(env->agent_path().size(), env->path_ticks().size());
    ASSERT_EQ(env->ball_path().size(), env->path_ticks().size());
    for (std::size_t i = 1; i < env->path_ticks().size(); ++i)
      EXPECT_LT(env->path_ticks()[i - 1], env->path_ticks()[i]);
    EXPECT_EQ(env->path_ticks().front(), 0);
    EXPECT_EQ(env->path_ticks().back(), env->match().state().tick);
    EXPECT_EQ(env->agent_path().back(), env->match().state().robots[0].pose);
    EXPECT_EQ(static_cast<std::uint64_t>(env->match().state().tick), env->episode().physics_steps);
  }
  EXPECT_EQ(every.agent_path().size(), every.episode().physics_steps + 1);
  EXPECT_LT(sparse.agent_path().size(), every.agent_path().size());
  EXPECT_EQ(ends.agent_path().size(), 6u);
  EXPECT_EQ(every.agent_path().back(), ends.agent_path().back());
}

}  // namespace
}  // namespace pitch::agents
