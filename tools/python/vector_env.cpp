// pitch Python module, `_pitch.VectorEnv` (pitch.VectorEnv adds the spaces in Python): batched
// reset/step over a VectorCore with the GIL released; every output is one numpy array
// allocated before the step and written in place by the C++ threads (no per-environment Python
// objects).
#include <memory>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "tools/python/bindings.h"
#include "tools/python/vector_core.h"
#include "tools/python/world_args.h"

namespace py = pybind11;

namespace pitch::python {
namespace {

class PyVectorEnv {
 public:
  PyVectorEnv(const worlds::World& world, int num_envs, int num_threads, std::uint64_t seed)
      : world_(world), core_(world_, num_envs, num_threads, seed) {}

  py::tuple reset(std::optional<std::uint64_t> seed, const py::object& options) {
    if (!options.is_none() && !(py::isinstance<py::dict>(options) && py::len(options) == 0))
      throw py::value_error("reset(): this environment takes no options");
    py::array_t<std::uint32_t> obs(core_.num_envs());
    std::uint32_t* p = obs.mutable_data();
    {
      py::gil_scoped_release release;
      core_.reset(seed, p);
    }
    return py::make_tuple(obs, py::dict());
  }

  py::tuple step(
      const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& actions) {
    const py::ssize_t n = core_.num_envs();
    if (actions.ndim() != 1 || actions.shape(0) != n)
      throw py::value_error("step(): expected " + std::to_string(n) + " actions, got shape " +
                            py::repr(py::getattr(actions, "shape")).cast<std::string>());
    py::array_t<std::uint32_t> obs(n);
    py::array_t<double> reward(n);
    py::array_t<bool> terminated(n), truncated(n), success(n);
    const BatchOut out{obs.mutable_data(), reward.mutable_data(), terminated.mutable_data(),
                       truncated.mutable_data(), success.mutable_data()};
    const std::int64_t* a = actions.data();
    {
      py::gil_scoped_release release;
      core_.step(a, out);
    }
    py::dict info;
    info["success"] = success;
    return py::make_tuple(obs, reward, terminated, truncated, info);
  }

  const VectorCore& core() const { return core_; }
  const worlds::World& world() const { return world_; }

 private:
  worlds::World world_;
  VectorCore core_;
};

}  // namespace

void bind_vector_env(py::module_& m) {
  py::class_<PyVectorEnv>(m, "VectorEnv", py::dynamic_attr(),
                          "num_envs environments of one world stepped in C++ on num_threads "
                          "threads; environment i is seeded seed + i.")
      .def(py::init([](const std::string& path, int num_envs, int num_threads,
                       std::optional<std::uint64_t> seed, const py::object& overrides,
                       const py::kwargs& kwargs) {
             const worlds::World world =
                 load_world_args(path, override_assignments(overrides, kwargs));
             return std::make_unique<PyVectorEnv>(world, num_envs, num_threads,
                                                  seed.value_or(world.seed));
           }),
           py::arg("world_path"), py::arg("num_envs") = 8, py::arg("num_threads") = 1,
           py::arg("seed") = py::none(), py::arg("overrides") = py::none())
      .def("reset", &PyVectorEnv::reset, py::kw_only(), py::arg("seed") = py::none(),
           py::arg("options") = py::none(),
           "Resets every environment (i with seed + i) -> (obs, info).")
      .def("step", &PyVectorEnv::step, py::arg("actions"),
           "One step of every environment -> (obs, rewards, terminations, truncations, info); "
           "auto-reset in NEXT_STEP mode.")
      .def("close", [](PyVectorEnv&) {})
      .def_property_readonly("num_envs", [](const PyVectorEnv& e) { return e.core().num_envs(); })
      .def_property_readonly("num_threads",
                             [](const PyVectorEnv& e) { return e.core().num_threads(); })
      .def_property_readonly("num_states",
                             [](const PyVectorEnv& e) { return e.core().env(0).num_states(); })
      .def_property_readonly("num_actions",
                             [](const PyVectorEnv& e) { return e.core().env(0).num_actions(); })
      .def_property_readonly("kind",
                             [](const PyVectorEnv& e) { return worlds::kind_name(e.world().kind); })
      .def_property_readonly("world_name", [](const PyVectorEnv& e) { return e.world().name; });
}

}  // namespace pitch::python
