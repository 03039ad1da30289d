#include "tools/report/report_images.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "agents/area_grid.h"
#include "learning/rng.h"
#include "learning/table_file.h"
#include "render/palette.h"
#include "render/render.h"
#include "tools/report/png_file.h"
#include "tools/report/report_kinds.h"
#include "tools/report/run_render.h"
#include "tools/runs/errors.h"
#include "tools/runs/kinds.h"
#include "tools/runs/output_files.h"
#include "tools/runs/trajectory_file.h"
#include "tools/stats/bootstrap.h"
#include "tools/stats/stats.h"

namespace pitch::report {

using namespace pitch::runs;  // NOLINT(google-build-using-namespace): the run files read here
namespace {

namespace fs = std::filesystem;

std::string axis_title(const std::string& column) {
  if (column == "steps") return "decisions to reach the ball in the episode";
  if (column == "greedy_steps") return "greedy path length (decisions)";
  if (column == "success") return "success (share of seeds)";
  if (column == "converged_episode") return "converged episode (episodes)";
  if (column == "decisions_to_convergence")
    return "decisions to convergence (environment steps spent)";
  if (column.rfind("episode_duration", 0) == 0) {
    std::string s = column;
    std::replace(s.begin(), s.end(), '_', ' ');
    return s + " (s of play)";
  }
  if (column == "goal_difference" || column == "goals_home" || column == "goals_away")
    return column == "goal_difference"
               ? "goal difference (goals per match, home - away)"
               : column.substr(0, 5) + " " + column.substr(6) + " (goals per match)";
  if (column.find("ratio") != std::string::npos || column.find("share") != std::string::npos) {
    std::string s = column;
    std::replace(s.begin(), s.end(), '_', ' ');
    return s + " (share of the match)";
  }
  std::string s = column;
  std::replace(s.begin(), s.end(), '_', ' ');
  return s;
}

agents::AreaGrid grid_of(const worlds::World& w) {
  return agents::make_area_grid(w.sim.field, w.ball_finding.grid);
}

}  // namespace

namespace {

/// One run's values of a column as a curve reads them: per episode, the ranked value (a
/// failure as the worst) or, over a moving window, the mean of the measured values.
struct RunCurveReader {
  const runs::KindSpec* kind = &runs::experiment_kinds().front();  // none
  std::string column;
  std::size_t window = 1;
  double missing = std::numeric_limits<double>::quiet_NaN();
  bool failures_ranked = false;
  bool lower_better = true;
  std::vector<double> sums;
  std::vector<std::size_t> counts;

