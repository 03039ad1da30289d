#include "worlds/world_loader.h"

#include <algorithm>
#include <filesystem>

#include "worlds/key_use.h"
#include "worlds/kind_table.h"
#include "worlds/name_rule.h"
#include "worlds/section_readers.h"

namespace pitch::worlds {
namespace {

namespace fs = std::filesystem;

/// A path as the chain shows it: canonical when it exists, else lexically normal.
std::string chain_key(const fs::path& path) {
  std::error_code ec;
  const fs::path canonical = fs::weakly_canonical(path, ec);
  return ec ? path.lexically_normal().string() : canonical.string();
}

std::string chain_text(const std::vector<std::string>& chain, const std::string& last) {
  std::string out;
  for (const auto& f : chain) out += fs::path(f).filename().string() + " -> ";
  return out + fs::path(last).filename().string();
}

/// Loads `path` and, first, the chain of files it `extends`; the result is the merged tree.
/// `chain` holds the files that extend this one (outermost first).
Value load_with_bases(const fs::path& path, std::vector<std::string>& chain) {
  Value doc = load_yaml_file(path.string());
  if (doc.is_null()) doc.kind = Value::Kind::kMap;  // an empty file is an empty world
  if (!doc.is_map()) throw ConfigError(doc.mark, "", "a world file must be a map of sections");
  const int at = doc.index_of("extends");
  if (at < 0) return doc;

  const Value& ref = doc.map[at].second;
  if (!ref.is_scalar() || ref.scalar.empty())
    throw ConfigError(ref.mark, "extends", "expected the path of a base world file");
  if (ref.scalar.find('\0') != std::string::npos)
    throw ConfigError(ref.mark, "extends", "a path has no NUL bytes");
  fs::path base_path = ref.scalar;
  if (base_path.is_relative()) base_path = path.parent_path() / base_path;
  base_path = base_path.lexically_normal();
  chain.push_back(chain_key(path));
  const std::string base_key = chain_key(base_path);
  if (std::find(chain.begin(), chain.end(), base_key) != chain.end())
    throw ConfigError(ref.mark, "extends",
                      "circular extends chain: " + chain_text(chain, base_key));
  if (static_cast<int>(chain.size()) >= kMaxExtendsFiles)
    throw ConfigError(ref.mark, "extends",
                      "an extends chain has at most " + std::to_string(kMaxExtendsFiles) +
                          " files: " + chain_text(chain, base_key));
  if (const std::string problem = file_problem(base_path.string()); !problem.empty()) {
    if (problem.rfind("cannot open", 0) == 0)
      throw ConfigError(ref.mark, "extends",
                        "base world '" + base_path.string() + "' not found (" + problem + ")");
    throw ConfigError(ref.mark, "extends", "base world '" + base_path.string() + "': " + problem);
  }
  Value merged = load_with_bases(base_path, chain);
  chain.pop_back();
  doc.map.erase(doc.map.begin() + at);
  doc.key_marks.erase(doc.key_marks.begin() + at);
  merge_into(merged, doc);
  return merged;
}

/// Gives every node of `v` (keys included) the mark `where`: the value of a flag's or a sweep
/// file's override stands at one place.
void restamp(Value& v, const Mark& where) {
  v.mark = where;
  for (auto& m : v.key_marks) m = where;
  for (auto& [key, item] : v.map) restamp(item, where);
  for (auto& item : v.seq) restamp(item, where);
}

/// The world's name becomes a directory name (runs/<name>-<algo>-<seed>), a JSON string and
/// page text: the one name rule (name_rule.h).
void check_name(const std::string& name, const Mark& mark) {
  if (const std::string why = name_problem(name); !why.empty())
    throw ConfigError(mark, "name", "'" + shown_name(name) + "' cannot name a world: " + why);
}

World read_world(Value tree, const std::string& path, const std::vector<Override>& overrides) {
  int set_index = 0;
  for (const Override& o : overrides)
    apply_override(tree, o, o.origin.file.empty() ? ++set_index : 0);

  World w;
  w.path = path;
  MapReader root(tree);
  const std::string stem = std::filesystem::path(path).stem().string();
  w.name = root.text("name", stem.empty() ? "world" : stem);
  check_name(w.name, root.has("name") ? root.mark_of("name") : Mark{path, 0, 0});
  w.seed = static_cast<std::uint64_t>(
      root.integer("seed", static_cast<std::int64_t>(sim::kDefaultSeed), 0, kMaxSeed));
  root.has("extends");  // resolved by load_with_bases; only reaches here in text worlds

  read_sim(root, w.sim);
  w.sim.name = w.name;
  w.sim.seed = w.seed;

  MapReader experiment = root.child("experiment");
  if (root.has("experiment")) {
    read_experiment(experiment, w);
    experiment.finish();
  }

  MapReader learning = root.child("learning");
  read_learning(learning, w.learning);
  learning.finish();
  // The shaping term's discount is the learner's (F = gamma Phi(s') - Phi(s)).
  w.ball_finding.shaping_gamma = w.learning.gamma;
  MapReader training = root.child("training");
  read_training(training, w.training);
  training.finish();
  MapReader evaluation = root.child("evaluation");
  w.evaluation.placements =
      evaluation.integer("placements", w.evaluation.placements, 0, kMaxPlacements);
  evaluation.finish();
  root.finish();
  check_experiment(w, tree);
  refuse_unused_keys(tree, w);

  // The merged world (bases and overrides) is written as config.yaml and read again by
  // `train --resume`: it must obey the limits of a file too.
  const TreeSize size = measure(tree);
  if (size.nodes > kMaxNodes || size.text_bytes > kMaxTextBytes || size.depth > kMaxDepth)
    throw ConfigError({path, 0, 0}, "",
                      "the merged world (extends and overrides) has " + std::to_string(size.nodes) +
                          " nodes, " + std::to_string(size.text_bytes) + " bytes of text and " +
                          std::to_string(size.depth) + " levels; the limits are " +
                          std::to_string(kMaxNodes) + ", " + std::to_string(kMaxTextBytes) +
                          " and " + std::to_string(kMaxDepth));
  w.resolved_yaml = emit_yaml(tree);
  if (w.resolved_yaml.size() > kMaxFileBytes)
    throw ConfigError({path, 0, 0}, "",
                      "the merged world (extends and overrides) is " +
                          std::to_string(w.resolved_yaml.size()) + " bytes as YAML, over the " +
                          std::to_string(kMaxFileBytes >> 20) + " MiB of a world file");
  w.content_hash = fnv1a64(w.resolved_yaml);
  return w;
}

}  // namespace

void apply_override(Value& root, const std::string& assignment, int index) {
  apply_override(root, Override::set(assignment), index);
}

void apply_override(Value& root, const Override& o, int index) {
  const bool numbered = o.origin.file.empty();
  const Mark at = numbered ? Mark{"--set", index, 1} : o.origin;
  const std::string& assignment = o.assignment;
  if (assignment.size() > kMaxFileBytes)
    throw ConfigError(at, "",
                      "an override longer than " + std::to_string(kMaxFileBytes >> 20) + " MiB");
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(at, "", "expected key.path=value, got '" + excerpt(assignment) + "'");
  const std::string key = assignment.substr(0, eq);
  for (char c : key)
    if (c == ' ' || c == '\t' || c == '\n' || c == '\r')
      throw ConfigError(at, excerpt(key), "a key path has no spaces (expected key.path=value)");
  if (key == "extends") throw ConfigError(at, key, "extends cannot be overridden");
  const std::string text = assignment.substr(eq + 1);
  Value value;
  if (numbered) {
    value = parse_yaml(text, "--set", index - 1, static_cast<int>(eq) + 1, key);
    // An empty value (`key=`) is null and has no position of its own: it stands after the '='.
    if (value.mark.line == 0) value.mark = {"--set", index, static_cast<int>(eq) + 2};
  } else {
    try {
      value = parse_yaml(text, at.file, 0, 0, key);
    } catch (const ConfigError& e) {
      throw ConfigError(at, e.path(), e.message());
    }
    restamp(value, at);
  }
  if (!root.is_map() && !root.is_null())
    throw ConfigError(at, key, "the world is not a map of sections");
  set_path(root, key, std::move(value), at);
}

namespace {

std::vector<Override> as_set_overrides(const std::vector<std::string>& overrides) {
  std::vector<Override> out;
  out.reserve(overrides.size());
  for (const auto& o : overrides) out.push_back(Override::set(o));
  return out;
}

}  // namespace

World load_world(const std::string& path, const std::vector<std::string>& overrides) {
  return load_world_labelled(path, as_set_overrides(overrides));
}

World load_world_labelled(const std::string& path, const std::vector<Override>& overrides) {
  return read_world(load_world_tree(path), path, overrides);
}

Value load_world_tree(const std::string& path) {
  std::vector<std::string> chain;
  return load_with_bases(path, chain);
}

World read_world_tree(Value tree, const std::string& path, const std::vector<Override>& overrides) {
  return read_world(std::move(tree), path, overrides);
}

World load_world_text(const std::string& text, const std::string& name,
                      const std::vector<std::string>& overrides) {
  Value tree = parse_yaml(text, name);
  if (tree.is_null()) tree.kind = Value::Kind::kMap;
  if (!tree.is_map()) throw ConfigError(tree.mark, "", "a world file must be a map of sections");
  return read_world(std::move(tree), name, as_set_overrides(overrides));
}

}  // namespace pitch::worlds
