#include "agents/keepaway.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>

#include "agents/drive_controller.h"
#include "sim/field.h"

namespace pitch::agents {
namespace {

// Gap between keeper 0's front and the ball at kick-off, m.
constexpr double kPlaceGap = 0.004;
// Get-open targets are recomputed this often, s.
constexpr double kReplanTime = 0.1;
// Get-open candidates: a kGrid x kGrid grid inset kInset from the region's edges.
constexpr int kGrid = 5;
constexpr double kInset = 0.15;
// Kick-off positions lie on a square this far inside the region's edges, m.
constexpr double kStartInset = 0.2;
// A get-open point this close to the ball or to another keeper's target is not taken, m.
constexpr double kOpenSpacing = 0.35;
// Random start placement: keepers at least this far apart, and this far from the takers'
// kick-off corner, m.
constexpr double kRandomSpacing = 0.35;
constexpr double kRandomFromTakers = 0.6;
// A pass has left once the ball is this far (centre to centre beyond touching) from the passer.
constexpr double kPassClear = 0.05;
// Dribbler passes: a keeper with the ball at hand (in control) but not on its dribbler decides
// after this many steps anyway (a ball it cannot trap, e.g. against its side).
constexpr int kLooseDecideTicks = 30;
// Dribbler passes: the chaser turns to face the ball and creeps onto it from this far beyond
// touching, m (drive_to brings it there), and at this speed, m/s.
constexpr double kTrapRange = 0.02;
constexpr double kCreepSpeed = 0.12;
// Dribbler passes: a receiver this close to its point on the ball's path faces the ball, m.
constexpr double kOnPath = 0.03;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("pitch::agents::KeepawayEnv: " + what);
}

double wrap(double a) {
  return std::remainder(a, 2 * std::numbers::pi);
}

double dist(sim::Vec2 a, sim::Vec2 b) {
  return (a - b).norm();
}

sim::Vec2 unit(sim::Vec2 v) {
  const double n = v.norm();
  return n > 1e-12 ? (1.0 / n) * v : sim::Vec2{1.0, 0.0};
}

/// Angle at `at` between the rays to a and b, in [0, pi].
double angle_at(sim::Vec2 at, sim::Vec2 a, sim::Vec2 b) {
  const sim::Vec2 u = a - at, v = b - at;
  const double cross = u.x * v.y - u.y * v.x;
  return std::abs(std::atan2(cross, u.dot(v)));
}

/// Distance from p to the segment a-b.
double segment_distance(sim::Vec2 p, sim::Vec2 a, sim::Vec2 b) {
  const sim::Vec2 ab = b - a;
  const double len2 = ab.dot(ab);
  const double t = len2 > 0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return dist(p, a + t * ab);
}

std::uint64_t mix(std::uint64_t h, std::uint64_t v) {
  std::uint64_t x = h ^ (v + 0x9E3779B97F4A7C15ULL + (h << 6) + (h >> 2));
  return learning::splitmix64(x);
}

std::uint64_t mix(std::uint64_t h, double v) {
  return mix(h, std::bit_cast<std::uint64_t>(v));
}

sim::WorldDef prepared(sim::WorldDef w, const KeepawayDef& d) {
  require(static_cast<int>(w.teams[0].robots.size()) == d.keepers &&
              static_cast<int>(w.teams[1].robots.size()) == d.takers,
          "the world's teams must have " + std::to_string(d.keepers) +
              " home robots (keepers) and " + std::to_string(d.takers) + " away robots (takers)");
  for (sim::RobotDef& keeper : w.teams[0].robots) {
    keeper.kicker.enabled = true;
    keeper.kicker.impulse = w.ball.mass * d.pass_speed;
  }
  for (sim::RobotDef& taker : w.teams[1].robots) taker.kicker.enabled = false;
  if (d.pass == KeepawayPassStyle::kDribbler) {  // the keepers' dribblers only
    for (sim::RobotDef& keeper : w.teams[0].robots) keeper.dribbler.enabled = true;
    for (sim::RobotDef& taker : w.teams[1].robots) taker.dribbler.enabled = false;
  }
  w.referee.reset_on_goal = false;
  return w;
}

}  // namespace

