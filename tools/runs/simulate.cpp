#include "tools/runs/simulate.h"

#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <vector>

#include <nlohmann/json.hpp>

#include "agents/scripted_drivers.h"
#include "learning/atomic_file.h"
#include "learning/rng.h"
#include "learning/seed_streams.h"
#include "sim/match.h"
#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_files.h"

namespace pitch::runs {
namespace {

// Progress is reported every this many physics steps (10 simulated seconds at 60 Hz).
constexpr std::int64_t kProgressEvery = 600;
// The longest simulation accepted, in physics steps (about 190 days at 60 Hz).
constexpr double kMaxSteps = 1e9;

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

/// The number of physics steps in `seconds`; InputError for a duration that is not usable.
std::int64_t step_count(double seconds, double dt) {
  if (!std::isfinite(seconds) || seconds <= 0.0)
    throw InputError("simulate: seconds must be a positive number, got " + format_double(seconds));
  const double steps = std::round(seconds / dt);
  if (steps > kMaxSteps)
    throw InputError("simulate: " + format_double(seconds) + " s is " + format_double(steps) +
                     " physics steps, more than the 1e9 allowed");
  return std::max<std::int64_t>(1, static_cast<std::int64_t>(steps));
}

void check_options(const worlds::World& world, const SimulateOptions& opt) {
  bool known = false;
  std::string names;
  for (std::string_view n : agents::driver_names()) {
    known = known || n == opt.drive;
    names += (names.empty() ? "" : ", ") + std::string(n);
  }
  if (!known)
    throw InputError("simulate: unknown drive '" + opt.drive + "' (drives: " + names + ")");
  if (opt.format != "csv" && opt.format != "jsonl")
    throw InputError("simulate: unknown format '" + opt.format + "' (formats: csv, jsonl)");
  if (opt.every < 1)
    throw InputError("simulate: every must be at least 1, got " + std::to_string(opt.every));
  if (opt.seed_requested && !simulate_is_random(world, opt.drive))
    throw InputError(seed_without_randomness(world, opt.drive));
}

}  // namespace

bool simulate_is_random(const worlds::World& world, std::string_view drive) {
  return drive == "random" || world.sim.noise.any();
}

std::string seed_without_randomness(const worlds::World& world, std::string_view drive) {
  if (simulate_is_random(world, drive)) return "";
  return "simulate --seed: this run has no randomness (drive '" + std::string(drive) +
         "' is deterministic and noise.kickoff_jitter and noise.wheel_jitter are 0), so every "
         "seed gives the same result; give it some with --set noise.wheel_jitter=0.05 (or "
         "noise.kickoff_jitter, or --drive random), or drop --seed";
}

SimulateResult simulate_world(const worlds::World& world, const SimulateOptions& opt) {
  check_options(world, opt);
  const std::int64_t steps = step_count(opt.seconds, world.sim.physics.dt);
  std::unique_ptr<agents::Driver> driver;
  try {
    driver = agents::make_driver(opt.drive, world.sim, world.seed);
  } catch (const std::invalid_argument& e) {
    throw InputError(std::string("simulate: ") + e.what());
  }
  sim::Match match(world.sim);

  SimulateResult result;
  result.dir = opt.out.empty() ? default_run_dir(world.name, "simulate", world.seed) : opt.out;
  result.seed = world.seed;
  result.random = simulate_is_random(world, opt.drive);
  result.physics_steps = steps;
  result.seconds = static_cast<double>(steps) * world.sim.physics.dt;
  const bool csv = opt.format == "csv";
  result.snapshots = result.dir / (csv ? "snapshots.csv" : "snapshots.jsonl");

  prepare_run_dir(result.dir);
  write_file_atomic(result.dir / "config.yaml", world.resolved_yaml);
  write_json(result.dir / "manifest.json", make_manifest(world, opt.command, "simulate"));

  learning::AtomicFile file(result.snapshots);  // streamed, renamed into place when complete
  if (csv) file.write(csv_header(match.robot_count()));
  std::vector<sim::WheelCommand> commands(match.robot_count());
  std::uint64_t hash = sim::hash_state(match.state());
  for (std::int64_t t = 0; t < steps; ++t) {
    driver->commands(match.state(), commands);
    const sim::MatchState& s = match.step(commands);
    if (s.events.goal_team >= 0) ++result.goals[s.events.goal_team];
    hash = sim::hash_state(s);
    if ((t + 1) % opt.every == 0 || t + 1 == steps) {
      file.write(csv ? csv_row(s) : json_row(s));
      ++result.snapshots_written;
    }
    if (s.fault != sim::Fault::kNone) {
      ++result.faults;
      // Each episode after a fault draws its own noise (without noise: the same as reset()).
      match.reset(learning::derive_seed(world.seed, learning::kFirstFaultResetStream +
                                                        static_cast<std::uint64_t>(result.faults)));
    }
    if (opt.progress && t % kProgressEvery == 0) opt.progress(t + 1, steps);
  }
  file.commit();
  if (opt.progress) opt.progress(steps, steps);
  result.final_hash = hash;

  const nlohmann::json summary = {
      {"world", world.name},           {"seed", world.seed},        {"drive", opt.drive},
      {"physics_steps", steps},        {"seconds", result.seconds}, {"goals_home", result.goals[0]},
      {"goals_away", result.goals[1]}, {"faults", result.faults},   {"final_hash", hex64(hash)}};
  write_json(result.dir / "summary.json", summary);
  return result;
}

}  // namespace pitch::runs
