#include "tools/report/replay_data.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <map>
#include <sstream>
#include <string_view>

#include "tools/report/kind_parts.h"
#include "tools/runs/errors.h"
#include "tools/runs/experiment.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_reader.h"
#include "tools/runs/trajectory_file.h"
#include "worlds/world_loader.h"

namespace pitch::report {
namespace {

namespace fs = std::filesystem;
using runs::InputError;

// Body colours as the PNGs draw them: confrontation_render.cpp's team colours, run_render.cpp's
// ball-finding agent.
constexpr std::uint32_t kTeamRgb[2] = {0x0072B2, 0xD55E00};
constexpr std::uint32_t kBallFindingAgentRgb = 0xD55E00;

/// A CSV of numbers with a header, read strictly: every row has every column, every cell is a
/// finite number (but in the text columns named, which are kept as 0).
struct Csv {
  fs::path path;
  std::map<std::string, std::size_t> index;
  std::vector<std::vector<double>> rows;

  bool has(const std::string& name) const { return index.count(name) != 0; }
  std::size_t column(const std::string& name) const {
    const auto it = index.find(name);
    if (it == index.end()) throw InputError(path.string() + ":1: no column '" + name + "'");
    return it->second;
  }
  /// Row r's value of a column that must be -1 (none), 0 (home) or 1 (away).
  int team(std::size_t r, std::size_t c, const char* what) const {
    const double v = rows[r][c];
    if (!(v == -1.0 || v == 0.0 || v == 1.0))
      throw InputError(path.string() + ":" + std::to_string(r + 2) + ": " + what +
                       " must be -1 (none), 0 (home) or 1 (away)");
    return static_cast<int>(v);
  }
};

Csv read_csv(const fs::path& path, const std::vector<std::string>& text_columns = {}) {
  Csv csv;
  csv.path = path;
  std::istringstream in(runs::read_file(path));
  std::string line;
  if (!std::getline(in, line) || line.empty())
    throw InputError(path.string() + ":1: empty (expected a header)");
  {
    std::stringstream ss(line);
    std::string name;
    while (std::getline(ss, name, ','))
      if (!csv.index.emplace(name, csv.index.size()).second)
        throw InputError(path.string() + ":1: column '" + name + "' twice");
  }
  std::vector<bool> text(csv.index.size(), false);
  for (const auto& name : text_columns)
    if (csv.has(name)) text[csv.index.at(name)] = true;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    std::vector<double> v;
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = line.find(',', start);
      const std::string_view cell = std::string_view(line).substr(
          start, comma == std::string::npos ? std::string::npos : comma - start);
      double x = 0;
      const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), x);
      const bool is_text = v.size() < text.size() && text[v.size()];
      if (is_text)
        x = 0;
      else if (ec != std::errc() || ptr != cell.data() + cell.size() || !std::isfinite(x))
        throw InputError(path.string() + ":" + std::to_string(number) + ": bad number '" +
                         std::string(cell) + "'");
      v.push_back(x);
      if (comma == std::string::npos) break;
      start = comma + 1;
    }
    if (v.size() != csv.index.size())
      throw InputError(path.string() + ":" + std::to_string(number) + ": " +
                       std::to_string(v.size()) + " values, the header has " +
                       std::to_string(csv.index.size()));
    csv.rows.push_back(std::move(v));
  }
  return csv;
}

/// The robots r0, r1, ... of a header with r<i>_x, r<i>_y, r<i>_heading columns.
int robot_columns(const Csv& csv) {
  int n = 0;
  while (csv.has("r" + std::to_string(n) + "_x")) ++n;
  return n;
}

