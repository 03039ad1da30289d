#include "tools/runs/confrontation_eval.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <initializer_list>
#include <memory>

#include "agents/confrontation.h"
#include "agents/shoot_eval.h"
#include "learning/policy.h"
#include "learning/seed_streams.h"
#include "learning/table_file.h"
#include "learning/weights_file.h"
#include "tools/runs/errors.h"

namespace pitch::runs {
namespace {

learning::AnyQTable load(const RunFiles& run, const std::string& name, std::uint32_t states,
                         std::uint32_t actions, learning::TableInfo* info_out = nullptr) {
  learning::TableInfo info;
  auto q = learning::load_any_q_table(run.dir / name, states, actions, &info);
  if (info_out) *info_out = info;
  if (info.world_hash != run.world.content_hash)
    throw InputError((run.dir / name).string() + ": the table was trained on another world");
  return q;
}

// One table per learner, except that a team sharing one table (optimized SARSA, beta = 1)
// wrote it once, under its first learner's name, with the number of actors in its header.
std::vector<const learning::AnyQTable*> load_tables_of(const RunFiles& run,
                                                       const agents::ConfrontationEnv& env,
                                                       std::vector<learning::AnyQTable>& tables) {
  std::vector<std::size_t> table_of;
  std::uint32_t shared_left = 0;
  tables.reserve(env.learners().size());
  for (std::size_t i = 0; i < env.learners().size(); ++i) {
    const std::string name = "q_robot" + std::to_string(env.learners()[i]) + ".qtable";
    if (shared_left > 0 && !std::filesystem::exists(run.dir / name)) {
      --shared_left;
      table_of.push_back(tables.size() - 1);
      continue;
    }
    learning::TableInfo info;
    tables.push_back(load(run, name, env.num_states(), env.num_actions(), &info));
    table_of.push_back(tables.size() - 1);
    shared_left = info.actors - 1;
  }
  std::vector<const learning::AnyQTable*> view;
  for (std::size_t t : table_of) view.push_back(&tables[t]);
  return view;
}

// A linear team's weights, weights_robot<r>.lweights per learner; a shared learner (one per
// team) is under its team's first learner's name. linear[k] is learner k's (copies when shared).
std::vector<const learning::AnyQTable*> load_weights_of(
    const RunFiles& run, const agents::ConfrontationEnv& env,
    std::vector<std::unique_ptr<learning::LinearSarsaLambda>>& linear) {
  const auto& def = run.world.confrontation;
  const learning::TileCodingSpec coding =
      agents::team_tile_coding(def.team_size, env.num_actions(), def.tiles);
  for (std::size_t i = 0; i < env.learners().size(); ++i) {
    const int r = env.learners()[i];
    const int first = env.team(static_cast<int>(i)) == 0 ? 0 : def.team_size;
    const int owner = def.shared_learner ? first : r;
    const std::filesystem::path path =
        run.dir / ("weights_robot" + std::to_string(owner) + ".lweights");
    linear.push_back(
        std::make_unique<learning::LinearSarsaLambda>(coding, learning::LinearSarsaParams{}));
    if (learning::load_weights(path, *linear.back()) != run.world.content_hash)
      throw InputError(path.string() + ": the weights were trained on another world");
  }
  return std::vector<const learning::AnyQTable*>(env.learners().size(), nullptr);
}

}  // namespace

TeamFigures evaluate_team_figures(agents::ConfrontationEnv& env, agents::TeamPolicy policy,
                                  const std::vector<const learning::AnyQTable*>& tables,
                                  int episodes, std::uint64_t seed) {
  return evaluate_team_figures(env, policy, agents::table_chooser(env, tables), episodes, seed);
}

TeamFigures evaluate_team_figures(agents::ConfrontationEnv& env, agents::TeamPolicy policy,
                                  const agents::TeamChooser& greedy, int episodes,
                                  std::uint64_t seed) {
  TeamFigures f;
  for (int i = 0; i < episodes; ++i) {
    learning::Rng rng(
        learning::derive_seed(seed, learning::kFirstEpisodeStream + static_cast<std::uint64_t>(i)));
    const agents::TeamEvaluation r = agents::evaluate_team(env, policy, greedy, rng);
    f.possession_ratio_home += r.possession_ratio_home;
    f.possession_ratio_away += r.possession_ratio_away;
    f.steal_ratio_home += r.steal_ratio_home;
    f.steal_ratio_away += r.steal_ratio_away;
    f.goals_home += r.goals_home;
    f.goals_away += r.goals_away;
    f.with_ball_share += r.with_ball_share;
  }
  const double n = std::max(1, episodes);
  for (double* v : {&f.possession_ratio_home, &f.possession_ratio_away, &f.steal_ratio_home,
                    &f.steal_ratio_away, &f.goals_home, &f.goals_away, &f.with_ball_share})
    *v /= n;
  f.goal_difference = f.goals_home - f.goals_away;
  return f;
}

nlohmann::json evaluate_shoot_run_files(const RunFiles& run, int episodes, std::uint64_t seed,
                                        std::string& report) {
  char line[256];
  nlohmann::json out;
  const int k = episodes > 0 ? episodes : run.world.shoot.eval_episodes;
  agents::ShootEnv env(run.world.sim, run.world.shoot, 0);
  const auto q = load(run, "q.qtable", env.num_states(), env.num_actions());
  double rate[3];
  const agents::ShooterPolicy policies[3] = {agents::ShooterPolicy::kGreedy,
                                             agents::ShooterPolicy::kRandom,
                                             agents::ShooterPolicy::kScripted};
  for (int i = 0; i < 3; ++i)
    rate[i] = agents::evaluate_shooter(env, policies[i], &q, k, seed).goal_rate;
  out = {{"episodes", k},
         {"goal_rate_greedy", rate[0]},
         {"goal_rate_random", rate[1]},
         {"goal_rate_scripted", rate[2]}};
  std::snprintf(line, sizeof line,
                "%d placements: goal rate greedy %.2f, random %.2f, scripted %.2f\n", k, rate[0],
                rate[1], rate[2]);
  report += line;
  return out;
}

nlohmann::json evaluate_confrontation_run(const RunFiles& run, int episodes, std::uint64_t seed,
                                          std::string& report) {
  char line[256];
  nlohmann::json out;
  const auto& def = run.world.confrontation;
  const int k = episodes > 0 ? episodes : def.eval_episodes;
  agents::ConfrontationEnv env(run.world.sim, def);
  std::vector<learning::AnyQTable> tables;
  std::vector<std::unique_ptr<learning::LinearSarsaLambda>> linear;
  const std::vector<const learning::AnyQTable*> view =
      run.world.learning.algo == learning::Algorithm::SarsaLambda
          ? load_weights_of(run, env, linear)
          : load_tables_of(run, env, tables);
  std::vector<double> x(static_cast<std::size_t>(env.num_variables())), qv;
  agents::TeamChooser greedy;
  if (!linear.empty())
    greedy = [&](std::size_t k, learning::Rng& r) {
      env.features(static_cast<int>(k), x);
      linear[k]->values(x.data(), qv);
      return learning::argmax_random_tie(qv.data(), env.num_actions(), r);
    };
  const agents::TeamPolicy policies[4] = {agents::TeamPolicy::kGreedy, agents::TeamPolicy::kRandom,
                                          agents::TeamPolicy::kScripted,
                                          agents::TeamPolicy::kChase};
  const char* suffix[4] = {"", "_random", "_scripted", "_chase"};
  out = {{"episodes", k}};
  TeamFigures f[4];
  for (int p = 0; p < 4; ++p) {
    f[p] = linear.empty() ? evaluate_team_figures(env, policies[p], view, k, seed)
                          : evaluate_team_figures(env, policies[p], greedy, k, seed);
    const TeamFigures& g = f[p];
    for (const auto& [name, v] : std::initializer_list<std::pair<const char*, double>>{
             {"possession_ratio_home", g.possession_ratio_home},
             {"possession_ratio_away", g.possession_ratio_away},
             {"steal_ratio_home", g.steal_ratio_home},
             {"steal_ratio_away", g.steal_ratio_away},
             {"goals_home", g.goals_home},
             {"goals_away", g.goals_away},
             {"goal_difference", g.goal_difference},
             {"with_ball_share", g.with_ball_share}})
      out[std::string(name) + suffix[p]] = v;
  }
  std::snprintf(line, sizeof line,
                "%d episodes: possession home %.3f away %.3f, steals home %.3f away %.3f, goals "
                "%.2f : %.2f\n",
                k, f[0].possession_ratio_home, f[0].possession_ratio_away, f[0].steal_ratio_home,
                f[0].steal_ratio_away, f[0].goals_home, f[0].goals_away);
  report += line;
  std::snprintf(line, sizeof line,
                "goal difference per episode: greedy %+.2f, random %+.2f, scripted %+.2f, chase "
                "%+.2f; possession home greedy %.3f, random %.3f, scripted %.3f, chase %.3f\n",
                f[0].goal_difference, f[1].goal_difference, f[2].goal_difference,
                f[3].goal_difference, f[0].possession_ratio_home, f[1].possession_ratio_home,
                f[2].possession_ratio_home, f[3].possession_ratio_home);
  report += line;
  return out;
}

}  // namespace pitch::runs
