#include "tools/report/report_document.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <sstream>

#include "render/render.h"
#include "tools/report/evidence_text.h"
#include "tools/report/html.h"
#include "tools/report/report_data.h"
#include "tools/report/report_images.h"
#include "tools/report/report_questions.h"
#include "tools/report/report_replays.h"
#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_files.h"
#include "tools/stats/bootstrap.h"
#include "tools/stats/comparisons.h"
#include "tools/stats/recommend.h"
#include "tools/stats/stats.h"
#include "tools/stats/survival.h"

namespace pitch::report {

using namespace pitch::runs;  // NOLINT(google-build-using-namespace): the run files read here
namespace {

namespace fs = std::filesystem;

std::string base64(const std::string& bytes) {
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8 |
                       (unsigned char)bytes[i + 2];
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], k[v & 63]};
  }
  if (i + 1 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16;
    out += {k[v >> 18], k[(v >> 12) & 63], '=', '='};
  } else if (i + 2 == bytes.size()) {
    const unsigned v = (unsigned char)bytes[i] << 16 | (unsigned char)bytes[i + 1] << 8;
    out += {k[v >> 18], k[(v >> 12) & 63], k[(v >> 6) & 63], '='};
  }
  return out;
}

/// Markdown and HTML written side by side from the same calls. `**bold**` in text becomes
/// <b> in HTML.
class Doc {
 public:
  explicit Doc(fs::path dir) : dir_(std::move(dir)) {}
  void heading(int level, const std::string& text) {
    md_ << std::string(static_cast<std::size_t>(level), '#') << " " << text << "\n\n";
    html_ << "<h" << level << ">" << inline_html(text) << "</h" << level << ">\n";
  }
  void paragraph(const std::string& text) {
    md_ << text << "\n\n";
    html_ << "<p>" << inline_html(text) << "</p>\n";
  }
  void bullets(const std::vector<std::string>& items) {
    html_ << "<ul>\n";
    for (const auto& i : items) {
      md_ << "- " << i << "\n";
      html_ << "<li>" << inline_html(i) << "</li>\n";
    }
    md_ << "\n";
    html_ << "</ul>\n";
  }
  void table(const std::vector<std::string>& header,
             const std::vector<std::vector<std::string>>& rows) {
    md_ << "|";
    // Inside a scroll container: a wide table scrolls, the page never does.
    html_ << "<div class=\"scroll\"><table>\n<tr>";
    for (const auto& h : header) {
      md_ << " " << h << " |";
      html_ << "<th>" << inline_html(h) << "</th>";
    }
    md_ << "\n|";
    html_ << "</tr>\n";
    for (std::size_t i = 0; i < header.size(); ++i) md_ << "---|";
    md_ << "\n";
    for (const auto& r : rows) {
      md_ << "|";
      html_ << "<tr>";
      for (const auto& c : r) {
        md_ << " " << c << " |";
        html_ << "<td>" << inline_html(c) << "</td>";
      }
      md_ << "\n";
      html_ << "</tr>\n";
    }
    md_ << "\n";
    html_ << "</table></div>\n";
  }
  /// Opens a disclosure (HTML <details>; in Markdown the summary line in italics).
  void details_begin(const std::string& summary) {
    md_ << "*" << summary << "*\n\n";
    html_ << "<details><summary>" << inline_html(summary) << "</summary>\n";
  }
  void details_end() { html_ << "</details>\n"; }
  /// An image file inside the report directory, referenced by md and embedded in html.
  void image(const fs::path& file, const std::string& caption) {
    const std::string rel = fs::relative(file, dir_).generic_string();
    md_ << "![" << caption << "](" << rel << ")\n\n";
    html_ << "<figure><img alt=\"" << html_attribute(caption) << "\" src=\"data:image/png;base64,"
          << base64(read_file(file)) << "\"><figcaption>" << html_text(caption)
          << "</figcaption></figure>\n";
  }
  /// A link to a file inside the report directory (a relative path, so it opens from disk).
  void link(const fs::path& file, const std::string& text) {
    const std::string rel = fs::relative(file, dir_).generic_string();
    md_ << "- [" << text << "](" << rel << ")\n";
    html_ << "<p><a href=\"" << html_attribute(rel) << "\">" << html_text(text) << "</a></p>\n";
  }
  std::string markdown() const { return md_.str(); }
  std::string html(const std::string& title) const {
    return "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + html_text(title) +
           "</title><style>body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}"
           "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:"
           "3px 8px;text-align:right}th{background:#eee}img{max-width:100%}figure{margin:1em 0}"
           ".scroll{max-width:100%;overflow-x:auto}details{margin:1em 0}summary{cursor:pointer}"
           "</style></head><body>\n" +
           html_.str() + "</body></html>\n";
  }

 private:
  static std::string inline_html(const std::string& s) {
    std::string e = html_text(s), o;
    bool open = false;
    for (std::size_t i = 0; i < e.size(); ++i) {
      if (e.compare(i, 2, "**") == 0) {
        o += open ? "</b>" : "<b>";
        open = !open;
        ++i;
      } else {
        o += e[i];
      }
    }
    return o;
  }
  fs::path dir_;
  std::ostringstream md_, html_;
};

