// Physics throughput: pitch's full Match::step against a plain Box2D world with the same bodies,
// shapes, step settings and drive, so the cost of pitch's own phases (command checks, drive
// model, referee, snapshot) shows as the ratio of the two. Both replay the same scripted
// episode of kScriptTicks steps and start afresh after it (pitch: reset(), raw: a rebuilt
// world), so that both simulate the same situations rather than drifting apart.
#include <benchmark/benchmark.h>
#include <box2d/box2d.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "sim/match.h"

namespace {

using pitch::sim::Pose;
using pitch::sim::WheelCommand;

constexpr int kScriptTicks = 600;

// The same scripted wheel commands for both benchmarks: arcs, reversing now and then, so
// robots meet walls, the ball and each other.
std::vector<WheelCommand> script(int robots) {
  std::vector<WheelCommand> out(static_cast<std::size_t>(kScriptTicks) * robots);
  for (int t = 0; t < kScriptTicks; ++t) {
    for (int i = 0; i < robots; ++i) {
      const int phase = (t + 37 * i) % 240;
      out[t * robots + i] =
          phase < 160 ? WheelCommand{1.0, 0.9 + 0.05 * (i % 3)} : WheelCommand{-0.8, -0.6};
    }
  }
  return out;
}

// n robots, half per team, in two columns facing the ball.
std::vector<Pose> starts(int n) {
  std::vector<Pose> out;
  for (int i = 0; i < n; ++i) {
    const bool home = i < (n + 1) / 2;
    const int k = home ? i : i - (n + 1) / 2;
    out.push_back(
        {home ? -0.4 - 0.2 * k : 0.4 + 0.2 * k, 0.3 * (k % 3) - 0.3, home ? 0.0 : 3.14159});
  }
  return out;
}

pitch::sim::WorldDef world(int n) {
  pitch::sim::WorldDef def;
  const auto poses = starts(n);
  for (int i = 0; i < n; ++i) {
    pitch::sim::RobotDef robot;
    robot.start = poses[i];
    def.teams[i < (n + 1) / 2 ? 0 : 1].robots.push_back(robot);
  }
  return def;
}

void BM_PitchStep(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  pitch::sim::Match match(world(n));
  const auto commands = script(n);
  std::int64_t steps = 0;
  for (auto _ : state) {
    const int t = static_cast<int>(steps % kScriptTicks);
    if (t == 0 && steps > 0) match.reset();
    benchmark::DoNotOptimize(match.step({commands.data() + t * n, static_cast<std::size_t>(n)}));
    ++steps;
  }
  if (match.state().fault != pitch::sim::Fault::kNone) state.SkipWithError("match faulted");
  state.SetItemsProcessed(steps);
}

// ---- Plain Box2D: the same world built and driven by hand (no pitch code) ----

constexpr float kScale = 10.0f;  // units per metre, as in pitch
constexpr float kDt = 1.0f / 60.0f;

// The same contact materials as pitch: ball-wall bounces at the wall restitution, robots do
// not bounce. Plain Box2D API, chosen per pair when a contact begins.
class RawMaterials : public b2ContactListener {
 public:
  void BeginContact(b2Contact* contact) override {
    const auto a = contact->GetFixtureA()->GetFilterData().categoryBits;
    const auto b = contact->GetFixtureB()->GetFilterData().categoryBits;
    const auto pair = a | b;
    if (pair == 3) {  // ball + wall
      contact->SetRestitution(0.5f);
      contact->SetFriction(0.2f);
    } else if (pair == 6) {  // ball + robot
      contact->SetRestitution(0.5f);
    } else {
      contact->SetRestitution(0.0f);
      if (pair & 1) contact->SetFriction(0.2f);
    }
  }
};

struct RawWorld {
  b2World world{b2Vec2(0.0f, 0.0f)};
  RawMaterials materials;
  b2Body* ball = nullptr;
  std::vector<b2Body*> robots;
  std::vector<float> left, right;  // slewed wheel speeds, m/s
};

void build_raw(RawWorld& w, int n) {
  w.world.SetAllowSleeping(false);
  w.world.SetContactListener(&w.materials);
  const float hx = 2.0f * kScale, hy = 1.4f * kScale, gy = 0.2f * kScale, bx = 2.15f * kScale;
  const b2Vec2 v[12] = {{-hx, hy}, {hx, hy},   {hx, gy},   {bx, gy},   {bx, -gy}, {hx, -gy},
                        {hx, -hy}, {-hx, -hy}, {-hx, -gy}, {-bx, -gy}, {-bx, gy}, {-hx, gy}};
  b2BodyDef wall_def;
  b2Body* walls = w.world.CreateBody(&wall_def);
  b2ChainShape chain;
  chain.CreateLoop(v, 12);
  b2FixtureDef wf;
  wf.shape = &chain;
  wf.friction = 0.2f;
  wf.restitution = 0.5f;
  wf.restitutionThreshold = 0.2f;
  wf.filter.categoryBits = 1;
  walls->CreateFixture(&wf);

  b2BodyDef bd;
  bd.type = b2_dynamicBody;
  bd.bullet = true;
  bd.fixedRotation = true;
  bd.linearDamping = 0.05f;
  w.ball = w.world.CreateBody(&bd);
  b2CircleShape circle;
  circle.m_radius = 0.0213f * kScale;
  b2FixtureDef bf;
  bf.shape = &circle;
  bf.density = 0.046f / (3.14159265f * circle.m_radius * circle.m_radius);
  bf.friction = 0.3f;
  bf.restitution = 0.5f;
  bf.restitutionThreshold = 0.2f;
  bf.filter.categoryBits = 2;
  w.ball->CreateFixture(&bf);

  for (const Pose& p : starts(n)) {
    b2BodyDef rd;
    rd.type = b2_dynamicBody;
    rd.position.Set(static_cast<float>(p.x) * kScale, static_cast<float>(p.y) * kScale);
    rd.angle = static_cast<float>(p.heading);
    b2Body* body = w.world.CreateBody(&rd);
    b2PolygonShape box;
    const float half = 0.0375f * kScale;
    box.SetAsBox(half, half);
    b2FixtureDef rf;
    rf.shape = &box;
    rf.density = 0.5f / (4.0f * half * half);
    rf.friction = 0.3f;
    rf.restitutionThreshold = 0.2f;
    rf.filter.categoryBits = 4;
    body->CreateFixture(&rf);
    w.robots.push_back(body);
  }
  w.left.assign(n, 0.0f);
  w.right.assign(n, 0.0f);
}

void drive_raw(RawWorld& w, const WheelCommand* commands) {
  const float half_base = 0.0325f * kScale, accel_step = 6.0f * kDt;
  for (std::size_t i = 0; i < w.robots.size(); ++i) {
    b2Body* body = w.robots[i];
    w.left[i] +=
        std::clamp(static_cast<float>(commands[i].left) - w.left[i], -accel_step, accel_step);
    w.right[i] +=
        std::clamp(static_cast<float>(commands[i].right) - w.right[i], -accel_step, accel_step);
    const b2Vec2 fwd = body->GetWorldVector(b2Vec2(1.0f, 0.0f));
    const b2Vec2 lat(-fwd.y, fwd.x);
    const b2Vec2 vel = body->GetLinearVelocity();
    const float m = body->GetMass(), inertia = body->GetInertia();
    const float limit = 0.8f * m * 9.81f * kScale / 2;
    const float push = m * ((w.left[i] + w.right[i]) / 2 * kScale - b2Dot(vel, fwd)) / kDt;
    const float torque =
        inertia * ((w.right[i] - w.left[i]) / 0.065f - body->GetAngularVelocity()) / kDt;
    const float fl = std::clamp(push / 2 - torque / (2 * half_base), -limit, limit);
    const float fr = std::clamp(push / 2 + torque / (2 * half_base), -limit, limit);
    body->ApplyForceToCenter((fl + fr) * fwd, true);
    body->ApplyTorque((fr - fl) * half_base, true);
    const float slide = std::clamp(-m * b2Dot(vel, lat), -2 * limit * kDt, 2 * limit * kDt);
    body->ApplyLinearImpulseToCenter(slide * lat, true);
  }
  const b2Vec2 bv = w.ball->GetLinearVelocity();
  const float speed = bv.Length();
  if (speed > 0.0f) {
    const float slowed = speed - 0.3f * kScale * kDt;
    w.ball->SetLinearVelocity(slowed > 0.0f ? (slowed / speed) * bv : b2Vec2(0.0f, 0.0f));
  }
}

void BM_RawBox2D(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  auto w = std::make_unique<RawWorld>();
  build_raw(*w, n);
  const auto commands = script(n);
  std::int64_t steps = 0;
  for (auto _ : state) {
    const int t = static_cast<int>(steps % kScriptTicks);
    if (t == 0 && steps > 0) {
      w.reset();
      w = std::make_unique<RawWorld>();
      build_raw(*w, n);
    }
    drive_raw(*w, commands.data() + t * n);
    w->world.Step(kDt, 8, 3);
    ++steps;
  }
  benchmark::DoNotOptimize(w->ball->GetPosition());
  state.SetItemsProcessed(steps);
}

// Cost of reset(): a freshly built world, the start of every episode.
void BM_PitchReset(benchmark::State& state) {
  pitch::sim::Match match(world(static_cast<int>(state.range(0))));
  for (auto _ : state) {
    match.reset();
    benchmark::DoNotOptimize(match.state());
  }
  state.SetItemsProcessed(state.iterations());
}

}  // namespace

BENCHMARK(BM_RawBox2D)->Arg(2)->Arg(4)->Arg(10);
BENCHMARK(BM_PitchStep)->Arg(2)->Arg(4)->Arg(10);
BENCHMARK(BM_PitchReset)->Arg(2)->Arg(10);