  /// Phase: each run's value at episode index i (runs without one left out).
  std::vector<double> values_at(const ReportConfig& c, std::size_t i) {
    std::vector<double> xs;
    for (std::size_t k = 0; k < c.runs.size(); ++k) {
      const auto& col = c.runs[k]->metrics.at(column);
      if (window == 1 || failures_ranked) {
        const runs::FigureReading x = runs::column_reading(*kind, column, col[i]);
        if (x.state != runs::ValueState::kAbsent) xs.push_back(runs::ranked_value(x, lower_better));
        continue;
      }
      // Measured values of episodes i - window + 1 .. i (a window never mixes in "missing").
      if (!(col[i] == missing)) {
        sums[k] += col[i];
        ++counts[k];
      }
      if (i >= window && !(col[i - window] == missing)) {
        sums[k] -= col[i - window];
        --counts[k];
      }
      if (counts[k] > 0) xs.push_back(sums[k] / static_cast<double>(counts[k]));
    }
    return xs;
  }
};

/// Phase: the point and band of one episode over seeds (mean, or the median when failures
/// are ranked), 200 seeded resamples; a band end among the failures is drawn at the episode's
/// worst (or best) measured value. Not finite when half the runs or more failed.
stats::Estimate episode_point(const std::vector<double>& xs, std::size_t i, bool median) {
  stats::BootstrapOptions o;
  o.resamples = 200;
  o.seed = learning::derive_seed(0x5EED, i);
  stats::Estimate m = stats::bootstrap(
      xs,
      median ? +[](std::span<const double> v) { return stats::median(v); }
             : +[](std::span<const double> v) { return stats::mean(v); },
      o);
  if (!std::isfinite(m.value)) return m;
  double worst = m.value, best = m.value;
  for (double x : xs)
    if (std::isfinite(x)) worst = std::max(worst, x), best = std::min(best, x);
  if (!std::isfinite(m.ci.hi)) m.ci.hi = worst;
  if (!std::isfinite(m.ci.lo)) m.ci.lo = best;
  return m;
}

/// The band of one configuration.
CurveBand config_band(const ReportConfig& c, const std::string& column) {
  CurveBand b;
  b.config = c.label;
  std::size_t n = std::numeric_limits<std::size_t>::max();
  bool budget = true, hours = !c.runs.empty();
  for (const ReportRun* r : c.runs) {
    n = std::min(n, r->metrics.at(column).size());
    budget = budget && r->metrics.columns.count("env_steps");
    hours = hours && r->metrics.columns.count("simulated_hours");
  }
  // Each run's trailing moving average over the kind's window (1: the episodes as they are).
  // A failure (greedy_steps -1: the greedy path loops or never reaches the ball) is the worst
  // value of its episode (runs::column_reading), never left out: such a column is drawn as the
  // median over seeds with failures ranked last, and an episode where half the runs or more
  // failed has no point.
  RunCurveReader reader;
  if (!c.runs.empty()) reader.kind = &runs::kind_spec(c.runs.front()->files.world.kind);
  reader.column = column;
  reader.window =
      c.runs.empty() ? 1 : static_cast<std::size_t>(std::max(1, reader.kind->curve_window));
  reader.missing = runs::missing_value(reader.kind->kind, column);
  reader.failures_ranked = !std::isnan(reader.missing);
  reader.lower_better = runs::lower_is_better(reader.kind->kind, column).value_or(true);
  reader.sums.assign(c.runs.size(), 0.0);
  reader.counts.assign(c.runs.size(), 0);
  b.failures_ranked = reader.failures_ranked;
  std::vector<double> spent(c.runs.size(), 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::vector<double> xs = reader.values_at(c, i);
    if (budget)
      for (std::size_t k = 0; k < c.runs.size(); ++k)
        spent[k] += c.runs[k]->metrics.at("env_steps")[i];
    if (xs.empty()) continue;
    const stats::Estimate m = episode_point(xs, i, b.failures_ranked);
    if (!std::isfinite(m.value)) continue;  // half or more failed: no point
    b.episode.push_back(static_cast<double>(i + 1));
    b.mean.push_back(m.value);
    b.lower.push_back(m.ci.lo);
    b.upper.push_back(m.ci.hi);
    if (budget) b.env_steps.push_back(stats::mean(spent));
    if (hours) {
      std::vector<double> h;
      for (const ReportRun* r : c.runs) h.push_back(r->metrics.at("simulated_hours")[i]);
      b.simulated_hours.push_back(stats::mean(h));
    }
  }
  return b;
}

}  // namespace

std::vector<CurveBand> curve_bands(const ReportExperiment& e, const std::string& column) {
  std::vector<CurveBand> out;
  for (const ReportConfig& c : e.configs) out.push_back(config_band(c, column));
  return out;
}

namespace {

/// One run's trailing moving average of `col` over `window` episodes (a "missing" value never
/// averaged in; NaN while the window holds no measured value).
std::vector<double> trailing_average(const std::vector<double>& col, std::size_t window,
                                     double missing) {
  std::vector<double> out(col.size(), std::numeric_limits<double>::quiet_NaN());
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = 0; i < col.size(); ++i) {
    if (!(col[i] == missing)) sum += col[i], ++count;
    if (i >= window && !(col[i - window] == missing)) sum -= col[i - window], --count;
    if (count > 0) out[i] = sum / static_cast<double>(count);
  }
  return out;
}

/// One run's position on the axis after each episode; empty when the run has no such column.
std::vector<double> axis_of(const ReportRun& run, CurveAxis axis, std::size_t n) {
  std::vector<double> x;
  if (axis == CurveAxis::kEpisodes) {
    for (std::size_t i = 0; i < n; ++i) x.push_back(static_cast<double>(i + 1));
    return x;
  }
  const char* name = axis == CurveAxis::kSimulatedHours ? "simulated_hours" : "env_steps";
  const auto it = run.metrics.columns.find(name);
  if (it == run.metrics.columns.end() || it->second.size() < n) return x;
  double spent = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    x.push_back(axis == CurveAxis::kSimulatedHours ? it->second[i] : (spent += it->second[i]));
  return x;
}

}  // namespace

