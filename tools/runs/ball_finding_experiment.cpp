// Ball finding on the physics under `pitch train`: records the trajectories of chosen episodes,
// tracks the greedy path against the optimum after every episode (converged_episode), and
// evaluates the learned greedy policy at the end.
#include <algorithm>

#include "agents/ball_finding.h"
#include "agents/ball_finding_eval.h"
#include "learning/seed_streams.h"
#include "tools/runs/experiment.h"
#include "tools/runs/trajectory_file.h"

namespace pitch::runs {
namespace {

/// Physics steps between recorded trajectory points (and every decision end).
constexpr int kRecordEvery = 2;

Trajectory trajectory_of(const agents::BallFindingEnv& env) {
  Trajectory t;
  t.ticks = env.path_ticks();
  t.agent = env.agent_path();
  t.ball = env.ball_path();
  t.areas = env.area_path();
  return t;
}

class BallFindingExperiment : public Experiment {
 public:
  BallFindingExperiment(const worlds::World& world, const ExperimentOptions& options)
      : world_(world),
        options_(options),
        recorded_(parse_episode_list(options.record_episodes,
                                     static_cast<std::uint64_t>(world.training.episodes),
                                     !options.record_strict)) {}

  learning::EnvironmentFactory factory() const override {
    const sim::WorldDef sim = world_.sim;
    const agents::BallFindingDef def = world_.ball_finding;
    return [sim, def] { return std::make_unique<agents::BallFindingEnv>(sim, def, kRecordEvery); };
  }

  void on_episode(learning::Trainer& trainer, learning::EpisodeRecord& record,
                  const std::filesystem::path& run_dir) override {
    const std::uint64_t episode = record.episode + 1;
    auto& env = static_cast<agents::BallFindingEnv&>(trainer.environment(0));
    if (std::binary_search(recorded_.begin(), recorded_.end(), episode)) {
      std::filesystem::create_directories(run_dir / "trajectories");
      write_trajectory(run_dir / "trajectories" / episode_file_name(episode), trajectory_of(env));
    }

    // The greedy path from the fixed start after this episode: steps (or -1 when it does not
    // reach the ball within 3x the optimum). Only meaningful with fixed placements.
    double greedy = -1;
    if (fixed_placement()) {
      const int optimal = env.episode().optimal_steps;
      agents::BallFindingEnv probe(world_.sim, world_.ball_finding, 0);
      learning::Rng rng(learning::derive_seed(trainer.seed(), learning::kGreedyStream));
      const auto eval = agents::evaluate_greedy(probe, trainer.q(0), rng,
                                                3 * static_cast<std::size_t>(optimal) + 3);
      greedy = eval.success ? eval.steps : -1;
      // Converged: within the tolerance of the optimum for `window` evaluations in a row;
      // converged_episode is the first of them.
      const agents::ConvergenceDef& c = world_.ball_finding.convergence;
      if (eval.success && eval.steps <= optimal + c.tolerance) {
        if (streak_ == 0) streak_start_ = episode;
        ++streak_;
        if (converged_episode_ == 0 && streak_ >= static_cast<std::uint64_t>(c.window))
          converged_episode_ = streak_start_;
      } else {
        streak_ = 0;
      }
    }
    record.extra.emplace_back("greedy_steps", greedy);
    moves_ += env.episode().moves;  // entity 0, like every per-episode figure
    moves_reached_ += env.episode().moves_reached;
  }

  nlohmann::json save_state(learning::Trainer& trainer) const override {
    const auto [physics_steps, faults] = totals(trainer);
    return {{"converged_episode", converged_episode_},
            {"streak", streak_},
            {"streak_start", streak_start_},
            {"moves", moves_},
            {"moves_reached", moves_reached_},
            {"physics_steps", physics_steps},
            {"faults", faults}};
  }

  void restore_state(const nlohmann::json& state) override {
    try {
      converged_episode_ = state_count(state, "converged_episode");
      streak_ = state_count(state, "streak");
      streak_start_ = state_count(state, "streak_start");
      moves_ = state_count(state, "moves");
      moves_reached_ = state_count(state, "moves_reached");
      // The environments restart their totals at 0: these are added in finish().
      base_physics_steps_ = state_count(state, "physics_steps");
      base_faults_ = state_count(state, "faults");
    } catch (const nlohmann::json::exception& e) {
      throw InputError(std::string("/experiment: ") + e.what());
    }
  }