/// A configuration's values of one figure as ranks order them (figure_value: a failure is the
/// worst value, a run that never got there +inf); runs without the figure left out.
std::vector<double> values_of(const ReportConfig& c, const Figure& f) {
  std::vector<double> v;
  for (const ReportRun* r : c.runs) {
    const double x = figure_value(*r, f);
    if (!std::isnan(x)) v.push_back(x);
  }
  return v;
}

/// A value as the report prints it: a number, or words for a failure or a censored run.
std::string shown(double v, const Figure& f) {
  const std::string w = value_words(v, f);
  return w.empty() ? num(v) : w;
}

std::string figure_title(const Figure& f) {
  std::string s = f.name;
  std::replace(s.begin(), s.end(), '_', ' ');
  return s + (f.lower_is_better ? " (lower is better)" : " (higher is better)");
}

std::string ci_text(const stats::Interval& ci) {
  return "[" + num(ci.lo) + ", " + num(ci.hi) + "]";
}

std::string ci_text(const stats::Interval& ci, const Figure& f) {
  return "[" + shown(ci.lo, f) + ", " + shown(ci.hi, f) + "]";
}

/// The report's bootstrap: percentile intervals, 2,000 resamples, a fixed seed (the same
/// inputs give the same report).
constexpr int kResamples = 2000;
stats::BootstrapOptions bootstrap_options() {
  stats::BootstrapOptions o;
  o.resamples = kResamples;
  o.seed = 20261215;
  return o;
}

/// IQM [CI] of a configuration's values of one figure (or, for a censored figure, how many
/// got there and the Kaplan-Meier median with its interval).
std::string summary_cell(const ReportConfig& c, const Figure& f, nlohmann::json& out) {
  const auto v = values_of(c, f);
  if (f.censored) {
    // Each run watched up to its own budget on the figure's axis (runs::FigureReading).
    std::vector<stats::TimeToEvent> data;
    for (const ReportRun* r : c.runs) {
      const runs::FigureReading x = reading_of(*r, f);
      if (x.measured()) data.push_back({x.value, true});
      if (x.state == runs::ValueState::kCensored) data.push_back({x.horizon, false});
    }
    const stats::KaplanMeier km = stats::kaplan_meier(data);
    out = {{"converged", km.events},        {"n", km.n},
           {"km_median", km.median},        {"km_ci_low", km.median_ci.lo},
           {"km_ci_high", km.median_ci.hi}, {"values", v}};
    return std::to_string(km.events) + " of " + std::to_string(km.n) + " reached; median " +
           shown(km.median, f) + " " + ci_text(km.median_ci, f);
  }
  std::size_t failed = 0;
  for (double x : v) failed += std::isinf(x);
  const auto stat = failed > 0 ? +[](std::span<const double> x) { return stats::median(x); }
                               : +[](std::span<const double> x) { return stats::iqm(x); };
  stats::Estimate e = stats::bootstrap(v, stat, bootstrap_options());
  // A percentile between two failures (inf - inf) is a failure too.
  const double worst = f.lower_is_better ? std::numeric_limits<double>::infinity()
                                         : -std::numeric_limits<double>::infinity();
  if (failed > 0 && std::isnan(e.ci.lo)) e.ci.lo = worst;
  if (failed > 0 && std::isnan(e.ci.hi)) e.ci.hi = worst;
  if (failed > 0 && std::isnan(e.value)) e.value = worst;
  std::vector<double> reached_values;
  for (double x : v)
    if (std::isfinite(x)) reached_values.push_back(x);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  out = {{"iqm", failed > 0 ? nan : e.value},
         {"median", stats::median(v)},
         {"ci_low", e.ci.lo},
         {"ci_high", e.ci.hi},
         {"summary", failed > 0 ? "median" : "iqm"},
         {"mean", failed > 0 ? nan : stats::mean(v)},
         {"sd", failed > 0 ? nan : stats::sd(v)},
         {"values", reached_values},
         {"failed", failed},
         {"reached", v.size() - failed},
         {"n", c.runs.size()},
         {"measured", v.size()}};
  if (v.empty()) return "no run measured";
  // A failure (greedy_steps of a greedy path that loops or never reaches the ball) is the
  // worst outcome: it has no number to average, so the summary is the median with failures
  // ranked last, and says how many runs got there.
  const std::string absent =
      v.size() < c.runs.size()
          ? " (" + std::to_string(c.runs.size() - v.size()) + " without the figure)"
          : "";
  if (failed > 0)
    return std::to_string(v.size() - failed) + " of " + std::to_string(v.size()) +
           " reached; median " + shown(e.value, f) + " " + ci_text(e.ci, f) + absent;
  return num(e.value) + " " + ci_text(e.ci) + absent;
}

std::string fixed_text(const std::map<std::string, std::string>& fixed) {
  std::string t;
  for (const auto& [k, v] : fixed) t += (t.empty() ? "" : ", ") + k + " = " + v;
  return t.empty() ? "-" : t;
}

/// The comparisons of one experiment on one figure.
struct FigureComparisons {
  const Figure* figure = nullptr;
  std::vector<stats::FactorComparison> list;
};

/// True when the configuration's runs learn with TD(0).
bool is_td0(const ReportConfig& c) {
  return !c.runs.empty() && c.runs.front()->files.world.learning.algo == learning::Algorithm::Td0;
}

