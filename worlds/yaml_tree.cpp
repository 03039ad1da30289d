#include "worlds/yaml_tree.h"

#include <yaml-cpp/anchor.h>
#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>
#include <yaml-cpp/yaml.h>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cstring>
#include <new>
#include <optional>
#include <sstream>
#include <unordered_map>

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

std::string join_path(const std::string& parent, const std::string& key) {
  return parent.empty() ? key : parent + "." + key;
}

/// Builds a Value tree from yaml-cpp's parser events (not YAML::Load: its nodes share aliases,
/// which a naive walk expands exponentially). Counts every node and scalar byte, aliases
/// included, and the nesting depth, and refuses past the limits as soon as they are crossed.
class TreeBuilder : public YAML::EventHandler {
 public:
  TreeBuilder(const std::string& file, int line_offset, int column_offset, std::string prefix)
      : file_(file),
        line_offset_(line_offset),
        column_offset_(column_offset),
        prefix_(std::move(prefix)) {}

  bool done() const { return done_; }
  Value take() { return std::move(root_); }

  void OnDocumentStart(const YAML::Mark&) override {}
  void OnDocumentEnd() override {}

  void OnNull(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    Value v;
    v.mark = at(mark);
    count(v.mark, 0);
    complete(std::move(v), anchor, 0);
  }

  void OnAlias(const YAML::Mark& mark, YAML::anchor_t anchor) override {
    const Mark where = at(mark);
    const auto it = anchors_.find(anchor);
    if (it == anchors_.end())
      throw ConfigError(where, current_path(), "an alias to a node that contains it (a cycle)");
    const Anchored& a = it->second;
    if (depth() + a.height > kMaxDepth)
      throw ConfigError(
          where, current_path(),
          "this alias nests maps and lists deeper than " + std::to_string(kMaxDepth) + " levels");
    if (nodes_ + a.nodes > kMaxNodes)
      throw ConfigError(where, current_path(),
                        "more than " + std::to_string(kMaxNodes) +
                            " nodes once aliases are expanded (an alias bomb?)");
    if (bytes_ + a.bytes > kMaxTextBytes)
      throw ConfigError(where, current_path(),
                        "more than " + std::to_string(kMaxTextBytes >> 20) +
                            " MiB of text once aliases are expanded (an alias bomb?)");
    nodes_ += a.nodes;
    bytes_ += a.bytes;
    // The copy carries the anchored node's marks, as yaml-cpp's shared node did.
    complete(Value(a.value), 0, a.height, a.nodes, a.bytes);
  }

  void OnScalar(const YAML::Mark& mark, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    Value v;
    v.mark = at(mark);
    count(v.mark, value.size());
    v.kind = Value::Kind::kScalar;
    v.scalar = value;
    v.quoted = tag == "!";
    complete(std::move(v), anchor, 0, 1, value.size());
  }

