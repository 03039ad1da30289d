// pitch Python module: the environment core (env_core.h).
#include "tools/python/env_core.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include "tools/runs/errors.h"
#include "tools/runs/experiment.h"

namespace pitch::python {

EnvOptions env_options(const std::string& mode, std::optional<int> steps_per_action) {
  EnvOptions o;
  if (mode == "continuous")
    o.mode = Mode::kContinuous;
  else if (mode != "discrete")
    throw std::invalid_argument("mode '" + mode + "': expected 'discrete' or 'continuous'");
  if (steps_per_action) {
    if (*steps_per_action < 1)
      throw std::invalid_argument("steps_per_action must be at least 1 (got " +
                                  std::to_string(*steps_per_action) + ")");
    o.physics_steps = *steps_per_action;
  }
  return o;
}

EnvCore::EnvCore(const worlds::World& world, std::uint64_t seed, const EnvOptions& options)
    : world_(world), default_seed_(seed) {
  if (world.kind == worlds::ExperimentKind::kConfrontation)
    throw runs::InputError(world.path + ": experiment.kind: " + worlds::kind_name(world.kind) +
                           " has several agents: use pitch.parallel_env");
  if (world.kind == worlds::ExperimentKind::kKeepaway)
    throw runs::InputError(world.path + ": experiment.kind: " + worlds::kind_name(world.kind) +
                           " has a real-valued state (tile coding): the Python environment offers "
                           "tabular worlds only");
  if (world.kind == worlds::ExperimentKind::kNone)
    throw runs::InputError(world.path +
                           ": experiment.kind: the world has no experiment (no environment)");
  env_ = runs::make_experiment(world_)->factory()();
  mode_ = options.mode;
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
  wheels_ = dynamic_cast<agents::WheelControl*>(env_.get());
  if (!wheels_)
    throw std::invalid_argument(std::string("mode='continuous': experiment.kind ") +
                                worlds::kind_name(world.kind) +
                                " has no continuous mode (ball_finding and shoot have)");
  physics_steps_ =
      options.physics_steps != 0 ? options.physics_steps : wheels_->default_physics_steps();
  wheel_bound_ = static_cast<float>(wheels_->max_wheel_speed());
}

const agents::WheelControl& EnvCore::wheels() const {
  if (!wheels_)
    throw std::invalid_argument("mode='discrete' has no observation vector or wheel speeds");
  return *wheels_;
}

void EnvCore::observation_bounds(float* low, float* high) const {
  agents::observation_bounds(wheels().controlled_match().def(),
                             static_cast<int>(wheels().observed_robots().size()), low, high);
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
  obs_ = env_->reset(rng_);
  needs_reset_ = false;
  episode_steps_ = 0;
  return obs_;
}

StepResult EnvCore::step(std::int64_t action) {
  if (mode_ != Mode::kDiscrete)
    throw std::invalid_argument("mode='continuous': the action is two wheel speeds");
  check_running();
  if (action < 0 || action >= static_cast<std::int64_t>(env_->num_actions()))
    throw std::invalid_argument("action " + std::to_string(action) + " outside Discrete(" +
                                std::to_string(env_->num_actions()) + ")");
  return finish(env_->step(static_cast<std::uint32_t>(action), rng_));
}

StepResult EnvCore::step_wheels(double left, double right) {
  if (mode_ != Mode::kContinuous)
    throw std::invalid_argument("mode='discrete': the action is a macro-action index");
  check_running();
  const double bound = wheel_bound_;
  if (!(std::abs(left) <= bound) || !(std::abs(right) <= bound))
    throw std::invalid_argument("action [" + std::to_string(left) + ", " + std::to_string(right) +
                                "] outside Box(-" + std::to_string(bound) + ", " +
                                std::to_string(bound) + ", (2,)): wheel speeds in m/s");
  return finish(wheels_->step_wheels({left, right, false}, physics_steps_));
}

learning::Metrics EnvCore::episode_metrics() const {
  learning::Metrics m;
  env_->episode_metrics(m);
  return m;
}

}  // namespace pitch::python
