#include "tools/report/keepaway_render.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

#include "agents/keepaway.h"
#include "learning/seed_streams.h"
#include "render/render.h"
#include "tools/report/png_file.h"
#include "tools/runs/errors.h"
#include "tools/runs/experiment.h"
#include "tools/runs/keepaway_weights.h"

namespace fs = std::filesystem;

namespace pitch::report {

namespace {

const char* end_text(agents::KeepawayEnd end) {
  return end == agents::KeepawayEnd::kTaker ? "a taker got the ball"
         : end == agents::KeepawayEnd::kOut ? "the ball left the region"
                                            : "cut at max_time";
}

std::string episode_title(const runs::RunFiles& run, std::uint64_t k, const char* policy,
                          const agents::KeepawayEpisode& ep) {
  char title[200];
  std::snprintf(title, sizeof title, "%s, %s keepers, kick-off %llu: %.2f s, %d passes, %s",
                run.world.name.c_str(), policy, static_cast<unsigned long long>(k), ep.duration,
                ep.passes, end_text(ep.end));
  return title;
}

}  // namespace

void play_keepaway_kickoffs(
    const runs::RunFiles& run, const std::string& episodes,
    const std::function<void(std::uint64_t, const char*, const agents::KeepawayEnv&)>& visit) {
  const agents::KeepawayDef& def = run.world.keepaway;
  const learning::LinearSarsaLambda learner = runs::load_keepaway_weights(run);
  const auto kickoffs = runs::parse_episode_list(episodes.empty() ? "1" : episodes,
                                                 static_cast<std::uint64_t>(def.eval_episodes));
  // The evaluation kick-offs of the run's summary.json (same seed stream).
  const std::uint64_t seed = learning::derive_seed(run.world.seed, learning::kKeepawayEvalStream);
  agents::KeepawayEnv env(run.world.sim, def, 2);
  const std::pair<const char*, agents::KeepawayPolicy> policies[] = {
      {"learned", agents::KeepawayPolicy::kLearned},
      {"hand_coded", agents::KeepawayPolicy::kHandCoded}};
  for (const std::uint64_t k : kickoffs)
    for (const auto& [name, policy] : policies) {
      agents::play_keepaway_episode(env, policy, &learner, seed, static_cast<int>(k - 1));
      visit(k, name, env);
    }
}

Replay keepaway_replay(const runs::RunFiles& run, const std::string& episodes) {
  const agents::KeepawayDef& def = run.world.keepaway;
  Replay replay;
  replay.kind = "keepaway";
  replay.world = run.world.sim;
  const int robots = def.keepers + def.takers;
  for (int r = 0; r < robots; ++r) {
    const int team = r < def.keepers ? 0 : 1;
    const auto& defs = run.world.sim.teams[static_cast<std::size_t>(team)].robots;
    replay.robots.push_back({"r" + std::to_string(r), team,
                             defs.empty() ? 0.075 : defs.front().size,
                             team == 0 ? 0x0072B2u : 0xD55E00u});
  }
  play_keepaway_kickoffs(
      run, episodes, [&](std::uint64_t k, const char* policy, const agents::KeepawayEnv& env) {
        ReplayEpisode ep;
        ep.episode = k;
        ep.caption = episode_title(run, k, policy, env.episode());
        ep.ticks = env.path_ticks();
        ep.ball = env.ball_path();
        ep.robots.assign(static_cast<std::size_t>(robots), {});
        const std::size_t rows = ep.ticks.size();
        if (env.robot_path().size() != rows * static_cast<std::size_t>(robots) ||
            ep.ball.size() != rows)
          throw std::logic_error("keepaway_replay: the recorded paths disagree in length");
        for (std::size_t i = 0; i < rows; ++i)
          for (int r = 0; r < robots; ++r)
            ep.robots[static_cast<std::size_t>(r)].push_back(
                env.robot_path()[i * static_cast<std::size_t>(robots) +
                                 static_cast<std::size_t>(r)]);
        // Events at the first row at or after their tick.
        const auto row_of = [&](std::int64_t tick) {
          const auto it = std::lower_bound(ep.ticks.begin(), ep.ticks.end(), tick);
          return static_cast<std::size_t>(std::min<std::ptrdiff_t>(
              it - ep.ticks.begin(), static_cast<std::ptrdiff_t>(rows) - 1));
        };
        if (rows > 0) {
          for (const agents::KeepawayPass& p : env.passes())
            ep.events.push_back({row_of(p.tick), ReplayEventKind::kPossession, 0});
          if (env.episode().ending_taker >= 0)
            ep.events.push_back({rows - 1, ReplayEventKind::kSteal, 1});
        }
        replay.episodes.push_back(std::move(ep));
      });
  replay.title = run.world.name + ": keepaway " + std::to_string(def.keepers) + " vs " +
                 std::to_string(def.takers) + ", evaluation kick-offs (learned and hand-coded " +
                 "keepers), after " + std::to_string(run.result.episodes) + " training episodes";
  return replay;
}

std::vector<fs::path> render_keepaway(const runs::RunFiles& run, const RenderRunOptions& o) {
  const agents::KeepawayDef& def = run.world.keepaway;
  const fs::path out = o.out.empty() ? run.dir / "images" : o.out;
  const render::Color keeper = render::rgb(0x0072B2), taker = render::rgb(0xD55E00);
  const render::Color pass = render::rgb(0xF0E442);
  render::Renderer renderer;
  std::vector<fs::path> written;
  play_keepaway_kickoffs(
      run, o.episodes, [&](std::uint64_t k, const char* name, const agents::KeepawayEnv& env) {
        render::FieldStyle style;
        style.width_px = o.width;
        style.height_px = o.height;
        render::Scene scene = render::field_scene(run.world.sim, style);
        const double h = def.region / 2;
        const sim::Vec2 c = def.centre;
        scene.world.add(render::Polyline{
            {{c.x - h, c.y - h}, {c.x + h, c.y - h}, {c.x + h, c.y + h}, {c.x - h, c.y + h}},
            render::rgb(0xffffff),
            2.0,
            true});
        const int robots = def.keepers + def.takers;
        const std::size_t instants = env.path_ticks().size();
        for (int r = 0; r < robots; ++r) {
          std::vector<sim::Pose> path;
          for (std::size_t i = 0; i < instants; ++i)
            path.push_back(env.robot_path()[i * static_cast<std::size_t>(robots) +
                                            static_cast<std::size_t>(r)]);
          render::TrajectoryStyle ts;
          ts.color = r < def.keepers ? keeper : taker;
          render::add_trajectory(scene, path, ts);
          if (!path.empty()) render::add_robot(scene, path.back(), 0.075, ts.color);
        }
        render::TrajectoryStyle bs;
        bs.color = render::rgb(0xffffff);
        bs.width_px = 1.5;
        render::add_trajectory(scene, env.ball_path(), bs);
        for (const agents::KeepawayPass& p : env.passes())
          scene.world.add(render::Arrow{p.from_at, p.to_at, pass, 2.5, 0.08});
        const agents::KeepawayEpisode& ep = env.episode();
        if (ep.ending_taker >= 0 && !env.ball_path().empty())
          render::add_marker(scene, env.ball_path().back(), render::MarkerShape::kStar, taker, 20);
        if (!env.ball_path().empty())
          render::add_ball(scene, env.ball_path().back(), run.world.sim.ball.radius);
        const std::vector<render::LegendEntry> legend = {
            {keeper, "keepers"},
            {taker, "takers"},
            {render::rgb(0xffffff), "ball"},
            {pass, "pass"},
            {taker, "taker got the ball", render::Swatch::kMarker, render::MarkerShape::kStar}};
        render::add_legend(scene, legend, render::Corner::kBottomRight);
        render::add_title(scene, episode_title(run, k, name, ep));
        const fs::path file =
            out / ("keepaway_" + std::string(name) + "_" + std::to_string(k) + ".png");
        fs::create_directories(out);
        render_png(renderer, scene, file);
        written.push_back(file);
      });
  return written;
}

}  // namespace pitch::report