  void OnSequenceStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(mark, Value::Kind::kSeq, anchor);
  }
  void OnSequenceEnd() override { close(); }

  void OnMapStart(const YAML::Mark& mark, const std::string&, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(mark, Value::Kind::kMap, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  /// A map or list being filled.
  struct Frame {
    Value value;
    YAML::anchor_t anchor = 0;
    std::string path;       ///< its key path
    int height = 1;         ///< levels of maps and lists in it, itself included
    std::size_t nodes = 1;  ///< nodes in it, itself and its keys included
    std::size_t bytes = 0;  ///< scalar bytes in it, keys included
    bool have_key = false;  ///< a map's key has been read, its value is next
    std::string key;
    Mark key_mark;
    std::unordered_map<std::string, std::size_t> index;  ///< a map's keys -> entry
  };
  /// A finished anchored node, for its aliases.
  struct Anchored {
    Value value;
    int height = 0;
    std::size_t nodes = 0;
    std::size_t bytes = 0;
  };

  Mark at(const YAML::Mark& m) const { return mark_of(m, file_, line_offset_, column_offset_); }
  int depth() const { return static_cast<int>(stack_.size()); }

  std::string current_path() const {
    if (stack_.empty()) return prefix_;
    const Frame& f = stack_.back();
    if (f.value.is_seq()) return join_path(f.path, std::to_string(f.value.seq.size()));
    return f.have_key ? join_path(f.path, f.key) : f.path;
  }

  void count(const Mark& where, std::size_t text) {
    if (++nodes_ > kMaxNodes)
      throw ConfigError(where, current_path(),
                        "more than " + std::to_string(kMaxNodes) + " nodes in one document");
    bytes_ += text;
    if (bytes_ > kMaxTextBytes)
      throw ConfigError(
          where, current_path(),
          "more than " + std::to_string(kMaxTextBytes >> 20) + " MiB of text in one document");
  }

  void open(const YAML::Mark& mark, Value::Kind kind, YAML::anchor_t anchor) {
    Frame f;
    f.value.kind = kind;
    f.value.mark = at(mark);
    f.anchor = anchor;
    f.path = current_path();
    if (depth() + 1 > kMaxDepth)
      throw ConfigError(
          f.value.mark, f.path,
          "maps and lists nested deeper than " + std::to_string(kMaxDepth) + " levels");
    count(f.value.mark, 0);
    stack_.push_back(std::move(f));
  }

  void close() {
    Frame f = std::move(stack_.back());
    stack_.pop_back();
    if (f.value.is_map() && f.have_key)  // cannot happen with yaml-cpp; be safe
      throw ConfigError(f.key_mark, join_path(f.path, f.key), "a key without a value");
    complete(std::move(f.value), f.anchor, f.height, f.nodes, f.bytes);
  }

  /// A finished node: remember it for its aliases, then hand it to its parent.
  void complete(Value v, YAML::anchor_t anchor, int height, std::size_t nodes = 1,
                std::size_t bytes = 0) {
    if (anchor != 0) {
      // The anchor keeps its own copy for its aliases: it counts against the limits too.
      nodes_ += nodes;
      bytes_ += bytes;
      if (nodes_ > kMaxNodes || bytes_ > kMaxTextBytes)
        throw ConfigError(v.mark, current_path(),
                          "more than " + std::to_string(kMaxNodes) + " nodes or " +
                              std::to_string(kMaxTextBytes >> 20) +
                              " MiB of text in one document (an anchored node counts twice)");
      anchors_[anchor] = Anchored{v, height, nodes, bytes};
    }
    if (stack_.empty()) {
      root_ = std::move(v);
      done_ = true;
      return;
    }
    Frame& f = stack_.back();
    f.height = std::max(f.height, height + 1);
    f.nodes += nodes;
    f.bytes += bytes;
    if (f.value.is_seq()) {
      f.value.seq.push_back(std::move(v));
      return;
    }
    if (!f.have_key) {
      if (!v.is_scalar()) throw ConfigError(v.mark, f.path, "map keys must be plain names");
      if (const auto it = f.index.find(v.scalar); it != f.index.end()) {
        const Mark& first = f.value.key_marks[it->second];
        throw ConfigError(
            v.mark, join_path(f.path, v.scalar),
            "duplicate key (first defined at line " + std::to_string(first.line) + ")");
      }
      f.key = std::move(v.scalar);
      f.key_mark = v.mark;
      f.have_key = true;
      return;
    }
    f.index.emplace(f.key, f.value.map.size());
    f.value.map.emplace_back(std::move(f.key), std::move(v));
    f.value.key_marks.push_back(f.key_mark);
    f.key.clear();
    f.have_key = false;
  }

  const std::string& file_;
  int line_offset_;
  int column_offset_;
  std::string prefix_;
  std::vector<Frame> stack_;
  std::unordered_map<YAML::anchor_t, Anchored> anchors_;
  std::size_t nodes_ = 0;
  std::size_t bytes_ = 0;
  Value root_;
  bool done_ = false;
};

/// Stops at the start of a second document: a file holds one.
class SecondDocument : public YAML::EventHandler {
 public:
  SecondDocument(const std::string& file, int line_offset, int column_offset)
      : file_(file), line_offset_(line_offset), column_offset_(column_offset) {}
  void OnDocumentStart(const YAML::Mark& mark) override {
    throw ConfigError(mark_of(mark, file_, line_offset_, column_offset_), "",
                      "a second YAML document ('---'): a file holds one document");
  }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark&, YAML::anchor_t) override {}
  void OnAlias(const YAML::Mark&, YAML::anchor_t) override {}
  void OnScalar(const YAML::Mark&, const std::string&, YAML::anchor_t,
                const std::string&) override {}
  void OnSequenceStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {}
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark&, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {}
  void OnMapEnd() override {}

 private:
  const std::string& file_;
  int line_offset_;
  int column_offset_;
};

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

