#include "worlds/map_reader.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

namespace pitch::worlds {
namespace {

/// The innermost live KeyPathRecorder of this thread, or nullptr.
thread_local KeyPathRecorder* recorder = nullptr;

void record_once(std::vector<std::string>& list, std::string path) {
  if (std::find(list.begin(), list.end(), path) == list.end()) list.push_back(std::move(path));
}

std::string kind_name(const Value& v) {
  switch (v.kind) {
    case Value::Kind::kNull:
      return "nothing";
    case Value::Kind::kScalar:
      return v.quoted ? "a string" : "'" + excerpt(v.scalar) + "'";
    case Value::Kind::kMap:
      return "a map";
    case Value::Kind::kSeq:
      return "a list";
  }
  return "?";
}

std::string format_number(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0 : 1)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

bool Range::contains(double x) const {
  const bool above = lo_open ? x > lo : x >= lo;
  const bool below = hi_open ? x < hi : x <= hi;
  return above && below;
}

std::string Range::describe() const {
  auto end = [](double x) {
    return std::isinf(x) ? std::string(x < 0 ? "-inf" : "inf") : format_number(x);
  };
  return (lo_open ? "(" : "[") + end(lo) + ", " + end(hi) + (hi_open ? ")" : "]");
}

double parse_number(const Value& v, const std::string& path) {
  if (!v.is_scalar() || v.quoted)
    throw ConfigError(v.mark, path, "expected a number, got " + kind_name(v));
  const std::string& s = v.scalar;
  double x = 0.0;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, x);
  if (ec == std::errc::result_out_of_range && ptr == end)
    throw ConfigError(v.mark, path, "must be a finite number, got '" + excerpt(s) + "'");
  if (ec != std::errc() || ptr != end)
    throw ConfigError(v.mark, path, "expected a number, got '" + excerpt(s) + "'");
  if (!std::isfinite(x))
    throw ConfigError(v.mark, path, "must be a finite number, got '" + excerpt(s) + "'");
  return x;
}

namespace {

/// The integer of scalar `v` into `x`; false when it has more than 64 bits. Anything that is not
/// a whole number is a ConfigError.
bool read_int64(const Value& v, const std::string& path, std::int64_t& x) {
  if (!v.is_scalar() || v.quoted)
    throw ConfigError(v.mark, path, "expected an integer, got " + kind_name(v));
  const std::string& s = v.scalar;
  const char* begin = s.data();
  const char* end = s.data() + s.size();
  if (begin != end && *begin == '+') ++begin;
  const auto [ptr, ec] = std::from_chars(begin, end, x);
  if (ec == std::errc::result_out_of_range && ptr == end) return false;
  if (ec != std::errc() || ptr != end)
    throw ConfigError(v.mark, path, "expected an integer, got '" + excerpt(s) + "'");
  return true;
}

}  // namespace

std::int64_t parse_integer(const Value& v, const std::string& path) {
  std::int64_t x = 0;
  if (!read_int64(v, path, x))
    throw ConfigError(v.mark, path,
                      "integer out of range (beyond 64 bits): '" + excerpt(v.scalar) + "'");
  return x;
}

std::int64_t parse_integer(const Value& v, const std::string& path, std::int64_t lo,
                           std::int64_t hi) {
  std::int64_t x = 0;
  if (!read_int64(v, path, x) || x < lo || x > hi)
    throw ConfigError(v.mark, path,
                      "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                          excerpt(v.scalar));
  return x;
}

std::string excerpt(std::string_view text) {
  constexpr std::size_t kShown = 60;
  if (text.size() <= kShown) return std::string(text);
  return std::string(text.substr(0, kShown - 3)) + "...";
}

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  if (word.size() > 64) return best;  // no key is that long; and edit distance is quadratic
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = edit_distance(word, c);
    if (d < best_distance) {
      best_distance = d;
      best = c;
    }
  }
  return best;
}

MapReader::MapReader(const Value* map, std::string path, Mark where)
    : map_(map), path_(std::move(path)), where_(std::move(where)) {
  if (map_ && map_->is_null()) map_ = nullptr;  // `key:` with nothing is an empty section
  if (map_ && !map_->is_map())
    throw ConfigError(map_->mark, path_, "expected a map of keys, got " + kind_name(*map_));
}

KeyPathRecorder::KeyPathRecorder() : outer_(recorder) {
  recorder = this;
}

KeyPathRecorder::~KeyPathRecorder() {
  recorder = outer_;
}

