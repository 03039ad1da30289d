#include "worlds/sweep_loader.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "worlds/map_reader.h"
#include "worlds/world_loader.h"

namespace pitch::worlds {
namespace {

namespace fs = std::filesystem;

std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

/// A label fit for a directory name: letters, digits, '.', '-' and '+'; others become '-'.
std::string check_label(const std::string& label, const Mark& mark, const std::string& path) {
  if (label.empty()) throw ConfigError(mark, path, "a value label cannot be empty");
  for (char c : label)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+'))
      throw ConfigError(
          mark, path,
          "label '" + label + "' names run directories: use letters, digits, '.', '-' or '+'");
  return label;
}

/// A map of key path -> value as overrides (`set:` and labelled factor values).
std::vector<SweepOverride> read_assignments(const Value& v, const std::string& path) {
  if (!v.is_map())
    throw ConfigError(v.mark, path,
                      "expected a map of key.path: value (e.g. {training.episodes: 50})");
  std::vector<SweepOverride> out;
  for (std::size_t i = 0; i < v.map.size(); ++i) {
    const auto& [key, value] = v.map[i];
    if (key == "extends" || key == "seed")
      throw ConfigError(
          v.key_marks[i], path + "." + key,
          key == "seed" ? "seeds come from the sweep's `seeds`" : "cannot be overridden");
    out.push_back({key + "=" + flow_yaml(value), value.mark});
  }
  return out;
}

std::vector<std::uint64_t> read_seeds(const Value& v, const std::string& path) {
  std::vector<std::uint64_t> seeds;
  if (v.is_seq()) {
    for (std::size_t i = 0; i < v.seq.size(); ++i) {
      const std::int64_t s = parse_integer(v.seq[i], path + "." + std::to_string(i));
      if (s < 0) throw ConfigError(v.seq[i].mark, path, "a seed is a non-negative integer");
      if (std::find(seeds.begin(), seeds.end(), std::uint64_t(s)) != seeds.end())
        throw ConfigError(v.seq[i].mark, path, "seed " + std::to_string(s) + " is listed twice");
      seeds.push_back(static_cast<std::uint64_t>(s));
    }
  } else if (v.is_map()) {
    MapReader r(&v, path, v.mark);
    r.require("count");
    const std::int64_t first = r.integer("first", 1, 0, INT64_MAX / 2);
    const std::int64_t count = r.integer("count", 1, 1, 100000);
    r.finish();
    for (std::int64_t i = 0; i < count; ++i) seeds.push_back(static_cast<std::uint64_t>(first + i));
  } else {
    throw ConfigError(v.mark, path, "expected a list of seeds or {first: F, count: N}");
  }
  if (seeds.empty()) throw ConfigError(v.mark, path, "at least one seed is needed");
  return seeds;
}

SweepFactor read_factor(const std::string& name, const Mark& name_mark, const Value& v,
                        const std::string& path) {
  if (!v.is_map())
    throw ConfigError(v.mark, path,
                      "expected {key: key.path, values: [...]} or {values: {label: {...}}}");
  SweepFactor f;
  f.name = check_label(name, name_mark, path);
  MapReader r(&v, path, v.mark);
  r.require("values");
  const std::string key = r.text("key", "");
  const Value* values = r.raw("values");
  r.finish();
  const std::string vpath = path + ".values";
  if (!key.empty()) {
    if (key == "seed" || key == "extends")
      throw ConfigError(r.mark_of("key"), path + ".key",
                        key == "seed" ? "seeds come from the sweep's `seeds`" : "cannot be varied");
    if (!values->is_seq())
      throw ConfigError(values->mark, vpath,
                        "with `key`, values is a list (e.g. [sarsa, q-learning])");
    for (const Value& value : values->seq) {
      const std::string label = value.is_scalar() ? value.scalar : flow_yaml(value);
      if (!value.is_scalar())
        throw ConfigError(
            value.mark, vpath,
            "a non-scalar value needs a label: use values: {label: {" + key + ": ...}}");
      f.values.push_back(
          {check_label(label, value.mark, vpath), {{key + "=" + flow_yaml(value), value.mark}}});
    }
  } else {
    if (!values->is_map())
      throw ConfigError(values->mark, vpath,
                        "without `key`, values is a map of label: {key.path: value, ...}");
    for (std::size_t i = 0; i < values->map.size(); ++i) {
      const auto& [label, sets] = values->map[i];
      f.values.push_back({check_label(label, values->key_marks[i], vpath),
                          read_assignments(sets, vpath + "." + label)});
    }
  }
  if (f.values.empty()) throw ConfigError(values->mark, vpath, "a factor needs at least one value");
  std::set<std::string> seen;
  for (const auto& value : f.values)
    if (!seen.insert(value.label).second)
      throw ConfigError(values->mark, vpath, "label '" + value.label + "' appears twice");
  return f;
}

/// Loads every configuration once so that a bad value fails now, at its line in the sweep file.
void validate(const Sweep& s, const std::vector<SweepOverride>& extra) {
  std::vector<std::size_t> index(s.factors.size(), 0);
  while (true) {
    std::vector<SweepOverride> all = s.set;
    all.insert(all.end(), extra.begin(), extra.end());
    for (std::size_t f = 0; f < s.factors.size(); ++f) {
      const auto& o = s.factors[f].values[index[f]].overrides;
      all.insert(all.end(), o.begin(), o.end());
    }
    std::vector<std::string> assignments;
    for (const auto& o : all) assignments.push_back(o.assignment);
    try {
      load_world(s.world, assignments);
    } catch (const ConfigError& e) {
      if (e.mark().file != "--set" || e.mark().line < 1 ||
          e.mark().line > static_cast<int>(all.size()))
        throw;
      throw ConfigError(all[static_cast<std::size_t>(e.mark().line - 1)].mark, e.path(),
                        e.message());
    }
    std::size_t f = 0;
    for (; f < index.size(); ++f) {
      if (++index[f] < s.factors[f].values.size()) break;
      index[f] = 0;
    }
    if (f == index.size()) break;
  }
}

Sweep read_sweep(const Value& root, const std::string& name, const std::string& base_dir) {
  if (!root.is_map())
    throw ConfigError(root.mark, "", "a sweep file is a map (name, world, vary, seeds)");
  Sweep s;
  s.path = name;
  MapReader r(root);
  r.require("world");
  r.require("seeds");
  const std::string stem = fs::path(name).stem().string();
  s.name = r.text("name", stem.empty() ? "sweep" : stem);
  if (s.name.empty() || s.name.find_first_of("/\\ ") != std::string::npos)
    throw ConfigError(r.mark_of("name"), "name", "a sweep name has no '/', '\\' or spaces");
  const std::string world = r.text("world", "");
  fs::path wp(world);
  if (wp.is_relative()) wp = fs::path(base_dir) / wp;
  s.world = wp.lexically_normal().string();
  if (!fs::is_regular_file(s.world))
    throw ConfigError(r.mark_of("world"), "world", "no such world file: " + s.world);
  if (const Value* set = r.raw("set")) s.set = read_assignments(*set, "set");
  if (const Value* vary = r.raw("vary")) {
    if (!vary->is_map()) throw ConfigError(vary->mark, "vary", "expected a map of factor: {...}");
    for (std::size_t i = 0; i < vary->map.size(); ++i)
      s.factors.push_back(read_factor(vary->map[i].first, vary->key_marks[i], vary->map[i].second,
                                      "vary." + vary->map[i].first));
  }
  s.seeds = read_seeds(*r.raw("seeds"), "seeds");
  if (const Value* quick = r.raw("quick")) {
    if (!quick->is_map())
      throw ConfigError(quick->mark, "quick", "expected {seeds: [...], set: {...}}");
    MapReader q(quick, "quick", quick->mark);
    s.quick.present = true;
    if (const Value* seeds = q.raw("seeds")) s.quick.seeds = read_seeds(*seeds, "quick.seeds");
    if (const Value* set = q.raw("set")) s.quick.set = read_assignments(*set, "quick.set");
    q.finish();
  }
  r.finish();
  validate(s, {});
  if (s.quick.present) validate(s, s.quick.set);
  return s;
}

}  // namespace

std::string flow_yaml(const Value& v) {
  switch (v.kind) {
    case Value::Kind::kNull:
      return "null";
    case Value::Kind::kScalar:
      return v.quoted ? quote(v.scalar) : v.scalar;
    case Value::Kind::kSeq: {
      std::string out = "[";
      for (std::size_t i = 0; i < v.seq.size(); ++i) out += (i ? ", " : "") + flow_yaml(v.seq[i]);
      return out + "]";
    }
    case Value::Kind::kMap: {
      std::string out = "{";
      for (std::size_t i = 0; i < v.map.size(); ++i)
        out += (i ? ", " : "") + v.map[i].first + ": " + flow_yaml(v.map[i].second);
      return out + "}";
    }
  }
  return "null";
}

Sweep load_sweep(const std::string& path) {
  const Value root = load_yaml_file(path);
  return read_sweep(root, path, fs::path(path).parent_path().string());
}

Sweep load_sweep_text(const std::string& text, const std::string& name,
                      const std::string& base_dir) {
  return read_sweep(parse_yaml(text, name), name, base_dir);
}

Sweep quick_variant(const Sweep& sweep) {
  Sweep q = sweep;
  if (!sweep.quick.present) return q;
  if (!sweep.quick.seeds.empty()) q.seeds = sweep.quick.seeds;
  q.set.insert(q.set.end(), sweep.quick.set.begin(), sweep.quick.set.end());
  return q;
}

}  // namespace pitch::worlds