/// The episodes of `list` (every recorded one when empty), each of them recorded.
std::vector<std::uint64_t> wanted_episodes(const runs::RunFiles& run, const std::string& list,
                                           const std::vector<std::uint64_t>& have) {
  std::vector<std::uint64_t> wanted =
      list.empty() ? have : runs::parse_episode_list(list, run.result.episodes);
  for (auto e : wanted)
    if (!std::binary_search(have.begin(), have.end(), e))
      throw InputError(run.dir.string() + ": episode " + std::to_string(e) +
                       " was not recorded (recorded: " + runs::episode_list_text(have) +
                       "; train with --record-episodes to keep others)");
  if (wanted.empty()) throw InputError(run.dir.string() + ": no recorded episodes to replay");
  return wanted;
}

/// The robot of `team` nearest the ball: the holder when only the team is recorded.
int nearest_of_team(const ReplayEpisode& ep, const std::vector<ReplayRobot>& robots,
                    std::size_t row, int team) {
  int best = -1;
  double best_d = std::numeric_limits<double>::infinity();
  for (std::size_t r = 0; r < robots.size(); ++r) {
    if (robots[r].team != team) continue;
    const double dx = ep.robots[r][row].x - ep.ball[row].x;
    const double dy = ep.robots[r][row].y - ep.ball[row].y;
    if (dx * dx + dy * dy < best_d) best_d = dx * dx + dy * dy, best = static_cast<int>(r);
  }
  return best;
}

/// Goals of a file that does not record them: the first row of each stay of the ball inside a
/// goal pocket (behind a goal line, inside the mouth); a ball at +x is a goal of team 0.
void goals_from_ball(const sim::FieldDef& f, ReplayEpisode& ep) {
  bool inside = false;
  for (std::size_t i = 0; i < ep.ball.size(); ++i) {
    const sim::Vec2 b = ep.ball[i];
    const bool in = std::abs(b.x) > 0.5 * f.length && std::abs(b.y) < 0.5 * f.goal.width;
    if (in && !inside) ep.events.push_back({i, ReplayEventKind::kGoal, b.x > 0 ? 0 : 1});
    inside = in;
  }
}

/// Possession changes (to a team, not counted as steals) from the possession column.
void possession_events(ReplayEpisode& ep, bool steals_recorded) {
  int last = -1;
  for (std::size_t i = 0; i < ep.possession.size(); ++i) {
    const int p = ep.possession[i];
    if (p >= 0 && p != last) {
      const bool steal = last >= 0;  // straight from one team to the other
      const bool already = std::any_of(ep.events.begin(), ep.events.end(), [&](const auto& e) {
        return e.row == i && e.kind == ReplayEventKind::kSteal;
      });
      if (!already)
        ep.events.push_back(
            {i, steal && !steals_recorded ? ReplayEventKind::kSteal : ReplayEventKind::kPossession,
             p});
    }
    if (p >= 0) last = p;
  }
}

void sort_events(ReplayEpisode& ep) {
  std::stable_sort(ep.events.begin(), ep.events.end(),
                   [](const ReplayEvent& a, const ReplayEvent& b) { return a.row < b.row; });
}

/// What a recording read from `file` must be to be replayed: ticks from 0 that never go back
/// and step by less than 2^31 (the page packs tick steps into 32 bits), and every position
/// inside the walls' reach (the field and its goals, with a metre to spare): a coordinate of
/// 1e308 or a tick jump past int32 is a forged or corrupt file, refused at its line (row r is
/// line r + 2, after the header).
void check_recording(const fs::path& file, const ReplayEpisode& ep, const sim::FieldDef& f) {
  const double reach_x = 0.5 * f.length + f.goal.depth + 1.0, reach_y = 0.5 * f.width + 1.0;
  const auto at = [&](std::size_t r) { return file.string() + ":" + std::to_string(r + 2) + ": "; };
  const auto check_point = [&](std::size_t r, double x, double y, const char* what) {
    if (!(std::abs(x) <= reach_x && std::abs(y) <= reach_y))
      throw InputError(at(r) + what + " at (" + runs::format_double(x) + ", " +
                       runs::format_double(y) + ") is outside the field's walls");
  };
  for (std::size_t r = 0; r < ep.ticks.size(); ++r) {
    const std::int64_t t = ep.ticks[r];
    if (t < 0) throw InputError(at(r) + "tick " + std::to_string(t) + " is negative");
    if (r > 0 && t < ep.ticks[r - 1])
      throw InputError(at(r) + "tick " + std::to_string(t) + " goes back from " +
                       std::to_string(ep.ticks[r - 1]));
    if (t - (r > 0 ? ep.ticks[r - 1] : 0) > std::numeric_limits<std::int32_t>::max())
      throw InputError(at(r) + "tick " + std::to_string(t) + " jumps by 2^31 ticks or more");
    check_point(r, ep.ball[r].x, ep.ball[r].y, "the ball");
    for (const auto& robot : ep.robots) check_point(r, robot[r].x, robot[r].y, "a robot");
  }
}

