#include "tools/report/replay_html.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>

#include <nlohmann/json.hpp>

#include "render/palette.h"
#include "render/scene_builders.h"
#include "tools/report/html.h"
#include "tools/report/replay_assets.h"
#include "tools/runs/output_files.h"

namespace pitch::report {
namespace {

constexpr double kHeadingQuantum = 1e-4;  // radians per unit

std::string base64(const std::string& bytes) {
  static constexpr char kTable[] =
      "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    std::uint32_t v = static_cast<std::uint8_t>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<std::uint8_t>(bytes[i + 1]) << 8;
    if (i + 2 < bytes.size()) v |= static_cast<std::uint8_t>(bytes[i + 2]);
    out += kTable[(v >> 18) & 63];
    out += kTable[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? kTable[(v >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kTable[v & 63] : '=';
  }
  return out;
}

/// Little-endian integers of one width, appended to a byte string.
class Packer {
 public:
  explicit Packer(int bytes) : bytes_(bytes) {}
  void add(std::int64_t v) {
    for (int b = 0; b < bytes_; ++b)
      out_ += static_cast<char>((static_cast<std::uint64_t>(v) >> (8 * b)) & 0xff);
  }
  std::string base64() const { return report::base64(out_); }

 private:
  int bytes_;
  std::string out_;
};

std::int64_t quantise(double v, double q) {
  return std::clamp<std::int64_t>(std::llround(v / q), -32767, 32767);
}

double wrap_heading(double h) {
  return std::atan2(std::sin(h), std::cos(h));
}

std::string css(render::Color c) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "rgba(%d,%d,%d,%.3g)", static_cast<int>(std::lround(c.r * 255)),
                static_cast<int>(std::lround(c.g * 255)), static_cast<int>(std::lround(c.b * 255)),
                c.a);
  return buf;
}

std::string css(std::uint32_t rgb) {
  return css(render::rgb(rgb));
}

const char* event_name(ReplayEventKind k) {
  switch (k) {
    case ReplayEventKind::kGoal:
      return "goal";
    case ReplayEventKind::kSteal:
      return "steal";
    case ReplayEventKind::kPossession:
      return "possession";
  }
  return "possession";
}

/// The page's header: the format, the view, the field's sizes and colours (the PNGs' field).
nlohmann::json replay_header_json(const Replay& replay, const ReplayPageOptions& options) {
  const sim::FieldDef& f = replay.world.field;
  render::FieldStyle style;  // the PNGs' field: the same view, sizes and colours
  style.width_px = options.width;
  style.height_px = options.height;
  const render::View view = render::field_scene(replay.world, style).view;
  nlohmann::json j;
  j["format"] = "pitch-replay";
  j["version"] = 1;
  j["title"] = replay.title;
  j["kind"] = replay.kind;
  j["dt"] = replay.world.physics.dt;
  j["view"] = {{"x0", view.world_min.x}, {"y0", view.world_min.y}, {"x1", view.world_max.x},
               {"y1", view.world_max.y}, {"w", view.width_px},     {"h", view.height_px}};
  j["field"] = {{"length", f.length},           {"width", f.width},
                {"goal_width", f.goal.width},   {"goal_depth", f.goal.depth},
                {"wall", style.wall_thickness}, {"centre_circle", style.centre_circle_radius},
                {"line_px", style.line_px},     {"grid_px", style.grid_px}};
  const render::Color grid =
      render::with_alpha(render::mix(style.grass, style.grid, style.grid.a), style.grass.a);
  j["colors"] = {{"background", css(style.background)},
                 {"grass", css(style.grass)},
                 {"lines", css(style.lines)},
                 {"walls", css(style.walls)},
                 {"home_goal", css(style.home_goal)},
                 {"away_goal", css(style.away_goal)},
                 {"grid", css(grid)},
                 {"team", {css(0x0072B2), css(0xD55E00)}},
                 {"ghost", css(0x56B4E9)}};
  j["grid"] = options.grid && replay.grid_cols > 0 && replay.grid_rows > 0
                  ? nlohmann::json{{"cols", replay.grid_cols}, {"rows", replay.grid_rows}}
                  : nlohmann::json(nullptr);
  return j;
}

nlohmann::json robots_json(const Replay& replay) {
  nlohmann::json robots = nlohmann::json::array();
  for (const auto& r : replay.robots) {
    nlohmann::json robot = {
        {"id", r.id}, {"team", r.team}, {"size", r.size}, {"color", css(r.rgb)}};
    if (r.dribbler) robot["dribbler"] = true;  // only then: replays without one stay as they were
    robots.push_back(std::move(robot));
  }
  return robots;
}

/// One episode, its columns packed (ticks as deltas, positions quantised by q).
nlohmann::json episode_json(const ReplayEpisode& ep, double q) {
  Packer ticks(4), ball(2), poses(2), possession(1), holder(1);
  std::int64_t last = 0;
  for (std::size_t i = 0; i < ep.ticks.size(); ++i) {
    ticks.add(ep.ticks[i] - last);  // deltas: small and regular
    last = ep.ticks[i];
    ball.add(quantise(ep.ball[i].x, q));
    ball.add(quantise(ep.ball[i].y, q));
    for (const auto& robot : ep.robots) {
      poses.add(quantise(robot[i].x, q));
      poses.add(quantise(robot[i].y, q));
      poses.add(std::llround(wrap_heading(robot[i].heading) / kHeadingQuantum));
    }
  }
  for (int p : ep.possession) possession.add(p);
  for (int h : ep.holder) holder.add(h);
  nlohmann::json events = nlohmann::json::array();
  for (const auto& e : ep.events) events.push_back({e.row, event_name(e.kind), e.team});
  return {{"episode", ep.episode},
          {"caption", ep.caption},
          {"n", ep.ticks.size()},
          {"ticks", ticks.base64()},
          {"ball", ball.base64()},
          {"poses", poses.base64()},
          {"possession", ep.possession.empty() ? "" : possession.base64()},
          {"holder", ep.holder.empty() ? "" : holder.base64()},
          {"events", events}};
}

}  // namespace

std::string replay_json(const Replay& replay, const ReplayPageOptions& options) {
  const sim::FieldDef& f = replay.world.field;
  const double extent = std::max({f.length + 2 * f.goal.depth, f.width, 1.0});
  const double q = std::max(0.001, extent / 30000.0);
  nlohmann::json j = replay_header_json(replay, options);
  j["ball_radius"] = replay.world.ball.radius;
  j["q"] = q;
  j["hq"] = kHeadingQuantum;
  j["robots"] = robots_json(replay);
  Packer ghost(2);
  for (const auto& p : replay.ghost) ghost.add(quantise(p.x, q)), ghost.add(quantise(p.y, q));
  j["ghost"] = ghost.base64();
  nlohmann::json episodes = nlohmann::json::array();
  for (const auto& ep : replay.episodes) episodes.push_back(episode_json(ep, q));
  j["episodes"] = episodes;
  return json_for_script(j);  // inside a <script> element: html.h's rule
}

std::string replay_html(const Replay& replay, const ReplayPageOptions& options) {
  const std::string w = std::to_string(options.width), h = std::to_string(options.height);
  std::string page;
  page += "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<title>";
  page += html_text(replay.title) + " - pitch replay</title>\n<style>\n";
  page += kReplayPlayerCss;
  page += "</style></head>\n<body>\n<main id=\"replay\">\n";
  page += "<header><h1 id=\"title\"></h1><span id=\"caption\"></span></header>\n";
  page +=
      "<div id=\"hud\"><span id=\"clock\"></span><span id=\"score\"></span>"
      "<span id=\"possession\"></span><span id=\"fps\"></span></div>\n";
  page += "<canvas id=\"field\" width=\"" + w + "\" height=\"" + h + "\"></canvas>\n";
  page +=
      "<div id=\"timeline\"><input id=\"scrub\" type=\"range\" min=\"0\" max=\"0\" value=\"0\" "
      "aria-label=\"tick\"><div id=\"markers\"></div></div>\n"
      "<div id=\"controls\">"
      "<button id=\"back\" title=\"one tick back (left arrow)\">&#9664;&#9646;</button>"
      "<button id=\"play\" title=\"play / pause (space)\">play</button>"
      "<button id=\"forward\" title=\"one tick forward (right arrow)\">&#9646;&#9654;</button>"
      "<label>speed <select id=\"speed\">"
      "<option>0.25</option><option>0.5</option><option selected>1</option><option>2</option>"
      "<option>4</option><option>8</option></select></label>"
      "<label>episode <select id=\"episode\"></select></label>"
      "<a id=\"link\" href=\"#\" title=\"a link to this tick (key L copies it)\">link to this "
      "tick</a><span id=\"copied\"></span></div>\n"
      "<p id=\"legend\"></p>\n"
      "<p id=\"help\">space play/pause &middot; &larr; &rarr; one tick &middot; [ ] speed &middot; "
      "L copy a link to this tick &middot; markers: goals (&#9679;), steals (&#9650;), possession "
      "changes (|)</p>\n</main>\n";
  page += "<script type=\"application/json\" id=\"pitch-replay-data\">";
  page += replay_json(replay, options);
  page += "</script>\n<script>\n";
  page += kReplayPlayerJs;
  page += "</script>\n</body></html>\n";
  return page;
}

void write_replay(const std::filesystem::path& dir, const std::string& episodes,
                  const std::filesystem::path& file, const ReplayPageOptions& options) {
  const Replay replay = read_replay(dir, episodes);
  runs::write_file_atomic(file, replay_html(replay, options));
}

}  // namespace pitch::report
