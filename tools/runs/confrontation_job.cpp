// Team training under `pitch train`: SARSA or optimized SARSA learners against a scripted team or
// another learning team, on the physics.
#include "tools/runs/confrontation_job.h"

#include <algorithm>
#include <chrono>
#include <sstream>

#include "agents/team_trainer.h"
#include "learning/table_file.h"
#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_files.h"
#include "tools/runs/trajectory_file.h"
#include "worlds/learner_config.h"

namespace pitch::runs {
namespace {

/// Seed stream of the greedy evaluation episodes (the same for every algorithm).
constexpr std::uint64_t kEvalStream = 3'000'001;
/// Physics steps between recorded snapshots of recorded episodes.
constexpr int kRecordEvery = 3;

struct Means {
  double pos_home = 0, pos_away = 0, steal_home = 0, steal_away = 0, goals_home = 0, goals_away = 0;
  void add(const agents::TeamEpisodeRecord& r) {
    pos_home += r.possession_ratio_home;
    pos_away += r.possession_ratio_away;
    steal_home += r.steal_ratio_home;
    steal_away += r.steal_ratio_away;
    goals_home += r.goals_home;
    goals_away += r.goals_away;
  }
  nlohmann::json json(int n) const {
    return {{"possession_ratio_home", pos_home / n}, {"possession_ratio_away", pos_away / n},
            {"steal_ratio_home", steal_home / n},    {"steal_ratio_away", steal_away / n},
            {"goals_home", goals_home / n},          {"goals_away", goals_away / n}};
  }
};

Means evaluate(agents::TeamTrainer& t, int episodes, std::uint64_t seed) {
  Means m;
  for (int i = 0; i < episodes; ++i) {
    learning::Rng rng(learning::derive_seed(seed, static_cast<std::uint64_t>(i)));
    m.add(t.evaluate_episode(rng));
  }
  return m;
}

/// tick,ball_x,ball_y,possession_team,steal_team,goal_team then x,y,heading per robot.
std::string team_trajectory_csv(const std::vector<sim::MatchState>& states) {
  std::ostringstream o;
  o << "tick,ball_x,ball_y,possession_team,steal_team,goal_team";
  const int n = states.empty() ? 0 : states[0].robot_count;
  for (int r = 0; r < n; ++r) o << ",r" << r << "_x,r" << r << "_y,r" << r << "_heading";
  o << "\n";
  for (const auto& s : states) {
    o << s.tick << ',' << format_double(s.ball.position.x) << ','
      << format_double(s.ball.position.y) << ',' << s.possession.team << ',' << s.events.steal_team
      << ',' << s.events.goal_team;
    for (int r = 0; r < n; ++r) {
      const auto& p = s.robots[static_cast<std::size_t>(r)].pose;
      o << ',' << format_double(p.x) << ',' << format_double(p.y) << ','
        << format_double(p.heading);
    }
    o << "\n";
  }
  return o.str();
}

}  // namespace

nlohmann::json train_confrontation(const worlds::World& world, const TrainJob& job) {
  const agents::ConfrontationDef& def = world.confrontation;
  const std::string& algo = world.learning.algo;
  if (algo != "sarsa" && algo != "optimized-sarsa")
    throw InputError(world.path +
                     ": learning.algo: team play trains sarsa or optimized-sarsa, not " + algo);
  learning::LearnerConfig lc;
  try {
    lc = worlds::to_learner_config(world.learning);
  } catch (const std::invalid_argument& e) {
    throw InputError(world.path + ": learning: " + e.what());
  }
  const auto episodes = static_cast<std::uint64_t>(world.training.episodes);
  const auto recorded =
      parse_episode_list(job.experiment.record_episodes, episodes, !job.experiment.record_strict);
  agents::TeamLearnerConfig config;
  config.share = {algo == "optimized-sarsa",
                  def.opponent_learns && def.opponent_algo == "optimized-sarsa"};
  config.alpha = world.learning.alpha.start;
  config.gamma = world.learning.gamma;
  config.epsilon = lc.epsilon;
  config.beta = world.learning.beta;
  config.initial_q = static_cast<float>(world.learning.initial_q);

  std::unique_ptr<agents::ConfrontationEnv> env;
  try {
    env = std::make_unique<agents::ConfrontationEnv>(world.sim, def);
  } catch (const std::invalid_argument& e) {
    throw InputError(world.path + ": experiment: " + e.what());
  }
  agents::TeamTrainer trainer(*env, config, world.seed);

  const std::filesystem::path& dir = job.out;
  prepare_run_dir(dir);
  write_file_atomic(dir / "config.yaml", world.resolved_yaml);
  write_json(dir / "manifest.json", make_manifest(world, job.command, "train"));

  std::ostringstream csv;
  csv << "episode,epsilon,possession_ratio_home,possession_ratio_away,steal_ratio_home,"
         "steal_ratio_away,goals_home,goals_away,role_switches_home,return_home,physics_steps";
  bool header_terms = false;
  const std::uint64_t eval_seed = learning::derive_seed(world.seed, kEvalStream);
  nlohmann::json curve = nlohmann::json::array();
  const auto every =
      std::max<std::uint64_t>(1, episodes / static_cast<std::uint64_t>(def.checkpoints));
  std::uint64_t physics_steps = 0;
  const auto start = std::chrono::steady_clock::now();
  for (std::uint64_t e = 1; e <= episodes; ++e) {
    const bool record = std::binary_search(recorded.begin(), recorded.end(), e);
    env->set_record_every(record ? kRecordEvery : 0);
    const double eps = config.epsilon.at(e - 1);
    const agents::TeamEpisodeRecord r = trainer.run_episode();
    physics_steps += r.physics_steps;
    const auto& terms = env->episode().reward_terms;
    if (!header_terms) {
      for (const auto& [name, v] : terms) csv << ',' << name;
      csv << "\n";
      header_terms = true;
    }
    csv << e << ',' << format_double(eps) << ',' << format_double(r.possession_ratio_home) << ','
        << format_double(r.possession_ratio_away) << ',' << format_double(r.steal_ratio_home) << ','
        << format_double(r.steal_ratio_away) << ',' << r.goals_home << ',' << r.goals_away << ','
        << r.role_switches_home << ',' << format_double(r.return_home) << ',' << r.physics_steps;
    for (const auto& [name, v] : terms) csv << ',' << format_double(v);
    csv << "\n";
    if (record) {
      std::filesystem::create_directories(dir / "trajectories");
      std::string name = episode_file_name(e);
      name = name.substr(name.find('/') + 1);
      write_file_atomic(dir / "trajectories" / (name.substr(0, name.size() - 4) + "_team.csv"),
                        team_trajectory_csv(env->recorded()));
    }
    if (e % every == 0 || e == episodes) {
      nlohmann::json point =
          evaluate(trainer, def.eval_episodes, eval_seed).json(def.eval_episodes);
      point["episode"] = e;
      curve.push_back(point);
    }
    if (job.progress)
      job.progress(static_cast<std::int64_t>(e), static_cast<std::int64_t>(episodes),
                   "possession " + format_double(r.possession_ratio_home));
  }
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  write_file_atomic(dir / "metrics.csv", csv.str());

  learning::TableInfo info;
  info.algorithm =
      algo == "sarsa" ? learning::Algorithm::Sarsa : learning::Algorithm::OptimizedSarsa;
  info.alpha = config.alpha;
  info.gamma = config.gamma;
  info.epsilon = config.epsilon.start();
  info.beta = config.beta;
  info.world_hash = world.content_hash;
  for (std::size_t k = 0; k < env->learners().size(); ++k)
    learning::save_table(dir / ("q_robot" + std::to_string(env->learners()[k]) + ".qtable"),
                         learning::AnyQTable(trainer.q(k)), info);

  nlohmann::json summary;
  summary["world"] = world.name;
  summary["algo"] = algo;
  summary["opponent"] = def.opponent_learns ? "learning-" + def.opponent_algo : "scripted";
  summary["seed"] = world.seed;
  summary["episodes"] = episodes;
  summary["team_size"] = def.team_size;
  summary["learners"] = env->learners().size();
  summary["states"] = env->num_states();
  summary["actions"] = env->num_actions();
  summary["table_bytes"] = static_cast<std::uint64_t>(env->num_states()) * env->num_actions() * 4;
  summary["physics_steps"] = physics_steps;
  summary["physics_steps_per_epoch"] = env->epoch_steps();
  summary["wall_seconds"] = wall;
  summary["physics_steps_per_second"] = wall > 0 ? physics_steps / wall : 0.0;
  summary["eval_episodes"] = def.eval_episodes;
  summary["curve"] = curve;
  for (const auto& [k, v] : curve.back().items())
    if (k != "episode") summary[k] = v;
  write_json(dir / "summary.json", summary);
  return summary;
}

}  // namespace pitch::runs