/// The columns of tick, ball and every robot's pose in a team or snapshot file.
struct PoseColumns {
  std::size_t tick = 0, bx = 0, by = 0;
  std::vector<std::array<std::size_t, 3>> robots;  ///< x, y, heading of r0, r1, ...
};

PoseColumns pose_columns(const Csv& csv, int robots) {
  PoseColumns c{csv.column("tick"), csv.column("ball_x"), csv.column("ball_y"), {}};
  for (int k = 0; k < robots; ++k) {
    const std::string p = "r" + std::to_string(k);
    c.robots.push_back({csv.column(p + "_x"), csv.column(p + "_y"), csv.column(p + "_heading")});
  }
  return c;
}

/// Appends row `r`'s tick, ball and robot poses to `ep` (ep.robots sized to the robots).
void append_poses(const Csv& csv, const PoseColumns& c, std::size_t r, ReplayEpisode& ep) {
  const auto& v = csv.rows[r];
  const double tick = v[c.tick];
  if (!(std::abs(tick) < 9e15) || tick != std::floor(tick))  // a whole number an int64 holds
    throw InputError(csv.path.string() + ":" + std::to_string(r + 2) + ": tick " +
                     runs::format_double(tick) + " is not a whole number of ticks");
  ep.ticks.push_back(static_cast<std::int64_t>(tick));
  ep.ball.push_back({v[c.bx], v[c.by]});
  for (std::size_t k = 0; k < c.robots.size(); ++k)
    ep.robots[k].push_back({v[c.robots[k][0]], v[c.robots[k][1]], v[c.robots[k][2]]});
}

/// A team trajectory (`episode_NNNN_team.csv` of shoot and confrontation runs).
ReplayEpisode read_team_episode(const fs::path& path, const Replay& replay) {
  const Csv csv = read_csv(path);
  const std::size_t pos = csv.column("possession_team"), steal = csv.column("steal_team"),
                    goal = csv.column("goal_team");
  const int n = robot_columns(csv);
  if (n != static_cast<int>(replay.robots.size()))
    throw InputError(path.string() + ":1: " + std::to_string(n) + " robots, the run has " +
                     std::to_string(replay.robots.size()));
  ReplayEpisode ep;
  ep.robots.resize(static_cast<std::size_t>(n));
  const PoseColumns columns = pose_columns(csv, n);
  bool possession_recorded = false, events_recorded = false;
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    append_poses(csv, columns, r, ep);
    const int p = csv.team(r, pos, "possession_team");
    const int s = csv.team(r, steal, "steal_team");
    const int g = csv.team(r, goal, "goal_team");
    possession_recorded |= p >= 0;
    events_recorded |= s >= 0 || g >= 0 || p >= 0;
    ep.possession.push_back(p);
    if (g >= 0) ep.events.push_back({r, ReplayEventKind::kGoal, g});
    if (s >= 0) ep.events.push_back({r, ReplayEventKind::kSteal, s});
  }
  for (std::size_t r = 0; r < ep.ticks.size(); ++r)
    ep.holder.push_back(
        ep.possession[r] < 0 ? -1 : nearest_of_team(ep, replay.robots, r, ep.possession[r]));
  if (!possession_recorded) ep.possession.clear(), ep.holder.clear();
  if (!events_recorded) goals_from_ball(replay.world.field, ep);  // shoot runs record neither
  possession_events(ep, true);
  sort_events(ep);
  return ep;
}

