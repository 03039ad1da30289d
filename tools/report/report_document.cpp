#include "tools/report/report_document.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <sstream>

#include <boost/math/distributions/normal.hpp>

#include "render/render.h"
#include "tools/report/report_data.h"
#include "tools/report/report_images.h"
#include "tools/report/stats.h"
#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_files.h"

namespace pitch::report {

using namespace pitch::runs;  // NOLINT(google-build-using-namespace): the run files read here
namespace {

namespace fs = std::filesystem;

/// Numbers as the report prints them: integers plainly, others with 4 significant digits.
std::string num(double x) {
  if (std::isnan(x)) return "n/a";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  if (std::fabs(x) < 1e9 && x == std::round(x))
    std::snprintf(buf, sizeof buf, "%.0f", x);
  else
    std::snprintf(buf, sizeof buf, "%.4g", x);
  return buf;
}

std::string pval(double p) {
  if (std::isnan(p)) return "n/a";
  if (p < 0.001) return "< 0.001";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", p);
  return buf;
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else
      o += c;
  }
  return o;
}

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
    html_ << "<table>\n<tr>";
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
    html_ << "</table>\n";
  }
  /// An image file inside the report directory, referenced by md and embedded in html.
  void image(const fs::path& file, const std::string& caption) {
    const std::string rel = fs::relative(file, dir_).generic_string();
    md_ << "![" << caption << "](" << rel << ")\n\n";
    html_ << "<figure><img alt=\"" << html_escape(caption) << "\" src=\"data:image/png;base64,"
          << base64(read_file(file)) << "\"><figcaption>" << html_escape(caption)
          << "</figcaption></figure>\n";
  }
  std::string markdown() const { return md_.str(); }
  std::string html(const std::string& title) const {
    return "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" + html_escape(title) +
           "</title><style>body{font-family:sans-serif;max-width:1100px;margin:auto;padding:1em}"
           "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #bbb;padding:"
           "3px 8px;text-align:right}th{background:#eee}img{max-width:100%}figure{margin:1em 0}"
           "</style></head><body>\n" +
           html_.str() + "</body></html>\n";
  }

 private:
  static std::string inline_html(const std::string& s) {
    std::string e = html_escape(s), o;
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

std::vector<double> values_of(const ReportConfig& c, const Figure& f) {
  std::vector<double> v;
  for (const ReportRun* r : c.runs) {
    const double x = figure_value(*r, f);
    if (!std::isnan(x)) v.push_back(x);
  }
  return v;
}

std::string figure_title(const Figure& f) {
  std::string s = f.name;
  std::replace(s.begin(), s.end(), '_', ' ');
  return s + (f.lower_is_better ? " (lower is better)" : " (higher is better)");
}

/// The factor two configurations differ in, when they differ in exactly one; else "".
std::string single_difference(const ReportConfig& a, const ReportConfig& b) {
  std::string diff;
  int n = 0;
  for (const auto& [k, v] : a.values) {
    const auto it = b.values.find(k);
    if (it == b.values.end() || it->second != v) {
      diff = k;
      ++n;
    }
  }
  return n == 1 ? diff : "";
}

struct Comparison {
  double welch_p, mwu_p, d, r;
  report::Interval ci_a, ci_b;
  bool overlap;
};

Comparison compare(const std::vector<double>& a, const std::vector<double>& b) {
  Comparison c{};
  c.welch_p = report::welch_t_test(a, b).p_value;
  c.mwu_p = report::mann_whitney_u(a, b).p_value;
  c.d = report::cohens_d(a, b);
  c.r = report::rank_biserial(a, b);
  c.ci_a = report::mean_ci(a);
  c.ci_b = report::mean_ci(b);
  c.overlap = !(c.ci_a.hi < c.ci_b.lo || c.ci_b.hi < c.ci_a.lo);
  if (a.size() < 2 || b.size() < 2) c.welch_p = std::nan("");
  return c;
}

/// Seeds per configuration for 80% power at two-sided 5% for effect size d (normal approx.).
double seeds_for_power(double d) {
  boost::math::normal n;
  const double z = boost::math::quantile(n, 0.975) + boost::math::quantile(n, 0.8);
  return std::ceil(2.0 * (z / d) * (z / d));
}

std::string ci_text(const report::Interval& ci) {
  return "[" + num(ci.lo) + ", " + num(ci.hi) + "]";
}

/// One recommendation bullet for a goal, from the numbers.
std::string recommend(const ReportExperiment& e, const std::string& goal, const Figure& f,
                      nlohmann::json& out) {
  std::vector<std::pair<double, const ReportConfig*>> ranked;
  for (const auto& c : e.configs) {
    const auto v = values_of(c, f);
    if (!v.empty()) ranked.push_back({report::mean(v), &c});
  }
  if (ranked.empty()) return "For " + goal + ": no run has " + f.name + ".";
  std::stable_sort(ranked.begin(), ranked.end(), [&](const auto& a, const auto& b) {
    return f.lower_is_better ? a.first < b.first : a.first > b.first;
  });
  const ReportConfig& best = *ranked[0].second;
  const auto va = values_of(best, f);
  std::string text = "For **" + goal + "** (" + f.name + ") the data favour **" + best.label +
                     "** (mean " + num(ranked[0].first) + ", 95% CI " +
                     ci_text(report::mean_ci(va)) + ", n = " + std::to_string(va.size()) + ")";
  out = {{"goal", goal}, {"figure", f.name}, {"best", best.label}, {"mean", ranked[0].first}};
  if (ranked.size() == 1) return text + "; it is the only configuration.";
  const ReportConfig& second = *ranked[1].second;
  const auto vb = values_of(second, f);
  const Comparison c = compare(va, vb);
  text += " over the runner-up " + second.label + " (mean " + num(ranked[1].first) + ", CI " +
          ci_text(c.ci_b) + ", n = " + std::to_string(vb.size()) +
          "): Welch p = " + pval(c.welch_p) + ", Mann-Whitney p = " + pval(c.mwu_p) +
          ", Cohen's d = " + num(c.d) + " (" + report::effect_size_word(c.d) + "), the CIs " +
          (c.overlap ? "overlap" : "do not overlap") + ". ";
  std::string strength;
  if (va.size() < 3 || vb.size() < 3)
    strength = "too few seeds to judge";
  else if (c.welch_p < 0.01 && !c.overlap)
    strength = "strong";
  else if (c.welch_p < 0.05 || c.mwu_p < 0.05)
    strength = "moderate";
  else
    strength = "weak";
  out["runner_up"] = second.label;
  out["welch_p"] = c.welch_p;
  out["mann_whitney_p"] = c.mwu_p;
  out["cohens_d"] = c.d;
  out["strength"] = strength;
  text += "Evidence: **" + strength + "**.";
  if (strength != "strong") {
    if (std::isfinite(c.d) && std::fabs(c.d) >= 0.05) {
      const double n = seeds_for_power(std::fabs(c.d));
      text += " Next: about " + num(n) +
              " seeds per configuration would detect a difference of "
              "this size (d = " +
              num(std::fabs(c.d)) + ") with 80% power at the 5% level (now " +
              std::to_string(std::min(va.size(), vb.size())) + ").";
      out["seeds_needed"] = n;
    } else {
      text +=
          " The two are practically equal on this figure (|d| < 0.05): more seeds will not "
          "separate them; choose by another goal.";
    }
  }
  if (f.name == "converged_episode" || f.name == "seconds_to_convergence") {
    for (const ReportConfig* cfg : {&best, &second}) {
      int missing = 0;
      for (const ReportRun* r : cfg->runs) missing += converged(*r) ? 0 : 1;
      if (missing > 0)
        text += " " + std::to_string(missing) + " of " + std::to_string(cfg->runs.size()) +
                " runs of " + cfg->label + " did not converge within " +
                num(static_cast<double>(cfg->runs.front()->files.result.episodes)) +
                " episodes (counted as episodes + 1): train longer.";
    }
  }
  return text;
}

void experiment_section(Doc& doc, render::Renderer& renderer, const ReportExperiment& e,
                        const fs::path& images, nlohmann::json& out, bool quiet) {
  doc.heading(2, "Experiment: " + e.kind);
  std::size_t runs = 0;
  for (const auto& c : e.configs) runs += c.runs.size();
  std::string factors;
  for (const auto& f : e.factors) factors += (factors.empty() ? "" : ", ") + f;
  doc.paragraph(std::to_string(e.configs.size()) + " configurations (varying " + factors + "), " +
                std::to_string(runs) + " runs. Means over seeds with 95% t confidence intervals.");

  doc.heading(3, "Learning curves");
  for (const auto& col : e.curves) {
    const fs::path png = images / (e.kind + "_curve_" + col + ".png");
    draw_curve(renderer, e, col, png);
    doc.image(png, e.kind + ": " + col + " per episode, mean and 95% CI over seeds");
    if (!quiet) std::cout << "  " << png.string() << "\n";
  }

  doc.heading(3, "Comparison");
  std::vector<std::string> header = {"configuration", "n"};
  for (const auto& f : e.figures) header.push_back(f.name + " mean [95% CI]");
  if (e.has_convergence) header.push_back("converged");
  std::vector<std::vector<std::string>> rows;
  nlohmann::json configs = nlohmann::json::array();
  for (const auto& c : e.configs) {
    std::vector<std::string> row = {c.label, std::to_string(c.runs.size())};
    nlohmann::json cj = {{"label", c.label}, {"values", c.values}, {"n", c.runs.size()}};
    for (const auto& f : e.figures) {
      const auto v = values_of(c, f);
      const report::Interval ci = report::mean_ci(v);
      row.push_back(num(report::mean(v)) + " " + ci_text(ci));
      cj["figures"][f.name] = {{"mean", report::mean(v)},
                               {"ci_low", ci.lo},
                               {"ci_high", ci.hi},
                               {"sd", report::sd(v)},
                               {"values", v}};
    }
    if (e.has_convergence) {
      int k = 0;
      for (const ReportRun* r : c.runs) k += converged(*r) ? 1 : 0;
      row.push_back(std::to_string(k) + "/" + std::to_string(c.runs.size()));
      cj["converged_runs"] = k;
    }
    rows.push_back(row);
    configs.push_back(cj);
  }
  doc.table(header, rows);
  std::vector<std::string> notes;
  for (const auto& f : e.figures) notes.push_back("**" + f.name + "**: " + figure_title(f));
  doc.bullets(notes);
  out["configs"] = configs;

  doc.heading(3, "Pairwise tests");
  std::vector<std::vector<std::string>> tests;
  nlohmann::json pairs = nlohmann::json::array();
  for (std::size_t i = 0; i < e.configs.size(); ++i)
    for (std::size_t j = i + 1; j < e.configs.size(); ++j) {
      const std::string factor = single_difference(e.configs[i], e.configs[j]);
      if (factor.empty() && e.configs.size() > 2) continue;
      for (const auto& f : e.figures) {
        if (f.name == "epoch_success_share" || f.name == "decisions_per_second") continue;
        const auto a = values_of(e.configs[i], f), b = values_of(e.configs[j], f);
        if (a.empty() || b.empty()) continue;
        const Comparison c = compare(a, b);
        tests.push_back({e.configs[i].label + " vs " + e.configs[j].label,
                         factor.empty() ? "several" : factor, f.name, num(report::mean(a)),
                         num(report::mean(b)), pval(c.welch_p), num(c.d), pval(c.mwu_p), num(c.r)});
        pairs.push_back({{"a", e.configs[i].label},
                         {"b", e.configs[j].label},
                         {"factor", factor},
                         {"figure", f.name},
                         {"welch_p", c.welch_p},
                         {"cohens_d", c.d},
                         {"mann_whitney_p", c.mwu_p},
                         {"rank_biserial", c.r}});
      }
    }
  if (tests.empty())
    doc.paragraph("No two configurations differ in exactly one factor: nothing to test.");
  else
    doc.table({"pair", "differs in", "figure", "mean A", "mean B", "Welch p", "Cohen's d",
               "Mann-Whitney p", "rank-biserial"},
              tests);
  doc.paragraph(
      "Welch's t-test (unequal variances) and the Mann-Whitney U test (normal "
      "approximation, tie and continuity corrections), both two-sided; Cohen's d with "
      "the pooled SD and the rank-biserial correlation, positive when A is larger.");
  out["pairs"] = pairs;

  doc.heading(3, "Trajectories, policy maps and state visits");
  const Figure& primary = e.figures.front();
  bool any = false;
  for (const auto& c : e.configs) {
    const ReportRun& rep = representative_run(c, primary);
    const fs::path dir = images / (e.kind + "_" + rep.id);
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
    const fs::path heat = images / (e.kind + "_" + c.label + "_visits.png");
    if (draw_visit_heat_map(renderer, c, heat)) pics.push_back(heat);
    if (pics.empty()) continue;
    any = true;
    doc.paragraph("**" + c.label + "**: representative run " + rep.id + " (median " + primary.name +
                  " = " + num(figure_value(rep, primary)) + ").");
    for (const auto& p : pics)
      doc.image(p, c.label + ": " + p.stem().string() + " (" + rep.id + ")");
  }
  if (!any) doc.paragraph("The runs of this experiment have no trajectory images to show.");

  doc.heading(3, "Recommendation");
  std::vector<std::string> rec;
  nlohmann::json recs = nlohmann::json::array();
  auto find = [&](const std::string& name) -> const Figure* {
    for (const auto& f : e.figures)
      if (f.name == name) return &f;
    return nullptr;
  };
  std::vector<std::pair<std::string, const Figure*>> goals;
  if (const Figure* f = find("converged_episode")) goals.push_back({"fastest convergence", f});
  goals.push_back({"best final figure", &e.figures.front()});
  if (const Figure* f = find("seconds_to_convergence"))
    goals.push_back({"best per wall-second", f});
  else if (const Figure* g = find("decisions_per_second"))
    goals.push_back({"best per wall-second", g});
  std::vector<std::string> winners;
  for (const auto& [goal, f] : goals) {
    nlohmann::json j;
    rec.push_back(recommend(e, goal, *f, j));
    recs.push_back(j);
    if (j.contains("best")) winners.push_back(j["best"]);
  }
  if (!winners.empty() &&
      std::all_of(winners.begin(), winners.end(), [&](const auto& w) { return w == winners[0]; }))
    rec.push_back("One configuration, **" + winners[0] + "**, leads on every goal above.");
  else if (!winners.empty())
    rec.push_back("No configuration leads on every goal: pick by the goal that matters.");
  doc.bullets(rec);
  out["recommendations"] = recs;
}

}  // namespace

