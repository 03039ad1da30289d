// pitch Python module: the environment core (env_core.h).
#include "tools/python/env_core.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "tools/python/egocentric.h"

namespace pitch::python {

const char* observation_name(Observation o) {
  switch (o) {
    case Observation::kIndex:
      return "index";
    case Observation::kCoordinates:
      return "coordinates";
    case Observation::kWorld:
      return "world";
    case Observation::kEgocentric:
      return "egocentric";
  }
  return "index";
}

EnvOptions env_options(const std::string& mode, const std::optional<std::string>& observation,
                       std::optional<int> steps_per_action) {
  EnvOptions o;
  if (mode == "continuous")
    o.mode = Mode::kContinuous;
  else if (mode != "discrete")
    throw std::invalid_argument("mode '" + mode + "': expected 'discrete' or 'continuous'");
  const bool discrete = o.mode == Mode::kDiscrete;
  const std::string obs = observation.value_or(discrete ? "index" : "egocentric");
  if (discrete && obs == "index")
    o.observation = Observation::kIndex;
  else if (discrete && obs == "coordinates")
    o.observation = Observation::kCoordinates;
  else if (!discrete && obs == "world")
    o.observation = Observation::kWorld;
  else if (!discrete && obs == "egocentric")
    o.observation = Observation::kEgocentric;
  else
    throw std::invalid_argument(
        "observation '" + obs + "': mode='" + mode + "' takes " +
        (discrete ? "'index' or 'coordinates'" : "'egocentric' or 'world'"));
  if (steps_per_action) {
    if (*steps_per_action < 1)
      throw std::invalid_argument("steps_per_action must be at least 1 (got " +
                                  std::to_string(*steps_per_action) + ")");
    o.physics_steps = *steps_per_action;
  }
  return o;
}

EnvCore::EnvCore(const worlds::World& world, std::uint64_t seed, const EnvOptions& options)
    : world_(world), made_(make_single_agent_env(world_)), default_seed_(seed) {
  mode_ = options.mode;
  observation_ = options.observation;
  if (observation_ == Observation::kCoordinates && made_.coordinate_sizes.empty())
    throw std::invalid_argument(std::string("observation='coordinates': experiment.kind ") +
                                worlds::kind_name(world.kind) +
                                " has no state coordinates (use observation='index')");
  if (options.physics_steps < 0)
    throw std::invalid_argument("steps_per_action must be at least 1 (got " +
                                std::to_string(options.physics_steps) + ")");
  if (mode_ == Mode::kDiscrete) {
    if (options.physics_steps != 0)
      throw std::invalid_argument(
          "steps_per_action applies to mode='continuous' only (a macro-action decides its own "
          "length)");
    return;
  }
  wheels_ = made_.wheels;
  if (!wheels_)
    throw std::invalid_argument(std::string("mode='continuous': experiment.kind ") +
                                worlds::kind_name(world.kind) +
                                " has no continuous mode (ball_finding and shoot have)");
  physics_steps_ =
      options.physics_steps != 0 ? options.physics_steps : wheels_->default_physics_steps();
  wheel_bound_ = wheels_->max_wheel_speed();
}

const agents::WheelControl& EnvCore::wheels() const {
  if (!wheels_)
    throw std::invalid_argument("mode='discrete' has no observation vector or wheel speeds");
  return *wheels_;
}

int EnvCore::observation_size() const {
  if (observation_ == Observation::kEgocentric)
    return egocentric_size(static_cast<int>(wheels().observed_robots().size()));
  return wheels().observation_size();
}

void EnvCore::observation_bounds(float* low, float* high) const {
  const agents::WheelControl& w = wheels();
  const int n = observation_size();
  if (observation_ == Observation::kEgocentric) {
    std::fill(low, low + n, -1.0f);
    std::fill(high, high + n, 1.0f);
    return;
  }
  agents::observation_bounds(w.controlled_match().def(),
                             static_cast<int>(w.observed_robots().size()), low, high);
  // The physics leaves angular velocity unbounded; a robot turns in place at most at
  // 2 max_wheel_speed / wheel_base, and a collision that spins it faster is clamped to that.
  const auto robots = w.observed_robots();
  for (std::size_t k = 0; k < robots.size(); ++k) {
    const sim::RobotDef& def = w.controlled_match().robot_def(robots[k]);
    const auto i = k * agents::kRobotObservationSize + agents::kRobotObservationSize - 1;
    high[i] = static_cast<float>(2 * def.max_wheel_speed / def.wheel_base);
    low[i] = -high[i];
  }
}

void EnvCore::observe(float* out) const {
  const agents::WheelControl& w = wheels();
  if (observation_ == Observation::kEgocentric) {
    observe_egocentric(w.controlled_match(), w.observed_robots(), out);
    return;
  }
  w.observe(out);
  float low[agents::kMaxObservationSize], high[agents::kMaxObservationSize];
  observation_bounds(low, high);
  for (int i = 0, n = observation_size(); i < n; ++i) out[i] = std::clamp(out[i], low[i], high[i]);
}

void EnvCore::coordinates(std::uint32_t state, std::int64_t* out) const {
  std::int64_t rest = state;
  const auto& sizes = made_.coordinate_sizes;
  for (std::size_t k = sizes.size(); k-- > 0;) {
    out[k] = rest % sizes[k];
    rest /= sizes[k];
  }
}

void EnvCore::check_running() const {
  if (needs_reset_)
    throw std::logic_error(episode_steps_ == 0 ? "step() before reset()"
                                               : "step() after the episode ended: call reset()");
}

StepResult EnvCore::finish(const learning::Step& s) {
  ++episode_steps_;
  obs_ = s.next_state;
  needs_reset_ = s.terminal || s.truncated;
  return {s.next_state, s.reward, s.terminal, s.truncated && !s.terminal, s.success};
}

std::uint32_t EnvCore::reset(std::optional<std::uint64_t> seed) {
  if (seed || !seeded_) {
    rng_.seed(seed.value_or(default_seed_));
    seeded_ = true;
  }
  obs_ = made_.env->reset(rng_);
  needs_reset_ = false;
  episode_steps_ = 0;
  return obs_;
}

StepResult EnvCore::step(std::int64_t action) {
  if (mode_ != Mode::kDiscrete)
    throw std::invalid_argument("mode='continuous': the action is two wheel speeds");
  check_running();
  if (action < 0 || action >= static_cast<std::int64_t>(made_.env->num_actions()))
    throw std::invalid_argument("action " + std::to_string(action) + " outside Discrete(" +
                                std::to_string(made_.env->num_actions()) + ")");
  return finish(made_.env->step(static_cast<std::uint32_t>(action), rng_));
}

StepResult EnvCore::step_wheels(double left, double right) {
  if (mode_ != Mode::kContinuous)
    throw std::invalid_argument("mode='discrete': the action is a macro-action index");
  check_running();
  if (!(std::abs(left) <= 1.0) || !(std::abs(right) <= 1.0))
    throw std::invalid_argument("action [" + std::to_string(left) + ", " + std::to_string(right) +
                                "] outside Box(-1.0, 1.0, (2,)): wheel speeds as fractions of "
                                "max_wheel_speed");
  const double v = wheel_bound_;
  return finish(wheels_->step_wheels({left * v, right * v, false}, physics_steps_));
}

learning::Metrics EnvCore::episode_metrics() const {
  learning::Metrics m;
  made_.env->episode_metrics(m);
  return m;
}

}  // namespace pitch::python
