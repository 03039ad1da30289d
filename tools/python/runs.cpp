// pitch Python module, the trainers and runs: pitch.train (runs::train_world, the same job as
// `pitch train`, with Ctrl-C as a stop request at the next episode boundary), pitch.load_run
// (runs::read_run of a run directory), Run (metrics columns, summary, Q tables as numpy views,
// the greedy path) and pitch.render_run (report::render_run).
#include <algorithm>
#include <chrono>
#include <csignal>
#include <map>
#include <memory>
#include <optional>
#include <string>

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include "learning/algorithm.h"
#include "learning/learner_defaults.h"
#include "learning/names.h"
#include "learning/table_file.h"
#include "tools/python/bindings.h"
#include "tools/python/world_args.h"
#include "tools/report/run_render.h"
#include "tools/runs/experiment.h"
#include "tools/runs/output_files.h"
#include "tools/runs/request.h"
#include "tools/runs/run_reader.h"
#include "tools/runs/state_visits_file.h"
#include "tools/runs/train_job.h"

namespace py = pybind11;

namespace pitch::python {
namespace {

/// A finished run directory with its Q tables loaded on demand (kept for the views).
class Run {
 public:
  explicit Run(const std::filesystem::path& dir) : files_(runs::read_run(dir)) {}

  const runs::RunFiles& files() const { return files_; }

  py::dict metrics() const {
    py::dict out;
    for (const auto& name : files_.metrics.names) {
      const auto& col = files_.metrics.columns.at(name);
      out[py::str(name)] = py::array_t<double>(static_cast<py::ssize_t>(col.size()), col.data());
    }
    return out;
  }

  py::object summary() const {
    return py::module_::import("json").attr("loads")(files_.summary.dump());
  }

  /// Table `name` (default q.qtable) as a read-only states x actions float32 view.
  py::array q_table(py::object self, const std::string& name) {
    auto it = tables_.find(name);
    if (it == tables_.end()) {
      const auto path = files_.dir / name;
      if (!std::filesystem::exists(path))
        throw runs::InputError(path.string() + ": no such table in the run");
      auto table = std::make_unique<learning::QTable>(
          learning::load_q_table(path, static_cast<std::uint32_t>(files_.result.states),
                                 static_cast<std::uint32_t>(files_.result.actions)));
      it = tables_.emplace(name, std::move(table)).first;
    }
    const learning::QTable& q = *it->second;
    const auto states = static_cast<py::ssize_t>(files_.result.states);
    const auto actions = static_cast<py::ssize_t>(files_.result.actions);
    py::array view(py::dtype::of<float>(), {states, actions},
                   {actions * static_cast<py::ssize_t>(sizeof(float)),
                    static_cast<py::ssize_t>(sizeof(float))},
                   q.data(), self);
    py::detail::array_proxy(view.ptr())->flags &= ~py::detail::npy_api::NPY_ARRAY_WRITEABLE_;
    return view;
  }

  /// The decisions made in each state by the actors on table `name` (its .visits.csv), as a
  /// uint64 array of one count per state.
  py::array_t<std::uint64_t> state_visits(const std::string& name) const {
    const auto path = files_.dir / runs::state_visits_name(name);
    if (!std::filesystem::exists(path))
      throw runs::InputError(path.string() + ": no state visits in the run (for table " + name +
                             ")");
    const auto visits = runs::read_state_visits(path, files_.result.states);
    py::array_t<std::uint64_t> out(static_cast<py::ssize_t>(files_.result.states));
    std::fill_n(out.mutable_data(), out.size(), std::uint64_t{0});
    for (const auto& [s, n] : visits) out.mutable_data()[s] = n;
    return out;
  }

