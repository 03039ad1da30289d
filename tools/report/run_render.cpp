#include "tools/report/run_render.h"

#include <algorithm>

#include "render/render.h"
#include "tools/report/gridworld_drawing.h"
#include "tools/report/kind_parts.h"
#include "tools/report/png_file.h"
#include "tools/runs/errors.h"
#include "tools/runs/experiment.h"
#include "tools/runs/run_reader.h"
#include "tools/runs/trajectory_file.h"

namespace pitch::report {

using namespace pitch::runs;  // NOLINT(google-build-using-namespace): the run files read here
namespace {

namespace fs = std::filesystem;

render::Scene base_scene(const worlds::World& w, const RenderRunOptions& o) {
  render::FieldStyle style;
  style.width_px = o.width;
  style.height_px = o.height;
  if (o.grid) {
    style.grid_cols = w.ball_finding.grid.cols;
    style.grid_rows = w.ball_finding.grid.rows;
  }
  return render::field_scene(w.sim, style);
}

void add_start_and_ball(render::Scene& scene, const worlds::World& w, const Trajectory& t) {
  const double size = w.sim.teams[0].robots.empty() ? 0.075 : w.sim.teams[0].robots[0].size;
  if (!t.agent.empty()) render::add_robot(scene, t.agent.back(), size, render::rgb(0xD55E00));
  if (!t.ball.empty()) {
    render::add_marker(scene, t.ball.front(), render::MarkerShape::kRing, render::rgb(0xffffff),
                       18.0);
    render::add_ball(scene, t.ball.back(), w.sim.ball.radius);
  }
}

std::string episode_caption(std::uint64_t e, const MetricsColumns& m, std::size_t row) {
  std::string text = "episode " + std::to_string(e);
  if (row < m.rows()) {
    text += ": " + std::to_string(static_cast<long long>(m.at("steps")[row])) + " decisions";
    if (m.columns.count("optimal_steps"))
      text +=
          " (optimum " + std::to_string(static_cast<long long>(m.at("optimal_steps")[row])) + ")";
    text += m.at("success")[row] != 0 ? ", ball found" : ", not found";
  }
  return text;
}

/// A ball-finding trajectory as pitch wrote it: with its area sequence, every area on the grid.
Trajectory read_ball_finding_trajectory(const RunFiles& run, const fs::path& path) {
  Trajectory t = read_trajectory(path);
  const auto& g = run.world.ball_finding.grid;
  const long areas = static_cast<long>(g.cols) * g.rows + 2;
  const fs::path areas_file = path.parent_path() / (path.stem().string() + "_areas.csv");
  if (t.areas.empty() && !t.agent.empty())
    throw runs::InputError(areas_file.string() + ": missing (the area sequence of " +
                           path.filename().string() + ")");
  for (std::size_t i = 0; i < t.areas.size(); ++i)
    if (t.areas[i] >= areas)
      throw runs::InputError(areas_file.string() + ":" + std::to_string(i + 2) + ": area " +
                             std::to_string(t.areas[i]) + " is not on the " +
                             std::to_string(areas) + "-area grid of config.yaml");
  return t;
}

/// The episodes to draw, each recorded (runs::InputError otherwise).
std::vector<std::uint64_t> wanted_ball_finding_episodes(const RunFiles& run,
                                                        const RenderRunOptions& o) {
  const auto recorded = runs::recorded_episodes(run.dir);
  std::vector<std::uint64_t> wanted =
      o.episodes.empty() ? recorded : parse_episode_list(o.episodes, run.result.episodes);
  for (auto e : wanted)
    if (!std::binary_search(recorded.begin(), recorded.end(), e))
      throw runs::InputError(run.dir.string() + ": episode " + std::to_string(e) +
                             " was not recorded (recorded: " + episode_list_text(recorded) +
                             "; train with --record-episodes to keep others)");
  return wanted;
}

/// One image per episode (episode_E.png); returns the legend entries of the overlay.
std::vector<render::LegendEntry> draw_episodes(render::Renderer& renderer, const RunFiles& run,
                                               const RenderRunOptions& o, const fs::path& out,
                                               const std::vector<std::uint64_t>& wanted,
                                               const std::vector<Trajectory>& episodes,
                                               const MetricsColumns& metrics,
                                               std::vector<fs::path>& written) {
  std::vector<render::LegendEntry> legend;
  for (std::size_t k = 0; k < wanted.size(); ++k) {
    const std::uint64_t e = wanted[k];
    const Trajectory& t = episodes[k];
    render::Scene scene = base_scene(run.world, o);
    render::add_trajectory(scene, t.agent, {});
    add_start_and_ball(scene, run.world, t);
    render::add_title(scene, episode_caption(e, metrics, e - 1));
    const fs::path file = out / ("episode_" + std::to_string(e) + ".png");
    render_png(renderer, scene, file);
    written.push_back(file);
    legend.push_back({{},
                      "episode " + std::to_string(e) + " (" +
                          std::to_string(static_cast<long long>(metrics.at("steps")[e - 1])) +
                          " decisions)"});
  }
  return legend;
}

/// Every episode on one image (episodes_overlay.png).
void draw_overlay(render::Renderer& renderer, const RunFiles& run, const RenderRunOptions& o,
                  const fs::path& out, const std::vector<Trajectory>& episodes,
                  std::vector<render::LegendEntry> legend, std::vector<fs::path>& written) {
  if (episodes.empty()) return;
  std::vector<std::vector<sim::Pose>> paths;
  for (const Trajectory& t : episodes) paths.push_back(t.agent);
  render::Scene scene = base_scene(run.world, o);
  const auto colors = render::add_trajectories(scene, paths);
  for (std::size_t i = 0; i < legend.size(); ++i) legend[i].color = colors[i];
  add_start_and_ball(scene, run.world, episodes.back());
  render::add_legend(scene, legend, render::Corner::kBottomRight);
  render::add_title(scene, run.world.name + ": training episodes overlaid");
  const fs::path file = out / "episodes_overlay.png";
  render_png(renderer, scene, file);
  written.push_back(file);
}

/// The greedy path after training (greedy.png), titled with its outcome.
void draw_greedy(render::Renderer& renderer, const RunFiles& run, const RenderRunOptions& o,
                 const fs::path& out, const Trajectory& greedy, std::vector<fs::path>& written) {
  render::Scene scene = base_scene(run.world, o);
  render::TrajectoryStyle style;
  style.color = render::rgb(0x56B4E9);
  render::add_trajectory(scene, greedy.agent, style);
  add_start_and_ball(scene, run.world, greedy);
  const auto& figures = std::get<runs::BallFindingResult>(run.result.kind);
  const std::string outcome =
      figures.greedy_success ? std::to_string(figures.greedy_steps) + " decisions (optimum " +
                                   std::to_string(figures.optimal_steps) + ")"
      : figures.greedy_loop
          ? "ball not reached: a " + std::to_string(figures.greedy_loop_length) +
                "-decision loop after " +
                std::to_string(figures.greedy_area_path.size() - 1 -
                               static_cast<std::size_t>(figures.greedy_loop_length)) +
                " decisions"
          : "ball not reached within the decision cap";
  render::add_title(scene, "greedy policy after " + std::to_string(run.result.episodes) +
                               " episodes: " + outcome);
  const fs::path file = out / "greedy.png";
  render_png(renderer, scene, file);
  written.push_back(file);
}

}  // namespace

std::vector<fs::path> render_ball_finding(const RunFiles& run, const RenderRunOptions& o) {
  const fs::path out = o.out.empty() ? run.dir / "images" : o.out;
  const fs::path greedy_file = run.dir / "trajectories" / "greedy.csv";
  if (!fs::exists(greedy_file))  // written by every finished ball-finding run
    throw runs::InputError(greedy_file.string() + ": missing (summary.json says the run finished)");
  const std::vector<std::uint64_t> wanted = wanted_ball_finding_episodes(run, o);
  const MetricsColumns metrics = read_metrics(run.dir / "metrics.csv");
  // Every file is read and checked before the first image is written.
  std::vector<Trajectory> episodes;
  for (auto e : wanted)
    episodes.push_back(
        read_ball_finding_trajectory(run, run.dir / "trajectories" / episode_file_name(e)));
  const Trajectory greedy = read_ball_finding_trajectory(run, greedy_file);
  fs::create_directories(out);

  render::Renderer renderer;
  std::vector<fs::path> written;
  auto legend = draw_episodes(renderer, run, o, out, wanted, episodes, metrics, written);
  draw_overlay(renderer, run, o, out, episodes, std::move(legend), written);
  draw_greedy(renderer, run, o, out, greedy, written);
  return written;
}

std::vector<fs::path> render_gridworld(const RunFiles& run, const RenderRunOptions& o) {
  const fs::path out = o.out.empty() ? run.dir / "images" : o.out;
  fs::create_directories(out);
  const auto& g = run.world.gridworld;
  render::Scene scene = gridworld_scene(g, o.width);
  const render::GridLayout layout = gridworld_layout(g);
  std::vector<sim::Vec2> path;
  const auto& figures = std::get<runs::GridworldResult>(run.result.kind);
  for (const auto& [r, c] : figures.greedy_path) {
    if (r < 0 || r >= g.rows || c < 0 || c >= g.cols)
      throw runs::InputError((run.dir / "summary.json").string() + ": greedy_path leaves the grid");
    path.push_back(layout.cell_centre(c, r));
  }
  render::TrajectoryStyle style;
  style.width_px = 4.0;
  render::add_trajectory(scene, path, style);
  render::add_title(
      scene, run.world.name + ": greedy path, " + std::to_string(figures.greedy_steps) + " steps");
  const fs::path file = out / "greedy.png";
  render::Renderer renderer;
  render_png(renderer, scene, file);
  return {file};
}

std::vector<fs::path> render_run(const fs::path& dir, const RenderRunOptions& options) {
  const RunFiles run = read_run(dir);
  if (const auto render = report_kind(run.world).render) return render(run, options);
  throw runs::InputError(dir.string() + ": nothing to render for a run without an experiment");
}

}  // namespace pitch::report