/// Every single-factor comparison of an experiment, per figure (wall-clock figures left out:
/// they measure the machine as much as the method; baselines too: a fixed policy's figure is
/// the same for every configuration). Exploratory: in no family, p uncorrected.
std::vector<FigureComparisons> comparisons_of(const ReportExperiment& e) {
  std::vector<FigureComparisons> out;
  for (const Figure& f : e.figures) {
    if (f.wall_clock || f.baseline) continue;
    out.push_back({&f, figure_comparisons(e, f, f.lower_is_better)});
  }
  return out;
}

std::string strength_of(const stats::FactorComparison& c) {
  return stats::evidence_word(stats::recommend(c));
}

/// One sentence on one comparison of a goal's figure.
/// `in_family` false: an exploratory comparison (no question asks it), in no Holm family:
/// its p is uncorrected and it claims no evidence.
std::string comparison_sentence(const Figure& f, const stats::FactorComparison& c,
                                nlohmann::json& out, bool in_family) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const std::string strength = in_family ? strength_of(c) : "exploratory";
  out = {{"figure", f.name},
         {"factor", c.factor},
         {"fixed", c.fixed},
         {"a", c.label_a},
         {"b", c.label_b},
         {"p_improvement", c.improvement.value},
         {"p_improvement_ci", {c.improvement.ci.lo, c.improvement.ci.hi}},
         {"iqm_difference", c.iqm_difference.value},
         {"iqm_difference_ci", {c.iqm_difference.ci.lo, c.iqm_difference.ci.hi}},
         {"paired", c.paired},
         {"pairs", c.pairs},
         {"mean_difference", c.mean_difference.value},
         {"mean_difference_ci", {c.mean_difference.ci.lo, c.mean_difference.ci.hi}},
         {"test", c.test},
         {"rank_only", c.rank_only},
         {"reached", {c.reached_a, c.reached_b}},
         {"horizon", c.horizon},
         {"no_events", c.no_events},
         {"power_alpha", c.alpha},
         {"p_value", c.p_value},
         {"holm_p", in_family ? nlohmann::json(c.p_holm) : nlohmann::json()},
         {"exploratory", !in_family},
         {"minimum_detectable_difference", c.rank_only ? nan : c.mdd},
         {"seeds_needed", c.rank_only ? nan : c.seeds_needed},
         {"evidence", strength}};
  std::string t =
      c.factor + " " + c.level_a + " vs " + c.level_b + " (" + fixed_text(c.fixed) + "): ";
  if (c.no_events) {
    return t + "no run of either reached it within the common horizon of " + num(c.horizon) +
           " (the smaller budget of the two): no evidence either way.";
  }
  if (c.constant) {
    return t + "every run of both gives " + shown(c.constant_value, f) +
           ": they are equal on this figure.";
  }
  const bool a_better = c.improvement.value > 0.5;
  // A censored figure has no IQM to subtract (runs that never got there hold a placeholder):
  // its comparison is by rank only.
  t += "P(" + c.level_a + " better) = " + num(c.improvement.value) + " " +
       ci_text(c.improvement.ci) +
       (c.rank_only ? std::string()
                    : ", IQM difference " + num(c.iqm_difference.value) + " " +
                          ci_text(c.iqm_difference.ci));
  if (c.rank_only)
    t += "; reached in " + std::to_string(c.reached_a) + " of " + std::to_string(c.n_a) + " and " +
         std::to_string(c.reached_b) + " of " + std::to_string(c.n_b) + " runs";
  const std::string holm =
      in_family ? ", Holm p " + p_relation(c.p_holm) : std::string(" (uncorrected)");
  if (std::isfinite(c.horizon))
    t += " within the common horizon of " + num(c.horizon) +
         " (both censored there), Gehan's censored rank test p " + p_relation(c.p_value) + holm +
         ". ";
  else if (c.paired)
    t += "; paired by seed (" + std::to_string(c.pairs) + " seeds): mean difference " +
         num(c.mean_difference.value) + " " + ci_text(c.mean_difference.ci) +
         ", Wilcoxon signed-rank p " + p_relation(c.p_value) + holm + ". ";
  else
    t += ", Mann-Whitney p " + p_relation(c.p_value) + holm + " (n = " + std::to_string(c.n_a) +
         ", " + std::to_string(c.n_b) + "). ";
  if (!in_family) {
    t += "Exploratory: no question asks it, so it is in no family and claims no evidence.";
  } else if (strength == "strong" || strength == "moderate") {
    t += "Evidence: **" + strength + "** for **" + (a_better ? c.level_a : c.level_b) + "**.";
  } else {
    t += "Evidence: **" + strength + "**";
    t += power_note(c, f.censored);
    t += ".";
  }
  return t;
}

/// The value every episode of every run of `e` has in `column`, or nullopt when they differ.
std::optional<double> constant_column(const ReportExperiment& e, const std::string& column) {
  std::optional<double> value;
  for (const auto& c : e.configs)
    for (const ReportRun* r : c.runs) {
      const auto it = r->metrics.columns.find(column);
      if (it == r->metrics.columns.end()) return std::nullopt;
      for (double v : it->second) {
        if (!value) value = v;
        if (!(v == *value)) return std::nullopt;
      }
    }
  return value;
}

