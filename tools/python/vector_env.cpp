// pitch Python module, `_pitch.VectorEnv` (pitch.VectorEnv adds the spaces in Python): batched
// reset/step over a VectorCore with the GIL released; every output is one numpy array
// allocated before the step and written in place by the C++ threads (no per-environment Python
// objects). Discrete: uint32 observations (N,), int actions (N,); continuous: float32
// observations (N, D), wheel speeds (N, 2).
#include <memory>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "tools/python/bindings.h"
#include "tools/python/env_binding.h"
#include "tools/python/vector_core.h"
#include "tools/python/world_args.h"
#include "tools/runs/errors.h"

namespace py = pybind11;

namespace pitch::python {
namespace {

/// Environment i is seeded seed + i: a seed is one of the CLI's (`--seed`, at most 2^63 - 1),
/// so that seed + i never wraps; a larger one is refused (pitch.ConfigError).
std::optional<std::uint64_t> checked_seed(std::optional<std::uint64_t> seed) {
  if (seed && *seed > static_cast<std::uint64_t>(worlds::kMaxSeed))
    throw runs::InputError("seed: " + std::to_string(*seed) + " is outside [0, " +
                           std::to_string(worlds::kMaxSeed) +
                           "] (environment i is seeded seed + i, which must not wrap)");
  return seed;
}

class PyVectorEnv {
 public:
  PyVectorEnv(const worlds::World& world, int num_envs, int num_threads, std::uint64_t seed,
              const EnvOptions& options)
      : world_(world), core_(world_, num_envs, num_threads, seed, options) {}

  py::tuple reset(std::optional<std::uint64_t> seed, const py::object& options) {
    check_no_options(options);
    seed = checked_seed(seed);
    BatchOut out;
    py::array obs = observations(out);
    {
      py::gil_scoped_release release;
      core_.reset(seed, out);
    }
    return py::make_tuple(obs, py::dict());
  }

  py::tuple step(const py::object& action_obj) {
    const py::ssize_t n = core_.num_envs();
    BatchOut out;
    py::array obs = observations(out);
    py::array_t<double> reward(n);
    py::array_t<bool> terminated(n), truncated(n), success(n);
    out.reward = reward.mutable_data();
    out.terminated = terminated.mutable_data();
    out.truncated = truncated.mutable_data();
    out.success = success.mutable_data();
    if (continuous()) {
      const auto wheels =
          py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(action_obj);
      if (!wheels || wheels.ndim() != 2 || wheels.shape(0) != n || wheels.shape(1) != 2)
        throw py::value_error("step(): expected wheel speeds of shape (" + std::to_string(n) +
                              ", 2), got " + shape_of(action_obj));
      const double* w = wheels.data();
      py::gil_scoped_release release;
      core_.step(nullptr, w, out);
    } else {
      // Macro-action indices are integers: a float array would be truncated by the cast (the
      // single env raises TypeError for a float action too).
      if (const py::array given = py::array::ensure(action_obj);
          given && given.size() > 0 && given.dtype().kind() != 'i' && given.dtype().kind() != 'u')
        throw py::type_error("step(): the actions are ints of the Discrete space, got dtype " +
                             py::str(given.dtype()).cast<std::string>());
      const auto actions =
          py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>::ensure(action_obj);
      if (!actions || actions.ndim() != 1 || actions.shape(0) != n)
        throw py::value_error("step(): expected " + std::to_string(n) + " actions, got shape " +
                              shape_of(action_obj));
      const std::int64_t* a = actions.data();
      py::gil_scoped_release release;
      core_.step(a, nullptr, out);
    }
    py::dict info;
    info["success"] = success;
    return py::make_tuple(obs, reward, terminated, truncated, info);
  }

  /// Environment i's current state as an RGB array (one renderer, made on first use).
  py::array_t<std::uint8_t> render(int i) {
    if (i < 0 || i >= core_.num_envs())
      throw py::index_error("render(): environment " + std::to_string(i) + " of " +
                            std::to_string(core_.num_envs()));
    return frames_.draw([this, i] { return core_.env(i).scene(); });
  }

  bool continuous() const { return core_.env(0).mode() == Mode::kContinuous; }
  const VectorCore& core() const { return core_; }
  const worlds::World& world() const { return world_; }

