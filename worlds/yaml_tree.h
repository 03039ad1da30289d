// pitch::worlds YAML tree: a parsed document that remembers where every key and value came
// from (file, line, column), refuses duplicate keys, merges `extends` bases and `--set`
// overrides, and emits canonical YAML. Only worlds/ sees yaml-cpp.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "worlds/config_error.h"

namespace pitch::worlds {

// Limits on hostile input (docs/world_format.md, "Limits"); each is checked before the work or
// allocation it bounds, and refused with a ConfigError at the offending mark.
/// Bytes of one world, sweep or base file, and of one `--set` value (1 MiB; the shipped worlds
/// are about 1 KiB). yaml-cpp's scanner can hold some 250 bytes per input byte of nested flow
/// collections before the first event, so this bounds its memory too.
inline constexpr std::size_t kMaxFileBytes = std::size_t{1} << 20;
/// Nodes (scalars, lists, maps and map keys) of one document, counting every alias expansion.
inline constexpr std::size_t kMaxNodes = 100'000;
/// Bytes of scalar text of one document, counting every alias expansion (16 MiB).
inline constexpr std::size_t kMaxTextBytes = std::size_t{16} << 20;
/// Nesting of maps and lists (the root map is level 1), also for `--set` key paths. Flow
/// collections ([..], {..}) deeper than this are refused by a lexical pass before yaml-cpp.
inline constexpr int kMaxDepth = 64;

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

/// Parses YAML text holding one document; `file` names it in marks and errors, `path_prefix` is
/// the key path of its root (for errors such as duplicate keys in a `--set` value). Refuses a
/// second document, more than kMaxNodes nodes or kMaxTextBytes of text after alias expansion,
/// nesting deeper than kMaxDepth and text over kMaxFileBytes. Throws ConfigError.
Value parse_yaml(std::string_view text, const std::string& file, int line_offset = 0,
                 int column_offset = 0, const std::string& path_prefix = "");

/// Why `path` cannot be read as a world or sweep file, or "" when it can: it is missing or not a
/// regular file (a directory, FIFO, device, socket), or larger than kMaxFileBytes. Only stat()s
/// the path: never opens it.
std::string file_problem(const std::string& path);

/// Reads and parses a file: refuses (file_problem) a non-regular file before opening it and reads
/// at most kMaxFileBytes + 1 bytes. Throws ConfigError (with the path) when unreadable or
/// malformed.
Value load_yaml_file(const std::string& path);

/// What a tree holds, as the limits count it.
struct TreeSize {
  std::size_t nodes = 0;       ///< scalars, lists, maps and map keys
  std::size_t text_bytes = 0;  ///< scalar and key text
  int depth = 0;               ///< levels of maps and lists (a scalar alone: 0)
};
/// Counts `v` (a merged world can exceed what each of its files holds).
TreeSize measure(const Value& v);

/// Deep-merges `over` into `base`: maps merge key by key, anything else replaces.
void merge_into(Value& base, const Value& over);

/// Sets `value` at a dotted key path (`a.b.2.c`: sequence index 2), creating maps as needed.
/// Refuses an index past the end of its list (any number of digits) and paths deeper than
/// kMaxDepth. Throws ConfigError at `where`.
void set_path(Value& root, std::string_view path, Value value, const Mark& where);

/// Canonical block-style YAML for the tree (keys in file order).
std::string emit_yaml(const Value& root);

/// FNV-1a 64-bit hash of a byte string.
std::uint64_t fnv1a64(std::string_view bytes);

}  // namespace pitch::worlds
