// pitch::worlds YAML tree: a parsed document that remembers where every key and value came
// from (file, line, column), refuses duplicate keys, merges `extends` bases and `--set`
// overrides, and emits canonical YAML. Only worlds/ sees yaml-cpp.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "worlds/config_error.h"

namespace pitch::worlds {

/// One node of a YAML document with its source position.
struct Value {
  enum class Kind { kNull, kScalar, kMap, kSeq };

  Kind kind = Kind::kNull;
  std::string scalar;                              ///< the text of a scalar
  bool quoted = false;                             ///< a quoted scalar is always a string
  std::vector<std::pair<std::string, Value>> map;  ///< entries in file order
  std::vector<Mark> key_marks;                     ///< where each map key stands
  std::vector<Value> seq;
  Mark mark;  ///< where the value stands

  // Out of line (yaml_tree.cpp): clang + libstdc++ 12 cannot instantiate them in-class while
  // Value is incomplete (std::pair<std::string, Value> in `map`).
  Value();
  ~Value();
  Value(const Value&);
  Value(Value&&) noexcept;
  Value& operator=(const Value&);
  Value& operator=(Value&&) noexcept;

  /// The entry for `key` of a map, or nullptr.
  const Value* find(std::string_view key) const;
  /// Mutable lookup.
  Value* find(std::string_view key);
  /// The index of `key` in `map`, or -1.
  int index_of(std::string_view key) const;
  bool is_map() const { return kind == Kind::kMap; }
  bool is_seq() const { return kind == Kind::kSeq; }
  bool is_scalar() const { return kind == Kind::kScalar; }
  bool is_null() const { return kind == Kind::kNull; }
};

/// Parses YAML text; `file` names it in marks and errors. Throws ConfigError.
Value parse_yaml(std::string_view text, const std::string& file, int line_offset = 0,
                 int column_offset = 0);

/// Reads and parses a file. Throws ConfigError (with the path) when unreadable or malformed.
Value load_yaml_file(const std::string& path);

/// Deep-merges `over` into `base`: maps merge key by key, anything else replaces.
void merge_into(Value& base, const Value& over);

/// Sets `value` at a dotted key path (`a.b.2.c`: sequence index 2), creating maps as needed.
void set_path(Value& root, std::string_view path, Value value, const Mark& where);

/// Canonical block-style YAML for the tree (keys in file order).
std::string emit_yaml(const Value& root);

/// FNV-1a 64-bit hash of a byte string.
std::uint64_t fnv1a64(std::string_view bytes);

}  // namespace pitch::worlds