/// The performance profiles of the figures that have one, and the share of runs better than
/// each natural threshold (into `out["profiles"]`).
void profiles_section(Doc& doc, render::Renderer& renderer, const ReportExperiment& e,
                      const fs::path& images, nlohmann::json& out, bool quiet) {
  std::vector<const Figure*> profiled;
  for (const auto& f : e.figures)
    if (f.profile) profiled.push_back(&f);
  if (profiled.empty()) return;
  doc.heading(3, "Performance profiles");
  doc.paragraph(
      "A performance profile (Agarwal et al. 2021) draws a figure's whole distribution over "
      "seeds instead of one summary: for each value, the share of runs at or better than it, "
      "with a 95% percentile bootstrap band (500 seeded resamples; one set of resamples for the "
      "whole curve). A curve above another everywhere is better at every quantile.");
  nlohmann::json pj = nlohmann::json::object();
  for (const Figure* f : profiled) {
    if (const std::vector<double> t = profile_thresholds(e, *f);
        t.size() == 1 && !std::isfinite(f->threshold)) {
      doc.paragraph(f->name + ": every measured run gives " + num(t[0]) + " (not drawn).");
      continue;
    }
    const fs::path png = images / (e.id() + "_profile_" + f->name + ".png");
    if (!draw_performance_profile(renderer, e, *f, png)) continue;
    doc.image(png, e.id() + ": performance profile of " + f->name);
    if (!quiet) std::cout << "  " << png.string() << "\n";
    if (!std::isfinite(f->threshold)) continue;
    const double tau[] = {f->threshold};
    std::string shares;
    for (const auto& c : e.configs) {
      const std::vector<double> xs = profile_sample(c, *f);
      if (xs.empty()) continue;
      stats::BootstrapOptions o;
      o.resamples = kResamples;
      o.seed = 0x9F0F11E;
      const stats::ProfileEstimate p =
          stats::performance_profile_ci(xs, tau, f->lower_is_better, o);
      shares += (shares.empty() ? "" : "; ") + c.label + " " + num(p.share[0]) + " " +
                ci_text({p.lower[0], p.upper[0]});
      pj[f->name][c.label] = {
          {"threshold", f->threshold}, {"share", p.share[0]}, {"ci", {p.lower[0], p.upper[0]}}};
    }
    doc.paragraph("Share of runs with " + f->name +
                  (f->lower_is_better ? " at or below " : " above ") + num(f->threshold) + ": " +
                  shares + ".");
  }
  out["profiles"] = pj;
}

/// The unit of a figure, for table headers.
std::string unit_of(const std::string& name) {
  if (name == "converged_episode") return "episodes";
  if (name == "decisions_to_convergence" || name == "greedy_steps" || name == "final steps")
    return "decisions";
  if (name.find("seconds") != std::string::npos) return "s";
  if (name.find("per_second") != std::string::npos) return "per s";
  if (name.find("goal_difference") != std::string::npos) return "goals per match";
  if (name.find("ratio") != std::string::npos || name.find("share") != std::string::npos ||
      name.find("rate") != std::string::npos)
    return "share";
  if (name.find("episode_duration") != std::string::npos) return "s of play";
  if (name.find("return") != std::string::npos) return "reward";
  if (name.find("goals") != std::string::npos) return "goals";
  return "value";
}

/// A comparison's row of a comparison table; `holm` is its Holm p text.
std::vector<std::string> comparison_row(const std::string& figure, const stats::FactorComparison& c,
                                        const std::string& holm, const std::string& mdd) {
  return {figure,
          c.factor,
          c.level_a + " vs " + c.level_b,
          fixed_text(c.fixed),
          c.no_events  ? std::string("-- (no run got there)")
          : c.constant ? std::string("equal")
                       : num(c.improvement.value) + " " + ci_text(c.improvement.ci),
          c.rank_only ? "-- (by rank: reached " + std::to_string(c.reached_a) + "/" +
                            std::to_string(c.n_a) + " vs " + std::to_string(c.reached_b) + "/" +
                            std::to_string(c.n_b) + ")"
                      : num(c.iqm_difference.value) + " " + ci_text(c.iqm_difference.ci),
          c.paired ? "paired, " + std::to_string(c.pairs) + " seeds: " +
                         num(c.mean_difference.value) + " " + ci_text(c.mean_difference.ci)
                   : std::string("- (unpaired)"),
          std::string(c.test == "gehan" ? "Gehan "
                      : c.paired        ? "signed-rank "
                                        : "U ") +
              pval(c.p_value),
          holm,
          mdd};
}