void validate(const KeepawayDef& d) {
  require(d.keepers >= 2, "keepers must be at least 2");
  require(d.takers == d.keepers - 1, "takers must be keepers - 1");
  require(d.keepers <= sim::kMaxRobotsPerTeam, "at most 5 keepers");
  const auto positive = [](double v) { return v > 0 && std::isfinite(v); };
  require(positive(d.region) && positive(d.pass_speed) && positive(d.strike_speed) &&
              positive(d.hold_time) && positive(d.keeper_speed) && positive(d.taker_speed) &&
              positive(d.control_gap) && positive(d.control_speed) && positive(d.taker_gap) &&
              positive(d.max_time) && positive(d.hand_hold_distance) &&
              positive(d.pass_arrival_speed),
          "sizes, speeds, gaps and times must be positive and finite");
  require(d.start_jitter >= 0 && d.start_jitter < d.region / 4, "start_jitter in [0, region/4)");
  require(d.eval_episodes >= 1, "eval_episodes must be at least 1");
  require(d.actuator_noise >= 0 && d.actuator_noise < 1 && d.kick_noise >= 0 &&
              d.kick_noise < std::numbers::pi,
          "actuator_noise in [0, 1), kick_noise in [0, pi)");
  require(d.tiles.tilings >= 1 && positive(d.tiles.distance) && positive(d.tiles.angle) &&
              d.tiles.table_size >= 1,
          "tiles: tilings, widths and table_size must be positive");
}

int keepaway_state_size(int keepers, int takers) {
  return keepers + takers + (keepers - 1) + takers + 2 * (keepers - 1);
}

void keepaway_state(sim::Vec2 centre, std::span<const sim::Vec2> keepers,
                    std::span<const sim::Vec2> takers, int holder, std::span<double> out,
                    std::vector<int>* teammates) {
  const int n = static_cast<int>(keepers.size()), m = static_cast<int>(takers.size());
  const sim::Vec2 k1 = keepers[static_cast<std::size_t>(holder)];
  std::vector<int> ks, ts;
  ks.push_back(holder);
  for (int i = 0; i < n; ++i)
    if (i != holder) ks.push_back(i);
  // Teammates and takers by distance to K1 (ties: by index, stable).
  std::stable_sort(ks.begin() + 1, ks.end(), [&](int a, int b) {
    return dist(keepers[static_cast<std::size_t>(a)], k1) <
           dist(keepers[static_cast<std::size_t>(b)], k1);
  });
  for (int j = 0; j < m; ++j) ts.push_back(j);
  std::stable_sort(ts.begin(), ts.end(), [&](int a, int b) {
    return dist(takers[static_cast<std::size_t>(a)], k1) <
           dist(takers[static_cast<std::size_t>(b)], k1);
  });
  const auto K = [&](int i) {
    return keepers[static_cast<std::size_t>(ks[static_cast<std::size_t>(i)])];
  };
  const auto T = [&](int j) {
    return takers[static_cast<std::size_t>(ts[static_cast<std::size_t>(j)])];
  };
  std::size_t o = 0;
  for (int i = 0; i < n; ++i) out[o++] = dist(K(i), centre);
  for (int j = 0; j < m; ++j) out[o++] = dist(T(j), centre);
  for (int i = 1; i < n; ++i) out[o++] = dist(k1, K(i));
  for (int j = 0; j < m; ++j) out[o++] = dist(k1, T(j));
  for (int i = 1; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < m; ++j) best = std::min(best, dist(K(i), T(j)));
    out[o++] = best;
  }
  for (int i = 1; i < n; ++i) {
    double best = std::numeric_limits<double>::infinity();
    for (int j = 0; j < m; ++j) best = std::min(best, angle_at(k1, K(i), T(j)));
    out[o++] = best;
  }
  if (teammates) teammates->assign(ks.begin() + 1, ks.end());
}

void keepaway_kickoff(sim::WorldDef& w, const KeepawayDef& d) {
  const sim::RobotDef base = !w.teams[0].robots.empty() ? w.teams[0].robots[0] : sim::RobotDef{};
  w.teams[0].robots.assign(static_cast<std::size_t>(d.keepers), base);
  w.teams[1].robots.assign(static_cast<std::size_t>(d.takers), base);
  const double h = d.region / 2 - kStartInset;
  // N + 1 points along the edge of the square (side 2h) from its bottom-left corner.
  const auto edge_point = [&](double f) {
    const double u = f * 8 * h;  // perimeter position
    const double side = 2 * h;
    sim::Vec2 p;
    if (u < side)
      p = {-h + u, -h};
    else if (u < 2 * side)
      p = {h, -h + (u - side)};
    else if (u < 3 * side)
      p = {h - (u - 2 * side), h};
    else
      p = {-h, h - (u - 3 * side)};
    return d.centre + p;
  };
  const auto facing_centre = [&](sim::Vec2 p) {
    const sim::Vec2 to = d.centre - p;
    return sim::Pose{p.x, p.y, std::atan2(to.y, to.x)};
  };
  const int n = d.keepers;
  for (int k = 0; k < n; ++k)
    w.teams[0].robots[static_cast<std::size_t>(k)].start =
        facing_centre(edge_point(static_cast<double>(k) / (n + 1)));
  const sim::Vec2 corner = edge_point(static_cast<double>(n) / (n + 1));
  const sim::Vec2 in = unit(d.centre - corner);
  const sim::Vec2 across{-in.y, in.x};
  for (int t = 0; t < d.takers; ++t)
    w.teams[1].robots[static_cast<std::size_t>(t)].start =
        facing_centre(corner + ((t - (d.takers - 1) / 2.0) * 0.12) * across);
}

