#include "sim/field.h"

#include <cmath>

namespace pitch::sim {

std::vector<Vec2> wall_outline(const FieldDef& f) {
  const double hx = f.length / 2, hy = f.width / 2, gy = f.goal.width / 2;
  const double bx = hx + f.goal.depth;
  // Clockwise from the top-left corner: top wall, +x pocket, bottom wall, -x pocket.
  return {{-hx, hy}, {hx, hy},   {hx, gy},   {bx, gy},   {bx, -gy}, {hx, -gy},
          {hx, -hy}, {-hx, -hy}, {-hx, -gy}, {-bx, -gy}, {-bx, gy}, {-hx, gy}};
}

bool inside_field(const FieldDef& f, Vec2 p, double margin) {
  const double ax = std::abs(p.x), ay = std::abs(p.y);
  if (ax <= f.length / 2 + margin && ay <= f.width / 2 + margin) return true;
  return ax <= f.length / 2 + f.goal.depth + margin && ay <= f.goal.width / 2 + margin;
}

int goal_scored_by(const FieldDef& f, Vec2 ball, double radius) {
  if (std::abs(ball.y) > f.goal.width / 2) return -1;
  if (ball.x - radius >= f.length / 2) return 0;
  if (ball.x + radius <= -f.length / 2) return 1;
  return -1;
}

Vec2 attacked_goal(const FieldDef& f, int team) {
  return {team == 0 ? f.length / 2 : -f.length / 2, 0.0};
}

}  // namespace pitch::sim
