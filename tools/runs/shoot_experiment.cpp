// Shooting against a goalkeeper under `pitch train`: records the attacker's and the ball's paths
// of chosen episodes, and at the end evaluates the learned greedy policy, a random policy and a
// scripted shooter on the same K placements (goal_rate_greedy / _random / _scripted).
#include <algorithm>
#include <sstream>

#include "agents/shoot.h"
#include "agents/shoot_eval.h"
#include "learning/seed_streams.h"
#include "tools/runs/experiment.h"
#include "tools/runs/output_files.h"
#include "tools/runs/trajectory_file.h"

namespace pitch::runs {
namespace {

/// Physics steps between recorded trajectory points.
constexpr int kRecordEvery = 2;

/// `episode_NNNN_team.csv`: the team-trajectory format of confrontation runs (attacker robot 0,
/// keeper robot 1; possession and events not recorded: -1), drawn by pitch render.
std::string team_file_name(std::uint64_t episode) {
  const std::string f = episode_file_name(episode);
  return f.substr(0, f.size() - 4) + "_team.csv";
}

std::string team_csv(const agents::ShootEnv& env) {
  std::ostringstream o;
  o << "tick,ball_x,ball_y,possession_team,steal_team,goal_team,r0_x,r0_y,r0_heading,r1_x,r1_y,"
       "r1_heading\n";
  for (std::size_t i = 0; i < env.path_ticks().size(); ++i) {
    const sim::Pose a = env.agent_path()[i], k = env.keeper_path()[i];
    o << env.path_ticks()[i] << ',' << format_double(env.ball_path()[i].x) << ','
      << format_double(env.ball_path()[i].y) << ",-1,-1,-1," << format_double(a.x) << ','
      << format_double(a.y) << ',' << format_double(a.heading) << ',' << format_double(k.x) << ','
      << format_double(k.y) << ',' << format_double(k.heading) << "\n";
  }
  return o.str();
}

class ShootExperiment : public Experiment {
 public:
  ShootExperiment(const worlds::World& world, const ExperimentOptions& options)
      : world_(world),
        recorded_(parse_episode_list(options.record_episodes,
                                     static_cast<std::uint64_t>(world.training.episodes),
                                     !options.record_strict)) {
    if (world.evaluation.placements > 0)
      world_.shoot.eval_episodes = static_cast<int>(world.evaluation.placements);
  }

  learning::EnvironmentFactory factory() const override {
    const sim::WorldDef sim = world_.sim;
    const agents::ShootDef def = world_.shoot;
    return [sim, def] { return std::make_unique<agents::ShootEnv>(sim, def, kRecordEvery); };
  }

  void on_episode(learning::Trainer& trainer, learning::EpisodeRecord&,
                  const std::filesystem::path& run_dir) override {
    const auto& env = static_cast<agents::ShootEnv&>(trainer.environment(0));
    const std::uint64_t episode = trainer.episode();
    goals_ += env.episode().goal;
    if (std::binary_search(recorded_.begin(), recorded_.end(), episode)) {
      Trajectory t;
      t.ticks = env.path_ticks();
      t.agent = env.agent_path();
      t.ball = env.ball_path();
      std::filesystem::create_directories(run_dir / "trajectories");
      write_trajectory(run_dir / "trajectories" / episode_file_name(episode), t);
      write_file_atomic(run_dir / "trajectories" / team_file_name(episode), team_csv(env));
    }
  }

  nlohmann::json save_state(learning::Trainer& trainer) const override {
    return {{"training_goals", goals_}, {"physics_steps", physics_steps(trainer)}};
  }

  void restore_state(const nlohmann::json& state) override {
    try {
      goals_ = state_count(state, "training_goals");
      // The environments restart their totals at 0: this is added in finish().
      base_physics_steps_ = state_count(state, "physics_steps");
    } catch (const nlohmann::json::exception& e) {
      throw InputError(std::string("/experiment: ") + e.what());
    }
  }

  void finish(learning::Trainer& trainer, RunResult& result,
              const std::filesystem::path&) const override {
    result.physics_steps = physics_steps(trainer);
    ShootResult r;
    r.training_goals = goals_;
    agents::ShootEnv env(world_.sim, world_.shoot, 0);
    r.states = env.num_states();
    r.possession_states = env.num_states() - env.possession_base();
    const int k = world_.shoot.eval_episodes;
    const std::uint64_t seed = learning::derive_seed(trainer.seed(), learning::kShootEvalStream);
    const auto eval = [&](agents::ShooterPolicy p) {
      return agents::evaluate_shooter(env, p, &trainer.q(0), k, seed);
    };
    r.greedy = eval(agents::ShooterPolicy::kGreedy);
    r.random = eval(agents::ShooterPolicy::kRandom);
    r.scripted = eval(agents::ShooterPolicy::kScripted);
    r.eval_episodes = static_cast<std::uint64_t>(k);
    result.kind = r;
  }

 private:
  /// Physics steps of all entities since the run began (resumes included).
  std::uint64_t physics_steps(learning::Trainer& trainer) const {
    std::uint64_t steps = base_physics_steps_;
    for (int i = 0; i < trainer.num_entities(); ++i)
      steps += static_cast<agents::ShootEnv&>(trainer.environment(i)).total_physics_steps();
    return steps;
  }

  worlds::World world_;
  std::vector<std::uint64_t> recorded_;
  std::uint64_t goals_ = 0;
  std::uint64_t base_physics_steps_ = 0;  ///< before the checkpoint this run resumed from
};

}  // namespace

std::unique_ptr<Experiment> make_shoot_experiment(const worlds::World& world,
                                                  const ExperimentOptions& options) {
  return std::make_unique<ShootExperiment>(world, options);
}

}  // namespace pitch::runs
