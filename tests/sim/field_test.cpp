#include "sim/field.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "sim/match.h"
#include "sim_test_util.h"

namespace pitch::sim {
namespace {

TEST(Field, OutlineIsClockwiseWithPockets) {
  const FieldDef field;
  const auto v = wall_outline(field);
  ASSERT_EQ(v.size(), 12u);
  double twice_area = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const Vec2 a = v[i], b = v[(i + 1) % v.size()];
    twice_area += a.x * b.y - b.x * a.y;
  }
  // Clockwise: negative signed area equal to the field plus both pockets.
  const double area = field.length * field.width + 2 * field.goal.width * field.goal.depth;
  EXPECT_NEAR(-twice_area / 2, area, 1e-12);
}

TEST(Field, InsideField) {
  const FieldDef f;
  EXPECT_TRUE(inside_field(f, {0.0, 0.0}));
  EXPECT_TRUE(inside_field(f, {1.99, 1.39}));
  EXPECT_FALSE(inside_field(f, {2.01, 1.0}));
  EXPECT_FALSE(inside_field(f, {0.0, -1.41}));
  EXPECT_TRUE(inside_field(f, {2.14, 0.19}));    // deep in the +x pocket
  EXPECT_TRUE(inside_field(f, {-2.14, -0.19}));  // deep in the -x pocket
  EXPECT_FALSE(inside_field(f, {2.16, 0.0}));    // behind the pocket
  EXPECT_FALSE(inside_field(f, {2.1, 0.21}));    // beside the pocket
  EXPECT_TRUE(inside_field(f, {2.16, 0.0}, 0.02));
}

TEST(Field, GoalNeedsTheWholeBallInThePocket) {
  const FieldDef f;
  const double r = 0.0213;
  EXPECT_EQ(goal_scored_by(f, {2.0 + r + 1e-6, 0.0}, r), 0);   // +x pocket: home scores
  EXPECT_EQ(goal_scored_by(f, {-2.0 - r - 1e-6, 0.1}, r), 1);  // -x pocket: away scores
  EXPECT_EQ(goal_scored_by(f, {2.0 + r / 2, 0.0}, r), -1);     // on the line
  EXPECT_EQ(goal_scored_by(f, {0.0, 0.0}, r), -1);
  EXPECT_EQ(attacked_goal(f, 0).x, 2.0);
  EXPECT_EQ(attacked_goal(f, 1).x, -2.0);
}

// A ball fired at 8 m/s at every wall, corner, post and pocket stays inside for 10 s.
TEST(Field, FastBallStaysInside) {
  WorldDef def = testing::make_world();
  def.referee.reset_on_goal = false;  // keep bouncing inside the pockets too
  def.ball.rolling_deceleration = 0.0;
  def.ball.linear_damping = 0.0;
  def.field.wall_restitution = 0.9;
  const double hx = def.field.length / 2, hy = def.field.width / 2, gy = def.field.goal.width / 2;
  const std::vector<Vec2> targets = {
      {hx, hy},  {-hx, hy},  {hx, -hy},        {-hx, -hy},       {hx, gy},          {hx, -gy},
      {-hx, gy}, {-hx, -gy}, {hx + 0.15, 0.2}, {hx + 0.15, 0.0}, {-hx - 0.15, -0.2}};
  std::vector<Vec2> directions;
  for (Vec2 t : targets) directions.push_back((1.0 / t.norm()) * t);
  for (int k = 0; k < 24; ++k) {
    const double a = 2 * std::numbers::pi * (k + 0.37) / 24;
    directions.push_back({std::cos(a), std::sin(a)});
  }
  Match match(def);
  for (const Vec2 start : {Vec2{0.0, 0.0}, Vec2{1.9, 1.3}, Vec2{-1.95, 0.0}, Vec2{2.1, 0.1}}) {
    for (const Vec2 d : directions) {
      match.reset();
      match.set_ball(start, 8.0 * d);
      for (int i = 0; i < testing::steps(def, 10.0); ++i) {
        const MatchState& s = match.step({});
        ASSERT_EQ(s.fault, Fault::kNone) << "start " << start.x << "," << start.y << " dir " << d.x
                                         << "," << d.y << " step " << i;
        ASSERT_TRUE(inside_field(def.field, s.ball.position, -def.ball.radius * 0.5))
            << s.ball.position.x << "," << s.ball.position.y;
      }
    }
  }
}

}  // namespace
}  // namespace pitch::sim
