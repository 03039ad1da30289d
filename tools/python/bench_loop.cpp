// pitch Python module, `_pitch.cpp_loop_seconds`: the plain C++ loop the benchmark (bench.py)
// compares Python against: num_envs EnvCores of a world stepped one after the other on the
// calling thread, with the given actions and the same NEXT_STEP auto-reset as VectorEnv.
#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "tools/python/bindings.h"
#include "tools/python/env_core.h"
#include "tools/python/world_args.h"

namespace py = pybind11;

namespace pitch::python {

void bind_bench_loop(py::module_& m) {
  m.def(
      "cpp_loop_seconds",
      [](const std::string& path,
         const py::array_t<std::int64_t, py::array::c_style | py::array::forcecast>& actions,
         std::uint64_t seed, const py::object& overrides, const py::kwargs& kwargs) {
        if (actions.ndim() != 2) throw py::value_error("actions: expected (steps, num_envs)");
        const worlds::World world = load_world_args(path, override_assignments(overrides, kwargs));
        const auto steps = actions.shape(0), n = actions.shape(1);
        std::vector<EnvCore> envs;
        for (py::ssize_t i = 0; i < n; ++i)
          envs.emplace_back(world, seed + static_cast<std::uint64_t>(i));
        std::vector<char> done(static_cast<std::size_t>(n), 0);
        const std::int64_t* a = actions.data();
        py::gil_scoped_release release;
        const auto start = std::chrono::steady_clock::now();
        for (auto& e : envs) e.reset(std::nullopt);
        for (py::ssize_t t = 0; t < steps; ++t)
          for (py::ssize_t i = 0; i < n; ++i) {
            EnvCore& e = envs[static_cast<std::size_t>(i)];
            if (done[static_cast<std::size_t>(i)]) {
              e.reset(std::nullopt);
              done[static_cast<std::size_t>(i)] = 0;
              continue;
            }
            const StepResult r = e.step(a[t * n + i]);
            done[static_cast<std::size_t>(i)] = (r.terminated || r.truncated) ? 1 : 0;
          }
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      },
      py::arg("world_path"), py::arg("actions"), py::arg("seed") = 1,
      py::arg("overrides") = py::none(),
      "Seconds the plain C++ loop takes over actions (steps, num_envs) (benchmarks only).");
}

}  // namespace pitch::python
