// pitch Python module, `_pitch.vector_loop_seconds`: a VectorCore (the C++ half of
// pitch.VectorEnv: the same environments, thread pool and NEXT_STEP auto-reset) stepped
// through the given actions from C++, one batch step after the other with no Python between
// them, timed in wall and process CPU seconds. The benchmark (bench.py) sets it beside
// pitch.VectorEnv's rate, which separates the pool's own cost from Python's serial part of a
// batch step (the call, the action conversion, the output arrays, the info dict).
#include <chrono>
#include <ctime>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "tools/python/bindings.h"
#include "tools/python/loop_input.h"
#include "tools/python/vector_core.h"

namespace py = pybind11;

namespace pitch::python {
namespace {

/// This process's CPU seconds, every thread's.
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

}  // namespace

void bind_vector_loop(py::module_& m) {
  m.def(
      "vector_loop_seconds",
      [](const std::string& path, const py::array& actions, int num_threads, std::uint64_t seed,
         const py::object& overrides, const std::string& mode,
         const std::optional<std::string>& observation, std::optional<int> steps_per_action,
         const py::kwargs& kwargs) {
        const LoopInput in =
            loop_input(path, actions, overrides, mode, observation, steps_per_action, kwargs);
        const bool continuous = in.continuous();
        const auto steps = in.steps, n = in.n;
        VectorCore core(in.world, static_cast<int>(n), num_threads, seed, in.options);
        const EnvCore& first = core.env(0);
        const auto u = static_cast<std::size_t>(n);
        std::vector<std::uint32_t> obs(u);
        std::vector<std::int64_t> coords(u * first.coordinate_sizes().size());
        std::vector<float> obs_vec(
            continuous ? u * static_cast<std::size_t>(first.observation_size()) : 0);
        std::vector<double> reward(u);
        // bool outputs, as the numpy arrays VectorEnv writes (std::vector<bool> packs bits).
        const auto flags = std::make_unique<bool[]>(3 * u);
        BatchOut out;
        out.obs = obs.data();
        out.obs_coords = coords.data();
        out.obs_vec = obs_vec.data();
        out.reward = reward.data();
        out.terminated = flags.get();
        out.truncated = flags.get() + u;
        out.success = flags.get() + 2 * u;
        const std::int64_t* a = in.actions();
        const double* w = in.wheel_speeds();
        double wall = 0.0, cpu = 0.0;
        {
          py::gil_scoped_release release;
          const double cpu0 = process_cpu_seconds();
          const auto start = std::chrono::steady_clock::now();
          core.reset(std::nullopt, out);
          for (py::ssize_t t = 0; t < steps; ++t)
            core.step(continuous ? nullptr : a + t * n, continuous ? w + 2 * t * n : nullptr, out);
          wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
          cpu = process_cpu_seconds() - cpu0;
        }
        return py::make_tuple(wall, cpu);
      },
      py::arg("world_path"), py::arg("actions"), py::arg("num_threads") = 1, py::arg("seed") = 1,
      py::arg("overrides") = py::none(), py::arg("mode") = "discrete",
      py::arg("observation") = py::none(), py::arg("steps_per_action") = py::none(),
      "(wall seconds, process CPU seconds) of a VectorCore on num_threads threads stepped "
      "through actions (steps, num_envs), or wheel speeds (steps, num_envs, 2) with "
      "mode='continuous', from C++ (benchmarks only).");
}

}  // namespace pitch::python