std::vector<SeedCurves> seed_curves(const ReportExperiment& e, const std::string& column,
                                    CurveAxis axis) {
  std::vector<SeedCurves> out;
  for (const ReportConfig& c : e.configs) {
    SeedCurves sc;
    sc.config = c.label;
    if (c.runs.empty()) {
      out.push_back(std::move(sc));
      continue;
    }
    const runs::KindSpec& kind = runs::kind_spec(c.runs.front()->files.world.kind);
    const auto window = static_cast<std::size_t>(std::max(1, kind.curve_window));
    const double missing = runs::missing_value(kind.kind, column);
    std::size_t n = std::numeric_limits<std::size_t>::max();
    for (const ReportRun* r : c.runs) n = std::min(n, r->metrics.at(column).size());
    std::vector<std::vector<double>> ys, xs;
    for (const ReportRun* r : c.runs) {
      std::vector<double> x = axis_of(*r, axis, n);
      if (x.size() != n) continue;  // no such axis in this run
      xs.push_back(std::move(x));
      ys.push_back(trailing_average(r->metrics.at(column), window, missing));
    }
    const std::size_t stride = std::max<std::size_t>(1, n / 1500);
    sc.run_x.resize(xs.size());
    sc.run_y.resize(xs.size());
    std::vector<std::size_t> points;
    for (std::size_t i = 0; i < n && !xs.empty(); i += stride) points.push_back(i);
    if (!points.empty() && points.back() + 1 != n) points.push_back(n - 1);
    for (const std::size_t i : points) {
      std::vector<double> v, at;
      for (std::size_t k = 0; k < xs.size(); ++k) {
        if (std::isnan(ys[k][i])) continue;
        sc.run_x[k].push_back(xs[k][i]);
        sc.run_y[k].push_back(ys[k][i]);
        v.push_back(ys[k][i]);
        at.push_back(xs[k][i]);
      }
      if (!v.empty()) {
        stats::BootstrapOptions o;
        o.resamples = 200;
        o.seed = learning::derive_seed(0x1C0, i);
        const stats::Estimate m = stats::bootstrap(
            v, +[](std::span<const double> s) { return stats::iqm(s); }, o);
        sc.x.push_back(stats::mean(at));
        sc.iqm.push_back(m.value);
        sc.lower.push_back(std::isfinite(m.ci.lo) ? m.ci.lo : m.value);
        sc.upper.push_back(std::isfinite(m.ci.hi) ? m.ci.hi : m.value);
      }
    }
    // The benchmarks of this configuration's runs (their kick-offs and pass), not the
    // experiment's.
    for (const runs::CurveReference& ref : kind.curve_references) {
      if (ref.column != column) continue;
      std::vector<double> v;
      for (const ReportRun* run : c.runs) {
        const auto it = run->files.summary.find(ref.figure);
        if (it != run->files.summary.end() && it->is_number()) v.push_back(it->get<double>());
      }
      if (!v.empty()) sc.references.emplace_back(ref.label, stats::mean(v));
    }
    out.push_back(std::move(sc));
  }
  return out;
}