namespace {

/// Refuses flow collections ([..], {..}) nested deeper than kMaxDepth before yaml-cpp sees the
/// text: its scanner keeps every token of an unclosed nesting in memory (some 250 bytes per
/// '[') before it reports the first event, so a file of '[' would cost a gigabyte. A lexical
/// pass: quoted scalars, comments and block scalars are skipped, a '[' or '{' in block context
/// counts only where a node starts. Its only errors are in the safe direction (a bracket it
/// takes for text), so it never refuses what the tree conversion would accept.
void check_flow_depth(std::string_view text, const std::string& file, int line_offset,
                      int column_offset, const std::string& path_prefix) {
  int depth = 0;
  int line = 0;         // 0-based, as yaml-cpp's marks
  std::size_t bol = 0;  // where the current line begins
  bool node_start = true;
  const std::size_t n = text.size();
  const auto column = [&](std::size_t i) { return static_cast<int>(i - bol); };
  const auto space = [](char c) { return c == ' ' || c == '\t'; };
  const auto indentation = [&](std::size_t from) {
    std::size_t k = from;
    while (k < n && text[k] == ' ') ++k;
    return k - from;
  };
  std::size_t i = 0;
  while (i < n) {
    const char c = text[i];
    if (c == '\n') {
      ++line;
      bol = ++i;
      if (depth == 0) node_start = true;
      continue;
    }
    if (c == '#' && (i == bol || space(text[i - 1]))) {  // a comment
      while (i < n && text[i] != '\n') ++i;
      continue;
    }
    if ((c == '\'' || c == '"') && (node_start || (i > bol && space(text[i - 1])))) {
      // A quoted scalar (or, when the quote is text, a stretch skipped: the safe direction).
      ++i;
      while (i < n) {
        if (text[i] == '\n') {
          ++line;
          bol = i + 1;
        } else if (c == '"' && text[i] == '\\') {
          ++i;
          if (i < n && text[i] == '\n') {
            ++line;
            bol = i + 1;
          }
        } else if (text[i] == c) {
          if (c == '\'' && i + 1 < n && text[i + 1] == '\'') {
            ++i;  // '' is a quote inside a single-quoted scalar
          } else {
            break;
          }
        }
        ++i;
      }
      ++i;
      node_start = false;
      continue;
    }
    if (depth == 0 && node_start && (c == '|' || c == '>')) {
      // A block scalar: its lines are more indented than the line of its indicator.
      const std::size_t own = indentation(bol);
      while (i < n && text[i] != '\n') ++i;
      while (i < n) {
        const std::size_t next = i + 1;
        const std::size_t ind = indentation(next);
        const bool blank = next + ind >= n || text[next + ind] == '\n';
        if (!blank && ind <= own) break;
        ++line;
        bol = next;
        i = next;
        while (i < n && text[i] != '\n') ++i;
      }
      continue;
    }
    if ((c == '[' || c == '{') && (depth > 0 || node_start)) {
      if (++depth > kMaxDepth) {
        const Mark where{file, line + 1 + line_offset,
                         column(i) + 1 + (line == 0 ? column_offset : 0)};
        throw ConfigError(
            where, path_prefix,
            "maps and lists nested deeper than " + std::to_string(kMaxDepth) + " levels");
      }
      node_start = true;
      ++i;
      continue;
    }
    if (depth > 0) {
      if (c == ']' || c == '}') {
        --depth;
        node_start = false;
      } else if (c == ',' || c == ':' || c == '?') {
        node_start = true;
      } else if (!space(c)) {
        node_start = false;
      }
      ++i;
      continue;
    }
    // Block context: a node starts after "- ", "? ", ": " and at a line's first character.
    const bool indicator =
        i + 1 >= n || space(text[i + 1]) || text[i + 1] == '\n' || text[i + 1] == '\r';
    if ((c == '-' || c == '?') && indicator) {
      // "- " and "? " keep a node start (they are text inside a plain scalar, node_start false)
    } else if (c == ':' && indicator) {
      node_start = true;
    } else if (node_start && (c == '&' || c == '!')) {
      while (i < n && !space(text[i]) && text[i] != '\n') ++i;  // an anchor or a tag
      continue;
    } else if (!space(c) && c != '\r') {
      node_start = false;
    }
    ++i;
  }
}

}  // namespace

