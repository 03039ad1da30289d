// pitch::sim internal: the Box2D world of one match (walls, ball, robots) and how it is built.
// Lives behind a pointer so that Match stays movable while Box2D keeps pointers into it.
#pragma once

#include <box2d/box2d.h>

#include <memory>
#include <vector>

#include "sim/world_def.h"

namespace pitch::sim::detail {

/// Fixture category bits, used to pick contact materials by pair.
inline constexpr std::uint16_t kWallCategory = 0x1;
inline constexpr std::uint16_t kBallCategory = 0x2;
inline constexpr std::uint16_t kRobotCategory = 0x4;

/// Bounces slower than this (m/s) are still elastic; Box2D's default of 1 unit/s kills slow ones.
inline constexpr double kRestitutionThreshold = 0.02;
/// Friction of robot bodies and the ball (ball-robot and robot-robot contacts).
inline constexpr double kBodyFriction = 0.3;

/// Sets restitution and friction per material pair when a contact begins. Box2D would mix
/// fixture values with max() (restitution), which cannot give ball-wall 0.5 but robot-wall 0.
class ContactMaterials : public b2ContactListener {
 public:
  /// Materials from the world's field and ball definitions.
  ContactMaterials(const FieldDef& field, const BallDef& ball);
  /// Box2D callback: picks the pair's restitution and friction.
  void BeginContact(b2Contact* contact) override;

 private:
  float ball_wall_restitution_;
  float ball_robot_restitution_;
  float wall_friction_;
};

/// The Box2D side of a match. Bodies are owned by the world.
/// Links box2d_timer.cpp's b2Timer (no clock reads) into every user of pitch::sim; does
/// nothing at run time.
void quiet_box2d_timers();

struct Physics {
  explicit Physics(const WorldDef& def);
  Physics(const Physics&) = delete;
  Physics& operator=(const Physics&) = delete;

  b2World world;
  ContactMaterials materials;
  b2Body* walls = nullptr;
  b2Body* ball = nullptr;
  std::vector<b2Body*> robots;  ///< home robots, then away robots
};

/// A freshly built world for def; bodies at their kick-off poses, at rest.
std::unique_ptr<Physics> build_physics(const WorldDef& def);

/// The flattened robot list of def: home robots, then away robots.
std::vector<const RobotDef*> flatten_robots(const WorldDef& def);

}  // namespace pitch::sim::detail