Replay read_simulation(const fs::path& dir, const std::string& episodes) {
  if (!episodes.empty())
    throw InputError("episode list '" + episodes + "': a simulation has one recording");
  const fs::path snapshots = dir / "snapshots.csv";
  if (!fs::exists(snapshots))
    throw InputError(snapshots.string() +
                     ": missing (the replay reads snapshots.csv: simulate with --format csv)");
  Replay replay;
  replay.world = worlds::load_world((dir / "config.yaml").string()).sim;
  replay.kind = "simulate";
  replay.title = replay.world.name + ": pitch simulate";
  const Csv csv = read_csv(snapshots, {"fault"});
  const int n = robot_columns(csv);
  const std::size_t world_robots =
      replay.world.teams[0].robots.size() + replay.world.teams[1].robots.size();
  if (static_cast<std::size_t>(n) != world_robots)
    throw InputError(snapshots.string() + ":1: " + std::to_string(n) + " robots' columns, the " +
                     "simulated world has " + std::to_string(world_robots));
  int on_team[2] = {0, 0};
  for (int k = 0; k < n; ++k) {
    const std::size_t c = csv.column("r" + std::to_string(k) + "_team");
    const int team =
        csv.rows.empty() ? 0 : csv.team(0, c, ("r" + std::to_string(k) + "_team").c_str());
    if (team < 0) throw InputError(snapshots.string() + ":2: robot without a team");
    if (++on_team[team] >
        static_cast<int>(replay.world.teams[static_cast<std::size_t>(team)].robots.size()))
      throw InputError(snapshots.string() + ":2: r" + std::to_string(k) + "_team: more robots " +
                       "on team " + std::to_string(team) + " than the simulated world has");
    const auto& defs = replay.world.teams[static_cast<std::size_t>(team)].robots;
    replay.robots.push_back({"r" + std::to_string(k), team,
                             defs.empty() ? 0.075 : defs.front().size, kTeamRgb[team],
                             !defs.empty() && defs.front().dribbler.enabled});
  }
  ReplayEpisode ep;
  ep.caption = "simulation, " + std::to_string(csv.rows.size()) + " snapshots";
  ep.robots.resize(static_cast<std::size_t>(n));
  const PoseColumns columns = pose_columns(csv, n);
  const std::size_t sh = csv.column("score_home"), sa = csv.column("score_away");
  const std::size_t pr = csv.column("possession_robot"), pt = csv.column("possession_team");
  double score[2] = {0, 0};
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const auto& v = csv.rows[r];
    append_poses(csv, columns, r, ep);
    ep.possession.push_back(csv.team(r, pt, "possession_team"));
    const int holder = static_cast<int>(v[pr]);
    if (holder < -1 || holder >= n)
      throw InputError(snapshots.string() + ":" + std::to_string(r + 2) +
                       ": possession_robot is no robot");
    ep.holder.push_back(holder);
    for (int t = 0; t < 2; ++t) {
      const double now = v[t == 0 ? sh : sa];
      if (now > score[t]) ep.events.push_back({r, ReplayEventKind::kGoal, t});
      score[t] = now;
    }
  }
  check_recording(snapshots, ep, replay.world.field);
  possession_events(ep, false);
  sort_events(ep);
  replay.episodes.push_back(std::move(ep));
  return replay;
}

std::string decisions_caption(std::uint64_t e, const runs::MetricsColumns& m) {
  std::string text = "episode " + std::to_string(e);
  if (e >= 1 && e <= m.rows()) {
    text += ": " + std::to_string(static_cast<long long>(m.at("steps")[e - 1])) + " decisions";
    if (m.columns.count("optimal_steps"))
      text +=
          " (optimum " + std::to_string(static_cast<long long>(m.at("optimal_steps")[e - 1])) + ")";
    text += m.at("success")[e - 1] != 0 ? ", ball found" : ", not found";
  }
  return text;
}

}  // namespace