Value parse_yaml(std::string_view text, const std::string& file, int line_offset, int column_offset,
                 const std::string& path_prefix) {
  if (text.size() > kMaxFileBytes)
    throw ConfigError({file, 0, 0}, path_prefix,
                      "larger than the limit of " + std::to_string(kMaxFileBytes >> 20) + " MiB (" +
                          std::to_string(text.size()) + " bytes)");
  check_flow_depth(text, file, line_offset, column_offset, path_prefix);
  try {
    std::istringstream in{std::string(text)};
    YAML::Parser parser(in);
    TreeBuilder builder(file, line_offset, column_offset, path_prefix);
    if (!parser.HandleNextDocument(builder) || !builder.done()) {
      Value empty;  // no document: an empty file
      empty.mark = {file, 0, 0};
      return empty;
    }
    SecondDocument second(file, line_offset, column_offset);
    parser.HandleNextDocument(second);
    return builder.take();
  } catch (const YAML::Exception& e) {
    throw ConfigError(mark_of(e.mark, file, line_offset, column_offset), path_prefix,
                      "YAML syntax error: " + e.msg);
  } catch (const std::bad_alloc&) {
    throw ConfigError({file, 0, 0}, path_prefix,
                      "out of memory while parsing " + std::to_string(text.size()) + " bytes");
  }
}

std::string file_problem(const std::string& path) {
  if (path.empty()) return "cannot open file (an empty path)";
  if (path.find('\0') != std::string::npos) return "cannot open file (a NUL byte in the path)";
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) {
    std::string reason = std::strerror(errno);
    if (!reason.empty()) reason[0] = static_cast<char>(std::tolower(reason[0]));
    return "cannot open file (" + reason + ")";
  }
  if (S_ISDIR(st.st_mode)) return "not a regular file (a directory)";
  if (S_ISFIFO(st.st_mode)) return "not a regular file (a FIFO)";
  if (S_ISCHR(st.st_mode)) return "not a regular file (a character device)";
  if (S_ISBLK(st.st_mode)) return "not a regular file (a block device)";
  if (S_ISSOCK(st.st_mode)) return "not a regular file (a socket)";
  if (!S_ISREG(st.st_mode)) return "not a regular file";
  if (static_cast<std::uint64_t>(st.st_size) > kMaxFileBytes)
    return "larger than the limit of " + std::to_string(kMaxFileBytes >> 20) + " MiB (" +
           std::to_string(st.st_size) + " bytes)";
  return "";
}