namespace {

/// Keepaway's curve (seed_curves) into `plot`: per configuration its seeds as thin lines, its
/// IQM band and its benchmark lines in shades of its colour.
void add_seed_curves(render::LinePlot& plot, const ReportExperiment& e, const std::string& column,
                     CurveAxis axis) {
  const std::vector<SeedCurves> curves = seed_curves(e, column, axis);
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
  for (const SeedCurves& sc : curves)
    for (const auto& xs : sc.run_x)
      for (double x : xs) x0 = std::min(x0, x), x1 = std::max(x1, x);
  const bool named = curves.size() > 1;
  for (std::size_t ci = 0; ci < curves.size(); ++ci) {
    const SeedCurves& sc = curves[ci];
    const render::Color colour = render::palette(static_cast<int>(ci));
    for (std::size_t k = 0; k < sc.run_x.size(); ++k) {
      render::Series s;
      s.x = sc.run_x[k];
      s.y = sc.run_y[k];
      s.color = render::mix(colour, render::rgb(0xffffff), 0.55);
      s.width_px = 0.8;
      plot.series.push_back(std::move(s));
    }
    render::Series band;
    const bool bare = e.factors.size() == 1 && e.configs[ci].values.count(e.factors.front()) &&
                      e.configs[ci].values.at(e.factors.front()) == sc.config;
    band.label = (bare ? e.factors.front() + " = " : std::string()) + sc.config +
                 ": IQM (n=" + std::to_string(sc.run_x.size()) + ")";
    band.x = sc.x;
    band.y = sc.iqm;
    band.lower = sc.lower;
    band.upper = sc.upper;
    band.color = colour;
    plot.series.push_back(std::move(band));
    if (!(x0 < x1)) continue;
    for (std::size_t k = 0; k < sc.references.size(); ++k) {
      const auto& [label, y] = sc.references[k];
      render::Series line;
      line.label = label + (named ? " [" + sc.config + "]" : std::string()) + " " +
                   runs::format_double(std::round(y * 100) / 100);
      line.x = {x0, x1};
      line.y = {y, y};
      // One configuration: the benchmarks in greys; several: in shades of each one's colour.
      const std::uint32_t greys[] = {0x333333, 0x777777, 0xAAAAAA};
      line.color =
          named ? render::mix(colour, render::rgb(0x000000), 0.15 + 0.25 * static_cast<double>(k))
                : render::rgb(greys[std::min(k, std::size(greys) - 1)]);
      line.width_px = 1.5;
      plot.series.push_back(std::move(line));
    }
  }
}

}  // namespace

