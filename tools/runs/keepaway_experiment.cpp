// Keepaway under `pitch train`: the linear SARSA(lambda) keepers through the one Trainer; every
// episode adds the cumulative simulated hours of play to metrics.csv; at the end the learned
// weights are written (weights.lweights) and the greedy learned policy and the study's three
// benchmark policies (random, always hold, hand-coded) play the same evaluation kick-offs.
// Checkpoints hold the weights (runs/checkpoint.h) and the simulated play so far.
#include <bit>
#include <cmath>
#include <stdexcept>

#include "agents/keepaway.h"
#include "learning/seed_streams.h"
#include "learning/weights_file.h"
#include "tools/runs/experiment.h"
#include "tools/runs/output_files.h"

namespace pitch::runs {
namespace {

KeepawayPolicyFigures figures_of(const agents::KeepawayEvaluation& e) {
  KeepawayPolicyFigures f;
  f.episodes = static_cast<std::uint64_t>(e.episodes);
  f.mean_duration = e.mean_duration;
  f.sd_duration = e.sd_duration;
  f.mean_passes = e.mean_passes;
  f.taker_rate = e.taker_rate;
  f.out_rate = e.out_rate;
  return f;
}

class KeepawayExperiment : public Experiment {
 public:
  /// Its evaluation polls no stop request (train_world checks one after it).
  KeepawayExperiment(const worlds::World& world, const ExperimentOptions&) : world_(world) {
    if (world.evaluation.placements > 0)
      world_.keepaway.eval_episodes = static_cast<int>(world.evaluation.placements);
  }

  /// Keepaway has no tabular environment: make_trainer builds the linear one.
  learning::EnvironmentFactory factory() const override { return {}; }

  std::unique_ptr<learning::Trainer> make_trainer(const learning::LearnerConfig& config,
                                                  std::uint64_t seed) const override {
    const sim::WorldDef sim = world_.sim;
    const agents::KeepawayDef def = world_.keepaway;
    auto trainer = std::make_unique<learning::Trainer>(
        config, [sim, def] { return std::make_unique<agents::KeepawayEnv>(sim, def); },
        agents::keepaway_tile_coding(def), seed);
    trainer->linear_learner().set_clear_unchosen_traces(def.clear_unchosen_traces);
    return trainer;
  }

  std::string table_name(int) const override { return "weights.lweights"; }

  void on_episode(learning::Trainer& trainer, learning::EpisodeRecord& record,
                  const std::filesystem::path&) override {
    const auto& env = static_cast<agents::KeepawayEnv&>(trainer.feature_environment());
    seconds_ += env.episode().duration;
    record.extra.emplace_back("simulated_hours", seconds_ / 3600.0);
    record.extra_mean = record.extra;
  }

  void finish(learning::Trainer& trainer, RunResult& result,
              const std::filesystem::path& run_dir) const override {
    auto& env = static_cast<agents::KeepawayEnv&>(trainer.feature_environment());
    const learning::LinearSarsaLambda& learner = trainer.linear_learner();
    learning::save_weights(run_dir / "weights.lweights", learner, world_.content_hash);
    result.physics_steps = base_physics_steps_ + env.total_physics_steps();
    result.table_bytes = learner.memory_bytes();
    KeepawayResult r;
    r.keepers = static_cast<std::uint64_t>(world_.keepaway.keepers);
    r.takers = static_cast<std::uint64_t>(world_.keepaway.takers);
    r.simulated_hours = seconds_ / 3600.0;
    r.weights = learner.coder().table_size();
    const int k = world_.keepaway.eval_episodes;
    r.eval_episodes = static_cast<std::uint64_t>(k);
    const std::uint64_t seed = learning::derive_seed(trainer.seed(), learning::kKeepawayEvalStream);
    agents::KeepawayEnv eval(world_.sim, world_.keepaway);
    using P = agents::KeepawayPolicy;
    const agents::KeepawayEvaluation learned =
        agents::evaluate_keepaway(eval, P::kLearned, &learner, k, seed);
    const agents::KeepawayEvaluation random =
        agents::evaluate_keepaway(eval, P::kRandom, nullptr, k, seed);
    const agents::KeepawayEvaluation hold =
        agents::evaluate_keepaway(eval, P::kHold, nullptr, k, seed);
    const agents::KeepawayEvaluation hand_coded =
        agents::evaluate_keepaway(eval, P::kHandCoded, nullptr, k, seed);
    // The ratios are only meaningful on one set of kick-offs.
    if (random.kickoffs != learned.kickoffs || hold.kickoffs != learned.kickoffs ||
        hand_coded.kickoffs != learned.kickoffs)
      throw std::logic_error("keepaway: the policies were evaluated on different kick-offs");
    r.learned = figures_of(learned);
    r.random = figures_of(random);
    r.hold = figures_of(hold);
    r.hand_coded = figures_of(hand_coded);
    r.kickoffs = learned.kickoffs;
    result.kind = r;
  }

  nlohmann::json save_state(learning::Trainer& trainer) const override {
    const auto& env = static_cast<agents::KeepawayEnv&>(trainer.feature_environment());
    // The simulated play so far, bit for bit (the metrics' simulated_hours continue from it).
    return {{"seconds_bits", hex64(std::bit_cast<std::uint64_t>(seconds_))},
            {"physics_steps", base_physics_steps_ + env.total_physics_steps()}};
  }

  void restore_state(const nlohmann::json& state) override {
    try {
      if (!state.is_object() || !state.contains("seconds_bits") ||
          !state["seconds_bits"].is_string())
        throw InputError("/experiment/seconds_bits: missing, or not a string of 16 hex digits");
      const std::optional<std::uint64_t> bits =
          parse_hex64(state["seconds_bits"].get<std::string>());
      const double seconds = std::bit_cast<double>(bits.value_or(0));
      if (!bits || !std::isfinite(seconds) || seconds < 0)
        throw InputError(
            "/experiment/seconds_bits: expected 16 hex digits of a finite, non-negative double");
      seconds_ = seconds;
      // The environment restarts its total at 0: this is added in finish().
      base_physics_steps_ = state_count(state, "physics_steps");
    } catch (const nlohmann::json::exception& e) {
      throw InputError(std::string("/experiment: ") + e.what());
    }
  }

 private:
  worlds::World world_;
  double seconds_ = 0.0;                  ///< simulated play of the training episodes so far
  std::uint64_t base_physics_steps_ = 0;  ///< a resumed run's physics steps before the resume
};

}  // namespace

std::unique_ptr<Experiment> make_keepaway_experiment(const worlds::World& world,
                                                     const ExperimentOptions& options) {
  return std::make_unique<KeepawayExperiment>(world, options);
}

}  // namespace pitch::runs