/// Phase: the learning curves (per episode, per environment step when budgets differ, per
/// simulated hour for keepaway).
void curves_section(Doc& doc, render::Renderer& renderer, const ReportExperiment& e,
                    bool unequal_data, const fs::path& images, bool quiet) {
  doc.heading(3, "Learning curves");
  if (unequal_data)
    doc.paragraph(
        "The configurations spend different amounts of environment data per episode (e.g. "
        "optimized SARSA runs K copies of every episode): each curve is drawn per episode (what "
        "the paper plots) and per environment step spent (what a user pays).");
  const bool hours = std::all_of(e.configs.begin(), e.configs.end(), [](const auto& c) {
    return std::all_of(c.runs.begin(), c.runs.end(), [](const ReportRun* r) {
      return r->metrics.columns.count("simulated_hours") > 0;
    });
  });
  for (const auto& col : e.curves) {
    // A constant series is a sentence, not a plot.
    if (const std::optional<double> v = constant_column(e, col)) {
      doc.paragraph(col + ": every episode of every run gives " + num(*v) + " (not drawn).");
      continue;
    }
    const fs::path png = images / (e.id() + "_curve_" + col + ".png");
    draw_curve(renderer, e, col, png);
    doc.image(png, e.id() + ": " + col + " per episode, mean and 95% bootstrap CI over seeds");
    if (!quiet) std::cout << "  " << png.string() << "\n";
    // Keepaway's curves as the study draws them: against hours of simulated play.
    if (hours) {
      const fs::path sim = images / (e.id() + "_curve_" + col + "_per_simulated_hour.png");
      draw_curve(renderer, e, col, sim, CurveAxis::kSimulatedHours);
      doc.image(sim, e.id() + ": " + col +
                         " against hours of simulated play, mean and 95% bootstrap CI over seeds");
      if (!quiet) std::cout << "  " << sim.string() << "\n";
    }
    if (unequal_data) {
      const fs::path data = images / (e.id() + "_curve_" + col + "_per_env_step.png");
      draw_curve(renderer, e, col, data, CurveAxis::kEnvironmentSteps);
      doc.image(data, e.id() + ": " + col + " per environment step spent");
      if (!quiet) std::cout << "  " << data.string() << "\n";
    }
  }
}

/// Phase: each configuration's summary of every figure, the questions' figures first.
void summary_section(Doc& doc, const ReportExperiment& e,
                     const std::vector<std::pair<std::string, double>>& per_episode,
                     const std::set<std::string>& deciding, nlohmann::json& out) {
  doc.heading(3, "Comparison");
  if (unequal_budgets(per_episode)) {
    std::string list;
    for (const auto& [label, steps] : per_episode)
      list += (list.empty() ? "" : ", ") + label + " " + num(std::round(steps));
    doc.paragraph("Budgets differ: mean environment steps per episode " + list +
                  ". Figures taken per episode (final values, converged_episode) compare equal "
                  "episodes, not equal data; decisions_to_convergence compares per environment "
                  "step.");
  }
  std::vector<std::string> header = {"configuration", "n"}, full_header = header;
  for (const auto& f : e.figures) {
    const std::string h =
        f.name + " (" + unit_of(f.name) + ")" + (f.censored ? ", Kaplan-Meier" : ", IQM [95% CI]");
    full_header.push_back(h);
    if (deciding.count(f.name)) header.push_back(h);
  }
  std::vector<std::vector<std::string>> rows, full_rows;
  nlohmann::json configs = nlohmann::json::array();
  for (const auto& c : e.configs) {
    std::vector<std::string> row = {c.label, std::to_string(c.runs.size())}, full_row = row;
    nlohmann::json cj = {{"label", c.label}, {"values", c.values}, {"n", c.runs.size()}};
    for (const auto& f : e.figures) {
      nlohmann::json fj;
      full_row.push_back(summary_cell(c, f, fj));
      if (deciding.count(f.name)) row.push_back(full_row.back());
      cj["figures"][f.name] = fj;
    }
    rows.push_back(row);
    full_rows.push_back(full_row);
    configs.push_back(cj);
  }
  doc.table(header, rows);
  doc.details_begin("Every figure (" + std::to_string(e.figures.size()) +
                    "), with which way is better");
  doc.table(full_header, full_rows);
  std::vector<std::string> notes;
  for (const auto& f : e.figures) notes.push_back("**" + f.name + "**: " + figure_title(f));
  doc.bullets(notes);
  doc.details_end();
  out["configs"] = configs;
}

const std::vector<std::string> kTestHeader = {"figure",
                                              "factor",
                                              "A vs B",
                                              "held equal",
                                              "P(A better) [95% CI]",
                                              "IQM A - B [95% CI]",
                                              "mean paired A - B [95% CI]",
                                              "p (test)",
                                              "Holm p",
                                              "min. detectable diff."};

