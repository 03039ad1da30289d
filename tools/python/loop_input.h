// pitch Python module, what the benchmark's C++ loops (`cpp_loop_seconds` in bench_loop.cpp,
// `vector_loop_seconds` in vector_loop.cpp) step through: the world of their Python arguments
// and their actions, checked and converted once.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "tools/python/env_core.h"
#include "worlds/world.h"

namespace pitch::python {

/// A loop's world and actions: integer actions (steps, num_envs) in the discrete mode, wheel
/// speeds (steps, num_envs, 2) in the continuous one.
struct LoopInput {
  EnvOptions options;
  worlds::World world;
  pybind11::array_t<std::int64_t, pybind11::array::c_style | pybind11::array::forcecast> index;
  pybind11::array_t<double, pybind11::array::c_style | pybind11::array::forcecast> wheels;
  pybind11::ssize_t steps = 0, n = 0;  ///< batch steps, environments

  /// The continuous mode (wheel speeds), from the options.
  bool continuous() const { return options.mode == Mode::kContinuous; }
  /// Discrete mode: the actions, row after row (nullptr in the continuous mode).
  const std::int64_t* actions() const { return continuous() ? nullptr : index.data(); }
  /// Continuous mode: the wheel speeds, (left, right) per action (nullptr in the discrete one).
  const double* wheel_speeds() const { return continuous() ? wheels.data() : nullptr; }
};

/// The loop input of the Python arguments (as pitch.make's: mode, observation,
/// steps_per_action, overrides and keyword overrides); ValueError for actions of the wrong
/// shape, the world loader's errors for a bad world.
LoopInput loop_input(const std::string& path, const pybind11::array& actions,
                     const pybind11::object& overrides, const std::string& mode,
                     const std::optional<std::string>& observation,
                     std::optional<int> steps_per_action, const pybind11::kwargs& kwargs);

}  // namespace pitch::python