learning::TileCodingSpec keepaway_tile_coding(const KeepawayDef& d) {
  learning::TileCodingSpec s;
  const int n = d.keepers, m = d.takers;
  s.num_variables = keepaway_state_size(n, m);
  s.num_actions = n;
  s.table_size = d.tiles.table_size;
  const int state = s.num_variables;
  const int angles_from = state - (n - 1);
  if (d.per_keeper) ++s.num_variables;  // the keeper index, after the state
  for (int v = 0; v < state; ++v) {
    const double width = v >= angles_from ? d.tiles.angle : d.tiles.distance;
    if (d.per_keeper)  // offsets t / tilings < 1 of a unit width: the index is its own tile
      s.groups.push_back({{v, state}, {width, 1.0}, d.tiles.tilings, {}});
    else
      s.groups.push_back({{v}, {width}, d.tiles.tilings, {}});
  }
  return s;
}

KeepawayEnv::KeepawayEnv(const sim::WorldDef& world, const KeepawayDef& def, int record_every)
    : def_(def),
      match_((validate(def), prepared(world, def))),
      state_size_(keepaway_state_size(def.keepers, def.takers)),
      record_every_(record_every) {
  require(record_every >= 0, "record_every must not be negative");
  const double h = def.region / 2;
  require(sim::inside_field(world.field, {def.centre.x - h, def.centre.y - h}) &&
              sim::inside_field(world.field, {def.centre.x + h, def.centre.y + h}),
          "the region is outside the field");
  state_.assign(static_cast<std::size_t>(state_size_), 0.0);
  commands_.resize(static_cast<std::size_t>(def.keepers + def.takers));
  open_targets_.resize(static_cast<std::size_t>(def.keepers));
  loose_ticks_.assign(static_cast<std::size_t>(def.keepers), 0);
}

double KeepawayEnv::ball_gap(int robot) const {
  const sim::MatchState& s = match_.state();
  const sim::Pose& p = s.robots[static_cast<std::size_t>(robot)].pose;
  const sim::Vec2 d = s.ball.position - p.position();
  const double c = std::cos(p.heading), sn = std::sin(p.heading);
  const double lx = c * d.x + sn * d.y, ly = -sn * d.x + c * d.y;
  const double h = match_.robot_def(robot).size / 2;
  const double qx = std::max(std::abs(lx) - h, 0.0), qy = std::max(std::abs(ly) - h, 0.0);
  return std::hypot(qx, qy) - match_.def().ball.radius;
}

bool KeepawayEnv::in_control(int k) const {
  return ball_gap(k) < def_.control_gap && match_.state().ball.velocity.norm() < def_.control_speed;
}

bool KeepawayEnv::has_ball(int k) const {
  if (def_.pass == KeepawayPassStyle::kWalkRound) return in_control(k);
  // On the dribbler, or at hand for a while without it (a ball it cannot trap).
  return in_control(k) && (match_.state().robots[static_cast<std::size_t>(k)].holding ||
                           loose_ticks_[static_cast<std::size_t>(k)] >= kLooseDecideTicks);
}

void KeepawayEnv::count_loose_ticks() {
  if (def_.pass == KeepawayPassStyle::kWalkRound) return;
  for (int k = 0; k < def_.keepers; ++k) {
    int& n = loose_ticks_[static_cast<std::size_t>(k)];
    n = in_control(k) && !match_.state().robots[static_cast<std::size_t>(k)].holding ? n + 1 : 0;
  }
}

sim::WheelCommand KeepawayEnv::face_ball(int k, bool creep) const {
  // Turn to face the ball (the robot's own limits: no ball held yet) and, if asked, creep onto
  // it once facing it: the dribbler traps what touches the front face.
  const sim::MatchState& s = match_.state();
  const sim::Pose& pose = s.robots[static_cast<std::size_t>(k)].pose;
  const sim::Vec2 to = s.ball.position - pose.position();
  const double error = wrap(std::atan2(to.y, to.x) - pose.heading);
  const double w = std::clamp(8.0 * error, -10.0, 10.0);
  const double v = creep && std::abs(error) < 0.3 ? kCreepSpeed : 0.0;
  const double spin = w * match_.robot_def(k).wheel_base / 2;
  return {v - spin, v + spin, false, true, 1.0};
}