nlohmann::json write_report(const ReportOptions& o) {
  std::vector<std::string> warnings;
  const std::vector<ReportRun> runs = load_report_runs(o.inputs, warnings);
  const std::vector<ReportExperiment> experiments = group_runs(runs);
  // Every input is read and checked above; only now is anything written. The report directory
  // follows the one output-directory rule: a report's own manifest.json or nothing.
  prepare_output_dir(o.out, "report");
  std::error_code ec;
  fs::create_directories(o.out / "images", ec);
  if (ec) throw runs::InputError(o.out.string() + ": cannot create directory: " + ec.message());
  if (!o.quiet)
    for (const auto& w : warnings) std::cerr << "pitch report: " << w << "\n";

  render::Renderer renderer;
  Doc doc(o.out);
  doc.heading(1, "pitch decision report");
  std::string inputs;
  for (const auto& i : o.inputs) inputs += (inputs.empty() ? "" : ", ") + i.string();
  doc.paragraph(
      "Inputs: " + inputs + " (" + std::to_string(runs.size()) + " runs" +
      (warnings.empty() ? "" : ", " + std::to_string(warnings.size()) + " unfinished left out") +
      ").");
  nlohmann::json report = {{"inputs", inputs}, {"warnings", warnings}};
  for (const ReportExperiment& e : experiments) {
    nlohmann::json ej = {{"kind", e.kind}};
    experiment_section(doc, renderer, e, o.out / "images", ej, o.quiet);
    report["experiments"].push_back(ej);
  }

  doc.heading(2, "Runs");
  std::vector<std::string> keys = {"episodes", "converged_episode", "greedy_steps", "wall_seconds",
                                   "decisions_per_second"};
  std::vector<std::vector<std::string>> rows;
  nlohmann::json rj = nlohmann::json::array();
  for (const ReportRun& r : runs) {
    std::vector<std::string> row = {r.id, r.config, num(static_cast<double>(r.files.result.seed))};
    nlohmann::json j = {{"id", r.id}, {"config", r.config}, {"dir", r.files.dir.string()}};
    for (const auto& k : keys) {
      const auto& s = r.files.summary;
      row.push_back(!s.contains(k) ? "" : s[k].is_number() ? num(s[k].get<double>()) : s[k].dump());
      j[k] = s.value(k, nlohmann::json());
    }
    rows.push_back(row);
    rj.push_back(j);
  }
  std::vector<std::string> header = {"run", "configuration", "seed"};
  header.insert(header.end(), keys.begin(), keys.end());
  doc.table(header, rows);
  report["runs"] = rj;

  write_file_atomic(o.out / "report.md", doc.markdown());
  write_file_atomic(o.out / "report.html", doc.html("pitch decision report"));
  write_json(o.out / "report.json", report);
  nlohmann::json manifest = directory_manifest("report");
  manifest["inputs"] = inputs;
  write_json(o.out / kManifestFile, manifest);
  return report;
}

}  // namespace pitch::report
