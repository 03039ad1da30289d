// Team play on the physics under `pitch train`: the learners of a ConfrontationEnv train through
// the one training loop (learning::Trainer over a MultiAgentEnvironment), against a scripted team
// or a learning one. Records team trajectories of chosen episodes, evaluates the greedy policies
// at evenly spread points of training (the curve of summary.json) and at the end.
#include <algorithm>
#include <sstream>

#include "agents/confrontation.h"
#include "learning/policy.h"
#include "learning/seed_streams.h"
#include "learning/weights_file.h"
#include "tools/runs/confrontation_eval.h"
#include "tools/runs/experiment.h"
#include "tools/runs/output_files.h"
#include "tools/runs/trajectory_file.h"

namespace pitch::runs {
namespace {

/// Physics steps between recorded snapshots of recorded episodes.
constexpr int kRecordEvery = 3;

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

/// The greedy choice of learner k on its linear learner's values (ties broken by `rng`).
agents::TeamChooser linear_greedy(const agents::ConfrontationEnv& env,
                                  const learning::Trainer& trainer) {
  return [&env, &trainer, x = std::vector<double>(static_cast<std::size_t>(env.num_variables())),
          q = std::vector<double>()](std::size_t k, learning::Rng& rng) mutable {
    env.features(static_cast<int>(k), x);
    trainer.team_learner(trainer.team_learner_of(static_cast<int>(k))).values(x.data(), q);
    return learning::argmax_random_tie(q.data(), env.num_actions(), rng);
  };
}

/// Mean figures of `episodes` evaluation episodes with the home team played by `policy`.
TeamFigures evaluate(agents::ConfrontationEnv& env, learning::Trainer& trainer, int episodes,
                     std::uint64_t seed, agents::TeamPolicy policy) {
  if (trainer.team_linear())
    return evaluate_team_figures(env, policy, linear_greedy(env, trainer), episodes, seed);
  std::vector<const learning::AnyQTable*> tables;
  for (int k = 0; k < trainer.num_entities(); ++k) tables.push_back(&trainer.q(k));
  return evaluate_team_figures(env, policy, tables, episodes, seed);
}

class ConfrontationExperiment : public Experiment {
 public:
  ConfrontationExperiment(const worlds::World& world, const ExperimentOptions& options)
      : world_(world),
        recorded_(parse_episode_list(options.record_episodes,
                                     static_cast<std::uint64_t>(world.training.episodes),
                                     !options.record_strict)) {
    if (world.evaluation.placements > 0)
      world_.confrontation.eval_episodes = static_cast<int>(world.evaluation.placements);
    // The linear team actors train both teams of a head-to-head match (a Python front end may
    // play the away team itself, so the world loads).
    if (world.learning.algo == learning::Algorithm::SarsaLambda &&
        world.confrontation.opponent_learns &&
        world.confrontation.opponent_algo != learning::Algorithm::SarsaLambda)
      throw InputError(world.path +
                       ": experiment.opponent.algo: head to head with learning.algo sarsa-lambda "
                       "needs experiment.opponent.algo: sarsa-lambda");
    try {
      agents::validate(world_.confrontation);
      agents::ConfrontationEnv probe(world_.sim, world_.confrontation);
      learners_ = probe.learners();
    } catch (const std::invalid_argument& e) {
      throw InputError(world.path + ": experiment: " + e.what());
    }
    const auto episodes = static_cast<std::uint64_t>(world.training.episodes);
    every_ = std::max<std::uint64_t>(
        1, episodes / static_cast<std::uint64_t>(std::max(1, world.confrontation.checkpoints)));
  }

  learning::EnvironmentFactory factory() const override { return {}; }

  std::unique_ptr<learning::Trainer> make_trainer(const learning::LearnerConfig& config,
                                                  std::uint64_t seed) const override {
    learning::LearnerConfig c = config;
    if (world_.confrontation.opponent_learns) c.opponent_algo = world_.confrontation.opponent_algo;
    const sim::WorldDef sim = world_.sim;
    const agents::ConfrontationDef def = world_.confrontation;
    const learning::MultiAgentFactory factory(
        [sim, def] { return std::make_unique<agents::ConfrontationEnv>(sim, def); });
    if (c.algo == learning::Algorithm::SarsaLambda)  // linear learners over team_features
      return std::make_unique<learning::Trainer>(
          c, factory, agents::team_tile_coding(def.team_size, agents::kTeamActions, def.tiles),
          def.shared_learner, seed);
    return std::make_unique<learning::Trainer>(c, factory, seed);
  }

  std::string table_name(int actor) const override {
    return "q_robot" + std::to_string(learners_[static_cast<std::size_t>(actor)]) + ".qtable";
  }

  void before_episode(learning::Trainer& trainer, std::uint64_t episode) override {
    const bool record = std::binary_search(recorded_.begin(), recorded_.end(), episode);
    env(trainer).set_record_every(record ? kRecordEvery : 0);
  }