sim::WheelCommand KeepawayEnv::chase_with_dribbler(int k) const {
  // The chaser of a dribbler world meets the ball with its front face: onto the path of a
  // moving ball, then facing it; to a resting ball forwards (never backing onto it), then
  // facing it and creeping onto it.
  const sim::MatchState& s = match_.state();
  const sim::Pose& pose = s.robots[static_cast<std::size_t>(k)].pose;
  const sim::RobotDef& robot = match_.robot_def(k);
  const double touch = robot.size / 2 + match_.def().ball.radius + 0.005;
  const sim::Vec2 ball = s.ball.position, v = s.ball.velocity;
  DriveParams p;
  p.max_speed = def_.keeper_speed;
  p.stop_radius = 0.004;
  sim::WheelCommand c;
  if (dist(pose.position(), ball) < touch + kTrapRange) {
    c = face_ball(k, v.norm() < def_.control_speed);
  } else if (v.norm() > def_.control_speed) {
    const sim::Vec2 dir = unit(v);
    const double ahead = (pose.position() - ball).dot(dir);
    const sim::Vec2 target = ball + std::max(ahead, touch) * dir;
    c = ahead > touch && dist(pose.position(), target) < kOnPath ? face_ball(k, false)
                                                                 : drive_to(pose, target, robot, p);
  } else {
    p.allow_reverse = false;
    c = drive_to(pose, ball + touch * unit(pose.position() - ball), robot, p);
  }
  c.dribble = true;
  return c;
}

void KeepawayEnv::compute_state() {
  const sim::MatchState& s = match_.state();
  std::vector<sim::Vec2> ks, ts;
  for (int i = 0; i < def_.keepers; ++i)
    ks.push_back(s.robots[static_cast<std::size_t>(i)].pose.position());
  for (int j = 0; j < def_.takers; ++j)
    ts.push_back(s.robots[static_cast<std::size_t>(def_.keepers + j)].pose.position());
  keepaway_state(def_.centre, ks, ts, holder_, state_, &teammates_);
}

void KeepawayEnv::record() {
  if (record_every_ == 0) return;
  const sim::MatchState& s = match_.state();
  path_ticks_.push_back(s.tick);
  ball_path_.push_back(s.ball.position);
  for (int i = 0; i < match_.robot_count(); ++i)
    robot_path_.push_back(s.robots[static_cast<std::size_t>(i)].pose);
}

void KeepawayEnv::reset(learning::Rng& rng, std::span<double> state) {
  match_.reset();
  episode_ = {};
  doing_ = Doing::kNothing;
  doer_ = -1;
  pass_.reset();
  dribbler_pass_.reset();
  std::fill(loose_ticks_.begin(), loose_ticks_.end(), 0);
  receiver_ = passer_ = -1;
  replan_ticks_ = 0;
  path_ticks_.clear();
  ball_path_.clear();
  robot_path_.clear();
  passes_.clear();
  // Noise of its own per episode (drawn only when there is noise: noiseless worlds keep the
  // draws, and so the results, of before).
  const bool noisy = def_.actuator_noise > 0 || def_.kick_noise > 0;
  const std::uint64_t noise_seed = noisy ? rng.next() : 0;
  noise_ = learning::Rng(noise_seed);
  const auto jitter = [&] {
    const double j = def_.start_jitter;
    return sim::Vec2{rng.uniform(-j, j), rng.uniform(-j, j)};
  };
  sim::Pose k0;
  for (int r = 0; r < match_.robot_count(); ++r) {
    const sim::Pose start = match_.robot_def(r).start;
    const sim::Vec2 p = start.position() + jitter();
    const sim::Pose pose{p.x, p.y, start.heading};
    if (r == 0) k0 = pose;
    match_.set_robot_pose(r, pose);
  }
  if (def_.start == KeepawayStart::kRandom) {
    place_randomly(rng);
    const sim::Vec2 p = match_.state().robots[0].pose.position();
    const sim::Vec2 to = def_.centre - p;
    k0 = {p.x, p.y, std::atan2(to.y, to.x)};
  }
  const double back = match_.robot_def(0).size / 2 + match_.def().ball.radius + kPlaceGap;
  match_.set_ball({k0.x + back * std::cos(k0.heading), k0.y + back * std::sin(k0.heading)});
  for (auto& c : commands_) c = {};
  match_.step(commands_);
  ++total_physics_steps_;
  // Nothing of the last episode carries over: the first plan skips the keeper that takes the
  // ball, whose open target is then where it stands (not where it went last episode).
  for (int k = 0; k < def_.keepers; ++k)
    open_targets_[static_cast<std::size_t>(k)] =
        match_.state().robots[static_cast<std::size_t>(k)].pose.position();
  hold_ticks_ = 0;
  episode_.physics_steps = 0;
  holder_ = 0;
  record();
  compute_state();
  std::uint64_t h = mix(0, noise_seed);
  for (int r = 0; r < match_.robot_count(); ++r) {
    const sim::Pose& p = match_.state().robots[static_cast<std::size_t>(r)].pose;
    h = mix(mix(mix(h, p.x), p.y), p.heading);
  }
  kickoff_hash_ = mix(mix(h, match_.state().ball.position.x), match_.state().ball.position.y);
  output_state(state);
}

void KeepawayEnv::output_state(std::span<double> out) const {
  std::copy(state_.begin(), state_.end(), out.begin());
  if (def_.per_keeper) out[state_.size()] = holder_;
}

