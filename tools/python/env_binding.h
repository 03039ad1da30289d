// pitch Python module, what the environment bindings share (single_env.cpp, keepaway_env.cpp,
// vector_env.cpp, parallel_env.cpp): the checks of reset options and discrete actions, an
// episode's metrics as a dict, and render() frames drawn off-screen with the GIL released.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "learning/environment.h"
#include "render/image.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace pitch::python {

/// ValueError unless `options` is None or an empty dict (the environments take no options).
void check_no_options(const pybind11::object& options);

/// A macro-action index from an int or numpy integer; TypeError naming the value otherwise.
std::int64_t discrete_action(const pybind11::object& action);

/// An episode's metrics (learning::Environment::episode_metrics) as {name: value}.
pybind11::dict metrics_dict(const learning::Metrics& metrics);

/// render() of one environment: a renderer made on first use, kept until close().
class Frames {
 public:
  /// `scene()` drawn (the GIL released while building and drawing it) as an RGB uint8 array
  /// (height, width, 3).
  pybind11::array_t<std::uint8_t> draw(const std::function<render::Scene()>& scene);
  /// Frees the renderer; the next draw makes another.
  void close() { renderer_.reset(); }

 private:
  std::unique_ptr<render::Renderer> renderer_;
  render::Image frame_;
};

}  // namespace pitch::python