/// Phase: the declared questions' comparisons (each question its own Holm family), then every
/// other single-factor comparison as exploratory (in no family, p uncorrected).
void comparisons_section(Doc& doc, const ReportExperiment& e,
                         const std::vector<FigureComparisons>& comparisons,
                         const std::vector<QuestionAnswer>& answers, nlohmann::json& out) {
  doc.heading(3, "Comparisons, one factor at a time");
  std::vector<std::vector<std::string>> asked;
  for (std::size_t qi = 0; qi < answers.size(); ++qi)
    for (const stats::FactorComparison& c : answers[qi].comparisons) {
      const bool tested = !c.constant && !c.no_events;
      asked.push_back(comparison_row(
          "Q" + std::to_string(qi + 1) + " " + answers[qi].question.figure, c,
          tested ? pval(c.p_holm) + " (m = " + std::to_string(answers[qi].family_size) + ")"
                 : std::string("--"),
          c.rank_only || !tested ? std::string("--")
                                 : num(c.mdd) + " (alpha " + num(c.alpha) + ")"));
    }
  if (!asked.empty()) {
    doc.paragraph(
        "The questions (Q1, Q2, ... as in the bottom line): each is one Holm family of "
        "its own comparisons (m of them), its power figures at alpha = 0.05 / m.");
    doc.table(kTestHeader, asked);
  }
  std::vector<std::vector<std::string>> exploratory;
  nlohmann::json pairs = nlohmann::json::array();
  for (const FigureComparisons& fc : comparisons)
    for (const stats::FactorComparison& c : fc.list) {
      exploratory.push_back(comparison_row(fc.figure->name, c, "exploratory",
                                           c.rank_only ? std::string("--") : num(c.mdd)));
      nlohmann::json j;
      const std::string sentence = comparison_sentence(*fc.figure, c, j, false);
      j["sentence"] = sentence;
      pairs.push_back(j);
    }
  if (exploratory.empty() && asked.empty())
    doc.paragraph("No two configurations differ in exactly one factor: nothing to compare.");
  if (!exploratory.empty()) {
    doc.details_begin("Exploratory comparisons (" + std::to_string(exploratory.size()) +
                      "): every single-factor comparison of every figure, not asked by a "
                      "question, so in no Holm family (p uncorrected: a hint, not evidence)");
    doc.table(kTestHeader, exploratory);
    doc.details_end();
  }
  doc.paragraph(
      "Only configurations that differ in one factor alone are compared, inside this "
      "experiment. P(A better) is the probability that a run of A beats a run of B (ties count "
      "half; Agarwal et al. 2021), with a bootstrap interval. When A and B ran the same seeds "
      "(a seed fixes the kick-offs, placements and evaluation episodes of both) the design is "
      "paired: the test is Wilcoxon's signed-rank test of the per-seed differences (exact), the "
      "interval a bootstrap over seeds of their mean, and the power figure uses the spread of "
      "the differences; otherwise the Mann-Whitney U test (two-sided, normal approximation, "
      "tie and continuity corrections). A figure where a run failed (a greedy path that loops or "
      "never reaches the ball) ranks that run last and is compared by rank only, unpaired. A "
      "\"time to\" figure is compared at a common horizon, the smaller of the two sides' "
      "budgets on its axis (episodes, or environment steps), with both sides censored there, by "
      "Gehan's censored rank test; when no run of either got there before that horizon there "
      "is no evidence. Holm's correction runs within each question's comparisons (one "
      "question, one family); a comparison no question asks is exploratory. The minimum "
      "detectable difference is the difference of means a two-sided test at the level Holm "
      "applies first (0.05 divided by the family's size; 0.05 for an exploratory one) would "
      "find with 80% power at these seeds.");
  out["comparisons"] = pairs;
  std::string td0_labels;
  for (const ReportConfig& c : e.configs)
    if (is_td0(c)) td0_labels += (td0_labels.empty() ? "" : ", ") + c.label;
  if (!td0_labels.empty())
    doc.paragraph("TD(0) (" + td0_labels +
                  ") learns state values: it is a prediction method and acts by the SARSA table "
                  "it learns alongside, so it is not compared with the control methods here "
                  "and never recommended over them.");
}

/// Phase: the representative run's trajectories, policy map and state visits of each
/// configuration, and links to the best and worst seed's replays.
void pictures_section(Doc& doc, render::Renderer& renderer, const ReportExperiment& e,
                      const fs::path& images) {
  doc.heading(3, "Trajectories, policy maps and state visits");
  const Figure& primary = e.figures.front();
  bool any = false;
  for (const auto& c : e.configs) {
    const ReportRun& rep = representative_run(c, primary);
    const fs::path dir = images / (e.id() + "_" + rep.id);
    std::vector<fs::path> pics;
    for (const fs::path& p : trajectory_images(rep, dir)) {
      fs::create_directories(dir);
      const fs::path copy = dir / p.filename();
      if (p != copy) fs::copy_file(p, copy, fs::copy_options::overwrite_existing);
      pics.push_back(copy);
    }
    fs::create_directories(dir);
    const fs::path policy = dir / "policy_map.png";
    if (draw_policy_map(renderer, rep, policy)) pics.push_back(policy);
    const fs::path heat = images / (e.id() + "_" + c.label + "_visits.png");
    if (draw_visit_heat_map(renderer, c, heat)) pics.push_back(heat);
    if (pics.empty()) continue;
    any = true;
    doc.paragraph("**" + c.label + "**: representative run " + rep.id + " (median " + primary.name +
                  " = " + shown(figure_value(rep, primary), primary) + ").");
    for (const auto& p : pics)
      doc.image(p, c.label + ": " + p.stem().string() + " (" + rep.id + ")");
  }
  if (!any) doc.paragraph("The runs of this experiment have no trajectory images to show.");
  for (const ReportReplay& r : write_config_replays(e, primary, images.parent_path() / "replays"))
    doc.link(r.file, "replay: " + r.config + ", " + r.which + " seed (run " + r.run + ", " +
                         primary.name + " = " + shown(r.value, primary) + ")");
}

/// Phase: each question's comparisons in full sentences (the bottom line in detail).
void recommendation_section(Doc& doc, const ReportExperiment& e,
                            const std::vector<QuestionAnswer>& answers, nlohmann::json& out) {
  doc.heading(3, "Recommendation");
  std::vector<std::string> rec;
  nlohmann::json recs = nlohmann::json::array();
  for (std::size_t qi = 0; qi < answers.size(); ++qi) {
    const QuestionAnswer& a = answers[qi];
    const std::string head = "Q" + std::to_string(qi + 1) + ", for **" + goal_text(a.question) +
                             "** (" + a.question.figure + ", " + a.question.axis + ")";
    if (!a.figure || a.comparisons.empty()) {
      rec.push_back(head + ": " + question_sentence(e, a));
      recs.push_back(
          {{"goal", goal_text(a.question)}, {"figure", a.question.figure}, {"comparisons", 0}});
      continue;
    }
    for (const stats::FactorComparison& c : a.comparisons) {
      nlohmann::json j;
      rec.push_back(head + ", " + comparison_sentence(*a.figure, c, j, true));
      j["goal"] = goal_text(a.question);
      j["family_size"] = a.family_size;
      recs.push_back(j);
    }
  }
  if (rec.empty()) rec.push_back("This experiment asks no question: nothing to recommend.");
  doc.bullets(rec);
  out["recommendations"] = recs;
}