void draw_curve(render::Renderer& r, const ReportExperiment& e, const std::string& column,
                const fs::path& path, CurveAxis axis) {
  render::LinePlot plot;
  const runs::KindSpec* kind =
      e.configs.empty() || e.configs.front().runs.empty()
          ? nullptr
          : &runs::kind_spec(e.configs.front().runs.front()->files.world.kind);
  const int window = kind ? std::max(1, kind->curve_window) : 1;
  const bool failures = !std::isnan(kind ? runs::missing_value(kind->kind, column)
                                         : std::numeric_limits<double>::quiet_NaN());
  const std::string against = axis == CurveAxis::kEpisodes         ? ", per episode"
                              : axis == CurveAxis::kSimulatedHours ? ", per simulated hour"
                                                                   : ", per environment step spent";
  plot.title = e.id() + ": " + axis_title(column) + against;
  // How the curve is made goes under the x axis, where there is room for it.
  const bool keepaway = kind && kind->kind == worlds::ExperimentKind::kKeepaway;
  const std::string how =
      keepaway ? std::to_string(window) +
                     "-episode moving average: each seed (thin), IQM and 95% CI over seeds"
      : failures   ? "median and 95% CI over seeds, a failed path ranked worst"
      : window > 1 ? std::to_string(window) + "-episode moving average, mean and 95% CI over seeds"
                   : "mean and 95% bootstrap CI over seeds";
  plot.x.title =
      (axis == CurveAxis::kEpisodes         ? std::string("episode")
       : axis == CurveAxis::kSimulatedHours ? std::string("hours of simulated play")
                                            : std::string("environment steps charged (every "
                                                          "copy that shares with the "
                                                          "evaluated table)")) +
      "; " + how;
  plot.y.title = axis_title(column);
  // The legend goes where the curves end up away from: a rising curve (higher is better) ends
  // in the top right, a falling one in the bottom right.
  if (kind && !runs::lower_is_better(kind->kind, column).value_or(true))
    plot.legend = render::Corner::kBottomRight;
  if (keepaway) {
    add_seed_curves(plot, e, column, axis);
    render_png(r, render::plot_scene(plot, 900, 540), path);
    return;
  }
  double lo = std::numeric_limits<double>::infinity(), hi = 0.0;
  for (const CurveBand& b : curve_bands(e, column)) {
    render::Series s;
    // A configuration named by the value of the one factor varied says which factor it is
    // ("lambda = 0.9", not "0.9").
    const bool bare = e.factors.size() == 1 && e.configs.size() > 0 &&
                      std::all_of(e.configs.begin(), e.configs.end(), [&](const auto& c) {
                        const auto it = c.values.find(e.factors.front());
                        return it != c.values.end() && it->second == c.label;
                      });
    s.label = (bare ? e.factors.front() + " = " : std::string()) + b.config + " (n=" +
              std::to_string(std::find_if(e.configs.begin(), e.configs.end(),
                                          [&](const auto& c) { return c.label == b.config; })
                                 ->runs.size()) +
              ")";
    s.x = axis == CurveAxis::kEpisodes         ? b.episode
          : axis == CurveAxis::kSimulatedHours ? b.simulated_hours
                                               : b.env_steps;
    if (s.x.size() != b.mean.size()) continue;  // no env_steps / simulated_hours column
    s.y = b.mean;
    s.lower = b.lower;
    s.upper = b.upper;
    for (double y : b.mean) {
      lo = std::min(lo, y);
      hi = std::max(hi, y);
    }
    plot.series.push_back(std::move(s));
  }
  // Fixed policies' figures as horizontal lines across the curves' extent (their mean over
  // every run of the experiment: the same evaluation kick-offs for every configuration).
  double x0 = std::numeric_limits<double>::infinity(), x1 = -x0;
  for (const render::Series& s : plot.series)
    for (double x : s.x) {
      x0 = std::min(x0, x);
      x1 = std::max(x1, x);
    }
  const std::uint32_t greys[] = {0x333333, 0x777777, 0xAAAAAA};
  std::size_t ref = 0;
  if (kind && x0 < x1)
    for (const runs::CurveReference& c : kind->curve_references) {
      if (c.column != column) continue;
      std::vector<double> v;
      for (const ReportConfig& config : e.configs)
        for (const ReportRun* run : config.runs) {
          const auto it = run->files.summary.find(c.figure);
          if (it != run->files.summary.end() && it->is_number()) v.push_back(it->get<double>());
        }
      if (v.empty()) continue;
      render::Series line;
      const double y = stats::mean(v);
      line.label = c.label + " " + runs::format_double(std::round(y * 100) / 100);
      line.x = {x0, x1};
      line.y = {y, y};
      line.color = render::rgb(greys[std::min(ref++, std::size(greys) - 1)]);
      line.width_px = 1.5;
      lo = std::min(lo, y);
      hi = std::max(hi, y);
      plot.series.push_back(std::move(line));
    }
  // Step counts fall by orders of magnitude early in training: a log axis shows the tail.
  if (column.find("steps") != std::string::npos && lo > 0.0 && hi / lo > 10.0) {
    plot.y.scale = render::AxisScale::kLog;
    plot.y.title += " (log scale)";
    for (auto& s : plot.series)
      for (double& v : s.lower) v = std::max(v, lo * 0.5);  // a band may reach below 0
  }
  render_png(r, render::plot_scene(plot, 900, 540), path);
}

std::vector<double> profile_sample(const ReportConfig& config, const Figure& f) {
  std::vector<double> xs;
  for (const ReportRun* run : config.runs) {
    // figure_value: a failure or a run that never got there is past every threshold.
    const double v = figure_value(*run, f);
    if (!std::isnan(v)) xs.push_back(v);
  }
  return xs;
}

