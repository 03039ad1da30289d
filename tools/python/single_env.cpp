// pitch Python module, the single-agent environment `_pitch.Env` (pitch.Env adds the spaces in
// Python): Gymnasium's reset/step/render/close over one EnvCore. Physics steps run with the GIL
// released; a gridworld step is too short for that to pay.
#include <memory>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "render/renderer.h"
#include "tools/python/bindings.h"
#include "tools/python/env_core.h"
#include "tools/python/render_state.h"
#include "tools/python/world_args.h"

namespace py = pybind11;

namespace pitch::python {
namespace {

class PyEnv {
 public:
  PyEnv(const std::string& path, std::optional<std::uint64_t> seed,
        const std::vector<std::string>& sets)
      : world_(load_world_args(path, sets)),
        core_(world_, seed.value_or(world_.seed)),
        release_gil_(world_.kind != worlds::ExperimentKind::kGridworld) {}

  py::tuple reset(std::optional<std::uint64_t> seed, const py::object& options) {
    if (!options.is_none() && !(py::isinstance<py::dict>(options) && py::len(options) == 0))
      throw py::value_error("reset(): this environment takes no options");
    std::uint32_t obs = 0;
    if (release_gil_) {
      py::gil_scoped_release release;
      obs = core_.reset(seed);
    } else {
      obs = core_.reset(seed);
    }
    return py::make_tuple(obs, py::dict());
  }

  py::tuple step(std::int64_t action) {
    StepResult r;
    if (release_gil_) {
      py::gil_scoped_release release;
      r = core_.step(action);
    } else {
      r = core_.step(action);
    }
    py::dict info;
    info["success"] = r.success;
    if (r.terminated || r.truncated) {
      py::dict metrics;
      for (const auto& [name, value] : core_.episode_metrics()) metrics[py::str(name)] = value;
      info["episode_steps"] = core_.episode_steps();
      info["metrics"] = metrics;
    }
    return py::make_tuple(r.obs, r.reward, r.terminated, r.truncated, info);
  }

  py::array_t<std::uint8_t> render() {
    {
      py::gil_scoped_release release;
      if (!renderer_) renderer_ = std::make_unique<render::Renderer>();
      render_state(core_, *renderer_, frame_);
    }
    py::array_t<std::uint8_t> rgb({frame_.height, frame_.width, 3});
    copy_rgb(frame_, rgb.mutable_data());
    return rgb;
  }

  void close() { renderer_.reset(); }

  const EnvCore& core() const { return core_; }
  const worlds::World& world() const { return world_; }

 private:
  worlds::World world_;
  EnvCore core_;
  bool release_gil_ = true;
  std::unique_ptr<render::Renderer> renderer_;
  render::Image frame_;
};

}  // namespace

void bind_single_env(py::module_& m) {
  py::class_<PyEnv>(m, "Env", py::dynamic_attr(),
                    "One single-agent environment of a world file (use pitch.make).")
      .def(py::init([](const std::string& path, std::optional<std::uint64_t> seed,
                       const py::object& overrides, const py::kwargs& kwargs) {
             return std::make_unique<PyEnv>(path, seed, override_assignments(overrides, kwargs));
           }),
           py::arg("world_path"), py::arg("seed") = py::none(), py::arg("overrides") = py::none())
      .def("reset", &PyEnv::reset, py::kw_only(), py::arg("seed") = py::none(),
           py::arg("options") = py::none(),
           "Starts an episode -> (obs, info). A seed restarts the environment's random stream: "
           "the same seed repeats the episode exactly.")
      .def("step", &PyEnv::step, py::arg("action"),
           "One decision -> (obs, reward, terminated, truncated, info).")
      .def("render", &PyEnv::render, "The current state as an RGB array (height, width, 3).")
      .def("close", &PyEnv::close, "Frees the renderer; the environment stays usable.")
      .def_property_readonly("num_states", [](const PyEnv& e) { return e.core().num_states(); })
      .def_property_readonly("num_actions", [](const PyEnv& e) { return e.core().num_actions(); })
      .def_property_readonly("kind",
                             [](const PyEnv& e) { return worlds::kind_name(e.world().kind); })
      .def_property_readonly("world_name", [](const PyEnv& e) { return e.world().name; })
      .def_property_readonly("world_seed", [](const PyEnv& e) { return e.world().seed; })
      .def_property_readonly("resolved_yaml",
                             [](const PyEnv& e) { return e.world().resolved_yaml; });
}

}  // namespace pitch::python
