#include "sim/physics.h"

#include <cmath>
#include <numbers>

#include "sim/field.h"
#include "sim/scale.h"

namespace pitch::sim::detail {
namespace {

b2Body* make_walls(b2World& world, const FieldDef& field) {
  b2BodyDef body_def;  // static
  b2Body* body = world.CreateBody(&body_def);
  std::vector<b2Vec2> vertices;
  for (Vec2 p : wall_outline(field)) vertices.push_back(to_units(p));
  b2ChainShape chain;
  chain.CreateLoop(vertices.data(), static_cast<int32>(vertices.size()));
  b2FixtureDef fixture;
  fixture.shape = &chain;
  fixture.friction = static_cast<float>(field.wall_friction);
  fixture.restitution = static_cast<float>(field.wall_restitution);
  fixture.restitutionThreshold = to_units(kRestitutionThreshold);
  fixture.filter.categoryBits = kWallCategory;
  body->CreateFixture(&fixture);
  return body;
}

b2Body* make_ball(b2World& world, const BallDef& ball) {
  b2BodyDef body_def;
  body_def.type = b2_dynamicBody;
  body_def.position = to_units(ball.position);
  body_def.bullet = true;  // continuous collision against robots too, not only walls
  // A rolling ball's spin about the vertical axis does not matter top-down; fixing it keeps
  // wall and robot friction from turning into spurious curves.
  body_def.fixedRotation = true;
  body_def.linearDamping = static_cast<float>(ball.linear_damping);
  b2Body* body = world.CreateBody(&body_def);
  b2CircleShape circle;
  circle.m_radius = to_units(ball.radius);
  const double area = std::numbers::pi * circle.m_radius * circle.m_radius;
  b2FixtureDef fixture;
  fixture.shape = &circle;
  fixture.density = static_cast<float>(ball.mass / area);
  fixture.friction = static_cast<float>(kBodyFriction);
  fixture.restitution = static_cast<float>(ball.restitution);
  fixture.restitutionThreshold = to_units(kRestitutionThreshold);
  fixture.filter.categoryBits = kBallCategory;
  body->CreateFixture(&fixture);
  return body;
}

b2Body* make_robot(b2World& world, const RobotDef& robot) {
  b2BodyDef body_def;
  body_def.type = b2_dynamicBody;
  body_def.position = to_units(robot.start.position());
  body_def.angle = static_cast<float>(std::remainder(robot.start.heading, 2 * std::numbers::pi));
  b2Body* body = world.CreateBody(&body_def);
  b2PolygonShape box;
  const float half = to_units(robot.size / 2);
  box.SetAsBox(half, half);
  b2FixtureDef fixture;
  fixture.shape = &box;
  fixture.density = static_cast<float>(robot.mass / (4.0 * half * half));
  fixture.friction = static_cast<float>(kBodyFriction);
  fixture.restitution = 0.0f;
  fixture.restitutionThreshold = to_units(kRestitutionThreshold);
  fixture.filter.categoryBits = kRobotCategory;
  body->CreateFixture(&fixture);
  return body;
}

}  // namespace

ContactMaterials::ContactMaterials(const FieldDef& field, const BallDef& ball)
    : ball_wall_restitution_(static_cast<float>(field.wall_restitution)),
      ball_robot_restitution_(static_cast<float>(ball.restitution)),
      wall_friction_(static_cast<float>(field.wall_friction)) {}

void ContactMaterials::BeginContact(b2Contact* contact) {
  const std::uint16_t pair = contact->GetFixtureA()->GetFilterData().categoryBits |
                             contact->GetFixtureB()->GetFilterData().categoryBits;
  // The restitution set here persists for the contact's lifetime (Box2D only mixes on creation).
  if (pair == (kBallCategory | kWallCategory)) {
    contact->SetRestitution(ball_wall_restitution_);
    contact->SetFriction(wall_friction_);
  } else if (pair == (kBallCategory | kRobotCategory)) {
    contact->SetRestitution(ball_robot_restitution_);
  } else {
    // Robots are heavy, motor-braked boxes: they do not bounce off walls or each other.
    contact->SetRestitution(0.0f);
    if (pair & kWallCategory) contact->SetFriction(wall_friction_);
  }
}

Physics::Physics(const WorldDef& def) : world(b2Vec2(0.0f, 0.0f)), materials(def.field, def.ball) {
  quiet_box2d_timers();  // box2d_timer.cpp linked in: no clock reads in the step
  // Sleeping would freeze a resting ball that a robot later pushes via our own forces only
  // after a wake-up; keeping every body awake is simpler and equally deterministic.
  world.SetAllowSleeping(false);
  world.SetContactListener(&materials);
  walls = make_walls(world, def.field);
  ball = make_ball(world, def.ball);
  for (const RobotDef* r : flatten_robots(def)) robots.push_back(make_robot(world, *r));
}

std::unique_ptr<Physics> build_physics(const WorldDef& def) {
  return std::make_unique<Physics>(def);
}

std::vector<const RobotDef*> flatten_robots(const WorldDef& def) {
  std::vector<const RobotDef*> out;
  for (const TeamDef& team : def.teams)
    for (const RobotDef& r : team.robots) out.push_back(&r);
  return out;
}

}  // namespace pitch::sim::detail
