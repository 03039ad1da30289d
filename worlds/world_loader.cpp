#include "worlds/world_loader.h"

#include "worlds/key_use.h"

#include <filesystem>
#include <set>

#include "worlds/section_readers.h"

namespace pitch::worlds {
namespace {

constexpr int kMaxExtendsDepth = 8;

/// Loads `path` and, first, the chain of files it `extends`; the result is the merged tree.
Value load_with_bases(const std::filesystem::path& path, std::set<std::string>& seen, int depth) {
  std::error_code ec;
  const auto canonical = std::filesystem::weakly_canonical(path, ec);
  const std::string key = ec ? path.string() : canonical.string();
  if (!seen.insert(key).second)
    throw ConfigError({path.string(), 0, 0}, "extends", "circular extends chain");
  if (depth > kMaxExtendsDepth)
    throw ConfigError({path.string(), 0, 0}, "extends", "extends chain deeper than 8 files");

  Value doc = load_yaml_file(path.string());
  if (doc.is_null()) doc.kind = Value::Kind::kMap;  // an empty file is an empty world
  if (!doc.is_map()) throw ConfigError(doc.mark, "", "a world file must be a map of sections");
  const int at = doc.index_of("extends");
  if (at < 0) return doc;

  const Value& ref = doc.map[at].second;
  if (!ref.is_scalar())
    throw ConfigError(ref.mark, "extends", "expected the path of a base world file");
  std::filesystem::path base_path = ref.scalar;
  if (base_path.is_relative()) base_path = path.parent_path() / base_path;
  if (!std::filesystem::exists(base_path))
    throw ConfigError(ref.mark, "extends", "base world '" + base_path.string() + "' not found");
  Value merged = load_with_bases(base_path, seen, depth + 1);
  doc.map.erase(doc.map.begin() + at);
  doc.key_marks.erase(doc.key_marks.begin() + at);
  merge_into(merged, doc);
  return merged;
}

World read_world(Value tree, const std::string& path, const std::vector<std::string>& overrides) {
  for (std::size_t i = 0; i < overrides.size(); ++i)
    apply_override(tree, overrides[i], static_cast<int>(i + 1));

  World w;
  w.path = path;
  MapReader root(tree);
  const std::string stem = std::filesystem::path(path).stem().string();
  w.name = root.text("name", stem.empty() ? "world" : stem);
  w.seed = static_cast<std::uint64_t>(root.integer("seed", 1, 0, INT64_MAX));
  root.has("extends");  // resolved by load_with_bases; only reaches here in text worlds

  read_sim(root, w.sim);
  w.sim.name = w.name;
  w.sim.seed = w.seed;

  MapReader experiment = root.child("experiment");
  if (root.has("experiment")) {
    experiment.require("kind");
    const std::string kind =
        experiment.choice("kind", "", {"gridworld", "ball_finding", "shoot", "confrontation"});
    if (kind == "gridworld") {
      w.kind = ExperimentKind::kGridworld;
      read_gridworld(experiment, w.gridworld);
    } else if (kind == "ball_finding") {
      w.kind = ExperimentKind::kBallFinding;
      read_ball_finding(experiment, w.sim, w.ball_finding);
    } else if (kind == "shoot") {
      w.kind = ExperimentKind::kShoot;
      read_shoot(experiment, w.sim, w.shoot);
    } else if (kind == "confrontation") {
      w.kind = ExperimentKind::kConfrontation;
      read_confrontation(experiment, w.confrontation);
    }
    experiment.finish();
  }

  MapReader learning = root.child("learning");
  read_learning(learning, w.learning);
  learning.finish();
  MapReader training = root.child("training");
  read_training(training, w.training);
  training.finish();
  root.finish();
  refuse_unused_keys(tree, w);

  w.resolved_yaml = emit_yaml(tree);
  w.content_hash = fnv1a64(w.resolved_yaml);
  return w;
}

}  // namespace

const char* kind_name(ExperimentKind kind) {
  switch (kind) {
    case ExperimentKind::kNone:
      return "none";
    case ExperimentKind::kGridworld:
      return "gridworld";
    case ExperimentKind::kBallFinding:
      return "ball_finding";
    case ExperimentKind::kShoot:
      return "shoot";
    case ExperimentKind::kConfrontation:
      return "confrontation";
  }
  return "?";
}

void apply_override(Value& root, const std::string& assignment, int index) {
  const Mark at{"--set", index, 1};
  const std::size_t eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ConfigError(at, "", "expected key.path=value, got '" + assignment + "'");
  const std::string key = assignment.substr(0, eq);
  for (char c : key)
    if (c == ' ' || c == '\t')
      throw ConfigError(at, key, "a key path has no spaces (expected key.path=value)");
  if (key == "extends") throw ConfigError(at, key, "extends cannot be overridden");
  Value value = parse_yaml(assignment.substr(eq + 1), "--set", index - 1, static_cast<int>(eq) + 1);
  if (!root.is_map() && !root.is_null())
    throw ConfigError(at, key, "the world is not a map of sections");
  set_path(root, key, std::move(value), at);
}

World load_world(const std::string& path, const std::vector<std::string>& overrides) {
  std::set<std::string> seen;
  return read_world(load_with_bases(path, seen, 0), path, overrides);
}

World load_world_text(const std::string& text, const std::string& name,
                      const std::vector<std::string>& overrides) {
  Value tree = parse_yaml(text, name);
  if (tree.is_null()) tree.kind = Value::Kind::kMap;
  if (!tree.is_map()) throw ConfigError(tree.mark, "", "a world file must be a map of sections");
  return read_world(std::move(tree), name, overrides);
}

}  // namespace pitch::worlds
