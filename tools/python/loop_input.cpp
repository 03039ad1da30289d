// pitch Python module: the benchmark loops' input (loop_input.h).
#include "tools/python/loop_input.h"

#include "tools/python/world_args.h"

namespace py = pybind11;

namespace pitch::python {

LoopInput loop_input(const std::string& path, const py::array& actions, const py::object& overrides,
                     const std::string& mode, const std::optional<std::string>& observation,
                     std::optional<int> steps_per_action, const py::kwargs& kwargs) {
  LoopInput in;
  in.options = env_options(mode, observation, steps_per_action);
  in.index = decltype(in.index)::ensure(actions);
  in.wheels = decltype(in.wheels)::ensure(actions);
  if (in.continuous() ? (in.wheels.ndim() != 3 || in.wheels.shape(2) != 2) : in.index.ndim() != 2)
    throw py::value_error(in.continuous() ? "actions: expected (steps, num_envs, 2)"
                                          : "actions: expected (steps, num_envs)");
  in.world = load_world_args(path, override_assignments(overrides, kwargs));
  in.steps = actions.shape(0);
  in.n = actions.shape(1);
  return in;
}

}  // namespace pitch::python
