#include "tools/check/golden_file.h"

#include <charconv>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"

namespace pitch::check {

using runs::format_double;
using runs::hex64;
using runs::InputError;
using runs::parse_hex64;
using runs::parse_whole;
using runs::read_file;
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

namespace {

/// The lines of a golden file, numbered, every refusal "<file>:<line>: <why>".
class GoldenLines {
 public:
  GoldenLines(const std::filesystem::path& file, const std::string& text)
      : file_(file), in_(text) {}

  [[noreturn]] void fail(const std::string& why) const {
    throw InputError(file_.string() + ":" + std::to_string(number_) + ": " + why);
  }

  /// The value of the next header line "key: value" (comment lines skipped).
  std::string header(const std::string& key) {
    while (std::getline(in_, line_)) {
      ++number_;
      if (!line_.empty() && line_[0] == '#') continue;
      break;
    }
    if (!in_ && line_.empty()) fail("missing `" + key + ":` (the file ends early)");
    const std::string prefix = key + ":";
    if (line_.rfind(prefix, 0) != 0) fail("expected `" + key + ": ...`");
    std::string value = line_.substr(prefix.size());
    if (!value.empty() && value[0] == ' ') value.erase(0, 1);
    return value;
  }

  std::uint64_t count(const std::string& key) {
    std::uint64_t v = 0;
    if (!parse_whole(header(key), v)) fail(key + ": expected a whole number");
    return v;
  }

  std::uint64_t hash(const std::string& key) {
    const std::optional<std::uint64_t> h = parse_hex64(header(key));
    if (!h) fail(key + ": expected 16 hex digits");
    return h.value_or(0);
  }

  /// Data row i of n.
  std::string row(std::uint64_t i, std::uint64_t n) {
    if (!std::getline(in_, line_)) {
      number_ += 1;
      fail(std::to_string(i) + " of " + std::to_string(n) + " rows (the file ends early)");
    }
    ++number_;
    return line_;
  }

  /// The value of an optional "key: value" line next, or nullopt (nothing read).
  std::optional<std::string> optional_line(const std::string& key) {
    const std::streampos at = in_.tellg();
    const int at_number = number_;
    const std::string prefix = key + ":";
    if (std::getline(in_, line_) && line_.rfind(prefix, 0) == 0) {
      ++number_;
      std::string value = line_.substr(prefix.size());
      if (!value.empty() && value[0] == ' ') value.erase(0, 1);
      return value;
    }
    in_.clear();
    in_.seekg(at);
    number_ = at_number;
    return std::nullopt;
  }

  /// Refuses anything but empty lines after the data.
  void finish() {
    while (std::getline(in_, line_)) {
      ++number_;
      if (!line_.empty()) fail("unexpected text after the golden's data");
    }
  }