void KeepawayEnv::place_randomly(learning::Rng& rng) {
  // The takers' kick-off corner: the mean of their start poses.
  sim::Vec2 corner{0.0, 0.0};
  for (int t = 0; t < def_.takers; ++t)
    corner = corner + match_.robot_def(def_.keepers + t).start.position();
  corner = (1.0 / def_.takers) * corner;
  const double h = def_.region / 2 - kStartInset;
  std::vector<sim::Vec2> placed;
  for (int k = 0; k < def_.keepers; ++k) {
    sim::Vec2 p;
    const sim::Vec2 start = match_.robot_def(k).start.position();
    const double spread = def_.region / 4;
    for (int attempt = 0;; ++attempt) {
      // Uniform in the disc of radius region / 4 about the kick-off point, inside the region.
      const double r = spread * std::sqrt(rng.uniform()),
                   a = rng.uniform(0.0, 2 * std::numbers::pi);
      p = start + sim::Vec2{r * std::cos(a), r * std::sin(a)} - def_.centre;
      p = def_.centre + sim::Vec2{std::clamp(p.x, -h, h), std::clamp(p.y, -h, h)};
      bool ok = dist(p, corner) >= kRandomFromTakers;
      for (const sim::Vec2& q : placed) ok = ok && dist(p, q) >= kRandomSpacing;
      if (ok || attempt >= 1000) break;  // (a region too small for the spacing: take the last)
    }
    placed.push_back(p);
    const sim::Vec2 to = def_.centre - p;
    match_.set_robot_pose(k, {p.x, p.y, std::atan2(to.y, to.x)});
  }
}

void KeepawayEnv::plan_get_open() {
  const sim::MatchState& s = match_.state();
  const sim::Vec2 ball = s.ball.position;
  const double h = def_.region / 2 - kInset;
  std::vector<sim::Vec2> taken;
  const int chaser = doer_ >= 0 ? doer_ : (receiver_ >= 0 ? receiver_ : -1);
  for (int k = 0; k < def_.keepers; ++k) {
    if (k == chaser) continue;
    double best = -std::numeric_limits<double>::infinity();
    sim::Vec2 pick = s.robots[static_cast<std::size_t>(k)].pose.position();
    for (int i = 0; i < kGrid; ++i)
      for (int j = 0; j < kGrid; ++j) {
        const sim::Vec2 p =
            def_.centre + sim::Vec2{-h + 2 * h * i / (kGrid - 1), -h + 2 * h * j / (kGrid - 1)};
        if (dist(p, ball) < kOpenSpacing) continue;
        bool crowded = false;
        for (const sim::Vec2& q : taken) crowded = crowded || dist(p, q) < kOpenSpacing;
        if (crowded) continue;
        double lane = std::numeric_limits<double>::infinity(), near = lane;
        for (int t = 0; t < def_.takers; ++t) {
          const sim::Vec2 tp = s.robots[static_cast<std::size_t>(def_.keepers + t)].pose.position();
          lane = std::min(lane, segment_distance(tp, ball, p));
          near = std::min(near, dist(tp, p));
        }
        // Safe lane and far from takers, a little preference for staying close.
        const double score = lane + 0.5 * near -
                             0.1 * dist(p, s.robots[static_cast<std::size_t>(k)].pose.position());
        if (score > best) {
          best = score;
          pick = p;
        }
      }
    taken.push_back(pick);
    open_targets_[static_cast<std::size_t>(k)] = pick;
  }
}

sim::WheelCommand KeepawayEnv::keeper_command(int k) {
  const sim::MatchState& s = match_.state();
  const sim::Pose& pose = s.robots[static_cast<std::size_t>(k)].pose;
  const sim::RobotDef& robot = match_.robot_def(k);
  const bool dribbler = def_.pass == KeepawayPassStyle::kDribbler;
  if (k == doer_) {
    if (doing_ == Doing::kPass) return dribbler ? dribbler_pass_->command(s) : pass_->command(s);
    return {0.0, 0.0, false, dribbler, 1.0};  // HoldBall: brake (the dribbler spinning)
  }
  // The receiver of a pass being lined up waits where it was passed to (facing the ball).
  if (k == receiver_ && doing_ == Doing::kPass)
    return dribbler ? face_ball(k, false) : sim::WheelCommand{};
  DriveParams p;
  p.max_speed = def_.keeper_speed;
  const sim::Vec2 ball = s.ball.position;
  const sim::Vec2 v = s.ball.velocity;
  // Who goes to the ball: the receiver of a pass in flight, else the keeper nearest the ball
  // (not one that is busy with the ball already).
  int chaser = receiver_;
  if (chaser < 0 && doer_ < 0) {
    double best = std::numeric_limits<double>::infinity();
    for (int i = 0; i < def_.keepers; ++i) {
      const double d = dist(s.robots[static_cast<std::size_t>(i)].pose.position(), ball);
      if (d < best) {
        best = d;
        chaser = i;
      }
    }
  }
  if (k == chaser && dribbler) return chase_with_dribbler(k);
  if (k == chaser) {
    const double touch = robot.size / 2 + match_.def().ball.radius + 0.005;
    sim::Vec2 target;
    if (v.norm() > def_.control_speed) {
      // Onto the ball's path, ahead of the ball: wait there for it.
      const sim::Vec2 dir = unit(v);
      const double ahead = std::max(0.0, (pose.position() - ball).dot(dir));
      target = ball + ahead * dir;
      if (ahead < touch) target = ball + touch * unit(pose.position() - ball);
    } else {
      target = ball + touch * unit(pose.position() - ball);
    }
    p.stop_radius = 0.004;
    return drive_to(pose, target, robot, p);
  }
  sim::WheelCommand c = drive_to(pose, open_targets_[static_cast<std::size_t>(k)], robot, p);
  c.dribble = dribbler;
  return c;
}