  py::object greedy_path() const {
    if (const auto* g = std::get_if<runs::GridworldResult>(&files_.result.kind)) {
      py::array_t<int> cells({static_cast<py::ssize_t>(g->greedy_path.size()), py::ssize_t{2}});
      auto out = cells.mutable_unchecked<2>();
      for (std::size_t i = 0; i < g->greedy_path.size(); ++i) {
        out(static_cast<py::ssize_t>(i), 0) = g->greedy_path[i][0];
        out(static_cast<py::ssize_t>(i), 1) = g->greedy_path[i][1];
      }
      return cells;
    }
    if (const auto* b = std::get_if<runs::BallFindingResult>(&files_.result.kind))
      return py::array_t<std::int64_t>(static_cast<py::ssize_t>(b->greedy_area_path.size()),
                                       b->greedy_area_path.data());
    throw runs::InputError(files_.dir.string() + ": a " + worlds::kind_name(files_.world.kind) +
                           " run has no greedy path");
  }

 private:
  runs::RunFiles files_;
  std::map<std::string, std::unique_ptr<learning::QTable>> tables_;
};

/// Prints "train NAME: done/total episodes" to sys.stderr at most every 0.2 s, and at the end.
class StderrProgress {
 public:
  explicit StderrProgress(std::string name) : name_(std::move(name)) {}
  void operator()(std::int64_t done, std::int64_t total) {
    const auto now = std::chrono::steady_clock::now();
    if (done < total && now - last_ < std::chrono::milliseconds(200)) return;
    last_ = now;
    const std::string line = "\rtrain " + name_ + ": " + std::to_string(done) + "/" +
                             std::to_string(total) + " episodes" + (done == total ? "\n" : "");
    py::module_::import("sys").attr("stderr").attr("write")(line);
  }