void experiment_section(Doc& doc, render::Renderer& renderer, const ReportExperiment& e,
                        const std::vector<FigureComparisons>& comparisons,
                        const std::vector<QuestionAnswer>& answers, const fs::path& images,
                        nlohmann::json& out, bool quiet) {
  doc.heading(2, "Experiment: " + e.kind + (e.problem.empty() ? "" : " (sweep " + e.problem + ")"));
  std::size_t runs = 0;
  for (const auto& c : e.configs) runs += c.runs.size();
  std::string factors;
  for (const auto& f : e.factors) factors += (factors.empty() ? "" : ", ") + f;
  doc.paragraph(std::to_string(e.configs.size()) + " configurations (varying " + factors + "), " +
                std::to_string(runs) +
                " runs. Summaries over seeds: the interquartile mean (IQM) with a 95% percentile "
                "bootstrap interval (" +
                std::to_string(kResamples) +
                " seeded resamples), so no interval leaves what the figure can take; \"time to\" "
                "figures count runs that never got there as censored (Kaplan-Meier median with "
                "its interval) instead of averaging them in.");
  // Environment data per episode: configurations that spend different amounts are compared
  // per environment step too.
  const std::vector<std::pair<std::string, double>> per_episode = env_steps_per_episode(e);
  curves_section(doc, renderer, e, unequal_budgets(per_episode), images, quiet);
  profiles_section(doc, renderer, e, images, out, quiet);
  // The figures the questions are about first, the rest behind a disclosure.
  std::set<std::string> deciding;
  for (const QuestionAnswer& a : answers) deciding.insert(a.question.figure);
  if (deciding.empty()) deciding.insert(e.figures.front().name);
  summary_section(doc, e, per_episode, deciding, out);
  comparisons_section(doc, e, comparisons, answers, out);
  pictures_section(doc, renderer, e, images);
  recommendation_section(doc, e, answers, out);
}

/// Every experiment's comparisons and answered questions.
struct Analysis {
  std::vector<std::vector<FigureComparisons>> comparisons;  ///< exploratory, per experiment
  std::vector<std::vector<QuestionAnswer>> answers;         ///< per experiment
  std::vector<bool> declared;  ///< per experiment: its sweep declares questions
};

/// Phase: compare and answer. Each question is its own Holm family; a comparison no question
/// asks is exploratory and in no family.
Analysis analyse(const std::vector<ReportExperiment>& experiments,
                 const std::vector<fs::path>& inputs) {
  Analysis a;
  const DeclaredQuestions declared = read_questions(inputs);
  for (const ReportExperiment& e : experiments) {
    a.comparisons.push_back(comparisons_of(e));
    const std::vector<Question> questions = questions_of(e, declared);
    a.declared.push_back(!questions.empty() && questions.front().declared);
    a.answers.push_back(answer_questions(e, questions));
  }
  return a;
}

/// Phase: the bottom line, the report's first section: one sentence per question.
void bottom_line_section(Doc& doc, const std::vector<ReportExperiment>& experiments,
                         const Analysis& a, bool quick, nlohmann::json& report) {
  doc.heading(2, "Bottom line");
  if (quick)
    doc.paragraph(
        "**This is a quick run** (few seeds and episodes, `--quick`): it checks that every "
        "experiment runs end to end and cannot decide anything a full run would.");
  std::vector<std::string> bottom;
  nlohmann::json bottom_json = nlohmann::json::array(), families = nlohmann::json::array();
  std::size_t tested = 0;
  std::string defaulted;
  for (std::size_t i = 0; i < experiments.size(); ++i) {
    if (!a.declared[i] && !a.answers[i].empty())
      defaulted += (defaulted.empty() ? "" : ", ") + experiments[i].id();
    for (std::size_t qi = 0; qi < a.answers[i].size(); ++qi) {
      const QuestionAnswer& qa = a.answers[i][qi];
      bottom.push_back("Q" + std::to_string(qi + 1) + ": " + question_sentence(experiments[i], qa));
      nlohmann::json j = question_answer_json(experiments[i], qa);
      j["sentence"] = bottom.back();
      bottom_json.push_back(j);
      tested += qa.family_size;
      if (qa.family_size > 0)
        families.push_back({{"experiment", experiments[i].id()},
                            {"figure", qa.question.figure},
                            {"factor", qa.question.factor},
                            {"question", qi + 1},
                            {"size", qa.family_size}});
    }
  }
  if (bottom.empty())
    bottom.push_back("No question: no two configurations differ in one factor alone.");
  doc.bullets(bottom);
  if (!defaulted.empty())
    doc.paragraph("Declared no questions: " + defaulted +
                  ". Asked by default about the first factor the sweep varies: the kind's "
                  "\"time to\" figures on their own axes and its primary figure per episode "
                  "(docs/sweep_and_report.md).");
  report["bottom_line"] = bottom_json;
  report["quick"] = quick;
  report["comparisons_in_family"] = tested;
  report["families"] = families;
}

