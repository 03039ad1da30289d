// pitch Python module, `_pitch.cpp_loop_seconds`: the plain C++ loop the benchmark (bench.py)
// compares Python against: num_envs EnvCores of a world stepped one after the other on the
// calling thread, with the given actions and the same NEXT_STEP auto-reset as VectorEnv. Either
// mode: integer actions (steps, num_envs) for the discrete one, wheel speeds
// (steps, num_envs, 2) with mode="continuous" (each reset and step then also writes the
// observation vector, as a Python step does).
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "tools/python/bindings.h"
#include "tools/python/env_core.h"
#include "tools/python/loop_input.h"

namespace py = pybind11;

namespace pitch::python {

void bind_bench_loop(py::module_& m) {
  m.def(
      "cpp_loop_seconds",
      [](const std::string& path, const py::array& actions, std::uint64_t seed,
         const py::object& overrides, const std::string& mode,
         const std::optional<std::string>& observation, std::optional<int> steps_per_action,
         const py::kwargs& kwargs) {
        const LoopInput in =
            loop_input(path, actions, overrides, mode, observation, steps_per_action, kwargs);
        const bool continuous = in.continuous();
        const auto steps = in.steps, n = in.n;
        std::vector<EnvCore> envs;
        for (py::ssize_t i = 0; i < n; ++i)
          envs.emplace_back(in.world, seed + static_cast<std::uint64_t>(i), in.options);
        std::vector<char> done(static_cast<std::size_t>(n), 0);
        std::vector<float> obs(continuous ? static_cast<std::size_t>(envs[0].observation_size())
                                          : 0);
        const auto observe = [&](const EnvCore& e) {
          if (continuous) e.observe(obs.data());
        };
        const std::int64_t* a = in.actions();
        const double* w = in.wheel_speeds();
        py::gil_scoped_release release;
        const auto start = std::chrono::steady_clock::now();
        for (auto& e : envs) {
          e.reset(std::nullopt);
          observe(e);
        }
        for (py::ssize_t t = 0; t < steps; ++t)
          for (py::ssize_t i = 0; i < n; ++i) {
            EnvCore& e = envs[static_cast<std::size_t>(i)];
            if (done[static_cast<std::size_t>(i)]) {
              e.reset(std::nullopt);
              observe(e);
              done[static_cast<std::size_t>(i)] = 0;
              continue;
            }
            const py::ssize_t k = t * n + i;
            const StepResult r = continuous ? e.step_wheels(w[2 * k], w[2 * k + 1]) : e.step(a[k]);
            observe(e);
            done[static_cast<std::size_t>(i)] = (r.terminated || r.truncated) ? 1 : 0;
          }
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      },
      py::arg("world_path"), py::arg("actions"), py::arg("seed") = 1,
      py::arg("overrides") = py::none(), py::arg("mode") = "discrete",
      py::arg("observation") = py::none(), py::arg("steps_per_action") = py::none(),
      "Seconds the plain C++ loop takes over actions (steps, num_envs), or wheel speeds "
      "(steps, num_envs, 2) with mode='continuous' (benchmarks only).");
}

}  // namespace pitch::python
