// pitch Python module, `_pitch.simulate`, `_pitch.sweep`, `_pitch.eval` and `_pitch.report`:
// the requests behind `pitch simulate`, `pitch sweep` and `pitch eval` (runs::plan_simulate,
// runs::run_sweep_request, runs::run_evaluate; tools/runs/request.h) and report::write_report,
// with the GIL released while they run. Results come back as JSON text (pitch/tools.py turns
// them into dicts).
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
#include "tools/runs/errors.h"
#include "tools/runs/request.h"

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
                     std::optional<std::int64_t> seed, const py::object& overrides,
                     const py::kwargs& kwargs) {
  runs::SimulateRequest request;  // the CLI's (runs::plan_simulate)
  request.world.world = path;
  request.world.sets = override_assignments(overrides, kwargs);
  request.world.seed = seed;
  request.options.seconds = seconds;
  request.options.drive = drive;
  request.options.format = format;
  request.options.every = every;
  request.options.out = out;
  request.options.command = "python: pitch.simulate";
  const worlds::World world = runs::plan_simulate(request);
  runs::SimulateResult r;
  {
    py::gil_scoped_release release;
    r = runs::run_simulate(world, request);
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
  runs::SweepRequest request;  // the CLI's (runs::run_sweep_request)
  request.file = path;
  request.out = out;
  request.options.jobs = jobs;
  request.options.resume = resume;
  request.options.command = "python: pitch.sweep";
  if (!log.is_none())
    request.options.log = [&log](const std::string& line) {
      py::gil_scoped_acquire acquire;
      log(line);
    };
  runs::SweepResult r;
  {
    py::gil_scoped_release release;
    r = runs::run_sweep_request(request);
  }
  const runs::SweepOutcome& o = r.outcome;
  return nlohmann::json{{"dir", r.dir.string()}, {"total", o.total},
                        {"ran", o.ran},          {"skipped", o.skipped},
                        {"failed", o.failed},    {"wall_seconds", o.wall_seconds}}
      .dump();
}

/// `pitch eval RUN`: the CLI's runs::run_evaluate; Ctrl-C (KeyboardInterrupt) ends the
/// placements early and writes nothing. Returns eval.json's text and the CLI's lines.
py::tuple eval(const std::string& run, std::int64_t placements, std::int64_t seed,
               const std::string& out) {
  if (seed < 0)
    throw runs::InputError("seed: " + std::to_string(seed) + " is outside [0, " +
                           std::to_string(INT64_MAX) + "]");
  runs::EvaluateRequest request;
  request.run = run;
  request.placements = placements;
  request.seed = static_cast<std::uint64_t>(seed);
  request.out = out;
  bool interrupted = false;
  request.stop = [&interrupted] {
    py::gil_scoped_acquire gil;
    if (!interrupted && PyErr_CheckSignals() != 0) interrupted = true;
    return interrupted;
  };
  runs::EvaluateOutcome r;
  {
    py::gil_scoped_release release;
    r = runs::run_evaluate(request);
  }
  if (interrupted) throw py::error_already_set();  // the KeyboardInterrupt PyErr_CheckSignals set
  return py::make_tuple(r.eval.result.dump(), r.eval.report, r.written.string());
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
  m.def("eval", &eval, py::arg("run"), py::kw_only(), py::arg("placements") = 0,
        py::arg("seed") = static_cast<std::int64_t>(runs::kDefaultSeed), py::arg("out") = "",
        "pitch eval: (eval.json's text, the CLI's lines, the file written).");
  m.def("report", &report, py::arg("inputs"), py::kw_only(), py::arg("out"),
        "pitch report: report.md, report.html, report.json; report.json's text.");
}

}  // namespace pitch::python