Replay ball_finding_replay(const runs::RunFiles& run, const std::string& episodes) {
  const fs::path& dir = run.dir;
  Replay replay;
  replay.world = run.world.sim;
  replay.kind = worlds::kind_name(run.world.kind);
  replay.grid_cols = run.world.ball_finding.grid.cols;
  replay.grid_rows = run.world.ball_finding.grid.rows;
  const auto& defs = run.world.sim.teams[0].robots;
  replay.robots.push_back(
      {"r0", 0, defs.empty() ? 0.075 : defs.front().size, kBallFindingAgentRgb});
  const auto wanted = wanted_episodes(run, episodes, runs::recorded_episodes(dir, ".csv"));
  for (auto e : wanted) {
    const runs::Trajectory t =
        runs::read_trajectory(dir / "trajectories" / runs::episode_file_name(e));
    ReplayEpisode ep;
    ep.episode = e;
    ep.caption = decisions_caption(e, run.metrics);
    ep.ticks = t.ticks;
    ep.ball = t.ball;
    ep.robots.push_back(t.agent);
    check_recording(dir / "trajectories" / runs::episode_file_name(e), ep, replay.world.field);
    replay.episodes.push_back(std::move(ep));
  }
  const fs::path greedy = dir / "trajectories" / "greedy.csv";
  if (fs::exists(greedy))
    for (const auto& p : runs::read_trajectory(greedy).agent) replay.ghost.push_back(p.position());
  replay.title =
      run.world.name + ": ball finding, " + std::to_string(run.result.episodes) + " episodes";
  return replay;
}

Replay match_replay(const runs::RunFiles& run, const std::string& episodes) {
  const fs::path& dir = run.dir;
  Replay replay;
  replay.world = run.world.sim;
  replay.kind = worlds::kind_name(run.world.kind);
  const MatchRobots robots = report_kind(run.world).robots(run.world);
  const int home = robots.home;
  const int all = robots.all;
  for (int k = 0; k < all; ++k) {
    const int team = k < home ? 0 : 1;
    const auto& defs = run.world.sim.teams[static_cast<std::size_t>(team)].robots;
    replay.robots.push_back({"r" + std::to_string(k), team,
                             defs.empty() ? 0.075 : defs.front().size, kTeamRgb[team],
                             !defs.empty() && defs.front().dribbler.enabled});
  }
  const auto wanted = wanted_episodes(run, episodes, runs::recorded_episodes(dir, "_team.csv"));
  for (auto e : wanted) {
    std::string name = runs::episode_file_name(e);
    name = name.substr(0, name.size() - 4) + "_team.csv";
    ReplayEpisode ep = read_team_episode(dir / "trajectories" / name, replay);
    check_recording(dir / "trajectories" / name, ep, replay.world.field);
    ep.episode = e;
    ep.caption = "episode " + std::to_string(e);
    replay.episodes.push_back(std::move(ep));
  }
  replay.title = run.world.name + ": " + (replay.kind == "shoot" ? "shooting" : "team play") +
                 ", " + std::to_string(run.result.episodes) + " episodes";
  return replay;
}

Replay read_replay(const fs::path& dir, const std::string& episodes) {
  const fs::path manifest = dir / "manifest.json";
  if (fs::exists(manifest)) {
    const nlohmann::json m = runs::read_json(manifest);
    if (m.is_object() && m.value("kind", "") == "simulate") return read_simulation(dir, episodes);
  }
  const runs::RunFiles run = runs::read_run(dir);
  // Keepaway records no training trajectories: its replay plays evaluation kick-offs again.
  if (const auto replay = report_kind(run.world).replay) return replay(run, episodes);
  throw InputError(dir.string() + ": a run of this kind records no trajectories to replay");
}

}  // namespace pitch::report
