#include "tools/check/golden_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"

namespace pitch::runs {
namespace {

/// 2: path goldens record their grid. Format 1 files are still read (a path then has no grid).
constexpr const char* kFormat = "pitch-golden 2";
constexpr const char* kFormat1 = "pitch-golden 1";
/// Golden files are small: a path of decisions, a trajectory of a few thousand points, the
/// greedy actions of the states a run learned about.
constexpr std::uint64_t kMaxGoldenBytes = std::uint64_t{64} << 20;

const char* const kTypeNames[] = {"path", "trajectory", "table"};

std::string fixed4(double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.4f", x);
  return std::string(buf) == "-0.0000" ? "0.0000" : buf;
}

}  // namespace

const char* golden_type_name(GoldenType type) {
  return kTypeNames[static_cast<int>(type)];
}

std::string golden_text(const Golden& g) {
  std::ostringstream out;
  out << "# pitch golden " << golden_type_name(g.type)
      << " (docs/checks.md); rewrite it with pitch check --update-golden\n";
  out << "format: " << kFormat << "\n";
  out << "type: " << golden_type_name(g.type) << "\n";
  out << "pitch_version: " << g.pitch_version << "\n";
  out << "world: " << g.world << "\n";
  out << "world_hash: " << hex64(g.world_hash) << "\n";
  out << "run_hash: " << hex64(g.run_hash) << "\n";
  out << "seed: " << g.seed << "\n";
  out << "source: " << g.source << "\n";
  switch (g.type) {
    case GoldenType::kPath:
      out << "grid: " << g.grid_cols << " " << g.grid_rows << "\n";
      out << "areas:";
      for (auto a : g.path) out << " " << a;
      out << "\n";
      if (g.greedy_return) out << "return: " << format_double(*g.greedy_return) << "\n";
      break;
    case GoldenType::kTrajectory:
      out << "points: " << g.trajectory.size() << "\n";
      for (const auto& p : g.trajectory) out << fixed4(p.x) << " " << fixed4(p.y) << "\n";
      break;
    case GoldenType::kTable:
      out << "states: " << g.states << "\n";
      out << "actions: " << g.actions << "\n";
      out << "greedy: " << g.greedy_actions.size() << "\n";
      for (const auto& [s, a] : g.greedy_actions) out << s << " " << a << "\n";
      break;
  }
  return out.str();
}

Golden read_golden(const std::filesystem::path& file, GoldenType type) {
  const std::string text = read_file(file, kMaxGoldenBytes);
  std::istringstream in(text);
  std::string line;
  int number = 0;
  auto fail = [&](const std::string& why) -> void {
    throw InputError(file.string() + ":" + std::to_string(number) + ": " + why);
  };
  // The header: "key: value" lines in a fixed order.
  auto header = [&](const std::string& key) {
    while (std::getline(in, line)) {
      ++number;
      if (!line.empty() && line[0] == '#') continue;
      break;
    }
    if (!in && line.empty()) fail("missing `" + key + ":` (the file ends early)");
    const std::string prefix = key + ":";
    if (line.rfind(prefix, 0) != 0) fail("expected `" + key + ": ...`");
    std::string value = line.substr(prefix.size());
    if (!value.empty() && value[0] == ' ') value.erase(0, 1);
    return value;
  };
  auto count = [&](const std::string& key) {
    std::uint64_t v = 0;
    if (!parse_whole(header(key), v)) fail(key + ": expected a whole number");
    return v;
  };
  Golden g;
  g.type = type;
  const std::string format = header("format");
  if (format != kFormat && format != kFormat1)
    fail("not a pitch golden file of this version (format: " + std::string(kFormat) + ")");
  const std::string t = header("type");
  if (t != golden_type_name(type))
    fail("holds a golden " + t + ", not a golden " + golden_type_name(type));
  g.pitch_version = header("pitch_version");
  g.world = header("world");
  const auto hash = [&](const std::string& key) {
    const std::optional<std::uint64_t> h = parse_hex64(header(key));
    if (!h) fail(key + ": expected 16 hex digits");
    return h.value_or(0);
  };
  g.world_hash = hash("world_hash");
  g.run_hash = hash("run_hash");
  g.seed = count("seed");
  g.source = header("source");
  auto row = [&](std::uint64_t i, std::uint64_t n) {
    if (!std::getline(in, line)) {
      number += 1;
      fail(std::to_string(i) + " of " + std::to_string(n) + " rows (the file ends early)");
    }
    ++number;
    return line;
  };
  switch (type) {
    case GoldenType::kPath: {
      if (format != kFormat1) {
        std::istringstream grid(header("grid"));
        std::string cols, rows, extra;
        if (!(grid >> cols >> rows) || (grid >> extra) || !parse_whole(cols, g.grid_cols) ||
            !parse_whole(rows, g.grid_rows) || g.grid_cols < 1 || g.grid_rows < 1 ||
            g.grid_cols > 100000 || g.grid_rows > 100000)
          fail("grid: expected `cols rows` (two whole numbers from 1 to 100000)");
      }
      std::istringstream areas(header("areas"));
      const std::int64_t cells = std::int64_t{g.grid_cols} * g.grid_rows;
      for (std::string word; areas >> word;) {
        std::int64_t a = 0;
        if (!parse_whole(word, a) || a < 0) fail("areas: '" + word + "' is not an area number");
        if (cells > 0 && a >= cells)
          fail("areas: area " + word + " is beyond the " + std::to_string(g.grid_cols) + " x " +
               std::to_string(g.grid_rows) + " grid (areas 0 to " + std::to_string(cells - 1) +
               ")");
        g.path.push_back(a);
      }
      if (g.path.empty()) fail("areas: empty");
      // Optional: the return of a gridworld's path.
      const std::streampos at = in.tellg();
      const int at_number = number;
      if (std::getline(in, line) && line.rfind("return:", 0) == 0) {
        ++number;
        std::string value = line.substr(7);
        if (!value.empty() && value[0] == ' ') value.erase(0, 1);
        double r = 0.0;
        if (!parse_whole(value, r) || !std::isfinite(r)) fail("return: expected a number");
        g.greedy_return = r;
      } else {
        in.clear();
        in.seekg(at);
        number = at_number;
      }
      break;
    }
    case GoldenType::kTrajectory: {
      const std::uint64_t n = count("points");
      if (n > kMaxGoldenBytes / 4) fail("points: too many");
      if (n == 0) fail("points: a trajectory of no points (nothing to compare with)");
      for (std::uint64_t i = 0; i < n; ++i) {
        std::istringstream ls(row(i, n));
        std::string xs, ys, extra;
        sim::Vec2 p;
        if (!(ls >> xs >> ys) || (ls >> extra) || !parse_whole(xs, p.x) || !parse_whole(ys, p.y) ||
            !std::isfinite(p.x) || !std::isfinite(p.y))
          fail("expected two numbers `x y` (metres)");
        if (std::abs(p.x) > kMaxGoldenCoordinate || std::abs(p.y) > kMaxGoldenCoordinate)
          fail("point " + xs + " " + ys + " lies beyond " + format_double(kMaxGoldenCoordinate) +
               " m of the origin: no field is that large");
        g.trajectory.push_back(p);
      }
      break;
    }
    case GoldenType::kTable: {
      g.states = count("states");
      g.actions = count("actions");
      const std::uint64_t n = count("greedy");
      if (n > g.states) fail("greedy: more rows than states");
      for (std::uint64_t i = 0; i < n; ++i) {
        std::istringstream ls(row(i, n));
        std::string ss, as, extra;
        std::uint64_t s = 0;
        int a = 0;
        if (!(ls >> ss >> as) || (ls >> extra) || !parse_whole(ss, s) || !parse_whole(as, a))
          fail("expected `state action`");
        if (s >= g.states || a < 0 || static_cast<std::uint64_t>(a) >= g.actions)
          fail("state " + ss + " or action " + as + " out of range");
        if (!g.greedy_actions.empty() && s <= g.greedy_actions.back().first)
          fail("states must ascend");
        g.greedy_actions.emplace_back(s, a);
      }
      break;
    }
  }
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty()) fail("unexpected text after the golden's data");
  }
  return g;
}

bool same_golden_content(const Golden& a, const Golden& b) {
  // Compared as written: positions at the file's resolution.
  Golden x = a, y = b;
  x.pitch_version = y.pitch_version = "";
  x.source = y.source = "";
  return golden_text(x) == golden_text(y);
}

}  // namespace pitch::runs
