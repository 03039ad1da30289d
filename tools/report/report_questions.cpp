#include "tools/report/report_questions.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "tools/report/evidence_text.h"
#include "tools/runs/errors.h"
#include "tools/runs/kinds.h"
#include "tools/runs/output_files.h"
#include "tools/runs/sweep_questions.h"

namespace pitch::report {
namespace {

namespace fs = std::filesystem;

/// The report's bootstrap for comparisons: percentile intervals, 2,000 resamples, a fixed seed.
stats::BootstrapOptions comparison_bootstrap() {
  stats::BootstrapOptions o;
  o.resamples = 2000;
  o.seed = 20261215;
  return o;
}

Question question_from_json(const nlohmann::json& j) {
  Question q;
  q.figure = j.at("figure").get<std::string>();
  q.factor = j.at("factor").get<std::string>();
  q.against = j.value("against", std::string());
  if (j.contains("at"))
    for (const auto& [k, v] : j.at("at").items()) q.at[k] = v.get<std::string>();
  q.axis = j.at("axis").get<std::string>();
  if (q.axis != "per-episode" && q.axis != "per-environment-step")
    throw std::invalid_argument("axis '" + q.axis + "' is neither per-episode nor " +
                                "per-environment-step");
  q.lower_is_better = j.at("lower_is_better").get<bool>();
  q.goal = j.value("goal", std::string());
  q.declared = j.value("declared", true);
  return q;
}

bool is_td0(const ReportConfig& c) {
  return !c.runs.empty() && c.runs.front()->files.world.learning.algo == learning::Algorithm::Td0;
}

double mean_wall_seconds(const ReportExperiment& e, const std::string& label) {
  for (const auto& c : e.configs)
    if (c.label == label) {
      double s = 0.0;
      for (const ReportRun* r : c.runs) s += r->files.result.wall_seconds;
      return c.runs.empty() ? 0.0 : s / static_cast<double>(c.runs.size());
    }
  return 0.0;
}

std::string held_text(const std::map<std::string, std::string>& fixed) {
  std::string t;
  for (const auto& [k, v] : fixed) t += (t.empty() ? "" : ", ") + k + " = " + v;
  return t;
}

/// One comparison's clause of a question's sentence.
std::string clause(const ReportExperiment& e, const QuestionAnswer& a,
                   const stats::FactorComparison& c, const stats::Recommendation& r) {
  const std::string family =
      a.family_size > 1
          ? ", Holm p " + p_relation(r.p_holm) + " in a family of " + std::to_string(a.family_size)
          : ", p " + p_relation(r.p_holm);
  switch (r.verdict) {
    case stats::Verdict::kNoEvents:
      return "cannot decide: no run of either got there within the common horizon of " +
             num(c.horizon);
    case stats::Verdict::kEqual:
      return "equal in every run (" + num(c.constant_value) + ")";
    case stats::Verdict::kTooFewSeeds:
      return "cannot decide at " + std::to_string(r.seeds) +
             " seeds: a comparison needs 3 seeds a side";
    case stats::Verdict::kUse:
      return "use **" + r.better + "** over " + r.worse + ": " + r.strength +
             " evidence (P(better) = " + num(r.p_better.value) + " [" + num(r.p_better.ci.lo) +
             ", " + num(r.p_better.ci.hi) + "], " + std::to_string(r.seeds) + " seeds" + family +
             ")";
    case stats::Verdict::kCannotDecide:
      break;
  }
  std::string t = "cannot decide at " + std::to_string(r.seeds) + " seeds (P(" + r.better +
                  " better) = " + num(r.p_better.value) + family;
  if (c.rank_only)
    t += "; reached in " + std::to_string(c.reached_a) + " of " + std::to_string(c.n_a) + " (" +
         c.level_a + ") and " + std::to_string(c.reached_b) + " of " + std::to_string(c.n_b) +
         " (" + c.level_b + ")" +
         (std::isfinite(c.horizon) ? " within the common horizon of " + num(c.horizon) : "");
  t += ")";
  const double minutes_per_seed =
      (mean_wall_seconds(e, c.label_a) + mean_wall_seconds(e, c.label_b)) / 60.0;
  if (c.rank_only && std::isfinite(r.rank_seeds_needed) &&
      r.rank_seeds_needed > static_cast<double>(r.seeds))
    t += "; about " + num(r.rank_seeds_needed) + " seeds (about " +
         num(std::max(1.0, std::round(r.rank_seeds_needed * minutes_per_seed))) +
         " min of runs here) would detect P(better) = " + num(r.p_better.value) +
         " (Noether's approximation for the rank test)";
  if (std::isfinite(r.seeds_needed) && std::isfinite(r.difference) && r.difference > 0.0) {
    if (r.seeds_needed > static_cast<double>(r.seeds)) {
      const double minutes = r.seeds_needed * minutes_per_seed;
      t += "; about " + num(r.seeds_needed) + " seeds (about " +
           num(std::max(1.0, std::round(minutes))) +
           " min of runs here) would detect a difference of " + num(r.difference);
    } else {
      t += "; by the normal approximation these seeds would detect the observed difference of " +
           num(r.difference) +
           ", but the exact rank test does not reach the corrected level: " + "run more seeds";
    }
  } else if (std::isfinite(r.mdd)) {
    t += "; the smallest difference these seeds detect is " + num(r.mdd);
  }
  return t;
}

}  // namespace

DeclaredQuestions read_questions(const std::vector<fs::path>& inputs) {
  DeclaredQuestions out;
  for (const fs::path& in : inputs) {
    const fs::path index_file = in / "index.json";
    if (!fs::is_regular_file(index_file)) continue;
    const nlohmann::json index = runs::read_json(index_file);
    const std::string problem = index.contains("sweep") && index["sweep"].is_string()
                                    ? index["sweep"].get<std::string>()
                                    : in.filename().string();
    try {
      if (index.contains("factors"))
        for (const auto& f : index.at("factors"))
          out.factors_by_problem[problem].push_back(f.get<std::string>());
      if (!index.contains("questions")) continue;
      std::vector<Question>& list = out.by_problem[problem];
      for (const auto& q : index.at("questions")) list.push_back(question_from_json(q));
    } catch (const std::exception& e) {
      throw runs::InputError(index_file.string() + ": malformed questions: " + e.what());
    }
  }
  return out;
}

std::vector<Question> questions_of(const ReportExperiment& e, const DeclaredQuestions& d) {
  if (const auto it = d.by_problem.find(e.problem); it != d.by_problem.end() && !it->second.empty())
    return it->second;
  // The first factor the configurations vary, in sweep-file order (run directories: algo).
  std::vector<std::string> order = e.factors;
  if (const auto it = d.factors_by_problem.find(e.problem); it != d.factors_by_problem.end())
    order = it->second;
  else
    std::stable_partition(order.begin(), order.end(), [](const auto& f) { return f == "algo"; });
  std::string factor;
  for (const std::string& f : order) {
    std::set<std::string> levels;
    for (const ReportConfig& c : e.configs)
      if (c.values.count(f)) levels.insert(c.values.at(f));
    if (levels.size() > 1) {
      factor = f;
      break;
    }
  }
  if (factor.empty()) return {};
  std::vector<Question> out;
  const ReportRun& any = *e.configs.front().runs.front();
  for (const auto& j : runs::default_questions(runs::kind_spec(any.files.world.kind), factor))
    out.push_back(question_from_json(j));
  return out;
}

std::string goal_text(const Question& q) {
  if (!q.goal.empty()) return q.goal;
  if (q.figure == "converged_episode") return "fastest convergence, per episode";
  if (q.figure == "decisions_to_convergence") return "fastest convergence, per environment step";
  std::string name = q.figure;
  std::replace(name.begin(), name.end(), '_', ' ');
  return (q.lower_is_better ? "lowest " : "highest ") + name;
}

std::vector<stats::FactorComparison> figure_comparisons(const ReportExperiment& e, const Figure& f,
                                                        bool lower_is_better) {
  std::vector<stats::ConfigSample> samples;
  for (const ReportConfig& c : e.configs) {
    stats::ConfigSample sample{c.label, c.values, {}, {}, {}};
    for (const ReportRun* r : c.runs) {
      const runs::FigureReading reading = reading_of(*r, f);
      const double x = runs::ranked_value(reading, lower_is_better);
      if (std::isnan(x)) continue;
      sample.x.push_back(x);
      sample.seeds.push_back(r->files.result.seed);
      // A "time to" figure is censored at the two sides' common horizon (compare_by_factor).
      if (f.censored) sample.horizon.push_back(reading.horizon);
    }
    samples.push_back(std::move(sample));
  }
  // A censored figure is compared by rank only: the placeholders of runs that never got there
  // make per-seed differences meaningless.
  std::vector<stats::FactorComparison> list =
      compare_by_factor(samples, lower_is_better, comparison_bootstrap(), !f.censored);
  // TD(0) learns state values (prediction) and acts by the SARSA table it learns alongside: it
  // is no control method to recommend, so it is never compared with one.
  std::map<std::string, bool> td0;
  for (const ReportConfig& c : e.configs) td0[c.label] = is_td0(c);
  std::erase_if(list,
                [&](const stats::FactorComparison& c) { return td0[c.label_a] != td0[c.label_b]; });
  return list;
}

bool asks(const Question& q, const stats::FactorComparison& c) {
  if (c.factor != q.factor) return false;
  if (!q.against.empty() && c.level_a != q.against && c.level_b != q.against) return false;
  for (const auto& [k, v] : q.at) {
    const auto it = c.fixed.find(k);
    if (it == c.fixed.end() || it->second != v) return false;
  }
  return true;
}

std::vector<QuestionAnswer> answer_questions(const ReportExperiment& e,
                                             const std::vector<Question>& questions) {
  std::vector<QuestionAnswer> out;
  for (const Question& q : questions) {
    QuestionAnswer a;
    a.question = q;
    for (const Figure& f : e.figures)
      if (f.name == q.figure) a.figure = &f;
    if (a.figure) {
      for (stats::FactorComparison& c : figure_comparisons(e, *a.figure, q.lower_is_better))
        if (asks(q, c)) a.comparisons.push_back(std::move(c));
      // The question's family: its comparisons that test something.
      std::vector<stats::FactorComparison*> family;
      for (stats::FactorComparison& c : a.comparisons)
        if (!c.constant && !c.no_events) family.push_back(&c);
      holm_family(family);
      a.family_size = family.size();
      a.alpha = family.empty() ? 0.05 : 0.05 / static_cast<double>(family.size());
      for (const stats::FactorComparison& c : a.comparisons)
        a.recommendations.push_back(recommend(c));
    }
    out.push_back(std::move(a));
  }
  return out;
}

std::vector<std::pair<std::string, double>> env_steps_per_episode(const ReportExperiment& e) {
  std::vector<std::pair<std::string, double>> out;
  for (const auto& c : e.configs) {
    double steps = 0.0, episodes = 0.0;
    for (const ReportRun* r : c.runs)
      if (r->metrics.columns.count("env_steps"))
        for (double v : r->metrics.columns.at("env_steps")) {
          steps += v;
          episodes += 1.0;
        }
    if (episodes > 0.0) out.push_back({c.label, steps / episodes});
  }
  return out;
}

bool unequal_budgets(const std::vector<std::pair<std::string, double>>& per_episode) {
  if (per_episode.size() < 2) return false;
  const auto [fewest, most] =
      std::minmax_element(per_episode.begin(), per_episode.end(),
                          [](const auto& a, const auto& b) { return a.second < b.second; });
  return most->second > 1.2 * fewest->second;
}

std::string question_sentence(const ReportExperiment& e, const QuestionAnswer& a) {
  const Question& q = a.question;
  std::string t = "**" + e.id() + "**, " + goal_text(q) + " (" + q.figure + "), " + q.factor +
                  (q.against.empty() ? "" : " against " + q.against) +
                  (q.at.empty() ? "" : " at " + held_text(q.at)) + ": ";
  if (!a.figure) return t + "the runs do not have this figure: cannot answer.";
  if (a.comparisons.empty())
    return t + "no two configurations differ in " + q.factor + " alone: nothing to compare.";
  for (std::size_t i = 0; i < a.comparisons.size(); ++i) {
    const stats::FactorComparison& c = a.comparisons[i];
    if (i) t += "; ";
    if (a.comparisons.size() > 1)
      t += (c.fixed.empty() ? c.level_a + " vs " + c.level_b : "at " + held_text(c.fixed)) +
           (q.against.empty() || c.fixed.empty() ? "" : ", " + c.level_a + " vs " + c.level_b) +
           ": ";
    t += clause(e, a, c, a.recommendations[i]);
  }
  if (!a.figure->censored && unequal_budgets(env_steps_per_episode(e)))
    t += " (after equal episodes, not equal data: the configurations spend different "
         "environment steps per episode)";
  return t + ".";
}

nlohmann::json question_answer_json(const ReportExperiment& e, const QuestionAnswer& a) {
  const Question& q = a.question;
  nlohmann::json comparisons = nlohmann::json::array();
  for (std::size_t i = 0; i < a.comparisons.size(); ++i) {
    const stats::FactorComparison& c = a.comparisons[i];
    const stats::Recommendation& r = a.recommendations[i];
    comparisons.push_back({{"a", c.label_a},
                           {"b", c.label_b},
                           {"fixed", c.fixed},
                           {"test", c.test},
                           {"p_value", c.p_value},
                           {"holm_p", c.p_holm},
                           {"in_family", !c.constant && !c.no_events},
                           {"p_improvement", c.improvement.value},
                           {"p_improvement_ci", {c.improvement.ci.lo, c.improvement.ci.hi}},
                           {"power_alpha", c.alpha},
                           {"minimum_detectable_difference", c.mdd},
                           {"seeds_needed", c.seeds_needed},
                           {"rank_seeds_needed", c.rank_seeds_needed},
                           {"evidence", evidence_word(r)},
                           {"better", r.better}});
  }
  return {{"experiment", e.id()},
          {"figure", q.figure},
          {"factor", q.factor},
          {"against", q.against},
          {"at", q.at},
          {"axis", q.axis},
          {"lower_is_better", q.lower_is_better},
          {"goal", goal_text(q)},
          {"declared", q.declared},
          {"family_size", a.family_size},
          {"alpha", a.alpha},
          {"comparisons", comparisons},
          {"sentence", question_sentence(e, a)}};
}

}  // namespace pitch::report
