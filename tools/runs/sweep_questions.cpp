#include "tools/runs/sweep_questions.h"

#include <algorithm>

#include "tools/runs/kinds.h"
#include "tools/runs/sweep_run.h"
#include "worlds/map_reader.h"
#include "worlds/world_loader.h"

namespace pitch::runs {
namespace {

using worlds::ConfigError;
using worlds::QuestionAxis;
using worlds::SweepQuestion;

/// The registry entry of a compared figure ("final X": column X's).
const FigureSpec* compared_spec(const KindSpec& spec, const std::string& name) {
  const std::string prefix = "final ";
  const std::string base = name.rfind(prefix, 0) == 0 ? name.substr(prefix.size()) : name;
  return figure_spec(spec.kind, base);
}

/// The figures a question may ask about: the kind's compared ones that are results.
std::string askable(const KindSpec& spec) {
  std::string t;
  for (const std::string& name : spec.compared) {
    const FigureSpec* f = compared_spec(spec, name);
    if (f && !f->wall_clock && !f->baseline) t += (t.empty() ? "" : ", ") + name;
  }
  return t;
}

/// The experiment kind of the sweep's first configuration (every configuration is one kind:
/// the report groups runs by kind, and a question about two kinds would compare nothing).
const KindSpec& kind_of(const worlds::Sweep& sweep) {
  const std::vector<SweepJob> jobs = plan_jobs(sweep);
  std::vector<std::string> overrides = jobs.front().overrides;
  return kind_spec(worlds::load_world(sweep.world, overrides).kind);
}

bool default_lower(const KindSpec& spec, const std::string& figure) {
  const FigureSpec* f = compared_spec(spec, figure);
  return f ? f->lower_is_better : true;
}

nlohmann::json question_json(const std::string& figure, const std::string& factor,
                             const std::string& against,
                             const std::vector<std::pair<std::string, std::string>>& at,
                             QuestionAxis axis, bool lower, const std::string& goal,
                             bool declared) {
  nlohmann::json held = nlohmann::json::object();
  for (const auto& [k, v] : at) held[k] = v;
  return {{"figure", figure},
          {"factor", factor},
          {"against", against},
          {"at", held},
          {"axis", worlds::axis_name(axis)},
          {"lower_is_better", lower},
          {"goal", goal},
          {"declared", declared}};
}

}  // namespace

void check_questions(const worlds::Sweep& sweep) {
  if (sweep.questions.empty()) return;
  const KindSpec& spec = kind_of(sweep);
  for (const SweepQuestion& q : sweep.questions) {
    const bool compared =
        std::find(spec.compared.begin(), spec.compared.end(), q.figure) != spec.compared.end();
    const FigureSpec* f = compared ? compared_spec(spec, q.figure) : nullptr;
    if (!f)
      throw ConfigError(q.figure_mark, q.path + ".figure",
                        "'" + worlds::excerpt(q.figure) + "' is not a figure " + spec.name +
                            " runs are compared on (" + askable(spec) + ")");
    if (f->wall_clock)
      throw ConfigError(q.figure_mark, q.path + ".figure",
                        q.figure +
                            " measures the machine as much as the method (wall clock): it is "
                            "run information, never a question");
    if (f->baseline)
      throw ConfigError(q.figure_mark, q.path + ".figure",
                        q.figure +
                            " is a fixed policy's figure, the same for every configuration: "
                            "there is nothing to compare");
    if (f->censored) {
      const QuestionAxis own =
          f->environment_steps ? QuestionAxis::kPerEnvironmentStep : QuestionAxis::kPerEpisode;
      if (q.axis != own)
        throw ConfigError(q.axis_mark, q.path + ".axis",
                          q.figure + " counts " +
                              (f->environment_steps ? "environment steps" : "episodes") +
                              ": ask it " + worlds::axis_name(own) +
                              (own == QuestionAxis::kPerEpisode
                                   ? " (per-environment-step: decisions_to_convergence)"
                                   : " (per-episode: converged_episode)"));
      if (q.lower_is_better && !*q.lower_is_better)
        throw ConfigError(q.direction_mark, q.path + ".direction",
                          q.figure + " is a \"time to\" figure: sooner is better (lower)");
    } else if (q.axis == QuestionAxis::kPerEnvironmentStep) {
      throw ConfigError(q.axis_mark, q.path + ".axis",
                        q.figure +
                            " is measured after equal training episodes: ask it per-episode "
                            "(per environment step, ask a \"time to\" figure counted in "
                            "environment steps, such as decisions_to_convergence)");
    }
  }
}

nlohmann::json questions_json(const worlds::Sweep& sweep) {
  nlohmann::json out = nlohmann::json::array();
  if (sweep.questions.empty()) return out;
  const KindSpec& spec = kind_of(sweep);
  for (const SweepQuestion& q : sweep.questions)
    out.push_back(question_json(q.figure, q.factor, q.against, q.at, q.axis,
                                q.lower_is_better.value_or(default_lower(spec, q.figure)), q.goal,
                                true));
  return out;
}

nlohmann::json default_questions(const KindSpec& spec, const std::string& factor) {
  nlohmann::json out = nlohmann::json::array();
  for (const std::string& name : spec.compared) {
    const FigureSpec* f = compared_spec(spec, name);
    if (!f || !f->censored || f->wall_clock || f->baseline) continue;
    out.push_back(question_json(
        name, factor, "", {},
        f->environment_steps ? QuestionAxis::kPerEnvironmentStep : QuestionAxis::kPerEpisode,
        f->lower_is_better, "", false));
  }
  for (const std::string& name : spec.compared) {
    const FigureSpec* f = compared_spec(spec, name);
    if (!f || f->wall_clock || f->baseline) continue;
    if (!f->censored)
      out.push_back(question_json(name, factor, "", {}, QuestionAxis::kPerEpisode,
                                  f->lower_is_better, "", false));
    break;  // the primary figure: the first result the kind compares
  }
  return out;
}

}  // namespace pitch::runs