void MapReader::know(std::string_view key, Use use) {
  if (std::find(known_.begin(), known_.end(), key) == known_.end()) known_.emplace_back(key);
  if (!recorder) return;
  record_once(use == Use::kValue   ? recorder->values
              : use == Use::kProbe ? recorder->probes
                                   : recorder->sections,
              path_of(key));
}

std::string MapReader::path_of(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

Mark MapReader::mark_of(std::string_view key) const {
  if (map_)
    if (const Value* v = map_->find(key)) return v->mark;
  return where_;
}

bool MapReader::has(std::string_view key) {
  know(key, Use::kProbe);
  return map_ && map_->find(key);
}

const Value* MapReader::raw(std::string_view key) {
  know(key);
  return map_ ? map_->find(key) : nullptr;
}

double MapReader::number(std::string_view key, double current, Range range) {
  const Value* v = raw(key);
  if (!v) return current;
  const double x = parse_number(*v, path_of(key));
  if (!range.contains(x))
    throw ConfigError(v->mark, path_of(key),
                      "must be in " + range.describe() + ", got " + excerpt(v->scalar));
  return x;
}

std::int64_t MapReader::integer(std::string_view key, std::int64_t current, std::int64_t lo,
                                std::int64_t hi) {
  const Value* v = raw(key);
  if (!v) return current;
  return parse_integer(*v, path_of(key), lo, hi);
}

bool MapReader::boolean(std::string_view key, bool current) {
  const Value* v = raw(key);
  if (!v) return current;
  if (v->is_scalar() && !v->quoted) {
    if (v->scalar == "true" || v->scalar == "True" || v->scalar == "TRUE") return true;
    if (v->scalar == "false" || v->scalar == "False" || v->scalar == "FALSE") return false;
  }
  throw ConfigError(v->mark, path_of(key), "expected true or false, got " + kind_name(*v));
}

std::string MapReader::text(std::string_view key, const std::string& current) {
  const Value* v = raw(key);
  if (!v) return current;
  if (!v->is_scalar())
    throw ConfigError(v->mark, path_of(key), "expected text, got " + kind_name(*v));
  return v->scalar;
}

std::string MapReader::choice(std::string_view key, const std::string& current,
                              const std::vector<std::string>& choices) {
  const Value* v = raw(key);
  if (!v) return current;
  std::string s = text(key, current);
  if (std::find(choices.begin(), choices.end(), s) != choices.end()) return s;
  std::string list;
  for (const auto& c : choices) list += (list.empty() ? "" : ", ") + c;
  std::string message = "must be one of " + list + ", got '" + excerpt(s) + "'";
  if (const std::string guess = closest_match(s, choices); !guess.empty())
    message += " (did you mean '" + guess + "'?)";
  throw ConfigError(v->mark, path_of(key), message);
}

std::vector<double> MapReader::numbers(std::string_view key, const std::vector<double>& current,
                                       std::size_t n) {
  const Value* v = raw(key);
  if (!v) return current;
  if (!v->is_seq())
    throw ConfigError(v->mark, path_of(key),
                      "expected a list of " + (n ? std::to_string(n) + " " : std::string()) +
                          "numbers, got " + kind_name(*v));
  if (n != 0 && v->seq.size() != n)
    throw ConfigError(v->mark, path_of(key),
                      "expected a list of " + std::to_string(n) + " numbers, got " +
                          std::to_string(v->seq.size()));
  std::vector<double> out;
  for (std::size_t i = 0; i < v->seq.size(); ++i)
    out.push_back(parse_number(v->seq[i], path_of(key) + "." + std::to_string(i)));
  return out;
}

MapReader MapReader::child(std::string_view key) {
  know(key, Use::kSection);
  const Value* v = map_ ? map_->find(key) : nullptr;
  return MapReader(v, path_of(key), v ? v->mark : where_);
}

void MapReader::require(std::string_view key) {
  if (!has(key)) throw ConfigError(where_, path_of(key), "required key is missing");
}

void MapReader::finish() const {
  if (!map_) return;
  for (std::size_t i = 0; i < map_->map.size(); ++i) {
    const std::string& key = map_->map[i].first;
    if (std::find(known_.begin(), known_.end(), key) != known_.end()) continue;
    std::string message = "unknown key";
    if (const std::string guess = closest_match(key, known_); !guess.empty())
      message += " (did you mean '" + guess + "'?)";
    else if (!known_.empty()) {
      std::string list;
      for (const auto& k : known_) list += (list.empty() ? "" : ", ") + k;
      message += " (known keys: " + list + ")";
    }
    throw ConfigError(map_->key_marks[i], path_of(key), message);
  }
}

}  // namespace pitch::worlds
