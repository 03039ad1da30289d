#include "tools/runs/kinds.h"

#include <stdexcept>

namespace pitch::runs {
namespace {

using worlds::ExperimentKind;

/// Figures of every trained run (metrics.csv and summary.json).
const std::vector<FigureSpec>& common_figures() {
  static const std::vector<FigureSpec> f = {
      {"steps", true},
      {"return", false},
      {"success", false},
      {"mean_steps", true},
      {"mean_return", false},
      {"success_rate", false},
      {"decisions", true},
      {"env_steps", true},
      {"physics_steps", true},
      {.name = "wall_seconds", .wall_clock = true},
      {.name = "decisions_per_second", .lower_is_better = false, .wall_clock = true},
      {.name = "physics_steps_per_second", .lower_is_better = false, .wall_clock = true},
      {.name = "seconds_to_convergence", .censored = true, .wall_clock = true, .derived = true},
      {.name = "decisions_to_convergence",
       .censored = true,
       .derived = true,
       .profile = true,
       .environment_steps = true}};
  return f;
}

std::unique_ptr<Experiment> make_none(const worlds::World&, const ExperimentOptions&) {
  return nullptr;
}

std::unique_ptr<Experiment> make_gridworld(const worlds::World& w, const ExperimentOptions&) {
  return make_gridworld_experiment(w);
}

/// Team play: every baseline (random, scripted, chase) as a line on the home team's curves.
std::vector<CurveReference> confrontation_references() {
  std::vector<CurveReference> refs;
  for (const char* column :
       {"possession_ratio_home", "steal_ratio_home", "goals_home", "goals_away"})
    for (const auto& [suffix, label] :
         {std::pair<const char*, const char*>{"_scripted", "scripted team (evaluation)"},
          {"_chase", "always go for the ball (evaluation)"},
          {"_random", "random actions (evaluation)"}})
      refs.push_back({column, std::string(column) + suffix, label});
  return refs;
}

/// The table; experiment_kinds() adds the names (worlds::kind_name: one spelling per kind).
std::vector<KindSpec> kind_table() {
  return {
      {ExperimentKind::kNone, "", make_none, {}, {}, {}, 1, {}},
      {ExperimentKind::kGridworld,
       "",
       make_gridworld,
       {{.name = "greedy_steps", .failed_unless = "greedy_success"},
        {"greedy_return", false},
        {"greedy_success", false},
        {"cliff_falls", true}},
       {"steps", "greedy_steps", "return", "success"},
       {"final steps", "greedy_steps", "wall_seconds", "decisions_per_second", "final return"},
       1,
       {},
       evaluate_gridworld_run,
       kind_result_type<GridworldResult>()},
      {ExperimentKind::kBallFinding,
       "",
       make_ball_finding_experiment,
       {{.name = "greedy_steps", .missing = -1.0, .failed_unless = "greedy_success"},
        {"greedy_success", false},
        {"greedy_optimal", false},
        {.name = "converged_episode", .censored = true, .profile = true},
        {"optimal_steps", true},
        {"physics_time", true},
        {"physics_seconds", true},
        {"epoch_success_share", false},
        {"ball_area_changes", true},
        {"faults", true}},
       {"steps", "greedy_steps", "return", "success"},
       {"final steps", "converged_episode", "decisions_to_convergence", "greedy_steps",
        "epoch_success_share", "wall_seconds", "decisions_per_second", "seconds_to_convergence",
        "final return"},
       1,
       {},
       evaluate_ball_finding_run,
       kind_result_type<BallFindingResult>(),
       true},
      {ExperimentKind::kShoot,
       "",
       make_shoot_experiment,
       {{.name = "goal_rate_greedy", .lower_is_better = false, .profile = true},
        {.name = "goal_rate_random", .lower_is_better = false, .baseline = true},
        {.name = "goal_rate_scripted", .lower_is_better = false, .baseline = true},
        {"training_goals", false},
        {"goal", false},
        {"save", true},
        {"lost", true},
        {"own_goal", true},
        {"timeout", true},
        {"faults", true},
        {"shots", true},
        {"dribbles", true},
        {"moves", true},
        {"time_to_goal", true},
        {"reward_goal", false},
        {"reward_save", false},
        {"reward_lost", false},
        {"reward_timeout", false},
        {"reward_step", false}},
       {"goal", "steps", "return", "success"},
       {"goal_rate_greedy", "final goal", "goal_rate_random", "goal_rate_scripted", "wall_seconds",
        "decisions_per_second", "final return"},
       1,
       {},
       evaluate_shoot_run,
       kind_result_type<ShootResult>(),
       true},
      {ExperimentKind::kConfrontation,
       "",
       make_confrontation_experiment,
       {{.name = "goal_difference", .lower_is_better = false, .profile = true, .threshold = 0.0},
        {.name = "goal_difference_random", .lower_is_better = false, .baseline = true},
        {.name = "goal_difference_scripted", .lower_is_better = false, .baseline = true},
        {.name = "goal_difference_chase", .lower_is_better = false, .baseline = true},
        {.name = "possession_ratio_home",
         .lower_is_better = false,
         .profile = true,
         .threshold = 0.5},
        {.name = "possession_ratio_home_random", .lower_is_better = false, .baseline = true},
        {.name = "possession_ratio_home_scripted", .lower_is_better = false, .baseline = true},
        {.name = "possession_ratio_home_chase", .lower_is_better = false, .baseline = true},
        {"possession_ratio_away", true},
        {.name = "possession_ratio_away_random", .lower_is_better = true, .baseline = true},
        {.name = "possession_ratio_away_scripted", .lower_is_better = true, .baseline = true},
        {"steal_ratio_home", false},
        {.name = "steal_ratio_home_random", .lower_is_better = false, .baseline = true},
        {.name = "steal_ratio_home_scripted", .lower_is_better = false, .baseline = true},
        {"steal_ratio_away", true},
        {.name = "steal_ratio_away_random", .lower_is_better = true, .baseline = true},
        {.name = "steal_ratio_away_scripted", .lower_is_better = true, .baseline = true},
        {"goals_home", false},
        {.name = "goals_home_random", .lower_is_better = false, .baseline = true},
        {.name = "goals_home_scripted", .lower_is_better = false, .baseline = true},
        {"goals_away", true},
        {.name = "goals_away_random", .lower_is_better = true, .baseline = true},
        {.name = "goals_away_scripted", .lower_is_better = true, .baseline = true},
        {.name = "with_ball_share_random", .lower_is_better = false, .baseline = true},
        {.name = "with_ball_share_scripted", .lower_is_better = false, .baseline = true},
        {.name = "with_ball_share_chase", .lower_is_better = false, .baseline = true},
        {"role_switches_home", true},
        {"return_home", false},
        {"with_ball_decisions", false},
        {"with_ball_share", false},
        {"reward_goal", false},
        {"reward_conceded", false},
        {"reward_steal", false},
        {"reward_lost", false},
        {"reward_attacker_progress", false},
        {"reward_defender_goal_side", false},
        {"reward_step", false},
        {"reward_possession", false}},
       {"possession_ratio_home", "possession_ratio_away", "steal_ratio_home", "steal_ratio_away",
        "goals_home", "goals_away", "steps", "return"},
       {"goal_difference", "goal_difference_random", "goal_difference_scripted",
        "goal_difference_chase", "possession_ratio_home", "steal_ratio_home",
        "final possession_ratio_home", "final steal_ratio_home", "final goals_home",
        "final with_ball_share", "final possession_ratio_away", "final steal_ratio_away",
        "final goals_away", "wall_seconds", "decisions_per_second", "final return"},
       1,
       // Issue 24: the baselines' greedy-evaluation figures (same kick-offs) on the team curves.
       confrontation_references(),
       evaluate_team_run,
       kind_result_type<ConfrontationResult>(),
       true},
      {ExperimentKind::kKeepaway,
       "",
       make_keepaway_experiment,
       {{.name = "episode_duration_learned", .lower_is_better = false, .profile = true},
        {.name = "episode_duration_random", .lower_is_better = false, .baseline = true},
        {.name = "episode_duration_hold", .lower_is_better = false, .baseline = true},
        {.name = "episode_duration_hand_coded", .lower_is_better = false, .baseline = true},
        // Learned over each benchmark on the same kick-offs (the study's comparison).
        {"ratio_learned_hand_coded", false},
        {"ratio_learned_random", false},
        {"ratio_learned_hold", false},
        {"episode_duration", false},
        {"simulated_hours", false},
        {"passes", false},
        {"holds", false},
        {"end_taker", true},
        {"end_out", true},
        {"end_timeout", false}},
       {"episode_duration", "passes", "steps", "return"},
       {"episode_duration_learned", "ratio_learned_hand_coded", "ratio_learned_random",
        "ratio_learned_hold", "final episode_duration", "episode_duration_random",
        "episode_duration_hold", "episode_duration_hand_coded", "wall_seconds",
        "decisions_per_second", "final return"},
       // Episodes end after a few seconds by chance: the study draws a sliding window.
       300,
       {{"episode_duration", "episode_duration_hand_coded", "hand-coded keepers (evaluation)"},
        {"episode_duration", "episode_duration_random", "random keepers (evaluation)"},
        {"episode_duration", "episode_duration_hold", "always hold (evaluation)"}},
       evaluate_keepaway_run,
       kind_result_type<KeepawayResult>()},
  };
}

}  // namespace

const std::vector<KindSpec>& experiment_kinds() {
  static const std::vector<KindSpec> kinds = [] {
    std::vector<KindSpec> k = kind_table();
    for (KindSpec& spec : k) spec.name = worlds::kind_name(spec.kind);
    return k;
  }();
  return kinds;
}

const KindSpec& kind_spec(worlds::ExperimentKind kind) {
  for (const KindSpec& k : experiment_kinds())
    if (k.kind == kind) return k;
  throw std::logic_error("kind_spec: an experiment kind without a descriptor");
}

const FigureSpec* figure_spec(worlds::ExperimentKind kind, const std::string& name) {
  for (const FigureSpec& f : kind_spec(kind).figures)
    if (f.name == name) return &f;
  for (const FigureSpec& f : common_figures())
    if (f.name == name) return &f;
  return nullptr;
}

std::optional<bool> lower_is_better(worlds::ExperimentKind kind, const std::string& name) {
  const FigureSpec* f = figure_spec(kind, name);
  return f ? std::optional<bool>(f->lower_is_better) : std::nullopt;
}

double missing_value(worlds::ExperimentKind kind, const std::string& name) {
  const FigureSpec* f = figure_spec(kind, name);
  return f ? f->missing : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace pitch::runs

namespace pitch::runs {

worlds::ExperimentKind kind_of(const RunResult& result) {
  for (const KindSpec& k : experiment_kinds())
    if (k.result.index == result.kind.index()) return k.kind;
  throw std::logic_error("kind_of: a result without a kind");
}

RunResult result_from_json(const nlohmann::json& summary, const std::filesystem::path& path,
                           worlds::ExperimentKind kind) {
  RunResult r = common_result_from_json(summary, path);
  const KindSpec& spec = kind_spec(kind);
  if (!spec.result.read)
    throw InputError(path.string() + ": the run's world has no experiment to report on");
  spec.result.read(summary, path, r);
  return r;
}

}  // namespace pitch::runs
