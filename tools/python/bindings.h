// pitch Python module: the parts of the extension module `pitch._pitch`, one registration
// function per file (module.cpp calls them in order).
#pragma once

#include <pybind11/pybind11.h>

namespace pitch::python {

/// pitch.ConfigError and the error translation (world_args.cpp).
void bind_errors(pybind11::module_& m);
/// _pitch.Env, the single-agent environment (single_env.cpp).
void bind_single_env(pybind11::module_& m);
/// _pitch.VectorEnv, many environments stepped on a thread pool (vector_env.cpp).
void bind_vector_env(pybind11::module_& m);
/// _pitch.ParallelCore, team play's agents (parallel_env.cpp).
void bind_parallel_env(pybind11::module_& m);
/// _pitch.KeepawayCore, keepaway's keeper with the ball (keepaway_env.cpp).
void bind_keepaway_env(pybind11::module_& m);
/// cpp_loop_seconds, the benchmark's C++ reference loop (bench_loop.cpp).
void bind_bench_loop(pybind11::module_& m);
/// vector_loop_seconds, VectorEnv's C++ half stepped from C++ (vector_loop.cpp).
void bind_vector_loop(pybind11::module_& m);
/// simulate, sweep and report (tools_api.cpp).
void bind_tools(pybind11::module_& m);
/// environment_table, experiment_kinds and world_kind (env_table_api.cpp).
void bind_environment_table(pybind11::module_& m);
/// train, load_run, render_run and Run (runs.cpp).
void bind_runs(pybind11::module_& m);

}  // namespace pitch::python