  void finish(learning::Trainer& trainer, RunResult& result,
              const std::filesystem::path& run_dir) const override {
    const auto [physics_steps, faults] = totals(trainer);
    result.physics_steps = physics_steps;
    BallFindingResult r;
    r.faults = faults;
    r.epoch_success_share =
        moves_ ? static_cast<double>(moves_reached_) / static_cast<double>(moves_) : 1.0;
    if (converged_episode_) r.converged_episode = converged_episode_;
    const double dt = world_.sim.physics.dt;
    r.physics_seconds = static_cast<double>(physics_steps) * dt;

    // The learned greedy policy from the fixed start (drawn as trajectories/greedy.csv) ...
    agents::BallFindingEnv env(world_.sim, world_.ball_finding, kRecordEvery);
    learning::Rng rng(learning::derive_seed(trainer.seed(), learning::kGreedyStream));
    const agents::GreedyEvaluation greedy = agents::evaluate_greedy(env, trainer.q(0), rng);
    Trajectory t;
    t.agent = greedy.agent_path;
    t.ball = greedy.ball_path;
    t.areas = greedy.area_path;
    t.ticks.resize(t.agent.size());
    const auto& ticks = env.path_ticks();
    std::copy_n(ticks.begin(), std::min(ticks.size(), t.ticks.size()), t.ticks.begin());
    std::filesystem::create_directories(run_dir / "trajectories");
    write_trajectory(run_dir / "trajectories" / "greedy.csv", t);
    r.greedy_steps = greedy.success ? greedy.steps : -1;
    r.greedy_success = greedy.success;
    r.greedy_optimal = greedy.optimal;
    r.greedy_loop = greedy.rollout.loop;
    r.greedy_loop_length = static_cast<std::int64_t>(greedy.rollout.loop_length());
    r.optimal_steps = greedy.optimal_steps;
    r.greedy_area_path.assign(greedy.area_path.begin(), greedy.area_path.end());

    // ... and, when asked, from K seeded random placements.
    // A stop request ends them early (train_world then writes no summary).
    if (world_.evaluation.placements > 0) {
      const auto runs = agents::evaluate_greedy_placements(
          world_.sim, world_.ball_finding, trainer.q(0),
          static_cast<int>(world_.evaluation.placements),
          learning::derive_seed(trainer.seed(), learning::kPlacementStream), 0, options_.stop);
      if (options_.stop && options_.stop()) return;
      r.placements = agents::summarize(runs);
    }
    result.kind = r;
  }

 private:
  /// Physics steps and faults of all entities since the run began (resumes included).
  std::pair<std::uint64_t, std::uint64_t> totals(learning::Trainer& trainer) const {
    std::uint64_t physics_steps = base_physics_steps_, faults = base_faults_;
    for (int i = 0; i < trainer.num_entities(); ++i) {
      const auto& env = static_cast<agents::BallFindingEnv&>(trainer.environment(i));
      physics_steps += env.total_physics_steps();
      faults += env.total_faults();
    }
    return {physics_steps, faults};
  }

  bool fixed_placement() const {
    return !world_.ball_finding.agent_random && !world_.ball_finding.ball_random;
  }

  worlds::World world_;
  ExperimentOptions options_;
  std::vector<std::uint64_t> recorded_;
  std::uint64_t converged_episode_ = 0;
  std::uint64_t streak_ = 0;        ///< evaluations in a row within the tolerance, up to now
  std::uint64_t streak_start_ = 0;  ///< the episode that streak began
  std::uint64_t moves_ = 0;
  std::uint64_t moves_reached_ = 0;
  std::uint64_t base_physics_steps_ = 0;  ///< before the checkpoint this run resumed from
  std::uint64_t base_faults_ = 0;
};

}  // namespace

std::unique_ptr<Experiment> make_ball_finding_experiment(const worlds::World& world,
                                                         const ExperimentOptions& options) {
  return std::make_unique<BallFindingExperiment>(world, options);
}

}  // namespace pitch::runs