Value load_yaml_file(const std::string& path) {
  const Mark whole{path, 0, 0};
  if (const std::string problem = file_problem(path); !problem.empty())
    throw ConfigError(whole, "", problem);
  // O_NONBLOCK: should the path have become a FIFO since the stat, open() must not wait for a
  // writer; fstat() then refuses it.
  const int fd = ::open(path.c_str(), O_RDONLY | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0)
    throw ConfigError(whole, "", "cannot open file (" + std::string(std::strerror(errno)) + ")");
  std::string content;
  std::string error;
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    error = "not a regular file";
  } else {
    // At most one byte over the limit: enough to tell that the file is too large.
    content.resize(kMaxFileBytes + 1);
    std::size_t got = 0;
    while (got < content.size()) {
      const ssize_t n = ::read(fd, content.data() + got, content.size() - got);
      if (n < 0 && errno == EINTR) continue;
      if (n < 0) {
        error = "cannot read file (" + std::string(std::strerror(errno)) + ")";
        break;
      }
      if (n == 0) break;
      got += static_cast<std::size_t>(n);
    }
    content.resize(got);
    if (error.empty() && got > kMaxFileBytes)
      error = "larger than the limit of " + std::to_string(kMaxFileBytes >> 20) + " MiB";
  }
  ::close(fd);
  if (!error.empty()) throw ConfigError(whole, "", error);
  if (content.find('\0') != std::string::npos)
    throw ConfigError(whole, "", "not a text file (contains NUL bytes)");
  return parse_yaml(content, path);
}

TreeSize measure(const Value& v) {
  TreeSize t;
  t.nodes = 1;
  t.text_bytes = v.scalar.size();
  const auto add = [&t](const TreeSize& child) {
    t.nodes += child.nodes;
    t.text_bytes += child.text_bytes;
    t.depth = std::max(t.depth, child.depth + 1);
  };
  if (v.is_map() || v.is_seq()) t.depth = 1;
  for (const auto& [key, item] : v.map) {
    ++t.nodes;
    t.text_bytes += key.size();
    add(measure(item));
  }
  for (const auto& item : v.seq) add(measure(item));
  return t;
}

void merge_into(Value& base, const Value& over) {
  if (base.is_map() && over.is_map()) {
    // A key index: merging two large maps must not cost |base| x |over| comparisons.
    std::unordered_map<std::string, std::size_t> index;
    index.reserve(base.map.size());
    for (std::size_t i = 0; i < base.map.size(); ++i) index.emplace(base.map[i].first, i);
    for (std::size_t i = 0; i < over.map.size(); ++i) {
      const auto& [key, item] = over.map[i];
      if (const auto it = index.find(key); it != index.end()) {
        merge_into(base.map[it->second].second, item);
        base.key_marks[it->second] = over.key_marks[i];
      } else {
        index.emplace(key, base.map.size());
        base.map.emplace_back(key, item);
        base.key_marks.push_back(over.key_marks[i]);
      }
    }
    return;
  }
  base = over;
}

namespace {

/// The list index a path part names, or nullopt when it has more digits than any list can
/// have entries (it is then past the end of every list).
std::optional<std::size_t> parse_index(std::string_view part) {
  std::size_t index = 0;
  const auto [ptr, ec] = std::from_chars(part.data(), part.data() + part.size(), index);
  if (ec != std::errc() || ptr != part.data() + part.size()) return std::nullopt;
  return index;
}

}  // namespace

void set_path(Value& root, std::string_view path, Value value, const Mark& where) {
  Value* node = &root;
  std::string walked;
  std::size_t start = 0;
  int depth = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    const std::string part(
        path.substr(start, dot == std::string_view::npos ? path.npos : dot - start));
    if (part.empty()) throw ConfigError(where, std::string(path), "empty key in path");
    if (++depth > kMaxDepth)
      throw ConfigError(where, walked,
                        "a key path deeper than " + std::to_string(kMaxDepth) + " levels");
    walked += (walked.empty() ? "" : ".") + part;
    const bool last = dot == std::string_view::npos;
    if (node->is_seq() && is_index(part)) {
      const std::optional<std::size_t> index = parse_index(part);
      if (!index || *index >= node->seq.size())
        throw ConfigError(
            where, walked,
            "index out of range (the list has " + std::to_string(node->seq.size()) + " entries)");
      node = &node->seq[*index];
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
  if (!out.good())
    throw ConfigError(root.mark, "", "cannot write the resolved YAML: " + out.GetLastError());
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
