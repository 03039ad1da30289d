#include "agents/shoot.h"

#include <array>
#include <cmath>
#include <functional>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>

#include "agents/macro_action.h"
#include "sim/field.h"

namespace pitch::agents {
namespace {

// Longest wait at reset for the referee to hand the attacker the ball, s.
constexpr double kSettleTime = 0.5;
// Gap between the attacker's front and the ball at placement, m.
constexpr double kPlaceGap = 0.004;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("pitch::agents::ShootEnv: " + what);
}

const ShootDef& validated(const ShootDef& d, const sim::WorldDef& w) {
  require(d.max_decisions >= 1, "max_decisions must be at least 1");
  require(d.eval_episodes >= 1, "eval_episodes must be at least 1");
  require(d.placement.x_min <= d.placement.x_max && d.placement.y_min <= d.placement.y_max,
          "placement ranges must have min <= max");
  require(sim::inside_field(w.field, {d.placement.x_min, d.placement.y_min}) &&
              sim::inside_field(w.field, {d.placement.x_max, d.placement.y_max}),
          "placement is outside the field");
  validate(d.buckets);
  validate(d.keeper);
  validate(d.actions);
  return d;
}

sim::WorldDef prepared(sim::WorldDef w) {
  if (w.teams[0].robots.empty()) w.teams[0].robots.emplace_back();
  if (w.teams[1].robots.empty()) w.teams[1].robots.push_back(w.teams[0].robots[0]);
  w.teams[1].robots.resize(1);
  w.teams[0].robots.resize(1);
  w.referee.reset_on_goal = false;
  return w;
}

}  // namespace

ShootEnv::ShootEnv(const sim::WorldDef& world, const ShootDef& def, int record_every)
    : def_(validated(def, world)),
      match_(prepared(world)),
      grid_(make_area_grid(world.field, def.grid)),
      keeper_(match_.def(), 1, 1, def.keeper),
      base_(agents::num_states(grid_)),
      num_states_(base_ + num_possession_states(def.buckets)),
      record_every_(record_every) {
  require(record_every >= 0, "record_every must not be negative");
}

bool ShootEnv::has_ball() const {
  return match_.state().possession.robot == 0;
}

PossessionView ShootEnv::view() const {
  const sim::MatchState& s = match_.state();
  const sim::FieldDef& f = match_.def().field;
  return possession_view(def_.buckets, s.ball.position, s.robots[keeper_robot_].pose.position(),
                         {f.length / 2, 0.0}, f.goal.width);
}

std::uint32_t ShootEnv::state() const {
  if (has_ball()) return base_ + view().index;
  const sim::MatchState& s = match_.state();
  return state_index(grid_, area_of(grid_, s.robots[0].pose.position()),
                     area_of(grid_, s.ball.position));
}

sim::Vec2 ShootEnv::shot_target(int side) const {
  const sim::FieldDef& f = match_.def().field;
  return {f.length / 2 + 0.05, side * (f.goal.width / 2 - def_.shot_aim)};
}

std::uint32_t ShootEnv::scripted_action() const {
  if (has_ball()) return static_cast<std::uint32_t>(ShootAction::kShootOpen);
  const sim::MatchState& s = match_.state();
  const int a = area_of(grid_, s.robots[0].pose.position());
  const int b = area_of(grid_, s.ball.position);
  const int ac = area_col(grid_, a), bc = area_col(grid_, b);
  const int ar = area_row(grid_, a), br = area_row(grid_, b);
  if (bc > ac) return static_cast<std::uint32_t>(GridAction::kRight);
  if (bc < ac) return static_cast<std::uint32_t>(GridAction::kLeft);
  if (br > ar) return static_cast<std::uint32_t>(GridAction::kUp);
  if (br < ar) return static_cast<std::uint32_t>(GridAction::kDown);
  // Same area but no possession: step toward the ball's side of the cell.
  return static_cast<std::uint32_t>(s.ball.position.x >= s.robots[0].pose.x ? GridAction::kRight
                                                                            : GridAction::kLeft);
}

void ShootEnv::record(const sim::MatchState& s) {
  agent_path_.push_back(s.robots[0].pose);
  keeper_path_.push_back(s.robots[keeper_robot_].pose);
  ball_path_.push_back(s.ball.position);
  path_ticks_.push_back(s.tick);
}