sim::WheelCommand KeepawayEnv::taker_command(int t) {
  const sim::MatchState& s = match_.state();
  const int r = def_.keepers + t;
  const sim::Pose& pose = s.robots[static_cast<std::size_t>(r)].pose;
  DriveParams p;
  p.max_speed = def_.taker_speed;
  p.stop_radius = 0.0;
  const sim::Vec2 ball = s.ball.position;
  if (std::find(chasing_takers_.begin(), chasing_takers_.end(), t) != chasing_takers_.end())
    return drive_to(pose, ball, match_.robot_def(r), p);
  // Mark: stand on the lane from the ball to the most open keeper not yet marked.
  double best = -1.0;
  sim::Vec2 target = ball;
  for (int k = 0; k < def_.keepers; ++k) {
    const sim::Vec2 kp = s.robots[static_cast<std::size_t>(k)].pose.position();
    if (dist(kp, ball) < 0.15) continue;  // the keeper with the ball
    double nearest = std::numeric_limits<double>::infinity();
    for (int o = 0; o < def_.takers; ++o)
      if (o != t)
        nearest = std::min(
            nearest,
            dist(s.robots[static_cast<std::size_t>(def_.keepers + o)].pose.position(), kp));
    if (nearest > best) {
      best = nearest;
      target = kp + 0.4 * (ball - kp);
    }
  }
  return drive_to(pose, target, match_.robot_def(r), p);
}

void KeepawayEnv::step_physics() {
  const sim::MatchState& s = match_.state();
  if (--replan_ticks_ <= 0) {
    plan_get_open();
    replan_ticks_ =
        std::max(1, static_cast<int>(std::lround(kReplanTime / match_.def().physics.dt)));
  }
  // The two takers nearest the ball go to it.
  chasing_takers_.clear();
  std::vector<int> order(static_cast<std::size_t>(def_.takers));
  for (int t = 0; t < def_.takers; ++t) order[static_cast<std::size_t>(t)] = t;
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return dist(s.robots[static_cast<std::size_t>(def_.keepers + a)].pose.position(),
                s.ball.position) <
           dist(s.robots[static_cast<std::size_t>(def_.keepers + b)].pose.position(),
                s.ball.position);
  });
  for (int i = 0; i < std::min(2, def_.takers); ++i)
    chasing_takers_.push_back(order[static_cast<std::size_t>(i)]);
  for (int k = 0; k < def_.keepers; ++k) commands_[static_cast<std::size_t>(k)] = keeper_command(k);
  for (int t = 0; t < def_.takers; ++t)
    commands_[static_cast<std::size_t>(def_.keepers + t)] = taker_command(t);
  if (def_.actuator_noise > 0)  // every player's wheels, as the study's simulator's actuators
    for (sim::WheelCommand& c : commands_) {
      const double a = def_.actuator_noise;
      c.left *= 1.0 + noise_.uniform(-a, a);
      c.right *= 1.0 + noise_.uniform(-a, a);
    }
  match_.step(commands_);
  count_loose_ticks();
  ++episode_.physics_steps;
  ++total_physics_steps_;
  if (record_every_ > 0 && episode_.physics_steps % static_cast<std::uint64_t>(record_every_) == 0)
    record();
}