  void on_episode(learning::Trainer& trainer, learning::EpisodeRecord& record,
                  const std::filesystem::path& run_dir) override {
    const std::uint64_t e = record.episode + 1;
    agents::ConfrontationEnv& team = env(trainer);
    physics_steps_ += team.episode().physics_steps;
    if (std::binary_search(recorded_.begin(), recorded_.end(), e)) {
      std::filesystem::create_directories(run_dir / "trajectories");
      const std::string f = episode_file_name(e);
      write_file_atomic(run_dir / "trajectories" / (f.substr(0, f.size() - 4) + "_team.csv"),
                        team_trajectory_csv(team.recorded()));
    }
    const auto episodes = static_cast<std::uint64_t>(world_.training.episodes);
    if (e % every_ == 0 || e == episodes) {
      team.set_record_every(0);
      curve_.push_back({e, evaluate(team, trainer, world_.confrontation.eval_episodes, eval_seed(),
                                    agents::TeamPolicy::kGreedy)});
    }
  }

  nlohmann::json save_state(learning::Trainer&) const override {
    // The learners' tables or weights are the checkpoint's own files (q<i> / w<i>).
    nlohmann::json curve = nlohmann::json::array();
    for (const CurvePoint& p : curve_) curve.push_back(to_json(p));
    return {{"physics_steps", physics_steps_}, {"curve", curve}};
  }

  void restore_state(const nlohmann::json& state) override {
    try {
      physics_steps_ = state_count(state, "physics_steps");
      const nlohmann::json& curve = state.at("curve");
      if (!curve.is_array()) throw InputError("team-play checkpoint state: curve is not a list");
      curve_.clear();
      for (std::size_t i = 0; i < curve.size(); ++i)
        curve_.push_back(curve_point_from_json(
            curve[i], "team-play checkpoint state: curve point " + std::to_string(i)));
    } catch (const nlohmann::json::exception& e) {
      throw InputError(std::string("/experiment: ") + e.what());
    }
  }

  void finish(learning::Trainer& trainer, RunResult& result,
              const std::filesystem::path& run_dir) const override {
    const auto& def = world_.confrontation;
    agents::ConfrontationEnv& team = env(trainer);
    result.physics_steps = physics_steps_;
    if (trainer.team_linear()) {  // weights_robot<first robot on it>.lweights per learner
      result.table_bytes = 0;
      for (int i = 0; i < trainer.num_team_learners(); ++i) {
        int owner = 0;
        while (trainer.team_learner_of(owner) != i) ++owner;
        learning::save_weights(
            run_dir / ("weights_robot" +
                       std::to_string(learners_[static_cast<std::size_t>(owner)]) + ".lweights"),
            trainer.team_learner(i), world_.content_hash);
        result.table_bytes += trainer.team_learner(i).memory_bytes();
      }
    }
    ConfrontationResult r;
    r.opponent = def.opponent_learns
                     ? "learning-" + std::string(learning::to_string(def.opponent_algo))
                     : "scripted";
    r.team_size = static_cast<std::uint64_t>(def.team_size);
    r.learners = learners_.size();
    r.physics_steps_per_epoch = static_cast<std::uint64_t>(team.epoch_steps());
    const double wall = result.wall_seconds;
    r.physics_steps_per_second = wall > 0 ? static_cast<double>(physics_steps_) / wall : 0.0;
    r.eval_episodes = static_cast<std::uint64_t>(def.eval_episodes);
    r.curve = curve_;
    if (!curve_.empty()) {
      r.final_figures = curve_.back().figures;
      // The baselines do not learn: evaluated once, on the same kick-offs as every curve point.
      r.random_figures =
          evaluate(team, trainer, def.eval_episodes, eval_seed(), agents::TeamPolicy::kRandom);
      r.scripted_figures =
          evaluate(team, trainer, def.eval_episodes, eval_seed(), agents::TeamPolicy::kScripted);
      r.chase_figures =
          evaluate(team, trainer, def.eval_episodes, eval_seed(), agents::TeamPolicy::kChase);
    }
    result.kind = r;
  }

 private:
  std::uint64_t eval_seed() const {
    return learning::derive_seed(world_.seed, learning::kConfrontationEvalStream);
  }
  static agents::ConfrontationEnv& env(learning::Trainer& trainer) {
    return static_cast<agents::ConfrontationEnv&>(trainer.multi_environment());
  }

  worlds::World world_;
  std::vector<std::uint64_t> recorded_;
  std::vector<int> learners_;
  std::uint64_t every_ = 1;
  std::uint64_t physics_steps_ = 0;
  std::vector<CurvePoint> curve_;
};

}  // namespace

std::unique_ptr<Experiment> make_confrontation_experiment(const worlds::World& world,
                                                          const ExperimentOptions& options) {
  return std::make_unique<ConfrontationExperiment>(world, options);
}

}  // namespace pitch::runs