std::uint32_t ShootEnv::reset(learning::Rng& rng) {
  match_.reset();
  keeper_.reset();
  episode_ = {};
  agent_path_.clear();
  keeper_path_.clear();
  ball_path_.clear();
  path_ticks_.clear();

  const ShootPlacement& p = def_.placement;
  const sim::Vec2 ball{rng.uniform(p.x_min, p.x_max + 1e-12),
                       rng.uniform(p.y_min, p.y_max + 1e-12)};
  const sim::FieldDef& f = match_.def().field;
  const sim::Vec2 goal{f.length / 2, 0.0};
  const double heading = std::atan2(goal.y - ball.y, goal.x - ball.x);
  const double back = match_.robot_def(0).size / 2 + match_.def().ball.radius + kPlaceGap;
  match_.set_ball(ball);
  match_.set_robot_pose(
      0, {ball.x - back * std::cos(heading), ball.y - back * std::sin(heading), heading});
  match_.set_robot_pose(keeper_robot_, keeper_.start_pose(ball.y));

  // Let the referee see the attacker in control (the keeper already reacts).
  const int settle = static_cast<int>(std::ceil(kSettleTime / match_.def().physics.dt));
  std::array<sim::WheelCommand, 2> cmd{};
  for (int i = 0; i < settle && !has_ball(); ++i) {
    cmd[0] = {};
    cmd[1] = keeper_.command(match_.state());
    match_.step(cmd);
  }
  record(match_.state());
  return state();
}

learning::Step ShootEnv::step(std::uint32_t action, learning::Rng& rng) {
  (void)rng;
  check_running("step");
  if (action >= 5)
    throw std::invalid_argument("pitch::agents::ShootEnv::step: action out of range");

  const bool had_ball = has_ball();
  const sim::MatchState& s0 = match_.state();
  std::optional<BallAction> ball_action;
  std::optional<GridMove> move;
  if (had_ball) {
    const PossessionView v = view();
    const auto a = static_cast<ShootAction>(action);
    const sim::Vec2 b = s0.ball.position;
    const sim::FieldDef& f = match_.def().field;
    switch (a) {
      case ShootAction::kShootOpen:
      case ShootAction::kShootOther: {
        const int side = a == ShootAction::kShootOpen ? v.open_side : -v.open_side;
        ball_action.emplace(match_.def(), 0, BallActionKind::kShot, shot_target(side), def_.actions,
                            s0);
        ++episode_.shots;
        break;
      }
      case ShootAction::kDribbleGoal:
        ball_action.emplace(match_.def(), 0, BallActionKind::kDribble, sim::Vec2{f.length / 2, 0.0},
                            def_.actions, s0);
        ++episode_.dribbles;
        break;
      case ShootAction::kDribbleUp:
        ball_action.emplace(match_.def(), 0, BallActionKind::kDribble, b + sim::Vec2{0.0, 1.0},
                            def_.actions, s0);
        ++episode_.dribbles;
        break;
      case ShootAction::kDribbleDown:
        ball_action.emplace(match_.def(), 0, BallActionKind::kDribble, b + sim::Vec2{0.0, -1.0},
                            def_.actions, s0);
        ++episode_.dribbles;
        break;
    }
  } else {
    move.emplace(match_.def(), grid_, def_.epoch, 0, static_cast<GridAction>(action), s0);
    ++episode_.moves;
  }

  return run_decision(
      [&](const sim::MatchState& s) {
        return ball_action ? ball_action->command(s) : move->command(s);
      },
      [&](const sim::MatchState& n, int) {
        return ball_action ? ball_action->done() : (move->done() || n.possession.robot == 0);
      });
}

learning::Step ShootEnv::step_wheels(sim::WheelCommand wheels, int physics_steps) {
  check_running("step_wheels");
  require(physics_steps >= 1, "step_wheels: physics_steps must be at least 1");
  wheels.kick = false;
  return run_decision(
      [wheels](const sim::MatchState&) { return wheels; },
      [physics_steps](const sim::MatchState&, int steps) { return steps >= physics_steps; });
}

