#include "tools/runs/confrontation_eval.h"

#include <cstdio>
#include <filesystem>

#include "agents/confrontation.h"
#include "agents/shoot_eval.h"
#include "learning/seed_streams.h"
#include "learning/table_file.h"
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

}  // namespace

nlohmann::json evaluate_confrontation_run(const RunFiles& run, int episodes, std::uint64_t seed,
                                          std::string& report) {
  char line[256];
  nlohmann::json out;
  if (run.world.kind == worlds::ExperimentKind::kShoot) {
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
  const auto& def = run.world.confrontation;
  const int k = episodes > 0 ? episodes : def.eval_episodes;
  agents::ConfrontationEnv env(run.world.sim, def);
  // One table per learner, except that a team sharing one table (optimized SARSA, beta = 1)
  // wrote it once, under its first learner's name, with the number of actors in its header.
  std::vector<learning::AnyQTable> tables;
  std::vector<std::size_t> table_of;
  std::uint32_t shared_left = 0;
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
  double pos[2] = {0, 0}, steal[2] = {0, 0}, goals[2] = {0, 0};
  for (int i = 0; i < k; ++i) {
    learning::Rng rng(
        learning::derive_seed(seed, learning::kFirstEpisodeStream + static_cast<std::uint64_t>(i)));
    const auto r = agents::evaluate_team_greedy(env, view, rng);
    pos[0] += r.possession_ratio_home / k;
    pos[1] += r.possession_ratio_away / k;
    steal[0] += r.steal_ratio_home / k;
    steal[1] += r.steal_ratio_away / k;
    goals[0] += static_cast<double>(r.goals_home) / k;
    goals[1] += static_cast<double>(r.goals_away) / k;
  }
  out = {{"episodes", k},
         {"possession_ratio_home", pos[0]},
         {"possession_ratio_away", pos[1]},
         {"steal_ratio_home", steal[0]},
         {"steal_ratio_away", steal[1]},
         {"goals_home", goals[0]},
         {"goals_away", goals[1]}};
  std::snprintf(line, sizeof line,
                "%d episodes: possession home %.3f away %.3f, steals home %.3f away %.3f, goals "
                "%.2f : %.2f\n",
                k, pos[0], pos[1], steal[0], steal[1], goals[0], goals[1]);
  report += line;
  return out;
}

}  // namespace pitch::runs
