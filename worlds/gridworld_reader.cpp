// Reads and checks `experiment` of kind gridworld (windy gridworld, cliff walking, any layout).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "worlds/section_readers.h"

namespace pitch::worlds {
namespace {

constexpr std::int64_t kMaxSide = 4096;

learning::Cell read_cell(const Value& v, const std::string& path,
                         const learning::GridworldSpec& s) {
  if (!v.is_seq() || v.seq.size() != 2)
    throw ConfigError(v.mark, path, "expected a cell [row, col]");
  const std::int64_t row = parse_integer(v.seq[0], path + ".0");
  const std::int64_t col = parse_integer(v.seq[1], path + ".1");
  if (row < 0 || row >= s.rows)
    throw ConfigError(
        v.seq[0].mark, path + ".0",
        "row " + std::to_string(row) + " outside the grid (0.." + std::to_string(s.rows - 1) + ")");
  if (col < 0 || col >= s.cols)
    throw ConfigError(v.seq[1].mark, path + ".1",
                      "column " + std::to_string(col) + " outside the grid (0.." +
                          std::to_string(s.cols - 1) + ")");
  return {static_cast<int>(row), static_cast<int>(col)};
}

/// `{row: r, cols: [a, b]}` or `{col: c, rows: [a, b]}`: a straight run of cells.
void read_cell_range(const Value& v, const std::string& path, learning::GridworldSpec& s) {
  MapReader r(&v, path, v.mark);
  const bool horizontal = r.has("row");
  const bool vertical = r.has("col");
  if (horizontal == vertical)
    throw ConfigError(v.mark, path, "a cliff range needs either row + cols or col + rows");
  const std::int64_t fixed =
      horizontal ? r.integer("row", 0, 0, s.rows - 1) : r.integer("col", 0, 0, s.cols - 1);
  const char* span_key = horizontal ? "cols" : "rows";
  r.require(span_key);
  const Value& span = *r.raw(span_key);
  const std::int64_t limit = horizontal ? s.cols - 1 : s.rows - 1;
  const std::string expected =
      "expected [first, last] with 0 <= first <= last <= " + std::to_string(limit);
  if (!span.is_seq() || span.seq.size() != 2)
    throw ConfigError(span.mark, r.path_of(span_key), expected);
  // Integers through the common helper (a fraction, or 1e300, is not a cell).
  const std::int64_t a = parse_integer(span.seq[0], r.path_of(span_key) + ".0", 0, limit);
  const std::int64_t b = parse_integer(span.seq[1], r.path_of(span_key) + ".1", 0, limit);
  if (a > b) throw ConfigError(span.mark, r.path_of(span_key), expected);
  r.finish();
  for (std::int64_t i = a; i <= b; ++i)
    s.cliff.push_back(horizontal ? learning::Cell{static_cast<int>(fixed), static_cast<int>(i)}
                                 : learning::Cell{static_cast<int>(i), static_cast<int>(fixed)});
}

}  // namespace

void read_gridworld(MapReader& e, learning::GridworldSpec& s) {
  e.require("rows");
  e.require("cols");
  s.rows = static_cast<int>(e.integer("rows", s.rows, 1, kMaxSide));
  s.cols = static_cast<int>(e.integer("cols", s.cols, 1, kMaxSide));
  e.require("start");
  e.require("goal");
  s.start = read_cell(*e.raw("start"), e.path_of("start"), s);
  s.goal = read_cell(*e.raw("goal"), e.path_of("goal"), s);
  if (s.start.row == s.goal.row && s.start.col == s.goal.col)
    throw ConfigError(e.mark_of("goal"), e.path_of("goal"), "goal equals the start cell");

  s.wind.clear();
  if (const Value* wind = e.raw("wind"); wind && !wind->is_null()) {
    if (!wind->is_seq())
      throw ConfigError(wind->mark, e.path_of("wind"),
                        "expected a list of integers, one per column");
    if (!wind->seq.empty() && static_cast<int>(wind->seq.size()) != s.cols)
      throw ConfigError(wind->mark, e.path_of("wind"),
                        "expected " + std::to_string(s.cols) + " entries (one per column), got " +
                            std::to_string(wind->seq.size()));
    for (std::size_t i = 0; i < wind->seq.size(); ++i) {
      const std::string path = e.path_of("wind") + "." + std::to_string(i);
      // The wind pushes toward row 0 (learning::validate refuses a negative one).
      s.wind.push_back(static_cast<int>(parse_integer(wind->seq[i], path, 0, s.rows)));
    }
  }

  s.cliff.clear();
  if (const Value* cliff = e.raw("cliff"); cliff && !cliff->is_null()) {
    if (!cliff->is_seq())
      throw ConfigError(cliff->mark, e.path_of("cliff"), "expected a list of cells or ranges");
    // A cell may be a cliff cell once: runs of up to 4096 cells could otherwise list the
    // 16.7M cells of the largest grid many times over.
    std::vector<bool> taken(static_cast<std::size_t>(s.rows) * static_cast<std::size_t>(s.cols));
    for (std::size_t i = 0; i < cliff->seq.size(); ++i) {
      const std::string path = e.path_of("cliff") + "." + std::to_string(i);
      const Value& item = cliff->seq[i];
      const std::size_t before = s.cliff.size();
      if (item.is_map())
        read_cell_range(item, path, s);
      else
        s.cliff.push_back(read_cell(item, path, s));
      for (std::size_t k = before; k < s.cliff.size(); ++k) {
        const learning::Cell& c = s.cliff[k];
        const std::size_t at = static_cast<std::size_t>(c.row) * s.cols + c.col;
        if (taken[at])
          throw ConfigError(item.mark, path,
                            "cell [" + std::to_string(c.row) + ", " + std::to_string(c.col) +
                                "] is already a cliff cell");
        taken[at] = true;
      }
    }
    for (const auto& c : s.cliff) {
      if (c.row == s.start.row && c.col == s.start.col)
        throw ConfigError(cliff->mark, e.path_of("cliff"), "the start cell is a cliff cell");
      if (c.row == s.goal.row && c.col == s.goal.col)
        throw ConfigError(cliff->mark, e.path_of("cliff"), "the goal cell is a cliff cell");
    }
  }

  MapReader rewards = e.child("rewards");
  s.step_reward = rewards.number("step", s.step_reward);
  s.cliff_reward = rewards.number("cliff", s.cliff_reward);
  rewards.finish();
  s.cliff_returns_to_start = e.boolean("cliff_returns_to_start", s.cliff_returns_to_start);
  s.max_steps = static_cast<int>(e.integer("max_steps", s.max_steps, 1, 100'000'000));
}

}  // namespace pitch::worlds