void KeepawayEnv::start_pass(int to) {
  sim::Vec2 aim = match_.state().robots[static_cast<std::size_t>(to)].pose.position();
  if (def_.kick_noise > 0) {  // the kick's direction: the aim turned about the ball
    const double turn = noise_.uniform(-def_.kick_noise, def_.kick_noise);
    const sim::Vec2 ball = match_.state().ball.position, d = aim - ball;
    const double c = std::cos(turn), sn = std::sin(turn);
    aim = ball + sim::Vec2{c * d.x - sn * d.y, sn * d.x + c * d.y};
  }
  if (def_.pass == KeepawayPassStyle::kDribbler) {
    WithBallDef w;
    w.pass_arrival_speed = def_.pass_arrival_speed;
    w.timeout = 3.0;
    dribbler_pass_ = std::make_unique<WithBallAction>(match_.def(), holder_, WithBallKind::kPass,
                                                      aim, w, match_.state());
  } else {
    BallActionDef a;
    a.approach_speed = def_.keeper_speed;
    a.shot_speed = def_.strike_speed;
    a.timeout = 3.0;
    pass_ = std::make_unique<BallAction>(match_.def(), holder_, BallActionKind::kShot, aim, a,
                                         match_.state());
  }
  receiver_ = to;
  passer_ = holder_;
}

bool KeepawayEnv::pass_over(const sim::MatchState& s, double clear) const {
  // Over once the ball has left the passer after the kick, or the action gave up.
  const double gone =
      dist(s.ball.position, s.robots[static_cast<std::size_t>(passer_)].pose.position());
  if (pass_) return (pass_->struck() && gone > clear) || pass_->done();
  if (dribbler_pass_->kicked())
    return gone > clear || (dribbler_pass_->done() && s.ball.velocity.norm() < def_.control_speed);
  return dribbler_pass_->done();
}

void KeepawayEnv::finish(KeepawayEnd end) {
  episode_.end = end;
  episode_.done = true;
  episode_.duration = match_.state().time;
  record();
}

learning::FeatureStep KeepawayEnv::step(std::uint32_t action, learning::Rng& rng,
                                        std::span<double> next) {
  (void)rng;
  if (episode_.done) throw std::logic_error("KeepawayEnv::step after the episode ended");
  if (action >= num_actions()) throw std::invalid_argument("KeepawayEnv::step: bad action");
  const double t0 = match_.state().time;
  ++episode_.decisions;
  doer_ = holder_;
  receiver_ = passer_ = -1;
  if (action == 0) {
    doing_ = Doing::kHold;
    ++episode_.holds;
    hold_ticks_ =
        std::max(1, static_cast<int>(std::lround(def_.hold_time / match_.def().physics.dt)));
  } else {
    doing_ = Doing::kPass;
    ++episode_.passes;
    const int to = teammate(static_cast<int>(action));
    passes_.push_back({match_.state().tick, holder_, to,
                       match_.state().robots[static_cast<std::size_t>(holder_)].pose.position(),
                       match_.state().robots[static_cast<std::size_t>(to)].pose.position()});
    start_pass(to);
  }
  const sim::RobotDef& rd = match_.robot_def(0);
  const double clear = rd.size / 2 + match_.def().ball.radius + kPassClear;
  const double half = def_.region / 2;
  for (;;) {
    step_physics();
    const sim::MatchState& s = match_.state();
    learning::FeatureStep out;
    out.duration = s.time - t0;
    out.reward = out.duration;
    // The end of the episode.
    KeepawayEnd end = KeepawayEnd::kNone;
    if (s.fault != sim::Fault::kNone) end = KeepawayEnd::kFault;
    for (int t = 0; t < def_.takers && end == KeepawayEnd::kNone; ++t)
      if (ball_gap(def_.keepers + t) < def_.taker_gap) {
        end = KeepawayEnd::kTaker;
        episode_.ending_taker = t;
      }
    const sim::Vec2 b = s.ball.position - def_.centre;
    if (end == KeepawayEnd::kNone && (std::abs(b.x) > half || std::abs(b.y) > half))
      end = KeepawayEnd::kOut;
    if (end == KeepawayEnd::kNone && s.time >= def_.max_time) end = KeepawayEnd::kTimeout;
    if (end != KeepawayEnd::kNone) {
      finish(end);
      out.terminal = end == KeepawayEnd::kTaker || end == KeepawayEnd::kOut;
      out.truncated = !out.terminal;
      out.success = end == KeepawayEnd::kTimeout;
      return out;
    }
    // The action in progress.
    if (doing_ == Doing::kHold && --hold_ticks_ <= 0) {
      doing_ = Doing::kNothing;
      doer_ = -1;
    } else if (doing_ == Doing::kPass) {
      if (pass_over(s, clear)) {
        doing_ = Doing::kNothing;
        doer_ = -1;
        pass_.reset();
        dribbler_pass_.reset();
      }
    }
    // A pass in flight ends when the ball slows down (or someone has it).
    if (receiver_ >= 0 && doing_ == Doing::kNothing && s.ball.velocity.norm() < def_.control_speed)
      receiver_ = -1;
    if (doing_ != Doing::kNothing) continue;
    for (int k = 0; k < def_.keepers; ++k)
      if (has_ball(k)) {
        holder_ = k;
        receiver_ = -1;
        compute_state();
        output_state(next);
        return out;
      }
  }
}

