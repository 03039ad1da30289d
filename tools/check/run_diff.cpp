#include "tools/check/run_diff.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "tools/check/greedy_policy.h"
#include "tools/check/path_compare.h"
#include "tools/check/path_overlay.h"
#include "tools/report/report_kinds.h"
#include "tools/runs/errors.h"
#include "tools/runs/kinds.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_reader.h"
#include "worlds/sweep_loader.h"
#include "worlds/yaml_tree.h"

namespace pitch::check {

using report::GridPaths;
using report::report_kind;
namespace {

namespace fs = std::filesystem;

/// "1 area", "3 areas".
std::string count_of(std::int64_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}
using runs::format_double;

/// Every leaf of a YAML tree as key.path -> flow text (lists are leaves).
void flatten(const worlds::Value& v, const std::string& path,
             std::vector<std::pair<std::string, std::string>>& out) {
  if (v.is_map()) {
    for (const auto& [k, child] : v.map) flatten(child, path.empty() ? k : path + "." + k, out);
    return;
  }
  out.emplace_back(path, worlds::flow_yaml(v));
}

std::map<std::string, std::string> config_keys(const runs::RunFiles& run) {
  std::vector<std::pair<std::string, std::string>> flat;
  flatten(worlds::parse_yaml(run.world.resolved_yaml, (run.dir / "config.yaml").string()), "",
          flat);
  return {flat.begin(), flat.end()};
}

bool same_number(double a, double b) {
  return a == b || (std::isnan(a) && std::isnan(b));
}

void diff_config(const runs::RunFiles& a, const runs::RunFiles& b, RunDiff& d) {
  const auto ka = config_keys(a), kb = config_keys(b);
  for (const auto& [k, v] : ka) {
    const auto it = kb.find(k);
    if (it == kb.end())
      d.lines.push_back("config " + k + ": A " + v + ", B (absent)");
    else if (it->second != v)
      d.lines.push_back("config " + k + ": A " + v + ", B " + it->second);
  }
  for (const auto& [k, v] : kb)
    if (!ka.count(k)) d.lines.push_back("config " + k + ": A (absent), B " + v);
}

void diff_metrics(const runs::RunFiles& a, const runs::RunFiles& b, RunDiff& d) {
  const auto& ma = a.metrics;
  const auto& mb = b.metrics;
  if (ma.rows() != mb.rows())
    d.lines.push_back("metrics.csv: A " + std::to_string(ma.rows()) + " episodes, B " +
                      std::to_string(mb.rows()));
  for (const std::string& name : ma.names) {
    if (!mb.columns.count(name)) {
      d.lines.push_back("metrics.csv " + name + ": a column of A only");
      continue;
    }
    const auto& x = ma.columns.at(name);
    const auto& y = mb.columns.at(name);
    const std::size_t n = std::min(x.size(), y.size());
    std::size_t differing = 0, first = n;
    for (std::size_t i = 0; i < n; ++i)
      if (!same_number(x[i], y[i])) {
        if (first == n) first = i;
        ++differing;
      }
    if (differing)
      d.lines.push_back("metrics.csv " + name + ": first differs at episode " +
                        std::to_string(first + 1) + " (A " + format_double(x[first]) + ", B " +
                        format_double(y[first]) + ", B - A " + format_double(y[first] - x[first]) +
                        "); " + std::to_string(differing) + " of " + std::to_string(n) +
                        " episodes differ");
  }
  for (const std::string& name : mb.names)
    if (!ma.columns.count(name)) d.lines.push_back("metrics.csv " + name + ": a column of B only");
}

void diff_summary(const runs::RunFiles& a, const runs::RunFiles& b, RunDiff& d) {
  for (const auto& [k, va] : a.summary.items()) {
    const runs::FigureSpec* spec = runs::figure_spec(a.world.kind, k);
    if (spec && spec->wall_clock) continue;
    // Paths are compared below, with their first divergence.
    if (k == "greedy_area_path" || k == "greedy_path") continue;
    if (!b.summary.contains(k)) {
      d.lines.push_back("summary " + k + ": in A only");
      continue;
    }
    const auto& vb = b.summary[k];
    if (va == vb) continue;
    if (va.is_primitive() && vb.is_primitive())
      d.lines.push_back("summary " + k + ": A " + va.dump() + ", B " + vb.dump());
    else
      d.lines.push_back("summary " + k + ": differs (A " + std::to_string(va.dump().size()) +
                        " bytes of JSON, B " + std::to_string(vb.dump().size()) + ")");
  }
}

/// The two runs' directories as the legend names them: the trailing path components that tell
/// them apart (default_s1 of two checks: "check_a/bf/runs/default_s1", "check_b/...").
std::pair<std::string, std::string> run_labels(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  const fs::path fa = fs::weakly_canonical(fs::absolute(a), ec);
  const fs::path fb = fs::weakly_canonical(fs::absolute(b), ec);
  std::vector<std::string> ca, cb;
  for (const auto& p : fa) ca.push_back(p.string());
  for (const auto& p : fb) cb.push_back(p.string());
  std::size_t k = 1;
  while (k < ca.size() && k < cb.size() && ca[ca.size() - k] == cb[cb.size() - k]) ++k;
  if (fa == fb) k = 1;
  auto tail = [k](const std::vector<std::string>& c) {
    std::string out;
    for (std::size_t i = c.size() - std::min(k, c.size()); i < c.size(); ++i)
      out += (out.empty() || out == "/" ? "" : "/") + c[i];
    return out;
  };
  return {tail(ca), tail(cb)};
}

/// The overlay to draw once everything was compared (nothing is written before).
struct PendingOverlay {
  std::vector<sim::Vec2> a, b;
  bool wanted = false;
};

void diff_paths(const runs::RunFiles& a, const runs::RunFiles& b, PendingOverlay& overlay,
                RunDiff& d) {
  const auto pa = greedy_areas(a), pb = greedy_areas(b);
  if (pa.empty() && pb.empty()) return;
  const auto ta = greedy_points(a), tb = greedy_points(b);
  overlay = {ta, tb, true};
  const double frechet = frechet_distance(ta, tb);
  const GridPaths* paths = report_kind(a.world).paths;
  const std::string unit = paths ? paths->unit : " m";
  const auto ga = area_grid_of(a.world), gb = area_grid_of(b.world);
  if (ga != gb) {
    // Area numbers of two grids name different places: only the trajectories compare.
    d.lines.push_back("greedy path: A numbers areas of a " + std::to_string(ga.first) + " x " +
                      std::to_string(ga.second) + " grid, B of a " + std::to_string(gb.first) +
                      " x " + std::to_string(gb.second) + " grid: not compared area by area; A " +
                      std::to_string(pa.size()) + " areas, B " + std::to_string(pb.size()) +
                      ", Frechet " + format_double(std::round(frechet * 1e4) / 1e4) + unit +
                      " between their trajectories");
    return;
  }
  const std::int64_t at = first_divergence(pa, pb);
  if (at >= 0) {
    auto area = [](const std::vector<std::int64_t>& p, std::int64_t i) {
      return i < static_cast<std::int64_t>(p.size()) ? std::to_string(p[i]) : "end";
    };
    d.lines.push_back("greedy path: first diverges at decision " + std::to_string(at) + " (A " +
                      area(pa, at) + ", B " + area(pb, at) + "), edit distance " +
                      count_of(edit_distance(pa, pb), "area") + ", Frechet " +
                      format_double(std::round(frechet * 1e4) / 1e4) + unit);
  } else if (frechet > 0) {
    d.lines.push_back("greedy path: the same areas; trajectories " +
                      format_double(std::round(frechet * 1e4) / 1e4) + unit + " apart (Frechet)");
  }
}

std::string percent(const VisitShare& v) {
  return format_double(std::round(1000.0 * v.share()) / 10.0) + "%";
}

void diff_tables(const runs::RunFiles& a, const runs::RunFiles& b, RunDiff& d) {
  if (!fs::exists(a.dir / "q.qtable") || !fs::exists(b.dir / "q.qtable")) return;
  if (a.result.states != b.result.states || a.result.actions != b.result.actions) {
    d.lines.push_back("tables: A " + std::to_string(a.result.states) + " x " +
                      std::to_string(a.result.actions) + ", B " + std::to_string(b.result.states) +
                      " x " + std::to_string(b.result.actions));
    return;
  }
  const auto ga = run_greedy_actions(a), gb = run_greedy_actions(b);
  std::vector<std::uint64_t> diff = differing_states(ga, gb);
  if (diff.empty()) return;
  std::string line = "tables: " + std::to_string(diff.size()) +
                     " states' greedy action differ (A learned " + std::to_string(ga.size()) +
                     " states, B " + std::to_string(gb.size()) + ")";
  const auto va = runs::run_state_visits(a), vb = runs::run_state_visits(b);
  if (va.empty() || vb.empty()) {
    std::string first;
    for (std::size_t i = 0; i < diff.size() && i < 8; ++i)
      first += (i ? ", " : "") + std::to_string(diff[i]);
    d.lines.push_back(line + "; first: " + first + " (no state visits in " +
                      (va.empty() ? "A" : "B") + ": not weighted)");
    return;
  }
  // Weighted by the decisions each run made there: a differing state the agents never act in
  // changes nothing they do; one they pass through every episode changes their path.
  auto visits = [](const std::map<std::uint64_t, std::uint64_t>& v, std::uint64_t s) {
    const auto it = v.find(s);
    return it == v.end() ? std::uint64_t{0} : it->second;
  };
  const VisitShare share_a = visit_share(va, diff), share_b = visit_share(vb, diff);
  std::stable_sort(diff.begin(), diff.end(), [&](std::uint64_t x, std::uint64_t y) {
    return visits(va, x) + visits(vb, x) > visits(va, y) + visits(vb, y);
  });
  std::string first;
  for (std::size_t i = 0; i < diff.size() && i < 8; ++i)
    first += std::string(i ? ", " : "") + std::to_string(diff[i]) + " (A " +
             std::to_string(visits(va, diff[i])) + ", B " + std::to_string(visits(vb, diff[i])) +
             ")";
  d.lines.push_back(line + "; visit-weighted: " + percent(share_a) + " of A's " +
                    std::to_string(share_a.total) + " decisions and " + percent(share_b) +
                    " of B's " + std::to_string(share_b.total) +
                    " were made in them; most visited: " + first);
}

}  // namespace

RunDiff diff_runs(const fs::path& dir_a, const fs::path& dir_b, const fs::path& out) {
  const runs::RunFiles a = runs::read_run(dir_a);
  const runs::RunFiles b = runs::read_run(dir_b);
  if (a.world.kind != b.world.kind)
    throw runs::InputError(dir_b.string() + ": a " + worlds::kind_name(b.world.kind) + " run, " +
                           dir_a.string() + " is a " + worlds::kind_name(a.world.kind) +
                           " run: pitch diff compares runs of one kind");
  if (!out.empty()) {
    // Refused now, before the comparison reads the tables: a bad --out costs nothing.
    if (const std::string p = runs::output_dir_problem(out, "diff"); !p.empty())
      throw runs::InputError(out.string() + ": " + p);
  }
  RunDiff d;
  PendingOverlay overlay;
  diff_config(a, b, d);
  diff_metrics(a, b, d);
  diff_summary(a, b, d);
  diff_paths(a, b, overlay, d);
  diff_tables(a, b, d);
  d.identical = d.lines.empty();
  // Everything of both runs was read and compared: only now is anything written.
  if (!out.empty()) {
    runs::prepare_output_dir(out, "diff");
    if (overlay.wanted) {
      const fs::path file = out / "greedy_overlay.png";
      const auto [la, lb] = run_labels(dir_a, dir_b);
      write_path_overlay(a.world, {"A: " + la, overlay.a}, {"B: " + lb, overlay.b},
                         "greedy paths: A vs B", file);
      d.images.push_back(file);
    }
  }
  return d;
}

}  // namespace pitch::check
