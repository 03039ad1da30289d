// pitch::runs evaluation of a finished run (run_eval.h): one evaluator per experiment kind.
#include "tools/runs/run_eval.h"

#include <cmath>
#include <cstdio>
#include <vector>

#include "agents/ball_finding_eval.h"
#include "agents/keepaway.h"
#include "learning/gridworld.h"
#include "learning/table_file.h"
#include "tools/runs/confrontation_eval.h"
#include "tools/runs/errors.h"
#include "tools/runs/figure_values.h"
#include "tools/runs/keepaway_weights.h"
#include "tools/runs/kinds.h"
#include "tools/runs/output_files.h"

namespace pitch::runs {
namespace {

learning::AnyQTable load_table(const RunFiles& run, std::uint32_t states, std::uint32_t actions) {
  learning::TableInfo info;
  learning::AnyQTable q = learning::load_any_q_table(run.dir / "q.qtable", states, actions, &info);
  if (info.world_hash != run.world.content_hash)
    throw InputError((run.dir / "q.qtable").string() +
                     ": the table was trained on another world (hash " + hex64(info.world_hash) +
                     ", config.yaml has " + hex64(run.world.content_hash) + ")");
  return q;
}

nlohmann::json eval_json(const agents::GreedyEvaluation& e) {
  return {{"steps", e.steps},     {"optimal_steps", e.optimal_steps}, {"success", e.success},
          {"optimal", e.optimal}, {"physics_steps", e.physics_steps}, {"area_path", e.area_path}};
}

/// The placements' summary: a placement whose greedy path loops or never reaches the ball is
/// the worst outcome, never a short path: the decisions are summarised by their median with
/// failures ranked last (ranked_value), and "k of n reached" says how many got there.
void summarize_placements(const std::vector<agents::GreedyEvaluation>& runs, EvalOutcome& out) {
  const agents::GreedySummary s = agents::summarize(runs);
  nlohmann::json each = nlohmann::json::array();
  std::vector<double> steps, optimum;
  int reached = 0;
  for (const auto& r : runs) {
    each.push_back(eval_json(r));
    const FigureReading x = r.success ? FigureReading{ValueState::kMeasured, double(r.steps)}
                                      : FigureReading{ValueState::kFailed};
    steps.push_back(ranked_value(x, true));
    optimum.push_back(r.optimal_steps);
    reached += r.success;
  }
  const double median_steps = ranked_median(steps);
  out.result["placements"] = {
      {"runs", s.runs},
      {"success_rate", s.success_rate},
      {"optimal_rate", s.optimal_rate},
      // No mean of failures.
      {"mean_steps", static_cast<std::uint64_t>(reached) < s.runs ? nlohmann::json()
                                                                  : nlohmann::json(s.mean_steps)},
      {"mean_optimal_steps", s.mean_optimal_steps},
      {"mean_excess_steps", s.mean_excess_steps},
      {"each", each},
      {"reached", reached},
      {"median_steps",
       std::isfinite(median_steps) ? nlohmann::json(median_steps) : nlohmann::json()},
      {"median_optimal_steps", ranked_median(optimum)}};
  const int placements = static_cast<int>(s.runs);
  const int optimal = static_cast<int>(std::lround(s.optimal_rate * placements));
  const std::string median_text = std::isfinite(median_steps)
                                      ? format_double(median_steps) + " decisions"
                                      : std::string("failed (half or more never reach the ball)");
  char line[256];
  std::snprintf(line, sizeof line,
                "%d random placements: reached the ball in %d of %d, optimal in %d of %d; "
                "median %s vs optimum median %s (failures ranked worst)\n",
                placements, reached, placements, optimal, placements, median_text.c_str(),
                format_double(ranked_median(optimum)).c_str());
  out.report += line;
}

}  // namespace

void evaluate_ball_finding_run(const RunFiles& run, const EvalRequest& request, EvalOutcome& out) {
  agents::BallFindingEnv env(run.world.sim, run.world.ball_finding, 0);
  const learning::AnyQTable q = load_table(run, env.num_states(), env.num_actions());
  learning::Rng rng(request.seed);
  const agents::GreedyEvaluation start = agents::evaluate_greedy(env, q, rng);
  out.result["start"] = eval_json(start);
  char line[256];
  // A greedy path that does not reach the ball is a failure, not a short path.
  if (start.success)
    std::snprintf(line, sizeof line, "from the start: %d decisions, optimum %d, %s\n", start.steps,
                  start.optimal_steps, start.optimal ? "optimal" : "found");
  else
    std::snprintf(line, sizeof line,
                  "from the start: the greedy path fails (ball not reached, stopped after %d "
                  "decisions), optimum %d\n",
                  start.steps, start.optimal_steps);
  out.report += line;
  if (request.placements <= 0) return;
  const auto runs = agents::evaluate_greedy_placements(
      run.world.sim, run.world.ball_finding, q, request.placements, request.seed, 0, request.stop);
  out.done = runs.size();
  if (request.stop && request.stop()) {
    out.stopped = true;
    return;
  }
  summarize_placements(runs, out);
}

void evaluate_gridworld_run(const RunFiles& run, const EvalRequest& request, EvalOutcome& out) {
  learning::Gridworld env(run.world.gridworld);
  const learning::AnyQTable q = load_table(run, env.num_states(), env.num_actions());
  learning::Rng rng(request.seed);
  const auto rollout = learning::greedy_rollout(env, q, env.num_states(), rng);
  out.result["start"] = {
      {"steps", rollout.steps()}, {"success", rollout.success}, {"return", rollout.total_reward}};
  char line[256];
  std::snprintf(line, sizeof line, "greedy path: %zu steps, return %g, %s\n", rollout.steps(),
                rollout.total_reward,
                rollout.success ? "goal reached" : "goal not reached (loops)");
  out.report += line;
}

void evaluate_shoot_run(const RunFiles& run, const EvalRequest& request, EvalOutcome& out) {
  out.result["eval"] = evaluate_shoot_run_files(run, request.placements, request.seed, out.report);
}

void evaluate_team_run(const RunFiles& run, const EvalRequest& request, EvalOutcome& out) {
  out.result["eval"] =
      evaluate_confrontation_run(run, request.placements, request.seed, out.report);
}

void evaluate_keepaway_run(const RunFiles& run, const EvalRequest& request, EvalOutcome& out) {
  // The learned keepers (greedy on weights.lweights) and the study's three benchmark policies,
  // each on the same K kick-offs drawn from the seed.
  const agents::KeepawayDef& def = run.world.keepaway;
  const learning::LinearSarsaLambda learner = load_keepaway_weights(run);
  agents::KeepawayEnv env(run.world.sim, def);
  const int k = request.placements > 0 ? request.placements : def.eval_episodes;
  const std::pair<const char*, agents::KeepawayPolicy> policies[] = {
      {"learned", agents::KeepawayPolicy::kLearned},
      {"random", agents::KeepawayPolicy::kRandom},
      {"hold", agents::KeepawayPolicy::kHold},
      {"hand_coded", agents::KeepawayPolicy::kHandCoded}};
  out.result["eval_episodes"] = k;
  char line[256];
  for (const auto& [name, policy] : policies) {
    const agents::KeepawayEvaluation e =
        agents::evaluate_keepaway(env, policy, &learner, k, request.seed);
    out.result[name] = {{"mean_duration", e.mean_duration},
                        {"sd_duration", e.sd_duration},
                        {"mean_passes", e.mean_passes},
                        {"taker_rate", e.taker_rate},
                        {"out_rate", e.out_rate}};
    std::snprintf(line, sizeof line,
                  "%-10s %d kick-offs: %.2f s (sd %.2f), %.2f passes, taker %.0f%%, out %.0f%%\n",
                  name, k, e.mean_duration, e.sd_duration, e.mean_passes, 100 * e.taker_rate,
                  100 * e.out_rate);
    out.report += line;
  }
}

EvalOutcome evaluate_run(const RunFiles& run, const EvalRequest& request) {
  const KindSpec& spec = kind_spec(run.world.kind);
  if (!spec.evaluate)
    throw InputError(run.dir.string() + ": nothing to evaluate for a run without an experiment");
  EvalOutcome out;
  out.result = {{"run", run.dir.string()}, {"world", run.world.name}};
  spec.evaluate(run, request, out);
  return out;
}

}  // namespace pitch::runs