/// Phase: the glossary of the words the bottom line uses.
void glossary_section(Doc& doc) {
  doc.heading(2, "Glossary");
  doc.bullets({
      "**IQM** (interquartile mean): the mean of the middle half of the runs, so one lucky or "
      "unlucky seed does not move it much.",
      "**P(A better)**: the chance that a run of A beats a run of B (ties count half); 0.5 means "
      "no difference, 1 means A always wins.",
      "**Holm**: a correction for asking several comparisons in one question; a difference "
      "counts only if its corrected p (Holm p) is below 0.05.",
      "**Kaplan-Meier**: how long runs take to get somewhere when some never get there in "
      "their budget; its median is the time by which half the runs got there.",
      "**Minimum detectable difference**: the smallest difference these seeds would find 4 "
      "times in 5, at the level the correction applies.",
      "**Exploratory**: a comparison no question asks; shown with its uncorrected p, never "
      "evidence.",
      "**not reached / greedy path failed**: the run never got there in its budget, or its "
      "learned path loops or never reaches the ball; ranked as the worst outcome, never as a "
      "number.",
  });
}

/// Phase: every run's headline figures, through the one value layer.
void runs_section(Doc& doc, const std::vector<ReportRun>& runs, nlohmann::json& report) {
  doc.heading(2, "Runs");
  const std::vector<std::string> keys = {"episodes", "converged_episode", "greedy_steps",
                                         "wall_seconds", "decisions_per_second"};
  std::vector<std::vector<std::string>> rows;
  nlohmann::json rj = nlohmann::json::array();
  for (const ReportRun& r : runs) {
    std::vector<std::string> row = {r.id, r.config, num(static_cast<double>(r.files.result.seed))};
    nlohmann::json j = {{"id", r.id}, {"config", r.config}, {"dir", r.files.dir.string()}};
    for (const auto& k : keys) {
      // A failed greedy path or a run that never converged in words, never -1 or null.
      const runs::FigureReading x = runs::figure_reading(r.files, k);
      row.push_back(x.measured()                           ? num(x.value)
                    : x.state == runs::ValueState::kAbsent ? std::string("--")
                                                           : runs::reading_words(x, k));
      j[k] = r.files.summary.value(k, nlohmann::json());
    }
    rows.push_back(row);
    rj.push_back(j);
  }
  std::vector<std::string> header = {"run", "configuration", "seed"};
  header.insert(header.end(), keys.begin(), keys.end());
  doc.table(header, rows);
  report["runs"] = rj;
}

}  // namespace

nlohmann::json write_report(const ReportOptions& o) {
  // Read: every input is read and checked before anything is written.
  std::vector<std::string> warnings;
  const std::vector<ReportRun> runs = load_report_runs(o.inputs, warnings);
  const std::vector<ReportExperiment> experiments = group_runs(runs);
  const Analysis analysis = analyse(experiments, o.inputs);
  // Prepare: the report directory follows the one output-directory rule.
  prepare_output_dir(o.out, "report");
  std::error_code ec;
  fs::create_directories(o.out / "images", ec);
  if (ec) throw runs::InputError(o.out.string() + ": cannot create directory: " + ec.message());
  if (!o.quiet)
    for (const auto& w : warnings) std::cerr << "pitch report: " << w << "\n";
  // Write the document: bottom line, inputs, experiments, glossary, runs.
  render::Renderer renderer;
  Doc doc(o.out);
  doc.heading(1, "pitch decision report");
  std::string inputs;
  for (const auto& i : o.inputs) inputs += (inputs.empty() ? "" : ", ") + i.string();
  nlohmann::json report = {{"inputs", inputs}, {"warnings", warnings}};
  bottom_line_section(doc, experiments, analysis, o.quick, report);
  doc.heading(2, "Inputs");
  doc.paragraph(
      "Inputs: " + inputs + " (" + std::to_string(runs.size()) + " runs" +
      (warnings.empty() ? "" : ", " + std::to_string(warnings.size()) + " unfinished left out") +
      "). The bottom line answers " + std::to_string(report["families"].size()) +
      " tested questions (" + std::to_string(report["comparisons_in_family"].get<std::size_t>()) +
      " comparisons): each question's p-values are Holm-corrected within it alone.");
  for (std::size_t i = 0; i < experiments.size(); ++i) {
    nlohmann::json ej = {{"kind", experiments[i].kind}, {"problem", experiments[i].problem}};
    experiment_section(doc, renderer, experiments[i], analysis.comparisons[i], analysis.answers[i],
                       o.out / "images", ej, o.quiet);
    report["experiments"].push_back(ej);
  }
  glossary_section(doc);
  runs_section(doc, runs, report);
  // Files: each written atomically, the manifest last.
  write_file_atomic(o.out / "report.md", doc.markdown());
  write_file_atomic(o.out / "report.html", doc.html("pitch decision report"));
  write_json(o.out / "report.json", report);
  nlohmann::json manifest = directory_manifest("report");
  manifest["inputs"] = inputs;
  write_json(o.out / kManifestFile, manifest);
  return report;
}

}  // namespace pitch::report
