// pitch Python module, `_pitch.KeepawayCore` (pitch.KeepawayEnv adds the spaces in Python):
// Gymnasium's reset/step/render over one KeepawayCore, float32 observations, the physics of a
// decision run with the GIL released.
#include <memory>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "tools/python/bindings.h"
#include "tools/python/env_binding.h"
#include "tools/python/keepaway_core.h"
#include "tools/python/render_state.h"
#include "tools/python/world_args.h"

namespace py = pybind11;

namespace pitch::python {
namespace {

class PyKeepaway {
 public:
  PyKeepaway(const std::string& path, std::optional<std::uint64_t> seed,
             const std::vector<std::string>& sets, KeepawayObservation observation)
      : world_(load_world_args(path, sets)),
        core_(world_, seed.value_or(world_.seed), observation) {}

  py::tuple reset(std::optional<std::uint64_t> seed, const py::object& options) {
    check_no_options(options);
    py::array_t<float> obs(core_.num_variables());
    float* out = obs.mutable_data();
    {
      py::gil_scoped_release release;
      core_.reset(seed, out);
    }
    py::dict info;
    info["holder"] = core_.env().holder();
    return py::make_tuple(obs, info);
  }

  py::tuple step(const py::object& action) {
    const std::int64_t a = discrete_action(action);
    py::array_t<float> obs(core_.num_variables());
    float* out = obs.mutable_data();
    learning::FeatureStep s;
    {
      py::gil_scoped_release release;
      s = core_.step(a, out);
    }
    py::dict info;
    info["success"] = s.success;
    info["duration"] = s.duration;
    info["holder"] = core_.env().holder();
    if (s.terminal || s.truncated) {
      info["episode_steps"] = core_.env().episode().decisions;
      info["metrics"] = metrics_dict(core_.episode_metrics());
    }
    return py::make_tuple(obs, s.reward, s.terminal, s.truncated, info);
  }

  py::tuple observation_bounds() const {
    const py::ssize_t n = core_.num_variables();
    py::array_t<float> low(n), high(n);
    core_.observation_bounds(low.mutable_data(), high.mutable_data());
    return py::make_tuple(low, high);
  }

  py::array_t<std::uint8_t> render() {
    return frames_.draw([this] { return match_scene(core_.env().match(), 0, 0); });
  }

  void close() { frames_.close(); }

  KeepawayCore& core() { return core_; }
  const KeepawayCore& core() const { return core_; }
  const worlds::World& world() const { return world_; }

 private:
  worlds::World world_;
  KeepawayCore core_;
  Frames frames_;
};

}  // namespace

void bind_keepaway_env(py::module_& m) {
  py::class_<PyKeepaway>(m, "KeepawayCore", py::dynamic_attr(),
                         "Keepaway's keeper with the ball as one agent (use pitch.make).")
      .def(py::init([](const std::string& path, std::optional<std::uint64_t> seed,
                       const py::object& overrides, const std::optional<std::string>& observation,
                       const py::kwargs& kwargs) {
             return std::make_unique<PyKeepaway>(path, seed,
                                                 override_assignments(overrides, kwargs),
                                                 keepaway_observation(observation));
           }),
           py::arg("world_path"), py::arg("seed") = py::none(), py::arg("overrides") = py::none(),
           py::arg("observation") = py::none())
      .def("reset", &PyKeepaway::reset, py::kw_only(), py::arg("seed") = py::none(),
           py::arg("options") = py::none(), "Starts an episode -> (obs, info).")
      .def("step", &PyKeepaway::step, py::arg("action"),
           "One decision of the keeper with the ball -> (obs, reward, terminated, truncated, "
           "info); the reward is the decision's seconds.")
      .def(
          "benchmark_action",
          [](PyKeepaway& e, const std::string& policy) {
            return e.core().benchmark_action(policy);
          },
          py::arg("policy"), "The action of 'random', 'hold' or 'hand_coded' in this state.")
      .def("render", &PyKeepaway::render, "The current state as an RGB array (height, width, 3).")
      .def("close", &PyKeepaway::close, "Frees the renderer; the environment stays usable.")
      .def_property_readonly("observation_bounds", &PyKeepaway::observation_bounds)
      .def_property_readonly(
          "observation",
          [](const PyKeepaway& e) {
            return e.core().observation() == KeepawayObservation::kRaw ? "raw" : "normalised";
          })
      .def_property_readonly("variable_names",
                             [](const PyKeepaway& e) { return e.core().variable_names(); })
      .def_property_readonly("num_variables",
                             [](const PyKeepaway& e) { return e.core().num_variables(); })
      .def_property_readonly("num_actions",
                             [](const PyKeepaway& e) { return e.core().num_actions(); })
      .def_property_readonly("kind", [](const PyKeepaway&) { return "keepaway"; })
      .def_property_readonly("world_name", [](const PyKeepaway& e) { return e.world().name; })
      .def_property_readonly("world_seed", [](const PyKeepaway& e) { return e.world().seed; });
}

}  // namespace pitch::python