void KeepawayEnv::episode_metrics(learning::Metrics& out) const {
  out.emplace_back("episode_duration", episode_.duration);
  out.emplace_back("passes", episode_.passes);
  out.emplace_back("holds", episode_.holds);
  out.emplace_back("end_taker", episode_.end == KeepawayEnd::kTaker ? 1.0 : 0.0);
  out.emplace_back("end_out", episode_.end == KeepawayEnd::kOut ? 1.0 : 0.0);
  out.emplace_back("end_timeout", episode_.end == KeepawayEnd::kTimeout ? 1.0 : 0.0);
  out.emplace_back("physics_steps", static_cast<double>(episode_.physics_steps));
}

std::vector<std::string> KeepawayEnv::metric_names() const {
  return {"episode_duration", "passes",      "holds",        "end_taker",
          "end_out",          "end_timeout", "physics_steps"};
}

std::uint32_t KeepawayEnv::benchmark_action(KeepawayPolicy policy, learning::Rng& rng) const {
  const int n = def_.keepers, m = def_.takers;
  switch (policy) {
    case KeepawayPolicy::kRandom:
      return rng.below(num_actions());
    case KeepawayPolicy::kHold:
      return 0;
    case KeepawayPolicy::kHandCoded: {
      // dist(K1, Tj) are the m values after the keepers' and takers' centre distances and
      // the n - 1 K1-Ki distances; the lane angles are the last n - 1.
      const std::size_t k1t = static_cast<std::size_t>(n + m + n - 1);
      double nearest = std::numeric_limits<double>::infinity();
      for (int j = 0; j < m; ++j)
        nearest = std::min(nearest, state_[k1t + static_cast<std::size_t>(j)]);
      if (nearest > def_.hand_hold_distance) return 0;
      const std::size_t ang = state_.size() - static_cast<std::size_t>(n - 1);
      const std::size_t kt = ang - static_cast<std::size_t>(n - 1);
      std::uint32_t best = 1;
      double best_score = -1.0;
      for (int k = 1; k < n; ++k) {
        // Most open: the widest lane angle, then the farthest taker.
        const double score = state_[ang + static_cast<std::size_t>(k - 1)] +
                             1e-3 * state_[kt + static_cast<std::size_t>(k - 1)];
        if (score > best_score) {
          best_score = score;
          best = static_cast<std::uint32_t>(k);
        }
      }
      return best;
    }
    case KeepawayPolicy::kLearned:
      break;
  }
  throw std::invalid_argument("benchmark_action: the learned policy is not a benchmark");
}

void play_keepaway_episode(KeepawayEnv& env, KeepawayPolicy policy,
                           const learning::LinearSarsaLambda* learner, std::uint64_t seed,
                           int index) {
  if (policy == KeepawayPolicy::kLearned && learner == nullptr)
    throw std::invalid_argument("play_keepaway_episode: the learned policy needs a learner");
  std::vector<double> state(static_cast<std::size_t>(env.num_variables())), q;
  const std::uint64_t s = learning::derive_seed(seed, static_cast<std::uint64_t>(index));
  learning::Rng kickoff(s), draws(s ^ 1);
  env.reset(kickoff, state);
  for (;;) {
    std::uint32_t a = 0;
    if (policy == KeepawayPolicy::kLearned) {
      learner->values(state.data(), q);
      a = learning::argmax_random_tie(q.data(), env.num_actions(), draws);
    } else {
      a = env.benchmark_action(policy, draws);
    }
    const learning::FeatureStep st = env.step(a, kickoff, state);
    if (st.terminal || st.truncated) break;
  }
}

KeepawayEvaluation evaluate_keepaway(KeepawayEnv& env, KeepawayPolicy policy,
                                     const learning::LinearSarsaLambda* learner, int episodes,
                                     std::uint64_t seed) {
  if (policy == KeepawayPolicy::kLearned && learner == nullptr)
    throw std::invalid_argument("evaluate_keepaway: the learned policy needs a learner");
  KeepawayEvaluation e;
  e.episodes = episodes;
  std::vector<double> durations;
  for (int i = 0; i < episodes; ++i) {
    play_keepaway_episode(env, policy, learner, seed, i);
    e.kickoffs = mix(e.kickoffs, env.kickoff_hash());
    const KeepawayEpisode& ep = env.episode();
    durations.push_back(ep.duration);
    e.mean_passes += ep.passes;
    e.taker_rate += ep.end == KeepawayEnd::kTaker;
    e.out_rate += ep.end == KeepawayEnd::kOut;
  }
  const double n = episodes;
  double sum = 0;
  for (double d : durations) sum += d;
  e.mean_duration = sum / n;
  double ss = 0;
  for (double d : durations) ss += (d - e.mean_duration) * (d - e.mean_duration);
  e.sd_duration = episodes > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  e.mean_passes /= n;
  e.taker_rate /= n;
  e.out_rate /= n;
  return e;
}

}  // namespace pitch::agents