int ShootEnv::default_physics_steps() const {
  return stay_steps(def_.epoch, match_.def().physics.dt);
}

void ShootEnv::check_running(const char* what) const {
  if (episode_.done)
    throw std::logic_error(std::string("pitch::agents::ShootEnv::") + what +
                           ": episode ended; reset()");
}

learning::Step ShootEnv::run_decision(const AttackerCommand& attacker, const EpochDone& done) {
  const bool had_ball = has_ball();
  const std::array<int, 2> score0 = match_.state().score;
  std::array<sim::WheelCommand, 2> cmd{};
  bool saved = false;
  int steps = 0;
  for (;;) {
    const sim::MatchState& s = match_.state();
    cmd[0] = attacker(s);
    cmd[1] = keeper_.command(s);
    const sim::MatchState& n = match_.step(cmd);
    ++steps;
    if (record_every_ > 0 && steps % record_every_ == 0) record(n);
    if (n.fault != sim::Fault::kNone) break;
    if (n.score != score0) break;
    if (n.possession.robot == keeper_robot_) {
      saved = true;
      break;
    }
    if (done(n, steps)) break;
  }
  const sim::MatchState& s = match_.state();
  if (path_ticks_.back() != s.tick) record(s);
  ++episode_.decisions;
  episode_.physics_steps += static_cast<std::uint64_t>(steps);
  total_physics_steps_ += static_cast<std::uint64_t>(steps);
  episode_.time = static_cast<double>(s.tick) * match_.def().physics.dt;

  learning::Step st;
  double reward = def_.rewards.step;
  episode_.reward_step += def_.rewards.step;
  if (s.fault != sim::Fault::kNone) {
    episode_.fault = 1;
    st.truncated = true;
  } else if (s.score[0] > score0[0]) {
    episode_.goal = 1;
    reward += def_.rewards.goal;
    episode_.reward_goal += def_.rewards.goal;
    st.terminal = st.success = true;
  } else if (s.score[1] > score0[1]) {
    episode_.own_goal = 1;
    ++episode_.lost;
    reward += def_.rewards.lost;
    episode_.reward_lost += def_.rewards.lost;
    st.terminal = true;
  } else if (saved) {
    episode_.save = 1;
    reward += def_.rewards.save;
    episode_.reward_save += def_.rewards.save;
    st.terminal = true;
  } else if (had_ball && !has_ball()) {
    ++episode_.lost;
    reward += def_.rewards.lost;
    episode_.reward_lost += def_.rewards.lost;
  }
  if (!st.terminal && !st.truncated &&
      episode_.decisions >= static_cast<std::uint64_t>(def_.max_decisions)) {
    episode_.timeout = 1;
    reward += def_.rewards.timeout;
    episode_.reward_timeout += def_.rewards.timeout;
    st.truncated = true;
  }
  st.reward = reward;
  st.next_state = state();
  episode_.done = st.terminal || st.truncated;
  return st;
}

std::vector<std::string> ShootEnv::metric_names() const {
  return {"goal",        "save",         "lost",           "own_goal",
          "timeout",     "faults",       "shots",          "dribbles",
          "moves",       "time_to_goal", "physics_steps",  "reward_goal",
          "reward_save", "reward_lost",  "reward_timeout", "reward_step"};
}

void ShootEnv::episode_metrics(learning::Metrics& out) const {
  const ShootEpisode& e = episode_;
  const std::vector<std::string> names = metric_names();
  const double values[] = {static_cast<double>(e.goal),
                           static_cast<double>(e.save),
                           static_cast<double>(e.lost),
                           static_cast<double>(e.own_goal),
                           static_cast<double>(e.timeout),
                           static_cast<double>(e.fault),
                           static_cast<double>(e.shots),
                           static_cast<double>(e.dribbles),
                           static_cast<double>(e.moves),
                           e.goal ? e.time : -1.0,
                           static_cast<double>(e.physics_steps),
                           e.reward_goal,
                           e.reward_save,
                           e.reward_lost,
                           e.reward_timeout,
                           e.reward_step};
  for (std::size_t i = 0; i < names.size(); ++i) out.emplace_back(names[i], values[i]);
}

}  // namespace pitch::agents