 private:
  /// The batch's observation array, allocated once, and where out writes into it.
  py::array observations(BatchOut& out) const {
    const py::ssize_t n = core_.num_envs();
    if (continuous()) {
      py::array_t<float> obs({n, static_cast<py::ssize_t>(core_.env(0).observation_size())});
      out.obs_vec = obs.mutable_data();
      return obs;
    }
    if (core_.env(0).observation() == Observation::kCoordinates) {
      py::array_t<std::int64_t> obs(
          {n, static_cast<py::ssize_t>(core_.env(0).coordinate_sizes().size())});
      out.obs_coords = obs.mutable_data();
      return obs;
    }
    py::array_t<std::uint32_t> obs(n);
    out.obs = obs.mutable_data();
    return obs;
  }

  static std::string shape_of(const py::object& x) {
    const py::array a = py::array::ensure(x);
    return a ? py::repr(py::getattr(a, "shape")).cast<std::string>()
             : py::repr(x).cast<std::string>();
  }

  worlds::World world_;
  VectorCore core_;
  Frames frames_;
};

}  // namespace

void bind_vector_env(py::module_& m) {
  py::class_<PyVectorEnv>(m, "VectorEnv", py::dynamic_attr(),
                          "num_envs environments of one world stepped in C++ on num_threads "
                          "threads; environment i is seeded seed + i.")
      .def(py::init([](const std::string& path, int num_envs, int num_threads,
                       std::optional<std::uint64_t> seed, const py::object& overrides,
                       const std::string& mode, const std::optional<std::string>& observation,
                       std::optional<int> steps_per_action, const py::kwargs& kwargs) {
             const EnvOptions options = env_options(mode, observation, steps_per_action);
             const worlds::World world =
                 load_world_args(path, override_assignments(overrides, kwargs));
             return std::make_unique<PyVectorEnv>(world, num_envs, num_threads,
                                                  checked_seed(seed).value_or(world.seed), options);
           }),
           py::arg("world_path"), py::arg("num_envs") = 8, py::arg("num_threads") = 1,
           py::arg("seed") = py::none(), py::arg("overrides") = py::none(),
           py::arg("mode") = "discrete", py::arg("observation") = py::none(),
           py::arg("steps_per_action") = py::none())
      .def("reset", &PyVectorEnv::reset, py::kw_only(), py::arg("seed") = py::none(),
           py::arg("options") = py::none(),
           "Resets every environment (i with seed + i) -> (obs, info).")
      .def("step", &PyVectorEnv::step, py::arg("actions"),
           "One step of every environment -> (obs, rewards, terminations, truncations, info); "
           "auto-reset in NEXT_STEP mode.")
      .def("render", &PyVectorEnv::render, py::arg("index"),
           "Environment index's current state as an RGB array (height, width, 3).")
      .def("close", [](PyVectorEnv&) {})
      .def_property_readonly("num_envs", [](const PyVectorEnv& e) { return e.core().num_envs(); })
      .def_property_readonly("num_threads",
                             [](const PyVectorEnv& e) { return e.core().num_threads(); })
      .def_property_readonly(
          "mode", [](const PyVectorEnv& e) { return e.continuous() ? "continuous" : "discrete"; })
      .def_property_readonly(
          "observation",
          [](const PyVectorEnv& e) { return observation_name(e.core().env(0).observation()); })
      .def_property_readonly(
          "coordinate_sizes",
          [](const PyVectorEnv& e) { return e.core().env(0).coordinate_sizes(); })
      .def_property_readonly("observation_bounds",
                             [](const PyVectorEnv& e) {
                               const EnvCore& c = e.core().env(0);
                               py::array_t<float> low(c.observation_size()),
                                   high(c.observation_size());
                               c.observation_bounds(low.mutable_data(), high.mutable_data());
                               return py::make_tuple(low, high);
                             })
      .def_property_readonly("max_wheel_speed",
                             [](const PyVectorEnv& e) { return e.core().env(0).max_wheel_speed(); })
      .def_property_readonly("steps_per_action",
                             [](const PyVectorEnv& e) { return e.core().env(0).physics_steps(); })
      .def_property_readonly("num_states",
                             [](const PyVectorEnv& e) { return e.core().env(0).num_states(); })
      .def_property_readonly("num_actions",
                             [](const PyVectorEnv& e) { return e.core().env(0).num_actions(); })
      .def_property_readonly("kind",
                             [](const PyVectorEnv& e) { return worlds::kind_name(e.world().kind); })
      .def_property_readonly("world_name", [](const PyVectorEnv& e) { return e.world().name; });
}

}  // namespace pitch::python