 private:
  const std::filesystem::path& file_;
  std::istringstream in_;
  std::string line_;
  int number_ = 0;
};

/// The header every golden has; returns its format.
std::string read_golden_header(GoldenLines& in, GoldenType type, Golden& g) {
  g.type = type;
  const std::string format = in.header("format");
  if (format != kFormat && format != kFormat1)
    in.fail("not a pitch golden file of this version (format: " + std::string(kFormat) + ")");
  const std::string t = in.header("type");
  if (t != golden_type_name(type))
    in.fail("holds a golden " + t + ", not a golden " + golden_type_name(type));
  g.pitch_version = in.header("pitch_version");
  g.world = in.header("world");
  g.world_hash = in.hash("world_hash");
  g.run_hash = in.hash("run_hash");
  g.seed = in.count("seed");
  g.source = in.header("source");
  return format;
}

/// A path: its grid (format 2), its areas, optionally its return (a gridworld's).
void read_golden_path(GoldenLines& in, const std::string& format, Golden& g) {
  if (format != kFormat1) {
    std::istringstream grid(in.header("grid"));
    std::string cols, rows, extra;
    if (!(grid >> cols >> rows) || (grid >> extra) || !parse_whole(cols, g.grid_cols) ||
        !parse_whole(rows, g.grid_rows) || g.grid_cols < 1 || g.grid_rows < 1 ||
        g.grid_cols > 100000 || g.grid_rows > 100000)
      in.fail("grid: expected `cols rows` (two whole numbers from 1 to 100000)");
  }
  std::istringstream areas(in.header("areas"));
  const std::int64_t cells = std::int64_t{g.grid_cols} * g.grid_rows;
  for (std::string word; areas >> word;) {
    std::int64_t a = 0;
    if (!parse_whole(word, a) || a < 0) in.fail("areas: '" + word + "' is not an area number");
    if (cells > 0 && a >= cells)
      in.fail("areas: area " + word + " is beyond the " + std::to_string(g.grid_cols) + " x " +
              std::to_string(g.grid_rows) + " grid (areas 0 to " + std::to_string(cells - 1) + ")");
    g.path.push_back(a);
  }
  if (g.path.empty()) in.fail("areas: empty");
  if (const std::optional<std::string> value = in.optional_line("return")) {
    double r = 0.0;
    if (!parse_whole(*value, r) || !std::isfinite(r)) in.fail("return: expected a number");
    g.greedy_return = r;
  }
}

/// A trajectory: its points (metres).
void read_golden_trajectory(GoldenLines& in, Golden& g) {
  const std::uint64_t n = in.count("points");
  if (n > kMaxGoldenBytes / 4) in.fail("points: too many");
  if (n == 0) in.fail("points: a trajectory of no points (nothing to compare with)");
  for (std::uint64_t i = 0; i < n; ++i) {
    std::istringstream ls(in.row(i, n));
    std::string xs, ys, extra;
    sim::Vec2 p;
    if (!(ls >> xs >> ys) || (ls >> extra) || !parse_whole(xs, p.x) || !parse_whole(ys, p.y) ||
        !std::isfinite(p.x) || !std::isfinite(p.y))
      in.fail("expected two numbers `x y` (metres)");
    if (std::abs(p.x) > kMaxGoldenCoordinate || std::abs(p.y) > kMaxGoldenCoordinate)
      in.fail("point " + xs + " " + ys + " lies beyond " + format_double(kMaxGoldenCoordinate) +
              " m of the origin: no field is that large");
    g.trajectory.push_back(p);
  }
}

/// A table policy: its shape and the greedy action of each state it learned about.
void read_golden_table(GoldenLines& in, Golden& g) {
  g.states = in.count("states");
  g.actions = in.count("actions");
  const std::uint64_t n = in.count("greedy");
  if (n > g.states) in.fail("greedy: more rows than states");
  for (std::uint64_t i = 0; i < n; ++i) {
    std::istringstream ls(in.row(i, n));
    std::string ss, as, extra;
    std::uint64_t s = 0;
    int a = 0;
    if (!(ls >> ss >> as) || (ls >> extra) || !parse_whole(ss, s) || !parse_whole(as, a))
      in.fail("expected `state action`");
    if (s >= g.states || a < 0 || static_cast<std::uint64_t>(a) >= g.actions)
      in.fail("state " + ss + " or action " + as + " out of range");
    if (!g.greedy_actions.empty() && s <= g.greedy_actions.back().first)
      in.fail("states must ascend");
    g.greedy_actions.emplace_back(s, a);
  }
}

}  // namespace

Golden read_golden(const std::filesystem::path& file, GoldenType type) {
  const std::string text = read_file(file, kMaxGoldenBytes);
  GoldenLines in(file, text);
  Golden g;
  const std::string format = read_golden_header(in, type, g);
  switch (type) {
    case GoldenType::kPath:
      read_golden_path(in, format, g);
      break;
    case GoldenType::kTrajectory:
      read_golden_trajectory(in, g);
      break;
    case GoldenType::kTable:
      read_golden_table(in, g);
      break;
  }
  in.finish();
  return g;
}

bool same_golden_content(const Golden& a, const Golden& b) {
  // Compared as written: positions at the file's resolution.
  Golden x = a, y = b;
  x.pitch_version = y.pitch_version = "";
  x.source = y.source = "";
  return golden_text(x) == golden_text(y);
}

}  // namespace pitch::check
