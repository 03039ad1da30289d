// pitch Python module, `_pitch.ParallelCore` (pitch.parallel_env wraps it in PettingZoo's
// parallel API in Python): lists in agent order, one epoch per step with the GIL released.
#include <memory>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "tools/python/bindings.h"
#include "tools/python/env_binding.h"
#include "tools/python/multi_env_core.h"
#include "tools/python/world_args.h"

namespace py = pybind11;

namespace pitch::python {

void bind_parallel_env(py::module_& m) {
  py::class_<MultiEnvCore>(m, "ParallelCore",
                           "Team play's agents in one match (use pitch.parallel_env).")
      .def(py::init([](const std::string& path, std::optional<std::uint64_t> seed,
                       const py::object& overrides, const py::kwargs& kwargs) {
             const worlds::World world =
                 load_world_args(path, override_assignments(overrides, kwargs));
             return std::make_unique<MultiEnvCore>(world, seed.value_or(world.seed));
           }),
           py::arg("world_path"), py::arg("seed") = py::none(), py::arg("overrides") = py::none())
      .def(
          "reset",
          [](MultiEnvCore& c, std::optional<std::uint64_t> seed) {
            py::gil_scoped_release release;
            return c.reset(seed);
          },
          py::arg("seed") = py::none(), "-> observations in agent order")
      .def(
          "step",
          [](MultiEnvCore& c, const std::vector<std::int64_t>& actions) {
            std::vector<learning::Step> steps;
            {
              py::gil_scoped_release release;
              steps = c.step(actions);
            }
            py::list obs, rewards, terminated, truncated;
            for (const auto& s : steps) {
              obs.append(s.next_state);
              rewards.append(s.reward);
              terminated.append(s.terminal);
              truncated.append(s.truncated);
            }
            return py::make_tuple(obs, rewards, terminated, truncated);
          },
          py::arg("actions"), "-> (observations, rewards, terminated, truncated) in agent order")
      .def(
          "render", [](const MultiEnvCore& c) { return Frames().draw([&c] { return c.scene(); }); },
          "The match as an RGB array (height, width, 3).")
      .def("episode_metrics",
           [](const MultiEnvCore& c) { return metrics_dict(c.episode_metrics()); })
      .def_property_readonly("names", &MultiEnvCore::names)
      .def_property_readonly("num_states", &MultiEnvCore::num_states)
      .def_property_readonly("num_actions", &MultiEnvCore::num_actions);
}

}  // namespace pitch::python
