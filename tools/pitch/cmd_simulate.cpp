// `pitch simulate WORLD.yaml [--seconds T] [--seed S] [--drive idle|random|chase] [--out DIR]`
// Steps the physics alone with scripted drivers, writes every snapshot, prints the final hash.
#include <cmath>
#include <cstdio>
#include <iostream>

#include "agents/scripted_drivers.h"
#include "sim/match.h"
#include "tools/pitch/cli_error.h"
#include "tools/pitch/commands.h"
#include "tools/pitch/progress.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_files.h"
#include "worlds/world_loader.h"

namespace pitch::cli {
namespace {

struct SimulateOptions {
  std::string world;
  double seconds = 10.0;
  std::int64_t seed = -1;
  std::string drive = "chase";
  std::string format = "csv";
  std::int64_t every = 1;
  std::vector<std::string> overrides;
  std::string out;
  bool quiet = false;
};

std::string csv_header(int robots) {
  std::string h =
      "tick,time,ball_x,ball_y,ball_vx,ball_vy,score_home,score_away,possession_robot,"
      "possession_team,fault";
  for (int i = 0; i < robots; ++i) {
    const std::string r = "r" + std::to_string(i) + "_";
    h += "," + r + "team," + r + "x," + r + "y," + r + "heading," + r + "vx," + r + "vy," + r +
         "omega";
  }
  return h + "\n";
}

std::string csv_row(const sim::MatchState& s) {
  std::string row = std::to_string(s.tick) + "," + format_double(s.time) + "," +
                    format_double(s.ball.position.x) + "," + format_double(s.ball.position.y) +
                    "," + format_double(s.ball.velocity.x) + "," +
                    format_double(s.ball.velocity.y) + "," + std::to_string(s.score[0]) + "," +
                    std::to_string(s.score[1]) + "," + std::to_string(s.possession.robot) + "," +
                    std::to_string(s.possession.team) + "," + sim::to_string(s.fault);
  for (const auto& r : s.robot_span())
    row += "," + std::to_string(r.team) + "," + format_double(r.pose.x) + "," +
           format_double(r.pose.y) + "," + format_double(r.pose.heading) + "," +
           format_double(r.velocity.x) + "," + format_double(r.velocity.y) + "," +
           format_double(r.angular_velocity);
  return row + "\n";
}

std::string json_row(const sim::MatchState& s) {
  nlohmann::json robots = nlohmann::json::array();
  for (const auto& r : s.robot_span())
    robots.push_back({{"team", r.team},
                      {"pose", {r.pose.x, r.pose.y, r.pose.heading}},
                      {"velocity", {r.velocity.x, r.velocity.y}},
                      {"angular_velocity", r.angular_velocity}});
  const nlohmann::json j = {
      {"tick", s.tick},
      {"time", s.time},
      {"ball",
       {{"position", {s.ball.position.x, s.ball.position.y}},
        {"velocity", {s.ball.velocity.x, s.ball.velocity.y}}}},
      {"robots", robots},
      {"score", {s.score[0], s.score[1]}},
      {"possession", {{"robot", s.possession.robot}, {"team", s.possession.team}}},
      {"fault", sim::to_string(s.fault)}};
  return j.dump() + "\n";
}

void run_simulate(const SimulateOptions& opt, CliContext& ctx) {
  std::vector<worlds::Override> overrides;
  for (const auto& s : opt.overrides) overrides.push_back(worlds::Override::set(s));
  if (opt.seed >= 0)
    overrides.push_back(worlds::Override::flag("--seed", "seed=" + std::to_string(opt.seed)));
  const worlds::World world = worlds::load_world_labelled(opt.world, overrides);
  auto driver = agents::make_driver(opt.drive, world.sim, world.seed);
  sim::Match match(world.sim);

  const std::filesystem::path dir = opt.out.empty()
                                        ? default_run_dir(world.name, "simulate", world.seed)
                                        : std::filesystem::path(opt.out);
  prepare_run_dir(dir);
  write_file_atomic(dir / "config.yaml", world.resolved_yaml);
  write_json(dir / "manifest.json", make_manifest(world, ctx.command, "simulate"));

  const auto steps = static_cast<std::int64_t>(std::llround(opt.seconds / world.sim.physics.dt));
  const bool csv = opt.format == "csv";
  std::string out = csv ? csv_header(match.robot_count()) : std::string();
  std::vector<sim::WheelCommand> commands(match.robot_count());
  Progress progress("simulate " + world.name, steps, "steps", opt.quiet);
  std::int64_t faults = 0;
  std::array<std::int64_t, 2> goals{};
  std::uint64_t hash = sim::hash_state(match.state());
  for (std::int64_t t = 0; t < steps; ++t) {
    driver->commands(match.state(), commands);
    const sim::MatchState& s = match.step(commands);
    if (s.events.goal_team >= 0) ++goals[s.events.goal_team];
    hash = sim::hash_state(s);
    if ((t + 1) % opt.every == 0 || t + 1 == steps) out += csv ? csv_row(s) : json_row(s);
    if (s.fault != sim::Fault::kNone) {
      ++faults;
      match.reset();
    }
    if (t % 600 == 0) progress.update(t + 1);
  }
  progress.update(steps);
  progress.finish();
  write_file_atomic(dir / (csv ? "snapshots.csv" : "snapshots.jsonl"), out);
  const nlohmann::json summary = {{"world", world.name},
                                  {"seed", world.seed},
                                  {"drive", opt.drive},
                                  {"physics_steps", steps},
                                  {"seconds", steps * world.sim.physics.dt},
                                  {"goals_home", goals[0]},
                                  {"goals_away", goals[1]},
                                  {"faults", faults},
                                  {"final_hash", hex64(hash)}};
  write_json(dir / "summary.json", summary);
  if (!opt.quiet) std::cout << "snapshots written to " << dir.string() << "\n";
  std::cout << hex64(hash) << "\n";
  ctx.exit_code = kExitOk;
}

}  // namespace

void add_simulate(CLI::App& app, CliContext& ctx) {
  auto opt = std::make_shared<SimulateOptions>();
  CLI::App* sub = app.add_subcommand(
      "simulate", "Step the physics with scripted robots; print the final state hash");
  sub->add_option("world", opt->world, "World file (YAML)")->required();
  sub->add_option("--seconds", opt->seconds, "Simulated time (default 10)")
      ->check(CLI::Range(1e-3, 1e6));
  sub->add_option("--seed", opt->seed, "Seed (overrides seed)")
      ->check(CLI::Range(std::int64_t{0}, INT64_MAX));
  sub->add_option("--drive", opt->drive, "Scripted drivers: idle, random or chase (default chase)")
      ->check(CLI::IsMember({"idle", "random", "chase"}));
  sub->add_option("--format", opt->format, "Snapshot file format: csv or jsonl (default csv)")
      ->check(CLI::IsMember({"csv", "jsonl"}));
  sub->add_option("--every", opt->every, "Write every N-th snapshot (default 1: all)")
      ->check(CLI::Range(std::int64_t{1}, std::int64_t{1'000'000}));
  sub->add_option("--set", opt->overrides, "Override a key: key.path=value (value as YAML)");
  sub->add_option("--out", opt->out, "Output directory (default runs/<world>-simulate-<seed>)");
  sub->add_flag("--quiet", opt->quiet, "No progress output");
  sub->callback([opt, &ctx] { run_simulate(*opt, ctx); });
}

}  // namespace pitch::cli
