#include "tools/report/report_data.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

#include "tools/runs/errors.h"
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

bool contains_any(const std::string& s, std::initializer_list<const char*> words) {
  for (const char* w : words)
    if (s.find(w) != std::string::npos) return true;
  return false;
}

}  // namespace

bool converged(const ReportRun& run) {
  const BallFindingResult* b = ball_finding(run);
  return b && b->converged_episode.has_value();
}

double final_mean(const std::vector<double>& column) {
  if (column.empty()) return std::numeric_limits<double>::quiet_NaN();
  const std::size_t n = std::max<std::size_t>(1, column.size() / 10);
  double s = 0.0;
  for (std::size_t i = column.size() - n; i < column.size(); ++i) s += column[i];
  return s / static_cast<double>(n);
}

double figure_value(const ReportRun& run, const Figure& f) {
  const RunResult& result = run.files.result;
  const auto episodes = static_cast<double>(result.episodes);
  if (f.name == "seconds_to_convergence") {
    if (episodes <= 0.0) return std::numeric_limits<double>::quiet_NaN();
    const double until =
        converged(run) ? static_cast<double>(*ball_finding(run)->converged_episode) : episodes;
    return result.wall_seconds * std::min(until, episodes) / episodes;
  }
  if (!f.from_summary) {
    const std::string col = f.name.substr(std::string("final ").size());
    if (!run.metrics.columns.count(col)) return std::numeric_limits<double>::quiet_NaN();
    return final_mean(run.metrics.columns.at(col));
  }
  if (f.name == "converged_episode" && ball_finding(run) && !converged(run)) return episodes + 1.0;
  // The other figures by their summary.json name, as the kind registry names them.
  const auto& s = run.files.summary;
  if (!s.contains(f.name) || !s[f.name].is_number())
    return std::numeric_limits<double>::quiet_NaN();
  return s[f.name].get<double>();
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
    auto e = std::find_if(out.begin(), out.end(), [&](const auto& x) { return x.kind == kind; });
    if (e == out.end()) e = out.insert(out.end(), ReportExperiment{kind, {}, {}, {}, {}, false});
    auto c = std::find_if(e->configs.begin(), e->configs.end(),
                          [&](const auto& x) { return x.label == r.config; });
    if (c == e->configs.end()) c = e->configs.insert(e->configs.end(), {r.config, r.values, {}});
    c->runs.push_back(&r);
    for (const auto& [k, v] : r.values)
      if (std::find(e->factors.begin(), e->factors.end(), k) == e->factors.end())
        e->factors.push_back(k);
  }
  for (ReportExperiment& e : out) {
    // Curves: the metrics columns every run has, in a preferred order, then any rate/ratio.
    std::set<std::string> common;
    bool first = true;
    for (const auto& c : e.configs)
      for (const ReportRun* r : c.runs) {
        std::set<std::string> names(r->metrics.names.begin(), r->metrics.names.end());
        if (first) common = names;
        std::set<std::string> keep;
        for (const auto& n : common)
          if (names.count(n)) keep.insert(n);
        common = keep;
        first = false;
      }
    const std::vector<std::string> preferred = {"goal_rate",
                                                "goal",
                                                "goals",
                                                "possession_ratio_home",
                                                "possession_ratio_away",
                                                "steal_ratio_home",
                                                "steal_ratio_away",
                                                "steps",
                                                "greedy_steps",
                                                "return",
                                                "success"};
    for (const auto& p : preferred)
      if (common.count(p)) e.curves.push_back(p);
    for (const auto& n : common)
      if (contains_any(n, {"rate", "ratio", "goal"}) &&
          std::find(e.curves.begin(), e.curves.end(), n) == e.curves.end())
        e.curves.push_back(n);
    // Figures: the primary curve's final value first, then convergence, then the others; which
    // way is better comes from the kind's descriptor (tools/runs/kinds.h), never from the name.
    const ReportRun& any = *e.configs.front().runs.front();
    const worlds::ExperimentKind kind = any.files.world.kind;
    for (std::size_t i = 0; i < e.curves.size(); ++i)
      if (i == 0 || contains_any(e.curves[i], {"rate", "ratio", "goal", "return"}))
        if (const auto lower = runs::lower_is_better(kind, e.curves[i]))
          e.figures.push_back({"final " + e.curves[i], *lower, false});
    e.has_convergence = ball_finding(any) != nullptr;
    std::vector<Figure> summary_figures;
    if (e.has_convergence) summary_figures.push_back({"converged_episode", true, true});
    for (const char* k :
         {"greedy_steps", "goal_rate_greedy", "goal_rate_random", "goal_rate_scripted",
          "epoch_success_share", "wall_seconds", "decisions_per_second"})
      if (any.files.summary.contains(k) && any.files.summary[k].is_number())
        if (const auto lower = runs::lower_is_better(kind, k))
          summary_figures.push_back({k, *lower, true});
    if (e.has_convergence) summary_figures.push_back({"seconds_to_convergence", true, false});
    e.figures.insert(e.figures.begin() + (e.figures.empty() ? 0 : 1), summary_figures.begin(),
                     summary_figures.end());
    // The goal rate of the learned greedy policy over evaluation episodes is the figure that
    // matters for the shooter (training episodes explore): make it the primary one.
    const auto greedy = std::find_if(e.figures.begin(), e.figures.end(),
                                     [](const Figure& f) { return f.name == "goal_rate_greedy"; });
    if (greedy != e.figures.end()) std::rotate(e.figures.begin(), greedy, greedy + 1);
  }
  return out;
}

}  // namespace pitch::report
