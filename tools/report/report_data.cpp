#include "tools/report/report_data.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tools/runs/errors.h"
#include "tools/runs/figure_values.h"
#include "tools/runs/kinds.h"
#include "tools/runs/output_files.h"

namespace pitch::report {

using namespace pitch::runs;  // NOLINT(google-build-using-namespace): the run files read here
namespace {

namespace fs = std::filesystem;

ReportRun read_one(const fs::path& dir, const std::string& id) {
  ReportRun r;
  r.id = id;
  r.files = read_run(dir);
  r.metrics = r.files.metrics;
  return r;
}

/// The ball-finding figures of a run, or null for another kind.
const BallFindingResult* ball_finding(const ReportRun& run) {
  return std::get_if<BallFindingResult>(&run.files.result.kind);
}

}  // namespace

bool converged(const ReportRun& run) {
  const BallFindingResult* b = ball_finding(run);
  return b && b->converged_episode.has_value();
}

double final_mean(const std::vector<double>& column) {
  return runs::final_mean(column);
}

runs::FigureReading reading_of(const ReportRun& run, const Figure& f) {
  return runs::figure_reading(run.files, f.name);
}

double figure_value(const ReportRun& run, const Figure& f) {
  return runs::ranked_value(reading_of(run, f), f.lower_is_better);
}

std::string value_words(double v, const Figure& f) {
  if (std::isnan(v)) return "--";
  if (std::isinf(v)) return f.censored ? "not reached" : "failed";
  return "";
}

std::vector<ReportRun> load_report_runs(const std::vector<fs::path>& inputs,
                                        std::vector<std::string>& warnings) {
  std::vector<ReportRun> runs;
  for (const fs::path& in : inputs) {
    if (fs::is_regular_file(in / "index.json")) {
      const nlohmann::json index = read_json(in / "index.json");
      if (!index.contains("jobs") || !index["jobs"].is_array())
        throw runs::InputError((in / "index.json").string() + ": not a sweep index (no jobs list)");
      for (const auto& job : index["jobs"]) {
        try {
          if (job.at("status").get<std::string>() != "done") {
            warnings.push_back(in.string() + ": job " + job.at("id").get<std::string>() + " is " +
                               job.at("status").get<std::string>() + ", left out");
            continue;
          }
          const std::string id = job.at("id").get<std::string>();
          check_path_name(id, (in / "index.json").string() + ": job id");
          if (job.at("dir").get<std::string>() != "runs/" + id)
            throw runs::InputError((in / "index.json").string() + ": job " + id + ": /dir " +
                                   job.at("dir").dump() + " is not runs/" + id);
          ReportRun r = read_one(in / "runs" / id, id);
          r.config = job.at("config").get<std::string>();
          r.problem = index.contains("sweep") && index["sweep"].is_string()
                          ? index["sweep"].get<std::string>()
                          : in.filename().string();
          for (const auto& [k, v] : job.at("values").items()) r.values[k] = v.get<std::string>();
          runs.push_back(std::move(r));
        } catch (const nlohmann::json::exception& e) {
          throw runs::InputError((in / "index.json").string() +
                                 ": malformed job entry: " + e.what());
        }
      }
    } else if (fs::exists(in / "summary.json") || fs::exists(in / "manifest.json")) {
      // A run directory, or what is left of one: read_run says precisely what is wrong.
      ReportRun r = read_one(in, in.filename().string());
      const std::string algo = r.files.result.algo;
      r.values = {{"algo", algo}, {"world", r.files.world.name}};
      r.config = algo + "_" + r.files.world.name;
      runs.push_back(std::move(r));
    } else {
      throw runs::InputError(in.string() +
                             ": not a run directory (no summary.json) or a sweep "
                             "directory (no index.json)");
    }
  }
  if (runs.empty()) throw runs::InputError("no finished runs in the inputs");
  return runs;
}

std::vector<ReportExperiment> group_runs(const std::vector<ReportRun>& runs) {
  std::vector<ReportExperiment> out;
  for (const ReportRun& r : runs) {
    const std::string kind = worlds::kind_name(r.files.world.kind);
    auto e = std::find_if(out.begin(), out.end(),
                          [&](const auto& x) { return x.kind == kind && x.problem == r.problem; });
    if (e == out.end())
      e = out.insert(out.end(), ReportExperiment{kind, r.problem, {}, {}, {}, {}});
    auto c = std::find_if(e->configs.begin(), e->configs.end(),
                          [&](const auto& x) { return x.label == r.config; });
    if (c == e->configs.end()) c = e->configs.insert(e->configs.end(), {r.config, r.values, {}});
    c->runs.push_back(&r);
    for (const auto& [k, v] : r.values)
      if (std::find(e->factors.begin(), e->factors.end(), k) == e->factors.end())
        e->factors.push_back(k);
  }
  for (ReportExperiment& e : out) {
    // Which curves and figures, and which way each is better, come from the kind's descriptor
    // (tools/runs/kinds.h); a curve or figure the runs do not all have is left out.
    const ReportRun& any = *e.configs.front().runs.front();
    const KindSpec& spec = kind_spec(any.files.world.kind);
    const auto every_run_has_column = [&](const std::string& col) {
      for (const auto& c : e.configs)
        for (const ReportRun* r : c.runs)
          if (!r->metrics.columns.count(col)) return false;
      return true;
    };
    for (const std::string& col : spec.curves)
      if (every_run_has_column(col)) e.curves.push_back(col);
    const std::string final_prefix = "final ";
    for (const std::string& name : spec.compared) {
      const bool from_metrics = name.rfind(final_prefix, 0) == 0;
      const std::string base = from_metrics ? name.substr(final_prefix.size()) : name;
      if (from_metrics && !every_run_has_column(base)) continue;
      const FigureSpec* f = figure_spec(spec.kind, base);
      if (!f) throw std::logic_error("kinds.cpp: compared figure without a descriptor: " + name);
      if (name == "decisions_to_convergence" && !every_run_has_column("env_steps")) continue;
      if (!from_metrics && !f->derived &&
          !(any.files.summary.contains(name) &&
            (any.files.summary[name].is_number() || any.files.summary[name].is_null())))
        continue;
      // A profile of "final X" would repeat that of X: only summary figures get one.
      e.figures.push_back({name, f->lower_is_better, !from_metrics && !f->derived, f->censored,
                           f->wall_clock, f->baseline, f->profile && !from_metrics, f->threshold});
    }
    if (e.figures.empty())
      throw runs::InputError(any.files.dir.string() + ": no figure of kind '" + spec.name +
                             "' to compare");
  }
  return out;
}

}  // namespace pitch::report