std::vector<double> profile_thresholds(const ReportExperiment& e, const Figure& f) {
  std::vector<double> t;
  for (const ReportConfig& c : e.configs)
    for (double v : profile_sample(c, f))
      if (std::isfinite(v)) t.push_back(v);
  if (std::isfinite(f.threshold)) t.push_back(f.threshold);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

bool draw_performance_profile(render::Renderer& r, const ReportExperiment& e, const Figure& f,
                              const fs::path& path) {
  std::vector<double> taus = profile_thresholds(e, f);
  if (taus.empty()) return false;
  // A margin either side, so the first and last steps (and a threshold at the edge) show.
  const double pad = taus.size() > 1 ? 0.05 * (taus.back() - taus.front()) : 1.0;
  taus.insert(taus.begin(), taus.front() - pad);
  taus.push_back(taus.back() + pad);
  render::LinePlot plot;
  // Below kMinProfileBandRuns runs a bootstrap band covers most of [0, 1] and the bands of the
  // configurations overlap into blocks: such a profile is drawn as its steps with a dot at each.
  bool banded = true;
  for (const ReportConfig& c : e.configs)
    banded = banded && profile_sample(c, f).size() >= kMinProfileBandRuns;
  plot.title = e.id() + ": performance profile of " + f.name +
               (banded ? " (95% bootstrap band)"
                       : " (no band: under " + std::to_string(kMinProfileBandRuns) + " runs)");
  // The axis names the figure's unit (goal difference: goals per match, home - away).
  plot.x.title = axis_title(f.name) + (f.censored ? "; runs that never converged are never counted"
                                                  : "; failed runs are never counted");
  plot.y.title =
      f.lower_is_better ? "share of runs at or below the value" : "share of runs above the value";
  plot.y.min = 0.0;
  plot.y.max = 1.0;
  plot.legend = f.lower_is_better ? render::Corner::kBottomRight : render::Corner::kTopRight;
  // A profile is a step function: each share holds from its threshold to the next one.
  const auto steps = [&](const std::vector<double>& y, std::vector<double>& sx,
                         std::vector<double>& sy) {
    for (std::size_t i = 0; i < taus.size(); ++i) {
      if (i > 0) {
        sx.push_back(taus[i]);
        sy.push_back(y[i - 1]);
      }
      sx.push_back(taus[i]);
      sy.push_back(y[i]);
    }
  };
  for (const ReportConfig& c : e.configs) {
    const std::vector<double> xs = profile_sample(c, f);
    if (xs.empty()) continue;
    stats::BootstrapOptions o;
    o.resamples = 500;
    o.seed = 0x9F0F11E;
    const stats::ProfileEstimate p = stats::performance_profile_ci(xs, taus, f.lower_is_better, o);
    render::Series s;
    s.label = c.label + " (n=" + std::to_string(xs.size()) + ")";
    std::vector<double> unused;
    steps(p.share, s.x, s.y);
    if (banded) {
      steps(p.lower, unused, s.lower);
      unused.clear();
      steps(p.upper, unused, s.upper);
    } else {
      s.markers = true;
    }
    plot.series.push_back(std::move(s));
  }
  if (std::isfinite(f.threshold)) {
    render::Series line;
    std::ostringstream label;
    label << "threshold " << f.threshold;
    line.label = label.str();
    line.x = {f.threshold, f.threshold};
    line.y = {0.0, 1.0};
    line.color = render::Color{0.47f, 0.47f, 0.47f, 1.0f};
    line.width_px = 1.0;
    plot.series.push_back(std::move(line));
  }
  render_png(r, render::plot_scene(plot, 900, 540), path);
  return true;
}

bool draw_policy_map(render::Renderer& r, const ReportRun& run, const fs::path& path) {
  const worlds::World& w = run.files.world;
  if (!report_kind(w).area_maps) return false;
  const agents::AreaGrid grid = grid_of(w);
  const auto areas = static_cast<std::uint32_t>(grid.num_areas());
  const learning::AnyQTable q =
      learning::load_any_q_table(run.files.dir / "q.qtable", areas * areas, 5);
  const int ball = agents::area_of(grid, w.ball_finding.ball_position);
  std::vector<int> actions(static_cast<std::size_t>(grid.num_cells()), -1);
  for (int a = 0; a < grid.num_cells(); ++a) {
    const std::uint32_t s =
        static_cast<std::uint32_t>(a) * areas + static_cast<std::uint32_t>(ball);
    std::visit(
        [&](const auto& t) {
          const float* row = t.row(s);
          int best = 0;
          bool all_equal = true;
          for (int k = 1; k < 5; ++k) {
            if (row[k] != row[0]) all_equal = false;
            if (row[k] > row[best]) best = k;
          }
          actions[static_cast<std::size_t>(a)] = all_equal ? -1 : best;
        },
        q);
  }
  render::FieldStyle style;
  style.grid_cols = grid.cols;
  style.grid_rows = grid.rows;
  render::Scene scene = render::field_scene(w.sim, style);
  const render::GridLayout layout = render::field_grid(w.sim.field, grid.cols, grid.rows);
  render::add_policy_arrows(scene, layout, actions);
  render::add_ball(scene, w.ball_finding.ball_position, w.sim.ball.radius * 1.5);
  render::add_title(scene, "greedy action per cell, " + run.id + ", ball area " +
                               std::to_string(ball) + " (none: not learnt)");
  render_png(r, scene, path);
  return true;
}

bool draw_visit_heat_map(render::Renderer& r, const ReportConfig& config, const fs::path& path) {
  const worlds::World& w = config.runs.front()->files.world;
  if (!report_kind(w).area_maps) return false;
  const agents::AreaGrid grid = grid_of(w);
  // Every decision of every training episode, in the agent's area (runs' q.visits.csv).
  std::vector<double> visits(static_cast<std::size_t>(grid.num_cells()), 0.0);
  std::uint64_t decisions = 0;
  std::size_t seeds = 0;
  for (const ReportRun* run : config.runs) {
    const auto counts = runs::run_state_visits(run->files);
    if (counts.empty()) continue;
    ++seeds;
    for (const auto& [state, n] : counts) {
      decisions += n;
      const int a = agents::agent_area_of_state(grid, static_cast<std::uint32_t>(state));
      if (a >= 0 && a < grid.num_cells())
        visits[static_cast<std::size_t>(a)] += static_cast<double>(n);
    }
  }
  if (decisions == 0) return false;
  for (double& v : visits) v = v > 0.0 ? std::log10(v) : std::numeric_limits<double>::quiet_NaN();
  render::FieldStyle style;
  render::Scene scene = render::field_scene(w.sim, style);
  const render::GridLayout layout = render::field_grid(w.sim.field, grid.cols, grid.rows);
  render::HeatMapStyle hs;
  hs.label = "log10 decisions";
  render::add_heat_map(scene, layout, visits, hs);
  render::add_grid(scene, layout, render::rgb(0xffffff, 0.22));
  render::add_ball(scene, w.ball_finding.ball_position, w.sim.ball.radius * 1.5);
  render::add_title(scene, "visits " + config.label + ": " + std::to_string(decisions) +
                               " decisions of all training episodes, " + std::to_string(seeds) +
                               " seeds");
  render_png(r, scene, path);
  return true;
}

const ReportRun& representative_run(const ReportConfig& config, const Figure& primary) {
  std::vector<std::pair<double, std::size_t>> v;
  for (std::size_t i = 0; i < config.runs.size(); ++i) {
    const double x = figure_value(*config.runs[i], primary);
    v.push_back({std::isnan(x) ? std::numeric_limits<double>::infinity() : x, i});
  }
  std::stable_sort(v.begin(), v.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  return *config.runs[v[(v.size() - 1) / 2].second];
}

std::vector<fs::path> trajectory_images(const ReportRun& run, const fs::path& out_dir) {
  if (!report_kind(run.files.world).area_maps) return {};
  std::vector<fs::path> out;
  const fs::path images = run.files.dir / "images";
  for (const char* name : {"episodes_overlay.png", "greedy.png"}) {
    if (fs::is_regular_file(images / name)) {
      out.push_back(images / name);
    } else {
      RenderRunOptions o;
      o.out = out_dir;
      const auto written = render_run(run.files.dir, o);
      out.clear();
      for (const char* n : {"episodes_overlay.png", "greedy.png"})
        if (std::find(written.begin(), written.end(), out_dir / n) != written.end())
          out.push_back(out_dir / n);
      return out;
    }
  }
  return out;
}

}  // namespace pitch::report
