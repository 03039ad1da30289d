// pitch::worlds typed, strict reading of one YAML map: numbers parsed fully and checked
// against ranges, types enforced, unknown keys refused with a suggestion for a misspelt one.
#pragma once

#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "learning/names.h"
#include "worlds/yaml_tree.h"

namespace pitch::worlds {

/// An allowed interval for a number; open or closed at each end.
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  /// True when `x` lies in the interval.
  bool contains(double x) const;
  /// "(0, 1]" style text.
  std::string describe() const;
};

/// (0, inf)
inline constexpr Range kPositive{0.0, std::numeric_limits<double>::infinity(), true, false};
/// [0, inf)
inline constexpr Range kNonNegative{0.0, std::numeric_limits<double>::infinity(), false, false};
/// [0, 1]
inline constexpr Range kUnit{0.0, 1.0, false, false};

/// Reads the keys of one map. Absent keys keep the caller's current value (the defaults).
class MapReader {
 public:
  /// A reader over `map` (may be nullptr: an absent section) at key path `path`.
  MapReader(const Value* map, std::string path, Mark where);
  /// The reader of the document root.
  explicit MapReader(const Value& root) : MapReader(&root, "", root.mark) {}

  /// True when the key is present (and marks it as known).
  bool has(std::string_view key);
  /// The raw value of a key (nullptr when absent); the key counts as known.
  const Value* raw(std::string_view key);
  /// A finite number within `range`.
  double number(std::string_view key, double current, Range range = {});
  /// An integer within [lo, hi].
  std::int64_t integer(std::string_view key, std::int64_t current, std::int64_t lo,
                       std::int64_t hi);
  /// true or false.
  bool boolean(std::string_view key, bool current);
  /// Any scalar as text.
  std::string text(std::string_view key, const std::string& current);
  /// One of `choices`.
  std::string choice(std::string_view key, const std::string& current,
                     const std::vector<std::string>& choices);
  /// One of the values of `names`, by its spelling there (the same errors as choice()).
  template <class E>
  E choice(std::string_view key, E current, std::span<const learning::Named<E>> names) {
    std::vector<std::string> choices;
    for (const auto& n : names) choices.emplace_back(n.name);
    const std::string name = choice(key, std::string(learning::name_in(names, current)), choices);
    return *learning::value_in(names, name);
  }
  /// A list of exactly `n` numbers (n = 0: any length).
  std::vector<double> numbers(std::string_view key, const std::vector<double>& current,
                              std::size_t n);
  /// The reader of a nested map (absent: an empty reader). Throws if the value is not a map.
  MapReader child(std::string_view key);
  /// Refuses a missing required key.
  void require(std::string_view key);
  /// Refuses every key that was never asked for, suggesting the closest known one.
  void finish() const;

  /// The full key path of `key` in this map.
  std::string path_of(std::string_view key) const;
  /// Where `key`'s value stands (the map itself when absent).
  Mark mark_of(std::string_view key) const;
  /// Where this map stands.
  const Mark& where() const { return where_; }
  const std::string& path() const { return path_; }

 private:
  void know(std::string_view key);

  const Value* map_;
  std::string path_;
  Mark where_;
  std::vector<std::string> known_;
};

/// Parses a whole scalar as a finite double; throws ConfigError at `v` for `path`.
double parse_number(const Value& v, const std::string& path);
/// Parses a whole scalar as an integer; throws ConfigError at `v` for `path`.
std::int64_t parse_integer(const Value& v, const std::string& path);
/// Parses a whole scalar as an integer in [lo, hi] (any number of digits: a value past the
/// 64-bit range is out of range too); throws ConfigError at `v` for `path`. Every integer key
/// is read through this.
std::int64_t parse_integer(const Value& v, const std::string& path, std::int64_t lo,
                           std::int64_t hi);
/// `text` for an error message: at most 60 characters (longer text is cut, with "...").
std::string excerpt(std::string_view text);
/// The closest of `candidates` to `word` if it is a plausible misspelling, else "".
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

}  // namespace pitch::worlds
