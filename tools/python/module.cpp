// pitch Python module: the extension `pitch._pitch` (the package pitch/ wraps it with the
// spaces and Gymnasium registration).
#include <pybind11/pybind11.h>

#include "tools/python/bindings.h"

PYBIND11_MODULE(_pitch, m) {
  m.doc() = "pitch: Box2D robot-soccer environments, trainers and runs (docs/python.md)";
  pitch::python::bind_errors(m);
  pitch::python::bind_single_env(m);
  pitch::python::bind_vector_env(m);
  pitch::python::bind_parallel_env(m);
  pitch::python::bind_keepaway_env(m);
  pitch::python::bind_environment_table(m);
  pitch::python::bind_runs(m);
  pitch::python::bind_tools(m);
  pitch::python::bind_bench_loop(m);
  pitch::python::bind_vector_loop(m);
}
