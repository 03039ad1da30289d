// The textbook gridworlds under `pitch train`: greedy path of the learned table (GridworldResult).
#include "learning/gridworld.h"
#include "learning/seed_streams.h"
#include "tools/runs/errors.h"
#include "tools/runs/experiment.h"

namespace pitch::runs {
namespace {

class GridworldExperiment : public Experiment {
 public:
  explicit GridworldExperiment(const worlds::World& world) : world_(world) {}

  learning::EnvironmentFactory factory() const override {
    const learning::GridworldSpec spec = world_.gridworld;
    return [spec] { return std::make_unique<learning::Gridworld>(spec); };
  }

  void finish(learning::Trainer& trainer, RunResult& result,
              const std::filesystem::path&) const override {
    learning::Gridworld env(world_.gridworld);
    learning::Rng rng(learning::derive_seed(trainer.seed(), learning::kGreedyStream));
    const std::size_t limit =
        static_cast<std::size_t>(world_.gridworld.rows) * world_.gridworld.cols * 4;
    const learning::Rollout path = learning::greedy_rollout(env, trainer.q(0), limit, rng);
    GridworldResult r;
    for (std::uint32_t s : path.states) {
      const learning::Cell c = env.cell_of(s);
      r.greedy_path.push_back({c.row, c.col});
    }
    r.greedy_steps = path.steps();
    r.greedy_success = path.success;
    r.greedy_return = path.total_reward;
    result.kind = r;
  }

  // Nothing carries over between episodes besides the trainer's own state.
  nlohmann::json save_state(learning::Trainer&) const override { return nlohmann::json::object(); }
  void restore_state(const nlohmann::json&) override {}

 private:
  worlds::World world_;
};

}  // namespace

std::unique_ptr<Experiment> make_gridworld_experiment(const worlds::World& world) {
  return std::make_unique<GridworldExperiment>(world);
}

}  // namespace pitch::runs
