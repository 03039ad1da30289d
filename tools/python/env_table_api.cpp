// pitch Python module, the environment table from Python: `_pitch.environment_table()` (every
// kind's environments, env_table.h), `_pitch.experiment_kinds()` (the run engine's kinds, to
// check the table against) and `_pitch.world_kind(path)` (which kind a world file is, so that
// pitch.parallel_env and pitch.make pick the environment class of a file given by path).
#include <string>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "tools/python/bindings.h"
#include "tools/python/env_table.h"
#include "tools/python/world_args.h"
#include "tools/runs/kinds.h"

namespace py = pybind11;

namespace pitch::python {

void bind_environment_table(py::module_& m) {
  m.def(
      "environment_table",
      [] {
        py::list rows;
        for (const EnvironmentSummary& e : environment_table()) {
          py::dict row;
          row["kind"] = e.kind;
          row["single_agent"] = e.single_agent;
          row["multi_agent"] = e.multi_agent;
          row["keepaway"] = e.keepaway;
          row["python"] = e.python;
          row["elsewhere"] = e.elsewhere;
          rows.append(row);
        }
        return rows;
      },
      "Every experiment kind's environments: [{kind, single_agent, multi_agent, keepaway, "
      "python, elsewhere}] in the order of the kinds.");
  m.def(
      "experiment_kinds",
      [] {
        py::list names;
        for (const auto& k : runs::experiment_kinds()) names.append(worlds::kind_name(k.kind));
        return names;
      },
      "The run engine's experiment kinds (pitch::runs::experiment_kinds), by name.");
  m.def(
      "world_kind",
      [](const std::string& path, const py::object& overrides, const py::kwargs& kwargs) {
        return std::string(
            worlds::kind_name(load_world_args(path, override_assignments(overrides, kwargs)).kind));
      },
      py::arg("world_path"), py::arg("overrides") = py::none(),
      "experiment.kind of a world file (with overrides as in pitch.make).");
}

}  // namespace pitch::python
