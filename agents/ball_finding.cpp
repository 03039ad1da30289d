#include "agents/ball_finding.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "sim/field.h"

namespace pitch::agents {
namespace {

// Free space (m) kept between a randomly placed ball and the walls or the robot.
constexpr double kPlacementClearance = 0.01;
// Random placements give up after this many rejected draws (never reached on a sane field).
constexpr int kMaxPlacementDraws = 10000;

void require(bool ok, const std::string& what) {
  if (!ok) throw std::invalid_argument("pitch::agents::BallFindingEnv: " + what);
}

const BallFindingDef& validated(const BallFindingDef& def, const sim::WorldDef& world) {
  require(def.max_decisions >= 1,
          "max_decisions must be at least 1 (got " + std::to_string(def.max_decisions) + ")");
  require(def.epoch.tolerance > 0.0 && def.epoch.tolerance <= 0.5,
          "epoch.tolerance must be in (0, 0.5] (got " + std::to_string(def.epoch.tolerance) + ")");
  require(def.epoch.timeout > 0.0, "epoch.timeout must be positive");
  require(def.epoch.stay > 0.0, "epoch.stay must be positive");
  require(std::isfinite(def.step_reward) && std::isfinite(def.found_reward),
          "rewards must be finite");
  if (!def.agent_random)
    require(sim::inside_field(world.field, def.agent_start.position()) &&
                std::isfinite(def.agent_start.heading),
            "agent.start is outside the field");
  if (!def.ball_random)
    require(sim::inside_field(world.field, def.ball_position),
            "ball.position is outside the field");
  return def;
}

sim::WorldDef prepared(sim::WorldDef world, const BallFindingDef& def) {
  if (world.teams[0].robots.empty()) world.teams[0].robots.emplace_back();
  // A ball pushed into a goal pocket stays there: the goal is one of the areas.
  world.referee.reset_on_goal = false;
  if (!def.agent_random) world.teams[0].robots[0].start = def.agent_start;
  if (!def.ball_random) world.ball.position = def.ball_position;
  return world;
}

}  // namespace

BallFindingEnv::BallFindingEnv(const sim::WorldDef& world, const BallFindingDef& def,
                               int record_every)
    : def_(validated(def, world)),
      match_(prepared(world, def)),
      grid_(make_area_grid(world.field, def.grid)),
      num_states_(agents::num_states(grid_)),
      record_every_(record_every),
      drive_(grid_drive_params()) {
  require(record_every >= 0, "record_every must not be negative");
  if (!def_.agent_random && !def_.ball_random)
    require(area_of(grid_, def_.agent_start.position()) != area_of(grid_, def_.ball_position),
            "agent.start and ball.position are in the same area");
  agent_area_ = area_of(grid_, match_.state().robots[0].pose.position());
  ball_area_ = area_of(grid_, match_.state().ball.position);
}

std::uint32_t BallFindingEnv::state() const {
  return state_index(grid_, agent_area_, ball_area_);
}

void BallFindingEnv::place(learning::Rng& rng) {
  const sim::WorldDef& world = match_.def();
  const double robot_reach = match_.robot_def(0).size * std::sqrt(0.5);
  const double radius = world.ball.radius;
  const auto apart = [&](sim::Vec2 robot, sim::Vec2 ball) {
    return area_of(grid_, robot) != area_of(grid_, ball) &&
           (ball - robot).norm() > robot_reach + radius + kPlacementClearance;
  };

  sim::Pose agent = def_.agent_start;
  sim::Vec2 ball = def_.ball_position;
  if (def_.agent_random) {
    for (int k = 0;; ++k) {
      const int cell = static_cast<int>(rng.below(static_cast<std::uint32_t>(grid_.num_cells())));
      const sim::Vec2 c = area_centre(grid_, cell);
      agent = {c.x, c.y, def_.agent_start.heading};
      if (def_.ball_random || apart(c, ball)) break;
      require(k < kMaxPlacementDraws, "no free cell for a random agent start");
    }
  }
  if (def_.ball_random) {
    const double margin = radius + kPlacementClearance;
    const double hx = world.field.length / 2 - margin, hy = world.field.width / 2 - margin;
    for (int k = 0;; ++k) {
      ball = {rng.uniform(-hx, hx), rng.uniform(-hy, hy)};
      if (apart(agent.position(), ball)) break;
      require(k < kMaxPlacementDraws, "no free place for a random ball");
    }
  }
  match_.set_robot_pose(0, agent);
  match_.set_ball(ball);
}

void BallFindingEnv::record(const sim::MatchState& state) {
  agent_path_.push_back(state.robots[0].pose);
  ball_path_.push_back(state.ball.position);
  path_ticks_.push_back(state.tick);
}

std::uint32_t BallFindingEnv::reset(learning::Rng& rng) {
  match_.reset();
  place(rng);
  episode_ = {};
  agent_path_.clear();
  ball_path_.clear();
  path_ticks_.clear();
  area_path_.clear();
  ball_area_path_.clear();
  action_path_.clear();

  const sim::MatchState& s = match_.state();
  record(s);
  agent_area_ = area_of(grid_, s.robots[0].pose.position());
  ball_area_ = area_of(grid_, s.ball.position);
  area_path_.push_back(agent_area_);
  ball_area_path_.push_back(ball_area_);
  episode_.start_agent_area = agent_area_;
  episode_.start_ball_area = ball_area_;
  episode_.optimal_steps = manhattan_distance(grid_, agent_area_, ball_area_);
  return state();
}

void BallFindingEnv::check_running(const char* what) const {
  if (episode_.done)
    throw std::logic_error(std::string("pitch::agents::BallFindingEnv::") + what +
                           ": the episode has ended; reset()");
}

bool BallFindingEnv::after_physics_step(const sim::MatchState& s, int steps_in_epoch) {
  if (record_every_ > 0 && steps_in_epoch % record_every_ == 0) record(s);
  return area_of(grid_, s.robots[0].pose.position()) == area_of(grid_, s.ball.position);
}

learning::Step BallFindingEnv::step(std::uint32_t action, learning::Rng& rng) {
  (void)rng;
  check_running("step");
  if (action >= static_cast<std::uint32_t>(kNumGridActions))
    throw std::invalid_argument("pitch::agents::BallFindingEnv::step: action " +
                                std::to_string(action) + " out of range");

  int steps_in_epoch = 0;
  const StepHook found = [this, &steps_in_epoch](const sim::MatchState& s) {
    return after_physics_step(s, ++steps_in_epoch);
  };
  const auto act = static_cast<GridAction>(action);
  const EpochOutcome out = run_macro_action(match_, 0, grid_, def_.epoch, act, drive_, found);
  action_path_.push_back(act);
  return finish_decision(out);
}

learning::Step BallFindingEnv::step_wheels(sim::WheelCommand wheels, int physics_steps) {
  check_running("step_wheels");
  require(physics_steps >= 1, "step_wheels: physics_steps must be at least 1");
  EpochOutcome out;
  out.start_area = out.target_area = agent_area_;
  wheels.kick = false;
  commands_.assign(static_cast<std::size_t>(match_.robot_count()), sim::WheelCommand{});
  commands_[0] = wheels;
  out.fault = match_.state().fault;
  while (out.fault == sim::Fault::kNone && out.physics_steps < physics_steps) {
    const sim::MatchState& s = match_.step(commands_);
    ++out.physics_steps;
    out.fault = s.fault;
    if (out.fault == sim::Fault::kNone && after_physics_step(s, out.physics_steps)) {
      out.stopped = true;
      break;
    }
  }
  return finish_decision(out);
}

int BallFindingEnv::default_physics_steps() const {
  return stay_steps(def_.epoch, match_.def().physics.dt);
}

learning::Step BallFindingEnv::finish_decision(const EpochOutcome& out) {
  const sim::MatchState& s = match_.state();
  if (path_ticks_.back() != s.tick) record(s);
  const int ball_before = ball_area_;
  agent_area_ = area_of(grid_, s.robots[0].pose.position());
  ball_area_ = area_of(grid_, s.ball.position);
  area_path_.push_back(agent_area_);
  ball_area_path_.push_back(ball_area_);

  ++episode_.decisions;
  ++total_decisions_;
  episode_.physics_steps += static_cast<std::uint64_t>(out.physics_steps);
  total_physics_steps_ += static_cast<std::uint64_t>(out.physics_steps);
  if (out.moving) {
    ++episode_.moves;
    if (out.reached) ++episode_.moves_reached;
  }
  if (ball_area_ != ball_before) ++episode_.ball_area_changes;

  learning::Step st;
  st.next_state = state();
  if (out.fault != sim::Fault::kNone) {
    episode_.fault = out.fault;
    episode_.faults = 1;
    ++total_faults_;
    st.truncated = true;
  } else if (agent_area_ == ball_area_) {
    st.terminal = true;
    st.success = true;
  } else if (episode_.decisions >= static_cast<std::uint64_t>(def_.max_decisions)) {
    st.truncated = true;
  }
  st.reward = st.success ? def_.found_reward : def_.step_reward;
  if (def_.progress_reward != 0.0) {
    // Potential-based shaping, F = gamma Phi(s') - Phi(s) with Phi = -c * distance to the ball
    // (Phi = 0 in the terminal state, where the distance is 0 too).
    const int before = manhattan_distance(grid_, area_path_[area_path_.size() - 2], ball_before);
    const int after = st.terminal ? 0 : manhattan_distance(grid_, agent_area_, ball_area_);
    if (before >= 0 && after >= 0)
      st.reward += def_.progress_reward * (before - def_.shaping_gamma * after);
  }
  episode_.done = st.terminal || st.truncated;
  episode_.success = st.success;
  episode_.truncated = st.truncated;
  return st;
}

std::vector<std::string> BallFindingEnv::metric_names() const {
  return {"optimal_steps",       "physics_steps",     "physics_time",
          "epoch_success_share", "ball_area_changes", "faults"};
}

void BallFindingEnv::episode_metrics(learning::Metrics& out) const {
  const double share = episode_.moves == 0 ? 1.0
                                           : static_cast<double>(episode_.moves_reached) /
                                                 static_cast<double>(episode_.moves);
  out.emplace_back("optimal_steps", episode_.optimal_steps);
  out.emplace_back("physics_steps", static_cast<double>(episode_.physics_steps));
  out.emplace_back("physics_time",
                   static_cast<double>(episode_.physics_steps) * match_.def().physics.dt);
  out.emplace_back("epoch_success_share", share);
  out.emplace_back("ball_area_changes", static_cast<double>(episode_.ball_area_changes));
  out.emplace_back("faults", episode_.faults);
}

}  // namespace pitch::agents
