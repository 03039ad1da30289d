// The textbook gridworlds: spec validation and Sutton & Barto step semantics.
#include "learning/gridworld.h"

#include <gtest/gtest.h>

#include <deque>
#include <functional>
#include <string>
#include <vector>

namespace pitch::learning {
namespace {

/// Expects validate(spec) to throw SpecError for `field`.
void expect_spec_error(const std::function<void(GridworldSpec&)>& edit, const std::string& field) {
  GridworldSpec spec = windy_gridworld_spec();
  edit(spec);
  try {
    validate(spec);
    ADD_FAILURE() << "no SpecError for " << field;
  } catch (const SpecError& e) {
    EXPECT_EQ(e.field(), field) << e.what();
    EXPECT_EQ(std::string(e.what()).rfind(field + ": ", 0), 0u) << e.what();
  }
}

TEST(GridworldSpec, BookSpecsAreValid) {
  EXPECT_NO_THROW(validate(windy_gridworld_spec()));
  EXPECT_NO_THROW(validate(cliff_walking_spec()));
}

TEST(GridworldSpec, ValidationNamesTheField) {
  expect_spec_error([](GridworldSpec& s) { s.rows = 0; }, "rows");
  expect_spec_error([](GridworldSpec& s) { s.cols = -3; }, "cols");
  expect_spec_error([](GridworldSpec& s) { s.start = {7, 0}; }, "start");
  expect_spec_error([](GridworldSpec& s) { s.goal = {0, 10}; }, "goal");
  expect_spec_error([](GridworldSpec& s) { s.goal = s.start; }, "goal");
  expect_spec_error([](GridworldSpec& s) { s.wind = {0, 1}; }, "wind");
  expect_spec_error([](GridworldSpec& s) { s.wind[4] = -1; }, "wind[4]");
  expect_spec_error([](GridworldSpec& s) { s.cliff = {{0, 0}, {9, 9}}; }, "cliff[1]");
  expect_spec_error([](GridworldSpec& s) { s.cliff = {s.goal}; }, "cliff[0]");
  expect_spec_error([](GridworldSpec& s) { s.cliff = {s.start}; }, "cliff[0]");
  expect_spec_error([](GridworldSpec& s) { s.max_steps = 0; }, "max_steps");
  GridworldSpec no_wind = windy_gridworld_spec();
  no_wind.wind.clear();
  EXPECT_NO_THROW(validate(no_wind));
  GridworldSpec bad = windy_gridworld_spec();
  bad.rows = 0;
  EXPECT_THROW(Gridworld{bad}, SpecError);
}

TEST(Gridworld, WindOfTheColumnBeforeTheMovePushesTowardRowZero) {
  Gridworld g(windy_gridworld_spec());
  Rng rng(1);
  EXPECT_EQ(g.reset(rng), g.state_of({3, 0}));
  EXPECT_EQ(g.num_states(), 70u);
  EXPECT_EQ(g.num_actions(), 4u);
  for (int c = 1; c <= 3; ++c) g.step(kRight, rng);  // columns 0..2 have no wind
  EXPECT_EQ(g.position(), (Cell{3, 3}));
  Step st = g.step(kRight, rng);  // wind of column 3 (1) applies, landing in column 4
  EXPECT_EQ(g.position(), (Cell{2, 4}));
  EXPECT_DOUBLE_EQ(st.reward, -1.0);
  EXPECT_FALSE(st.terminal);
  g.step(kRight, rng);  // col 4, wind 1
  g.step(kRight, rng);  // col 5, wind 1
  EXPECT_EQ(g.position(), (Cell{0, 6}));
  g.step(kDown, rng);  // col 6, wind 2: 0 + 1 - 2 = -1 -> clipped to 0
  EXPECT_EQ(g.position(), (Cell{0, 6}));
  g.step(kLeft, rng);  // col 6, wind 2, clipped
  EXPECT_EQ(g.position(), (Cell{0, 5}));
  g.step(kUp, rng);  // clipped at the top
  EXPECT_EQ(g.position(), (Cell{0, 5}));
}

TEST(Gridworld, ClipsAtTheEdgesAndEndsOnTheGoal) {
  GridworldSpec spec;
  spec.rows = 2;
  spec.cols = 2;
  spec.start = {0, 0};
  spec.goal = {1, 1};
  Gridworld g(spec);
  Rng rng(1);
  g.reset(rng);
  EXPECT_EQ(g.step(kLeft, rng).next_state, 0u);
  EXPECT_EQ(g.step(kUp, rng).next_state, 0u);
  EXPECT_FALSE(g.step(kDown, rng).terminal);
  const Step st = g.step(kRight, rng);
  EXPECT_TRUE(st.terminal);
  EXPECT_TRUE(st.success);
  EXPECT_EQ(st.next_state, g.state_of(spec.goal));
}

TEST(Gridworld, CliffReturnsToStartWithoutEndingTheEpisode) {
  Gridworld g(cliff_walking_spec());
  Rng rng(1);
  g.reset(rng);
  const Step st = g.step(kRight, rng);
  EXPECT_DOUBLE_EQ(st.reward, -100.0);
  EXPECT_FALSE(st.terminal);
  EXPECT_EQ(st.next_state, g.state_of({3, 0}));
  Metrics m;
  g.episode_metrics(m);
  ASSERT_EQ(m.size(), 1u);
  EXPECT_EQ(m[0].first, "cliff_falls");
  EXPECT_DOUBLE_EQ(m[0].second, 1.0);
  EXPECT_EQ(g.metric_names(), std::vector<std::string>{"cliff_falls"});
}

TEST(Gridworld, CliffCanEndTheEpisode) {
  GridworldSpec spec = cliff_walking_spec();
  spec.cliff_returns_to_start = false;
  spec.cliff_reward = -7.0;
  Gridworld g(spec);
  Rng rng(1);
  g.reset(rng);
  const Step st = g.step(kRight, rng);
  EXPECT_DOUBLE_EQ(st.reward, -7.0);
  EXPECT_TRUE(st.terminal);
  EXPECT_FALSE(st.success);
}

TEST(Gridworld, TruncatesAtMaxSteps) {
  GridworldSpec spec = windy_gridworld_spec();
  spec.max_steps = 3;
  Gridworld g(spec);
  Rng rng(1);
  g.reset(rng);
  EXPECT_FALSE(g.step(kLeft, rng).truncated);
  EXPECT_FALSE(g.step(kLeft, rng).truncated);
  const Step st = g.step(kLeft, rng);
  EXPECT_TRUE(st.truncated);
  EXPECT_FALSE(st.terminal);
  g.reset(rng);
  EXPECT_FALSE(g.step(kLeft, rng).truncated);
}

/// Shortest number of moves from start to goal by breadth-first search over the dynamics.
int shortest_path(const GridworldSpec& spec) {
  Gridworld g(spec);
  Rng rng(1);
  std::vector<int> dist(g.num_states(), -1);
  std::deque<std::uint32_t> open{g.state_of(spec.start)};
  dist[open.front()] = 0;
  while (!open.empty()) {
    const std::uint32_t s = open.front();
    open.pop_front();
    for (std::uint32_t a = 0; a < 4; ++a) {
      // Step from cell s: a world that starts there.
      GridworldSpec from = spec;
      from.start = g.cell_of(s);
      if (from.start == spec.goal) continue;
      Gridworld w(from);
      w.reset(rng);
      const Step st = w.step(a, rng);
      if (st.terminal) return dist[s] + 1;
      if (dist[st.next_state] < 0) {
        dist[st.next_state] = dist[s] + 1;
        open.push_back(st.next_state);
      }
    }
  }
  return -1;
}

TEST(Gridworld, BookWindyOptimumIs15Steps) {
  EXPECT_EQ(shortest_path(windy_gridworld_spec()), 15);
  GridworldSpec calm = windy_gridworld_spec();
  calm.wind.clear();
  EXPECT_EQ(shortest_path(calm), 7);
}

}  // namespace
}  // namespace pitch::learning
