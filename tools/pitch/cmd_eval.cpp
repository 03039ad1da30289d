// `pitch eval RUN [--placements K] [--seed S] [--out DIR] [--quiet]`
// Loads a run's learned table and follows its greedy policy from the run's start (and from K
// seeded random placements); reports steps against the optimum and writes eval.json.
#include <cmath>
#include <csignal>
#include <cstdio>
#include <iostream>

#include "agents/ball_finding_eval.h"
#include "agents/keepaway.h"
#include "learning/gridworld.h"
#include "learning/table_file.h"
#include "learning/weights_file.h"
#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/pitch/signals.h"
#include "tools/runs/confrontation_eval.h"
#include "tools/runs/figure_values.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_files.h"
#include "tools/runs/run_reader.h"

namespace pitch::cli {
namespace {

struct EvalOptions {
  std::string run;
  int placements = 0;
  std::int64_t seed = 1;
  std::string out;
  bool quiet = false;
};

learning::AnyQTable load_table(const RunFiles& run, std::uint32_t states, std::uint32_t actions) {
  learning::TableInfo info;
  learning::AnyQTable q = learning::load_any_q_table(run.dir / "q.qtable", states, actions, &info);
  if (info.world_hash != run.world.content_hash)
    throw UsageError((run.dir / "q.qtable").string() +
                     ": the table was trained on another world (hash " + hex64(info.world_hash) +
                     ", config.yaml has " + hex64(run.world.content_hash) + ")");
  return q;
}

nlohmann::json eval_json(const agents::GreedyEvaluation& e) {
  return {{"steps", e.steps},     {"optimal_steps", e.optimal_steps}, {"success", e.success},
          {"optimal", e.optimal}, {"physics_steps", e.physics_steps}, {"area_path", e.area_path}};
}

void run_eval(const EvalOptions& opt, CliContext& ctx) {
  const RunFiles run = read_run(opt.run);
  nlohmann::json result = {{"run", run.dir.string()}, {"world", run.world.name}};
  std::string report;
  char line[256];
  if (run.world.kind == worlds::ExperimentKind::kBallFinding) {
    agents::BallFindingEnv env(run.world.sim, run.world.ball_finding, 0);
    const learning::AnyQTable q = load_table(run, env.num_states(), env.num_actions());
    learning::Rng rng(static_cast<std::uint64_t>(opt.seed));
    const agents::GreedyEvaluation start = agents::evaluate_greedy(env, q, rng);
    result["start"] = eval_json(start);
    // A greedy path that does not reach the ball is a failure, not a short path.
    if (start.success)
      std::snprintf(line, sizeof line, "from the start: %d decisions, optimum %d, %s\n",
                    start.steps, start.optimal_steps, start.optimal ? "optimal" : "found");
    else
      std::snprintf(line, sizeof line,
                    "from the start: the greedy path fails (ball not reached, stopped after %d "
                    "decisions), optimum %d\n",
                    start.steps, start.optimal_steps);
    report += line;
    if (opt.placements > 0) {
      // SIGINT / SIGTERM end a long evaluation between placements: nothing is written, exit
      // 130 / 143 (docs/cli.md), as a stopped training does.
      install_stop_handlers();
      const auto runs = agents::evaluate_greedy_placements(
          run.world.sim, run.world.ball_finding, q, opt.placements,
          static_cast<std::uint64_t>(opt.seed), 0, [] { return stop_signal().load() != 0; });
      remove_stop_handlers();
      if (const int sig = stop_signal().load(); sig != 0) {
        std::cerr << "pitch: eval stopped by " << (sig == SIGINT ? "SIGINT" : "SIGTERM")
                  << " after " << runs.size() << " of " << opt.placements
                  << " placements; nothing written\n";
        ctx.exit_code = exit_code_for_signal(sig);
        return;
      }
      const agents::GreedySummary s = agents::summarize(runs);
      nlohmann::json each = nlohmann::json::array();
      for (const auto& r : runs) each.push_back(eval_json(r));
      result["placements"] = {{"runs", s.runs},
                              {"success_rate", s.success_rate},
                              {"optimal_rate", s.optimal_rate},
                              {"mean_steps", s.mean_steps},
                              {"mean_optimal_steps", s.mean_optimal},
                              {"mean_excess_steps", s.mean_excess},
                              {"each", each}};
      // A placement whose greedy path loops or never reaches the ball is the worst outcome,
      // never a short path: the decisions are summarised by their median with failures ranked
      // last (runs::ranked_value), and "k of n reached" says how many got there.
      std::vector<double> steps, optimum;
      int reached = 0;
      for (const auto& r : runs) {
        const runs::FigureReading x =
            r.success ? runs::FigureReading{runs::ValueState::kMeasured, double(r.steps)}
                      : runs::FigureReading{runs::ValueState::kFailed};
        steps.push_back(runs::ranked_value(x, true));
        optimum.push_back(r.optimal_steps);
        reached += r.success;
      }
      const double median_steps = runs::ranked_median(steps);
      result["placements"]["reached"] = reached;
      result["placements"]["median_steps"] =
          std::isfinite(median_steps) ? nlohmann::json(median_steps) : nlohmann::json();
      result["placements"]["median_optimal_steps"] = runs::ranked_median(optimum);
      if (reached < s.runs) result["placements"]["mean_steps"] = nullptr;  // no mean of failures
      const int optimal = static_cast<int>(std::lround(s.optimal_rate * s.runs));
      const std::string median_text =
          std::isfinite(median_steps) ? runs::format_double(median_steps) + " decisions"
                                      : std::string("failed (half or more never reach the ball)");
      std::snprintf(line, sizeof line,
                    "%d random placements: reached the ball in %d of %d, optimal in %d of %d; "
                    "median %s vs optimum median %s (failures ranked worst)\n",
                    s.runs, reached, s.runs, optimal, s.runs, median_text.c_str(),
                    runs::format_double(runs::ranked_median(optimum)).c_str());
      report += line;
    }
  } else if (run.world.kind == worlds::ExperimentKind::kGridworld) {
    learning::Gridworld env(run.world.gridworld);
    const learning::AnyQTable q = load_table(run, env.num_states(), env.num_actions());
    learning::Rng rng(static_cast<std::uint64_t>(opt.seed));
    const auto rollout = learning::greedy_rollout(env, q, env.num_states(), rng);
    result["start"] = {
        {"steps", rollout.steps()}, {"success", rollout.success}, {"return", rollout.total_reward}};
    std::snprintf(line, sizeof line, "greedy path: %zu steps, return %g, %s\n", rollout.steps(),
                  rollout.total_reward,
                  rollout.success ? "goal reached" : "goal not reached (loops)");
    report += line;
  } else if (run.world.kind == worlds::ExperimentKind::kShoot ||
             run.world.kind == worlds::ExperimentKind::kConfrontation) {
    result["eval"] = evaluate_confrontation_run(run, opt.placements,
                                                static_cast<std::uint64_t>(opt.seed), report);
  } else if (run.world.kind == worlds::ExperimentKind::kKeepaway) {
    // The learned keepers (greedy on weights.lweights) and the study's three benchmark
    // policies, each on the same K kick-offs drawn from --seed.
    const agents::KeepawayDef& def = run.world.keepaway;
    learning::LinearSarsaLambda learner(agents::keepaway_tile_coding(def), {});
    const auto path = run.dir / "weights.lweights";
    try {
      if (learning::load_weights(path, learner) != run.world.content_hash)
        throw UsageError(path.string() + ": the weights were trained on another world");
    } catch (const learning::TableFileError& e) {
      throw UsageError(e.what());
    }
    agents::KeepawayEnv env(run.world.sim, def);
    const int k = opt.placements > 0 ? opt.placements : def.eval_episodes;
    const std::pair<const char*, agents::KeepawayPolicy> policies[] = {
        {"learned", agents::KeepawayPolicy::kLearned},
        {"random", agents::KeepawayPolicy::kRandom},
        {"hold", agents::KeepawayPolicy::kHold},
        {"hand_coded", agents::KeepawayPolicy::kHandCoded}};
    result["eval_episodes"] = k;
    for (const auto& [name, policy] : policies) {
      const agents::KeepawayEvaluation e =
          agents::evaluate_keepaway(env, policy, &learner, k, static_cast<std::uint64_t>(opt.seed));
      result[name] = {{"mean_duration", e.mean_duration},
                      {"sd_duration", e.sd_duration},
                      {"mean_passes", e.mean_passes},
                      {"taker_rate", e.taker_rate},
                      {"out_rate", e.out_rate}};
      std::snprintf(line, sizeof line,
                    "%-10s %d kick-offs: %.2f s (sd %.2f), %.2f passes, taker %.0f%%, out %.0f%%\n",
                    name, k, e.mean_duration, e.sd_duration, e.mean_passes, 100 * e.taker_rate,
                    100 * e.out_rate);
      report += line;
    }
  } else {
    throw UsageError(run.dir.string() + ": nothing to evaluate for a run without an experiment");
  }
  namespace fs = std::filesystem;
  const fs::path out = opt.out.empty() ? run.dir : fs::path(opt.out);
  std::error_code ec;
  const bool into_run = opt.out.empty() || fs::equivalent(out, run.dir, ec);
  // Another directory follows the one output-directory rule (an eval directory of its own).
  if (!into_run) prepare_output_dir(out, "eval");
  write_json(out / "eval.json", result);
  if (!into_run) {
    nlohmann::json manifest = directory_manifest("eval");
    manifest["run"] = run.dir.string();
    write_json(out / kManifestFile, manifest);
  }
  if (!opt.quiet) std::cout << report << "written to " << (out / "eval.json").string() << "\n";
  ctx.exit_code = kExitOk;
}

}  // namespace

void add_eval(CLI::App& app, CliContext& ctx) {
  auto opt = std::make_shared<EvalOptions>();
  CLI::App* sub =
      app.add_subcommand("eval", "Follow a run's greedy policy; steps against the optimum");
  sub->add_option("run", opt->run, "Run directory (from pitch train)")->required();
  sub->add_option("--placements", opt->placements, "Also from K seeded random placements")
      ->check(kDecimal)
      ->check(CLI::Range(0, 100000));
  sub->add_option("--seed", opt->seed, "Seed of the placements and tie-breaking (default 1)")
      ->check(kDecimal)
      ->check(CLI::Range(std::int64_t{0}, INT64_MAX));
  sub->add_option("--out", opt->out,
                  "Directory for eval.json (default RUN); absent, empty or an earlier eval's");
  sub->add_flag("--quiet", opt->quiet, "Print nothing");
  sub->callback([opt, &ctx] { run_eval(*opt, ctx); });
}

}  // namespace pitch::cli
