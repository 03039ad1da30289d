// pitch report questions: the questions the report answers about each experiment (declared in
// the sweep file, carried by the sweep's index.json, or the documented defaults), each
// compared within its own Holm family, with power at the alpha that family applies, and the
// bottom-line sentence that answers it.
#pragma once

#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "tools/report/report_data.h"
#include "tools/stats/comparisons.h"
#include "tools/stats/recommend.h"

namespace pitch::report {

/// One question about an experiment: which level of `factor` is better on `figure`.
struct Question {
  std::string figure;
  std::string factor;
  std::string against;                    ///< only comparisons with this level ("" = all)
  std::map<std::string, std::string> at;  ///< other factors held at these levels
  std::string axis = "per-episode";       ///< or "per-environment-step"
  bool lower_is_better = true;
  std::string goal;       ///< words for it ("" = made from figure and axis)
  bool declared = false;  ///< written in the sweep file (else a default)
};

/// The questions the inputs declare: for each sweep input (index.json with a `questions`
/// list), its problem name -> its questions and its factors in file order. Inputs without a
/// list (run directories, older sweeps) are absent. runs::InputError for a malformed list.
struct DeclaredQuestions {
  std::map<std::string, std::vector<Question>> by_problem;
  std::map<std::string, std::vector<std::string>> factors_by_problem;
};
DeclaredQuestions read_questions(const std::vector<std::filesystem::path>& inputs);

/// The questions of `e`: those its sweep declares, else the defaults (runs::default_questions:
/// the kind's "time to" figures on their axes and its primary figure, about the first factor
/// the configurations vary, in sweep-file order).
std::vector<Question> questions_of(const ReportExperiment& e, const DeclaredQuestions& declared);

/// The goal of a question in words ("fastest convergence, per episode", "best final steps").
std::string goal_text(const Question& q);

/// Every single-factor comparison of `e` on figure `f`, `lower_is_better` orienting it (TD(0)
/// never compared with a control method). Not in any family: p_holm is p_value.
std::vector<stats::FactorComparison> figure_comparisons(const ReportExperiment& e, const Figure& f,
                                                        bool lower_is_better);

/// One question answered: its comparisons (the factor's levels, the others held equal), Holm
/// within them alone, their recommendations.
struct QuestionAnswer {
  Question question;
  const Figure* figure = nullptr;  ///< null: the runs do not have the figure
  std::vector<stats::FactorComparison> comparisons;
  std::vector<stats::Recommendation> recommendations;  ///< one per comparison
  std::size_t family_size = 0;  ///< the comparisons tested (not constant, not without events)
  double alpha = 0.05;          ///< the level Holm applies first: 0.05 / family size
};

/// Answers each question of `e`.
std::vector<QuestionAnswer> answer_questions(const ReportExperiment& e,
                                             const std::vector<Question>& questions);

/// True when comparison `c` (of any figure of `e`) is one question `q` asks.
bool asks(const Question& q, const stats::FactorComparison& c);

/// Mean environment steps per episode of each configuration (label, steps), for those whose
/// runs count them.
std::vector<std::pair<std::string, double>> env_steps_per_episode(const ReportExperiment& e);

/// Whether the configurations spend more than 20% different data per episode.
bool unequal_budgets(const std::vector<std::pair<std::string, double>>& per_episode);

/// The bottom line's sentence for one answered question of `e`: "use X for G: strong evidence
/// (P(better) = 0.842 [0.62, 1], 10 seeds, ...)", or "cannot decide at n seeds; about N seeds
/// (about T min of runs here) would detect a difference of D", per comparison of its family.
std::string question_sentence(const ReportExperiment& e, const QuestionAnswer& a);

/// The question and its answer as report.json carries them.
nlohmann::json question_answer_json(const ReportExperiment& e, const QuestionAnswer& a);

}  // namespace pitch::report
