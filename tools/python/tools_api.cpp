// pitch Python module, `_pitch.simulate`, `_pitch.sweep` and `_pitch.report`: the run engine's
// own calls behind `pitch simulate`, `pitch sweep` and `pitch report` (runs::simulate_world,
// runs::run_sweep, report::write_report), with the GIL released while they run. Results come
// back as JSON text (pitch/tools.py turns them into dicts).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <nlohmann/json.hpp>

#include "tools/python/bindings.h"
#include "tools/python/world_args.h"
#include "tools/report/report_document.h"
#include "tools/runs/simulate.h"
#include "tools/runs/sweep_run.h"
#include "worlds/sweep_loader.h"

namespace py = pybind11;

namespace pitch::python {
namespace {

std::string hex(std::uint64_t v) {
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
  return buf;
}

std::string simulate(const std::string& path, double seconds, const std::string& drive,
                     const std::string& format, std::int64_t every, const std::string& out,
                     std::optional<std::uint64_t> seed, const py::object& overrides,
                     const py::kwargs& kwargs) {
  std::vector<worlds::Override> flags;
  if (seed) flags.push_back(worlds::Override::flag("--seed", "seed=" + std::to_string(*seed)));
  const worlds::World world = load_world_args(path, override_assignments(overrides, kwargs), flags);
  runs::SimulateOptions o;
  o.seconds = seconds;
  o.drive = drive;
  o.format = format;
  o.every = every;
  o.out = out;
  o.command = "python: pitch.simulate";
  o.seed_requested = seed.has_value();
  runs::SimulateResult r;
  {
    py::gil_scoped_release release;
    r = runs::simulate_world(world, o);
  }
  return nlohmann::json{{"dir", r.dir.string()},
                        {"snapshots", r.snapshots.string()},
                        {"seed", r.seed},
                        {"random", r.random},
                        {"physics_steps", r.physics_steps},
                        {"seconds", r.seconds},
                        {"goals", r.goals},
                        {"faults", r.faults},
                        {"snapshots_written", r.snapshots_written},
                        {"final_hash", hex(r.final_hash)}}
      .dump();
}

std::string sweep(const std::string& path, const std::string& out, int jobs, bool resume,
                  const py::object& log) {
  const worlds::Sweep s = worlds::load_sweep(path);
  runs::check_sweep_names(s);
  runs::SweepOptions o;
  o.out = out.empty() ? std::filesystem::path("runs") / ("sweep-" + s.name)
                      : std::filesystem::path(out);
  o.jobs = jobs;
  o.resume = resume;
  o.command = "python: pitch.sweep";
  if (!log.is_none())
    o.log = [&log](const std::string& line) {
      py::gil_scoped_acquire acquire;
      log(line);
    };
  runs::SweepOutcome r;
  {
    py::gil_scoped_release release;
    r = runs::run_sweep(s, o);
  }
  return nlohmann::json{{"dir", o.out.string()}, {"total", r.total},
                        {"ran", r.ran},          {"skipped", r.skipped},
                        {"failed", r.failed},    {"wall_seconds", r.wall_seconds}}
      .dump();
}

std::string report(const std::vector<std::string>& inputs, const std::string& out) {
  report::ReportOptions o;
  o.inputs.assign(inputs.begin(), inputs.end());
  o.out = out;
  o.quiet = true;
  py::gil_scoped_release release;
  return report::write_report(o).dump();
}

}  // namespace

void bind_tools(py::module_& m) {
  m.def("simulate", &simulate, py::arg("world_path"), py::kw_only(), py::arg("seconds") = 10.0,
        py::arg("drive") = "chase", py::arg("format") = "csv", py::arg("every") = 1,
        py::arg("out") = "", py::arg("seed") = py::none(), py::arg("overrides") = py::none(),
        "pitch simulate: the physics with scripted drivers; JSON of the result.");
  m.def("sweep", &sweep, py::arg("sweep_path"), py::kw_only(), py::arg("out") = "",
        py::arg("jobs") = 0, py::arg("resume") = false, py::arg("log") = py::none(),
        "pitch sweep: every (configuration, seed) job; JSON of the outcome.");
  m.def("report", &report, py::arg("inputs"), py::kw_only(), py::arg("out"),
        "pitch report: report.md, report.html, report.json; report.json's text.");
}

}  // namespace pitch::python
