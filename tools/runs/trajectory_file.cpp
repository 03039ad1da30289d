#include "tools/runs/trajectory_file.h"

#include <cmath>
#include <type_traits>

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <sstream>

#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"

namespace pitch::runs {
namespace {

constexpr const char* kHeader = "tick,agent_x,agent_y,agent_heading,ball_x,ball_y";

std::filesystem::path areas_path(const std::filesystem::path& path) {
  return path.parent_path() / (path.stem().string() + "_areas.csv");
}

/// A whole field as a number; a NaN or infinite double is no field pitch writes.
template <typename T>
bool parse_field(std::string_view s, T& out) {
  const auto [ptr, ec] = std::from_chars(s.data(), s.data() + s.size(), out);
  if constexpr (std::is_floating_point_v<T>)
    if (!std::isfinite(out)) return false;
  return ec == std::errc() && ptr == s.data() + s.size();
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    parts.push_back(
        line.substr(start, comma == std::string_view::npos ? line.npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return parts;
}

}  // namespace

std::string episode_file_name(std::uint64_t episode) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "episode_%04llu.csv", static_cast<unsigned long long>(episode));
  return buf;
}

void write_trajectory(const std::filesystem::path& path, const Trajectory& t) {
  std::string out = std::string(kHeader) + "\n";
  out.reserve(t.ticks.size() * 64);
  for (std::size_t i = 0; i < t.ticks.size(); ++i) {
    out += std::to_string(t.ticks[i]) + "," + format_double(t.agent[i].x) + "," +
           format_double(t.agent[i].y) + "," + format_double(t.agent[i].heading) + "," +
           format_double(t.ball[i].x) + "," + format_double(t.ball[i].y) + "\n";
  }
  write_file_atomic(path, out);
  if (!t.areas.empty()) {
    std::string areas = "decision,area\n";
    for (std::size_t i = 0; i < t.areas.size(); ++i)
      areas += std::to_string(i) + "," + std::to_string(t.areas[i]) + "\n";
    write_file_atomic(areas_path(path), areas);
  }
}

Trajectory read_trajectory(const std::filesystem::path& path) {
  std::istringstream in(read_file(path));
  std::string line;
  if (!std::getline(in, line) || line != kHeader)
    throw InputError(path.string() + ":1: not a pitch trajectory file (expected header " + kHeader +
                     ")");
  Trajectory t;
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    const auto f = split(line);
    std::int64_t tick = 0;
    double v[5];
    bool ok = f.size() == 6 && parse_field(f[0], tick);
    for (int i = 0; ok && i < 5; ++i) ok = parse_field(f[i + 1], v[i]);
    if (!ok)
      throw InputError(path.string() + ":" + std::to_string(number) + ": malformed trajectory row");
    t.ticks.push_back(tick);
    t.agent.push_back({v[0], v[1], v[2]});
    t.ball.push_back({v[3], v[4]});
  }
  if (std::filesystem::exists(areas_path(path))) {
    std::istringstream ain(read_file(areas_path(path)));
    std::getline(ain, line);
    number = 1;
    while (std::getline(ain, line)) {
      ++number;
      const auto f = split(line);
      int decision = 0, area = 0;
      if (f.size() != 2 || !parse_field(f[0], decision) || !parse_field(f[1], area) || area < 0)
        throw InputError(areas_path(path).string() + ":" + std::to_string(number) +
                         ": malformed row");
      t.areas.push_back(area);
    }
  }
  return t;
}

std::vector<std::uint64_t> recorded_episodes(const std::filesystem::path& dir,
                                             std::string_view suffix) {
  std::vector<std::uint64_t> out;
  if (!std::filesystem::is_directory(dir / "trajectories")) return out;
  for (const auto& entry : std::filesystem::directory_iterator(dir / "trajectories")) {
    const std::string name = entry.path().filename().string();
    const std::string_view prefix = "episode_";
    if (name.size() <= prefix.size() + suffix.size() || name.rfind(prefix, 0) != 0 ||
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    // episode_0001_areas.csv is not an episode of suffix ".csv": the number must end there.
    const char* b = name.data() + prefix.size();
    const char* end = name.data() + name.size() - suffix.size();
    std::uint64_t e = 0;
    const auto [ptr, ec] = std::from_chars(b, end, e);
    if (ec == std::errc() && ptr == end) out.push_back(e);
  }
  std::sort(out.begin(), out.end());
  return out;
}

std::string episode_list_text(const std::vector<std::uint64_t>& episodes) {
  std::string s;
  for (auto x : episodes) s += (s.empty() ? "" : ", ") + std::to_string(x);
  return s.empty() ? "none" : s;
}

}  // namespace pitch::runs
