// Reads and checks the physics sections of a world file into sim::WorldDef.
#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "worlds/section_readers.h"

namespace pitch::worlds {
namespace {

constexpr int kMaxRobotsPerTeam = 5;

sim::Vec2 read_point(MapReader& r, std::string_view key, sim::Vec2 current) {
  const auto xs = r.numbers(key, {current.x, current.y}, 2);
  return {xs[0], xs[1]};
}

sim::Pose read_pose(MapReader& r, std::string_view key, sim::Pose current) {
  const Value* v = r.raw(key);
  if (!v) return current;
  if (!v->is_seq() || (v->seq.size() != 2 && v->seq.size() != 3))
    throw ConfigError(v->mark, r.path_of(key), "expected [x, y] or [x, y, heading]");
  const auto xs = r.numbers(key, {}, 0);
  return {xs[0], xs[1], xs.size() == 3 ? xs[2] : 0.0};
}

void read_robot_keys(MapReader& r, sim::RobotDef& robot) {
  robot.size = r.number("size", robot.size, kPositive);
  robot.mass = r.number("mass", robot.mass, kPositive);
  robot.wheel_base = r.number("wheel_base", robot.wheel_base, kPositive);
  robot.max_wheel_speed = r.number("max_wheel_speed", robot.max_wheel_speed, kPositive);
  robot.max_wheel_accel = r.number("max_wheel_accel", robot.max_wheel_accel, kPositive);
  robot.traction = r.number("traction", robot.traction, kPositive);
  MapReader kicker = r.child("kicker");
  robot.kicker.enabled = kicker.boolean("enabled", robot.kicker.enabled);
  robot.kicker.impulse = kicker.number("impulse", robot.kicker.impulse, kNonNegative);
  kicker.finish();
  MapReader dribbler = r.child("dribbler");
  robot.dribbler.enabled = dribbler.boolean("enabled", robot.dribbler.enabled);
  robot.dribbler.hold_force =
      dribbler.number("hold_force", robot.dribbler.hold_force, {0.0, 100.0, false, false});
  robot.dribbler.reach = dribbler.number("reach", robot.dribbler.reach, {0.0, 0.1, false, false});
  robot.dribbler.release_time =
      dribbler.number("release_time", robot.dribbler.release_time, {0.0, 10.0, false, false});
  dribbler.finish();
  if (robot.wheel_base > robot.size * 1.5)
    throw ConfigError(r.mark_of("wheel_base"), r.path_of("wheel_base"),
                      "wider than 1.5 x the robot size (" + std::to_string(robot.size) + ")");
}

void check_inside(const sim::FieldDef& field, double x, double y, double margin, const Mark& mark,
                  const std::string& path, const char* what) {
  const double hx = field.length / 2 - margin;
  const double hy = field.width / 2 - margin;
  if (std::abs(x) > hx || std::abs(y) > hy)
    throw ConfigError(mark, path,
                      std::string(what) + " outside the field (x must be within +-" +
                          std::to_string(hx) + ", y within +-" + std::to_string(hy) + ")");
}

// The largest kick-off jitter that keeps every body inside the field and off every other body
// however the draws fall (each moves up to j per axis, so up to j * sqrt(2)); `why` says which
// pair or wall limits it.
double max_kickoff_jitter(const sim::WorldDef& def, std::string& why) {
  const double r2 = std::sqrt(2.0);
  double limit = std::numeric_limits<double>::infinity();
  const auto bound = [&](double j, std::string reason) {
    if (j < limit) {
      limit = j;
      why = std::move(reason);
    }
  };
  const double hx = def.field.length / 2, hy = def.field.width / 2;
  const sim::Vec2 b = def.ball.position;
  bound(std::min(hx - def.ball.radius - std::abs(b.x), hy - def.ball.radius - std::abs(b.y)),
        "the ball would leave the field");
  struct Body {
    sim::Vec2 p;
    double reach;  // half-diagonal of a robot
    std::string path;
  };
  std::vector<Body> robots;
  const char* team_names[2] = {"home", "away"};
  for (int t = 0; t < 2; ++t)
    for (std::size_t i = 0; i < def.teams[t].robots.size(); ++i) {
      const sim::RobotDef& r = def.teams[t].robots[i];
      const std::string path =
          std::string("teams.") + team_names[t] + ".robots." + std::to_string(i);
      bound(std::min(hx - r.size / 2 - std::abs(r.start.x), hy - r.size / 2 - std::abs(r.start.y)),
            path + " would leave the field");
      bound(((b - r.start.position()).norm() - r.size / 2 * r2 - def.ball.radius) / (2 * r2),
            path + " could touch the ball");
      for (const Body& o : robots)
        bound(((o.p - r.start.position()).norm() - o.reach - r.size / 2 * r2) / (2 * r2),
              path + " could touch " + o.path);
      robots.push_back({r.start.position(), r.size / 2 * r2, path});
    }
  return limit;
}

/// A robot of a team as placed, for the overlap check.
struct Placed {
  sim::RobotDef robot;
  std::string path;
  Mark mark;
};

void read_physics(MapReader& root, sim::WorldDef& def) {
  MapReader physics = root.child("physics");
  def.physics.dt = physics.number("dt", def.physics.dt, {0.0, 0.1, true, false});
  def.physics.velocity_iterations = static_cast<int>(
      physics.integer("velocity_iterations", def.physics.velocity_iterations, 1, 100));
  def.physics.position_iterations = static_cast<int>(
      physics.integer("position_iterations", def.physics.position_iterations, 1, 100));
  physics.finish();
}

void read_field(MapReader& root, sim::WorldDef& def) {
  MapReader field = root.child("field");
  def.field.length = field.number("length", def.field.length, {0.2, 100.0, false, false});
  def.field.width = field.number("width", def.field.width, {0.2, 100.0, false, false});
  def.field.wall_restitution = field.number("wall_restitution", def.field.wall_restitution, kUnit);
  def.field.wall_friction = field.number("wall_friction", def.field.wall_friction, kNonNegative);
  MapReader goal = field.child("goal");
  def.field.goal.width = goal.number("width", def.field.goal.width, kPositive);
  def.field.goal.depth = goal.number("depth", def.field.goal.depth, kPositive);
  if (def.field.goal.width >= def.field.width)
    throw ConfigError(
        goal.mark_of("width"), goal.path_of("width"),
        "goal wider than its wall (field.width is " + std::to_string(def.field.width) + ")");
  goal.finish();
  field.finish();
}

void read_ball(MapReader& root, sim::WorldDef& def) {
  MapReader ball = root.child("ball");
  def.ball.radius = ball.number("radius", def.ball.radius, {0.0, 0.5, true, false});
  def.ball.mass = ball.number("mass", def.ball.mass, kPositive);
  def.ball.rolling_deceleration =
      ball.number("rolling_deceleration", def.ball.rolling_deceleration, kNonNegative);
  def.ball.linear_damping = ball.number("linear_damping", def.ball.linear_damping, kNonNegative);
  def.ball.restitution = ball.number("restitution", def.ball.restitution, kUnit);
  def.ball.position = read_point(ball, "position", def.ball.position);
  check_inside(def.field, def.ball.position.x, def.ball.position.y, def.ball.radius,
               ball.mark_of("position"), ball.path_of("position"), "ball position");
  if (2 * def.ball.radius >= def.field.goal.width)
    throw ConfigError(ball.mark_of("radius"), ball.path_of("radius"),
                      "ball does not fit through the goal mouth");
  ball.finish();
}

/// `robot`: the defaults of every robot of the teams.
sim::RobotDef read_robot_defaults(MapReader& root) {
  sim::RobotDef robot_defaults;
  MapReader robot = root.child("robot");
  read_robot_keys(robot, robot_defaults);
  robot.finish();
  return robot_defaults;
}

void read_referee(MapReader& root, sim::WorldDef& def) {
  MapReader referee = root.child("referee");
  def.referee.possession_gap =
      referee.number("possession_gap", def.referee.possession_gap, kNonNegative);
  def.referee.possession_min_time =
      referee.number("possession_min_time", def.referee.possession_min_time, kNonNegative);
  def.referee.steal_max_free_time =
      referee.number("steal_max_free_time", def.referee.steal_max_free_time, kNonNegative);
  def.referee.reset_on_goal = referee.boolean("reset_on_goal", def.referee.reset_on_goal);
  def.referee.max_speed = referee.number("max_speed", def.referee.max_speed, kPositive);
  def.referee.contest_by_dribbler =
      referee.boolean("contest_by_dribbler", def.referee.contest_by_dribbler);
  referee.finish();
}

/// `teams`: each robot from the defaults, its own keys and its start; returns them as placed.
std::vector<Placed> read_teams(MapReader& root, const sim::RobotDef& robot_defaults,
                               sim::WorldDef& def) {
  std::vector<Placed> placed;
  MapReader teams = root.child("teams");
  const char* team_names[2] = {"home", "away"};
  for (int t = 0; t < 2; ++t) {
    MapReader team = teams.child(team_names[t]);
    def.teams[t].robots.clear();
    if (const Value* robots = team.raw("robots")) {
      if (!robots->is_seq() && !robots->is_null())
        throw ConfigError(robots->mark, team.path_of("robots"), "expected a list of robots");
      if (robots->seq.size() > kMaxRobotsPerTeam)
        throw ConfigError(robots->mark, team.path_of("robots"),
                          "at most " + std::to_string(kMaxRobotsPerTeam) +
                              " robots per team, got " + std::to_string(robots->seq.size()));
      for (std::size_t i = 0; i < robots->seq.size(); ++i) {
        const std::string path = team.path_of("robots") + "." + std::to_string(i);
        MapReader entry(&robots->seq[i], path, robots->seq[i].mark);
        sim::RobotDef r = robot_defaults;
        read_robot_keys(entry, r);
        entry.require("start");
        r.start = read_pose(entry, "start", r.start);
        check_inside(def.field, r.start.x, r.start.y, r.size / 2, entry.mark_of("start"),
                     entry.path_of("start"), "start pose");
        entry.finish();
        def.teams[t].robots.push_back(r);
        placed.push_back({r, entry.path_of("start"), entry.mark_of("start")});
      }
    }
    team.finish();
  }
  teams.finish();
  return placed;
}

/// Robots may not start on top of each other or of the ball (Box2D would fling them apart).
void check_overlaps(const std::vector<Placed>& placed, const sim::WorldDef& def) {
  for (std::size_t a = 0; a < placed.size(); ++a) {
    const sim::RobotDef& ra = placed[a].robot;
    for (std::size_t b = 0; b < a; ++b) {
      const sim::RobotDef& rb = placed[b].robot;
      const double d = std::hypot(ra.start.x - rb.start.x, ra.start.y - rb.start.y);
      if (d < (ra.size + rb.size) * 0.5 * std::sqrt(2.0))
        throw ConfigError(placed[a].mark, placed[a].path, "overlaps " + placed[b].path);
    }
    const double db =
        std::hypot(ra.start.x - def.ball.position.x, ra.start.y - def.ball.position.y);
    if (db < ra.size * 0.5 * std::sqrt(2.0) + def.ball.radius)
      throw ConfigError(placed[a].mark, placed[a].path, "overlaps the ball position");
  }
}

void read_noise(MapReader& root, sim::WorldDef& def) {
  MapReader noise = root.child("noise");
  def.noise.kickoff_jitter =
      noise.number("kickoff_jitter", def.noise.kickoff_jitter, {0.0, 0.5, false, false});
  def.noise.wheel_jitter =
      noise.number("wheel_jitter", def.noise.wheel_jitter, {0.0, 10.0, false, false});
  if (def.noise.kickoff_jitter > 0.0) {
    std::string why;
    const double limit = max_kickoff_jitter(def, why);
    if (def.noise.kickoff_jitter > limit)
      throw ConfigError(noise.mark_of("kickoff_jitter"), noise.path_of("kickoff_jitter"),
                        "too large for these start positions: " + why + " (at most " +
                            std::to_string(std::max(limit, 0.0)) + " m here)");
  }
  noise.finish();
}

}  // namespace

void read_sim(MapReader& root, sim::WorldDef& def) {
  read_physics(root, def);
  read_field(root, def);
  read_ball(root, def);
  const sim::RobotDef robot_defaults = read_robot_defaults(root);
  read_referee(root, def);
  const std::vector<Placed> placed = read_teams(root, robot_defaults, def);
  check_overlaps(placed, def);
  read_noise(root, def);
}

}  // namespace pitch::worlds
