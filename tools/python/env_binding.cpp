// pitch Python module: what the environment bindings share (env_binding.h).
#include "tools/python/env_binding.h"

#include <string>

#include "tools/python/render_state.h"

namespace py = pybind11;

namespace pitch::python {

void check_no_options(const py::object& options) {
  if (!options.is_none() && !(py::isinstance<py::dict>(options) && py::len(options) == 0))
    throw py::value_error("reset(): this environment takes no options");
}

std::int64_t discrete_action(const py::object& action) {
  try {
    return action.cast<std::int64_t>();
  } catch (const py::cast_error&) {
    throw py::type_error("step(): the action is an int of the Discrete space, got " +
                         py::repr(action).cast<std::string>());
  }
}

py::dict metrics_dict(const learning::Metrics& metrics) {
  py::dict d;
  for (const auto& [name, value] : metrics) d[py::str(name)] = value;
  return d;
}

py::array_t<std::uint8_t> Frames::draw(const std::function<render::Scene()>& scene) {
  {
    py::gil_scoped_release release;
    if (!renderer_) renderer_ = std::make_unique<render::Renderer>();
    renderer_->render(scene(), frame_);
  }
  py::array_t<std::uint8_t> rgb({frame_.height, frame_.width, 3});
  copy_rgb(frame_, rgb.mutable_data());
  return rgb;
}

}  // namespace pitch::python