 private:
  std::string name_;
  std::chrono::steady_clock::time_point last_{};
};

std::unique_ptr<Run> train(const std::string& path, const std::optional<std::string>& algo,
                           std::optional<std::int64_t> episodes, std::optional<std::int64_t> seed,
                           const std::optional<std::string>& out, const py::object& progress,
                           std::optional<std::int64_t> checkpoint_every,
                           const std::optional<std::string>& record_episodes,
                           std::optional<std::int64_t> placements, const py::object& overrides,
                           const py::kwargs& kwargs) {
  // The CLI's request (runs::plan_train): the same overrides, limits and default directory, so
  // config.yaml and metrics.csv are the CLI's for the same arguments.
  runs::TrainRequest request;
  request.world.world = path;
  request.world.sets = override_assignments(overrides, kwargs);
  request.world.algo = algo;
  request.world.episodes = episodes;
  request.world.seed = seed;
  request.world.placements = placements;
  request.record_episodes = record_episodes;
  request.checkpoint_every = checkpoint_every;
  if (out) request.out = *out;
  // manifest.json's command line is what the run reader takes the recorded episodes from.
  request.command = "pitch.train(" + path + ")" +
                    (record_episodes ? " --record-episodes " + *record_episodes : "");
  runs::TrainPlan plan = runs::plan_train(request);
  const worlds::World& world = plan.world;
  runs::TrainJob& job = plan.job;

  // Progress and stop requests run with the GIL; a Python exception in either (Ctrl-C's
  // KeyboardInterrupt from PyErr_CheckSignals, or one raised by a progress callable) becomes a
  // stop request: the trainer checkpoints at this episode boundary, then it is re-raised.
  std::optional<py::error_already_set> pending;
  StderrProgress printer(world.name);
  job.progress = [&](std::int64_t done, std::int64_t total, const std::string& note) {
    py::gil_scoped_acquire gil;
    if (pending) return;
    try {
      if (progress.is_none() || (py::isinstance<py::bool_>(progress) && !progress.cast<bool>()))
        return;
      if (py::isinstance<py::bool_>(progress))
        printer(done, total);
      else
        progress(done, total, note);
    } catch (py::error_already_set& e) {
      pending.emplace(std::move(e));
    }
  };
  job.stop = [&]() -> int {
    py::gil_scoped_acquire gil;
    if (!pending && PyErr_CheckSignals() != 0) pending.emplace();
    return pending ? SIGINT : 0;
  };
  try {
    {
      py::gil_scoped_release release;
      runs::run_train(plan);
    }
    if (pending) {  // raised during the last episode: the run is complete, still re-raise it
      pending->restore();
      throw py::error_already_set();
    }
  } catch (const runs::Interrupted& e) {
    if (pending) {
      if (pending->matches(PyExc_KeyboardInterrupt)) {
        PyErr_SetString(PyExc_KeyboardInterrupt, e.what());
        throw py::error_already_set();
      }
      pending->restore();
      throw py::error_already_set();
    }
    throw;
  }
  return std::make_unique<Run>(job.out);
}

std::string episodes_text(const py::object& episodes) {
  if (episodes.is_none()) return "";
  if (py::isinstance<py::str>(episodes)) return episodes.cast<std::string>();
  std::string out;
  for (const auto& e : episodes) {
    if (!out.empty()) out += ",";
    out += py::str(e).cast<std::string>();
  }
  return out;
}

}  // namespace

void bind_runs(py::module_& m) {
  py::class_<Run>(m, "Run", "A finished run directory (pitch.train, pitch.load_run).")
      .def_property_readonly("path", [](const Run& r) { return r.files().dir.string(); })
      .def_property_readonly("metric_columns", &Run::metrics,
                             "metrics.csv as a dict of column name -> float64 numpy array.")
      .def_property_readonly(
          "metrics",
          [](const Run& r) {
            return py::module_::import("pitch.tables").attr("metrics_table")(r.metrics());
          },
          "metrics.csv as a pandas DataFrame when pandas is importable, else metric_columns.")
      .def_property_readonly("summary", &Run::summary, "summary.json as a dict.")
      .def_property_readonly("kind",
                             [](const Run& r) { return worlds::kind_name(r.files().world.kind); })
      .def_property_readonly("world_name", [](const Run& r) { return r.files().world.name; })
      .def(
          "q_table",
          [](py::object self, const std::string& name) {
            return self.cast<Run&>().q_table(self, name);
          },
          py::arg("name") = "q.qtable",
          "The learned Q table as a read-only (states, actions) float32 view (no copy).")
      .def("state_visits", &Run::state_visits, py::arg("name") = "q.qtable",
           "Decisions made in each state by the actors on table `name` (its .visits.csv), as "
           "a (states,) uint64 array.")
      .def("greedy_path", &Run::greedy_path,
           "The greedy path after training: gridworld cells (n, 2) [row, col], ball-finding "
           "areas (n,).");
  m.def(
      "load_run", [](const std::string& path) { return std::make_unique<Run>(path); },
      py::arg("path"), "Reads a run directory written by `pitch train` or pitch.train.");
  m.def("train", &train, py::arg("world_path"), py::kw_only(), py::arg("algo") = py::none(),
        py::arg("episodes") = py::none(), py::arg("seed") = py::none(), py::arg("out") = py::none(),
        py::arg("progress") = true, py::arg("checkpoint_every") = py::none(),
        py::arg("record_episodes") = py::none(), py::arg("placements") = py::none(),
        py::arg("overrides") = py::none(), "Trains like `pitch train` and returns the Run.");
  m.def(
      "render_run",
      [](const py::object& run, const py::object& episodes, const std::optional<std::string>& out) {
        const std::string dir = py::isinstance<Run>(run)
                                    ? run.cast<const Run&>().files().dir.string()
                                    : py::str(run).cast<std::string>();
        report::RenderRunOptions o;
        o.episodes = episodes_text(episodes);
        if (out) {  // the output-directory rule's refusal, as pitch render --out (not an OSError)
          if (const std::string why = runs::output_dir_problem(*out, "images"); !why.empty())
            throw runs::InputError(*out + ": " + why);
          o.out = *out;
        }
        std::vector<std::string> files;
        {
          py::gil_scoped_release release;
          for (const auto& f : report::render_run(dir, o)) files.push_back(f.string());
        }
        return files;
      },
      py::arg("run"), py::arg("episodes") = py::none(), py::arg("out") = py::none(),
      "Draws a run's recorded episodes (e.g. episodes=[1, 10, 20]) and greedy path to PNGs; "
      "returns the files.");
}

}  // namespace pitch::python
