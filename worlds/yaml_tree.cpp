#include "worlds/yaml_tree.h"

#include <yaml-cpp/yaml.h>

#include <charconv>
#include <fstream>
#include <sstream>

namespace pitch::worlds {

Value::Value() = default;
Value::~Value() = default;
Value::Value(const Value&) = default;
Value::Value(Value&&) noexcept = default;
Value& Value::operator=(const Value&) = default;
Value& Value::operator=(Value&&) noexcept = default;
namespace {

Mark mark_of(const YAML::Mark& m, const std::string& file, int line_offset, int column_offset) {
  // yaml-cpp marks are 0-based; ours are 1-based. Overrides sit on one line at an offset.
  if (m.line < 0) return {file, 0, 0};
  return {file, m.line + 1 + line_offset, m.column + 1 + (m.line == 0 ? column_offset : 0)};
}

Value convert(const YAML::Node& node, const std::string& file, int line_offset, int column_offset) {
  Value v;
  v.mark = mark_of(node.Mark(), file, line_offset, column_offset);
  switch (node.Type()) {
    case YAML::NodeType::Undefined:
    case YAML::NodeType::Null:
      v.kind = Value::Kind::kNull;
      break;
    case YAML::NodeType::Scalar:
      v.kind = Value::Kind::kScalar;
      v.scalar = node.Scalar();
      v.quoted = node.Tag() == "!";
      break;
    case YAML::NodeType::Sequence:
      v.kind = Value::Kind::kSeq;
      for (const auto& item : node)
        v.seq.push_back(convert(item, file, line_offset, column_offset));
      break;
    case YAML::NodeType::Map:
      v.kind = Value::Kind::kMap;
      for (const auto& kv : node) {
        const Mark key_mark = mark_of(kv.first.Mark(), file, line_offset, column_offset);
        if (!kv.first.IsScalar()) throw ConfigError(key_mark, "", "map keys must be plain names");
        const std::string key = kv.first.Scalar();
        if (int previous = v.index_of(key); previous >= 0) {
          const Mark& first = v.key_marks[previous];
          throw ConfigError(
              key_mark, key,
              "duplicate key (first defined at line " + std::to_string(first.line) + ")");
        }
        v.map.emplace_back(key, convert(kv.second, file, line_offset, column_offset));
        v.key_marks.push_back(key_mark);
      }
      break;
  }
  return v;
}

bool is_index(std::string_view part) {
  if (part.empty()) return false;
  for (char c : part)
    if (c < '0' || c > '9') return false;
  return true;
}

void emit(YAML::Emitter& out, const Value& v) {
  switch (v.kind) {
    case Value::Kind::kNull:
      out << YAML::Null;
      break;
    case Value::Kind::kScalar:
      if (v.quoted)
        out << YAML::DoubleQuoted << v.scalar;
      else
        out << v.scalar;
      break;
    case Value::Kind::kSeq: {
      bool flat = true;
      for (const auto& item : v.seq) flat = flat && (item.is_scalar() || item.is_null());
      if (flat) out << YAML::Flow;
      out << YAML::BeginSeq;
      for (const auto& item : v.seq) emit(out, item);
      out << YAML::EndSeq;
      break;
    }
    case Value::Kind::kMap:
      out << YAML::BeginMap;
      for (const auto& [key, item] : v.map) {
        out << YAML::Key << key << YAML::Value;
        emit(out, item);
      }
      out << YAML::EndMap;
      break;
  }
}

}  // namespace

int Value::index_of(std::string_view key) const {
  for (std::size_t i = 0; i < map.size(); ++i)
    if (map[i].first == key) return static_cast<int>(i);
  return -1;
}

const Value* Value::find(std::string_view key) const {
  const int i = index_of(key);
  return i < 0 ? nullptr : &map[i].second;
}

Value* Value::find(std::string_view key) {
  const int i = index_of(key);
  return i < 0 ? nullptr : &map[i].second;
}

Value parse_yaml(std::string_view text, const std::string& file, int line_offset,
                 int column_offset) {
  try {
    const YAML::Node node = YAML::Load(std::string(text));
    return convert(node, file, line_offset, column_offset);
  } catch (const YAML::Exception& e) {
    throw ConfigError(mark_of(e.mark, file, line_offset, column_offset), "",
                      "YAML syntax error: " + e.msg);
  }
}

Value load_yaml_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError({path, 0, 0}, "", "cannot open file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError({path, 0, 0}, "", "cannot read file");
  const std::string content = text.str();
  if (content.find('\0') != std::string::npos)
    throw ConfigError({path, 0, 0}, "", "not a text file (contains NUL bytes)");
  return parse_yaml(content, path);
}

void merge_into(Value& base, const Value& over) {
  if (base.is_map() && over.is_map()) {
    for (std::size_t i = 0; i < over.map.size(); ++i) {
      const auto& [key, item] = over.map[i];
      if (Value* existing = base.find(key)) {
        merge_into(*existing, item);
        base.key_marks[base.index_of(key)] = over.key_marks[i];
      } else {
        base.map.emplace_back(key, item);
        base.key_marks.push_back(over.key_marks[i]);
      }
    }
    return;
  }
  base = over;
}

void set_path(Value& root, std::string_view path, Value value, const Mark& where) {
  Value* node = &root;
  std::string walked;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string part(
        path.substr(start, dot == std::string_view::npos ? path.npos : dot - start));
    if (part.empty()) throw ConfigError(where, std::string(path), "empty key in path");
    walked += (walked.empty() ? "" : ".") + part;
    const bool last = dot == std::string_view::npos;
    if (node->is_seq() && is_index(part)) {
      std::size_t index = 0;
      std::from_chars(part.data(), part.data() + part.size(), index);
      if (index >= node->seq.size())
        throw ConfigError(
            where, walked,
            "index out of range (the list has " + std::to_string(node->seq.size()) + " entries)");
      node = &node->seq[index];
    } else {
      if (node->is_null()) {
        node->kind = Value::Kind::kMap;
        node->mark = where;
      }
      if (!node->is_map())
        throw ConfigError(where, walked, "cannot set a key inside a value that is not a map");
      Value* child = node->find(part);
      if (!child) {
        Value fresh;
        fresh.mark = where;
        node->map.emplace_back(part, std::move(fresh));
        node->key_marks.push_back(where);
        child = &node->map.back().second;
      } else {
        node->key_marks[node->index_of(part)] = where;
      }
      node = child;
    }
    if (last) break;
    start = dot + 1;
  }
  *node = std::move(value);
}

std::string emit_yaml(const Value& root) {
  YAML::Emitter out;
  out.SetIndent(2);
  emit(out, root);
  return std::string(out.c_str()) + "\n";
}

std::uint64_t fnv1a64(std::string_view bytes) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return h;
}

}  // namespace pitch::worlds
