// pitch Python module, the single-agent environment `_pitch.Env` (pitch.Env adds the spaces in
// Python): Gymnasium's reset/step/render/close over one EnvCore, in the discrete mode (int
// observations and actions) or the continuous one (float32 observation arrays, wheel-speed
// pairs). Physics steps run with the GIL released; a gridworld step is too short for that to pay.
#include <array>
#include <memory>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "tools/python/bindings.h"
#include "tools/python/env_binding.h"
#include "tools/python/env_core.h"
#include "tools/python/world_args.h"

namespace py = pybind11;

namespace pitch::python {
namespace {

class PyEnv {
 public:
  PyEnv(const std::string& path, std::optional<std::uint64_t> seed,
        const std::vector<std::string>& sets, const EnvOptions& options)
      : world_(load_world_args(path, sets)), core_(world_, seed.value_or(world_.seed), options) {}

  py::tuple reset(std::optional<std::uint64_t> seed, const py::object& options) {
    check_no_options(options);
    std::uint32_t obs = 0;
    if (core_.release_gil()) {
      py::gil_scoped_release release;
      obs = core_.reset(seed);
    } else {
      obs = core_.reset(seed);
    }
    return py::make_tuple(observation(obs), py::dict());
  }

  py::tuple step(const py::object& action) {
    StepResult r;
    if (core_.mode() == Mode::kContinuous) {
      const auto wheels = wheel_action(action);
      py::gil_scoped_release release;
      r = core_.step_wheels(wheels[0], wheels[1]);
    } else if (core_.release_gil()) {
      const std::int64_t index = discrete_action(action);
      py::gil_scoped_release release;
      r = core_.step(index);
    } else {
      r = core_.step(discrete_action(action));
    }
    py::dict info;
    info["success"] = r.success;
    if (r.terminated || r.truncated) {
      info["episode_steps"] = core_.episode_steps();
      info["metrics"] = metrics_dict(core_.episode_metrics());
    }
    return py::make_tuple(observation(r.obs), r.reward, r.terminated, r.truncated, info);
  }

  /// Continuous mode: the observation bounds as two float32 arrays.
  py::tuple observation_bounds() const {
    const py::ssize_t n = core_.observation_size();
    py::array_t<float> low(n), high(n);
    core_.observation_bounds(low.mutable_data(), high.mutable_data());
    return py::make_tuple(low, high);
  }

  py::array_t<std::uint8_t> render() {
    return frames_.draw([this] { return core_.scene(); });
  }

  void close() { frames_.close(); }

  const EnvCore& core() const { return core_; }
  const worlds::World& world() const { return world_; }

 private:
  /// The discrete state index as an int, or a fresh float32 array of the continuous observation.
  py::object observation(std::uint32_t state) const {
    if (core_.observation() == Observation::kIndex) return py::int_(state);
    if (core_.observation() == Observation::kCoordinates) {
      py::array_t<std::int64_t> coords(static_cast<py::ssize_t>(core_.coordinate_sizes().size()));
      core_.coordinates(state, coords.mutable_data());
      return coords;
    }
    py::array_t<float> obs(core_.observation_size());
    core_.observe(obs.mutable_data());
    return obs;
  }

  /// Two wheel speeds from any array-like of shape (2,).
  static std::array<double, 2> wheel_action(const py::object& action) {
    const auto a = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(action);
    if (!a || a.ndim() != 1 || a.shape(0) != 2)
      throw py::value_error(
          "step(): mode='continuous' takes two wheel speeds (left, right) "
          "of shape (2,), got " +
          py::repr(action).cast<std::string>());
    return {a.data()[0], a.data()[1]};
  }

  worlds::World world_;
  EnvCore core_;
  Frames frames_;
};

}  // namespace

void bind_single_env(py::module_& m) {
  py::class_<PyEnv>(m, "Env", py::dynamic_attr(),
                    "One single-agent environment of a world file (use pitch.make).")
      .def(py::init([](const std::string& path, std::optional<std::uint64_t> seed,
                       const py::object& overrides, const std::string& mode,
                       const std::optional<std::string>& observation,
                       std::optional<int> steps_per_action, const py::kwargs& kwargs) {
             return std::make_unique<PyEnv>(path, seed, override_assignments(overrides, kwargs),
                                            env_options(mode, observation, steps_per_action));
           }),
           py::arg("world_path"), py::arg("seed") = py::none(), py::arg("overrides") = py::none(),
           py::arg("mode") = "discrete", py::arg("observation") = py::none(),
           py::arg("steps_per_action") = py::none())
      .def("reset", &PyEnv::reset, py::kw_only(), py::arg("seed") = py::none(),
           py::arg("options") = py::none(),
           "Starts an episode -> (obs, info). A seed restarts the environment's random stream: "
           "the same seed repeats the episode exactly.")
      .def("step", &PyEnv::step, py::arg("action"),
           "One decision -> (obs, reward, terminated, truncated, info).")
      .def("render", &PyEnv::render, "The current state as an RGB array (height, width, 3).")
      .def("close", &PyEnv::close, "Frees the renderer; the environment stays usable.")
      .def_property_readonly("num_states", [](const PyEnv& e) { return e.core().num_states(); })
      .def_property_readonly("mode",
                             [](const PyEnv& e) {
                               return e.core().mode() == Mode::kDiscrete ? "discrete"
                                                                         : "continuous";
                             })
      .def_property_readonly(
          "observation", [](const PyEnv& e) { return observation_name(e.core().observation()); })
      .def_property_readonly("coordinate_sizes",
                             [](const PyEnv& e) { return e.core().coordinate_sizes(); })
      .def_property_readonly("observation_bounds", &PyEnv::observation_bounds,
                             "Continuous mode: (low, high) float32 arrays of the observation.")
      .def_property_readonly("max_wheel_speed",
                             [](const PyEnv& e) { return e.core().max_wheel_speed(); })
      .def_property_readonly("steps_per_action",
                             [](const PyEnv& e) { return e.core().physics_steps(); })
      .def_property_readonly("num_actions", [](const PyEnv& e) { return e.core().num_actions(); })
      .def_property_readonly("kind",
                             [](const PyEnv& e) { return worlds::kind_name(e.world().kind); })
      .def_property_readonly("world_name", [](const PyEnv& e) { return e.world().name; })
      .def_property_readonly("world_seed", [](const PyEnv& e) { return e.world().seed; })
      .def_property_readonly("resolved_yaml",
                             [](const PyEnv& e) { return e.world().resolved_yaml; });
}

}  // namespace pitch::python
