#include "tools/report/confrontation_render.h"

#include <cstdio>
#include <fstream>
#include <sstream>

#include "render/render.h"
#include "tools/report/png_file.h"
#include "tools/report/report_kinds.h"
#include "tools/runs/errors.h"
#include "tools/runs/experiment.h"
#include "tools/runs/output_files.h"
#include "tools/runs/trajectory_file.h"

namespace pitch::report {

using namespace pitch::runs;  // NOLINT(google-build-using-namespace): the run files read here
namespace fs = std::filesystem;
namespace {

struct TeamTrajectory {
  std::vector<sim::Vec2> ball;
  std::vector<int> possession, steal;
  std::vector<std::vector<sim::Pose>> robots;
};

TeamTrajectory read_team_csv(const fs::path& path) {
  std::istringstream in(read_file(path));
  std::string line;
  std::getline(in, line);
  const auto columns = static_cast<std::size_t>(std::count(line.begin(), line.end(), ',') + 1);
  if (columns < 6 || (columns - 6) % 3 != 0)
    throw runs::InputError(path.string() + ":1: not a team trajectory header");
  TeamTrajectory t;
  t.robots.resize((columns - 6) / 3);
  int row = 1;
  while (std::getline(in, line)) {
    ++row;
    std::vector<double> v;
    std::stringstream ss(line);
    std::string cell;
    while (std::getline(ss, cell, ',')) {
      char* end = nullptr;
      v.push_back(std::strtod(cell.c_str(), &end));
      if (end == cell.c_str() || *end != '\0')
        throw runs::InputError(path.string() + ":" + std::to_string(row) + ": bad number '" + cell +
                               "'");
    }
    if (v.size() != columns)
      throw runs::InputError(path.string() + ":" + std::to_string(row) + ": expected " +
                             std::to_string(columns) + " values");
    for (std::size_t k : {std::size_t{3}, std::size_t{4}})
      if (!(v[k] == -1.0 || v[k] == 0.0 || v[k] == 1.0))
        throw runs::InputError(path.string() + ":" + std::to_string(row) +
                               (k == 3 ? ": possession" : ": steal") +
                               " must be -1 (none), 0 (home) or 1 (away)");
    t.ball.push_back({v[1], v[2]});
    t.possession.push_back(static_cast<int>(v[3]));
    t.steal.push_back(static_cast<int>(v[4]));
    for (std::size_t r = 0; r < t.robots.size(); ++r)
      t.robots[r].push_back({v[6 + 3 * r], v[7 + 3 * r], v[8 + 3 * r]});
  }
  return t;
}

std::string team_file(std::uint64_t e) {
  char buf[40];
  std::snprintf(buf, sizeof buf, "episode_%04llu_team.csv", static_cast<unsigned long long>(e));
  return buf;
}

}  // namespace

std::vector<fs::path> render_confrontation(const RunFiles& run, const RenderRunOptions& o) {
  const fs::path out = o.out.empty() ? run.dir / "images" : o.out;
  fs::create_directories(out);
  std::vector<std::uint64_t> recorded;
  if (fs::exists(run.dir / "trajectories"))
    for (const auto& f : fs::directory_iterator(run.dir / "trajectories")) {
      unsigned long long e = 0;
      if (std::sscanf(f.path().filename().string().c_str(), "episode_%llu_team.csv", &e) == 1)
        recorded.push_back(e);
    }
  std::sort(recorded.begin(), recorded.end());
  const std::uint64_t total = run.result.episodes;
  const std::vector<std::uint64_t> wanted =
      o.episodes.empty() ? recorded : parse_episode_list(o.episodes, total);
  const render::Color team_color[2] = {render::rgb(0x0072B2), render::rgb(0xD55E00)};
  render::Renderer renderer;
  std::vector<fs::path> written;
  for (auto e : wanted) {
    const fs::path file_in = run.dir / "trajectories" / team_file(e);
    if (!fs::exists(file_in))
      throw runs::InputError(run.dir.string() + ": episode " + std::to_string(e) +
                             " was not recorded");
    const TeamTrajectory t = read_team_csv(file_in);
    render::FieldStyle style;
    style.width_px = o.width;
    style.height_px = o.height;
    render::Scene scene = render::field_scene(run.world.sim, style);
    const int home = report_kind(run.world).robots(run.world).home;
    for (std::size_t r = 0; r < t.robots.size(); ++r) {
      render::TrajectoryStyle ts;
      ts.color = team_color[static_cast<int>(r) < home ? 0 : 1];
      render::add_trajectory(scene, t.robots[r], ts);
      const auto& defs = run.world.sim.teams[static_cast<int>(r) < home ? 0 : 1].robots;
      const bool dribbler = !defs.empty() && defs.front().dribbler.enabled;
      if (!t.robots[r].empty())
        render::add_robot(scene, t.robots[r].back(), 0.075, ts.color, dribbler);
    }
    render::TrajectoryStyle bs;
    bs.color = render::rgb(0xffffff);
    bs.width_px = 1.5;
    render::add_trajectory(scene, t.ball, bs);
    int steals = 0, possessions = 0;
    for (std::size_t i = 0; i < t.ball.size(); ++i) {
      if (t.steal[i] >= 0) {
        render::add_marker(scene, t.ball[i], render::MarkerShape::kStar, team_color[t.steal[i]],
                           16);
        ++steals;
      } else if (t.possession[i] >= 0 && (i == 0 || t.possession[i - 1] != t.possession[i])) {
        render::add_marker(scene, t.ball[i], render::MarkerShape::kDisc,
                           team_color[t.possession[i]], 9);
        ++possessions;
      }
    }
    if (!t.ball.empty()) render::add_ball(scene, t.ball.back(), run.world.sim.ball.radius);
    const std::vector<render::LegendEntry> legend = {
        {team_color[0], "home (learning)"},
        {team_color[1], "away"},
        {render::rgb(0xffffff), "ball"},
        {render::rgb(0xcccccc), "possession won", render::Swatch::kMarker,
         render::MarkerShape::kDisc},
        {render::rgb(0xcccccc), "steal", render::Swatch::kMarker, render::MarkerShape::kStar}};
    render::add_legend(scene, legend, render::Corner::kBottomRight);
    render::add_title(scene, run.world.name + " episode " + std::to_string(e) + ": " +
                                 std::to_string(possessions) + " possessions, " +
                                 std::to_string(steals) + " steals");
    const fs::path file = out / ("episode_" + std::to_string(e) + ".png");
    render_png(renderer, scene, file);
    written.push_back(file);
  }
  return written;
}

}  // namespace pitch::report
