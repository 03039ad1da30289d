#include "worlds/sweep_loader.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "worlds/map_reader.h"
#include "worlds/name_rule.h"
#include "worlds/section_readers.h"
#include "worlds/world_loader.h"

namespace pitch::worlds {
namespace {

namespace fs = std::filesystem;

/// A YAML double-quoted scalar that reads back as exactly `s` (control bytes escaped: a raw
/// line break inside quotes would be folded into a space).
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (c == '\n') {
      out += "\\n";
    } else if (c == '\t') {
      out += "\\t";
    } else if (c == '\r') {
      out += "\\r";
    } else if (u < 0x20 || u == 0x7f) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[u >> 4];
      out += hex[u & 15];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

/// True when a plain scalar reads back as the same plain scalar in flow context (inside
/// [..] or {..}): names, numbers, paths. Anything else is written quoted; it cannot be a number
/// or a boolean, so quoting does not change what the loader makes of it.
bool plain_is_safe(const std::string& s) {
  if (s.empty()) return false;
  for (char c : s) {
    const bool ok = std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' ||
                    c == '-' || c == '+' || c == '/';
    if (!ok) return false;
  }
  // A leading '-' is a list entry unless a number or word follows it at once.
  return !(s[0] == '-' && s.size() == 1);
}

/// A label fit for a directory name: letters, digits, '.', '-' and '+'; others become '-'.
std::string check_label(const std::string& label, const Mark& mark, const std::string& path) {
  if (label.empty()) throw ConfigError(mark, path, "a value label cannot be empty");
  for (char c : label)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '+'))
      throw ConfigError(mark, path,
                        "label '" + excerpt(label) +
                            "' names run directories: use letters, digits, '.', '-' or '+'");
  if (label.size() > 100)
    throw ConfigError(mark, path, "label '" + excerpt(label) + "' is longer than 100 characters");
  return label;
}

}  // namespace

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
    if (v.seq.size() > kMaxSweepJobs)
      throw ConfigError(v.mark, path,
                        std::to_string(v.seq.size()) + " seeds, over the limit of " +
                            std::to_string(kMaxSweepJobs) + " jobs");
    std::set<std::int64_t> seen;
    for (std::size_t i = 0; i < v.seq.size(); ++i) {
      const std::int64_t s = parse_integer(v.seq[i], path + "." + std::to_string(i), 0, kMaxSeed);
      if (!seen.insert(s).second)
        throw ConfigError(v.seq[i].mark, path, "seed " + std::to_string(s) + " is listed twice");
      seeds.push_back(static_cast<std::uint64_t>(s));
    }
  } else if (v.is_map()) {
    MapReader r(&v, path, v.mark);
    r.require("count");
    const std::int64_t first = r.integer("first", 1, 0, kMaxSeed / 2);
    const std::int64_t count = r.integer("count", 1, 1, static_cast<std::int64_t>(kMaxSweepJobs));
    r.finish();
    for (std::int64_t i = 0; i < count; ++i) seeds.push_back(static_cast<std::uint64_t>(first + i));
  } else {
    throw ConfigError(v.mark, path, "expected a list of seeds or {first: F, count: N}");
  }
  if (seeds.empty()) throw ConfigError(v.mark, path, "at least one seed is needed");
  return seeds;
}

namespace {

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

/// The index of the factor named `name`, or -1.
int factor_index(const Sweep& s, const std::string& name) {
  for (std::size_t i = 0; i < s.factors.size(); ++i)
    if (s.factors[i].name == name) return static_cast<int>(i);
  return -1;
}

/// The labels of a factor, for messages: "sarsa, optimized-sarsa".
std::string labels_of(const SweepFactor& f) {
  std::string t;
  for (const auto& v : f.values) t += (t.empty() ? "" : ", ") + v.label;
  return t;
}

/// The factors a question may name: those with two levels or more.
std::string varied_factors(const Sweep& s) {
  std::string t;
  for (const auto& f : s.factors)
    if (f.values.size() > 1) t += (t.empty() ? "" : ", ") + f.name;
  return t.empty() ? "none: this sweep varies nothing" : t;
}

bool has_label(const SweepFactor& f, const std::string& label) {
  return std::any_of(f.values.begin(), f.values.end(),
                     [&](const SweepValue& v) { return v.label == label; });
}

/// Reads one entry of `questions:` against the sweep's factors (already read).
SweepQuestion read_question(const Value& v, const std::string& path, const Sweep& s) {
  if (!v.is_map())
    throw ConfigError(v.mark, path,
                      "a question is a map {figure: F, factor: X, axis: per-episode | "
                      "per-environment-step, direction: lower | higher}");
  SweepQuestion q;
  q.path = path;
  q.mark = v.mark;
  MapReader r(&v, path, v.mark);
  r.require("figure");
  r.require("factor");
  r.require("axis");
  q.figure = r.text("figure", "");
  q.figure_mark = r.mark_of("figure");
  if (q.figure.empty()) throw ConfigError(q.figure_mark, path + ".figure", "expected a figure");
  q.factor = r.text("factor", "");
  const int fi = factor_index(s, q.factor);
  if (fi < 0 || s.factors[static_cast<std::size_t>(fi)].values.size() < 2)
    throw ConfigError(r.mark_of("factor"), path + ".factor",
                      "'" + excerpt(q.factor) + "' is not a factor this sweep varies (varied: " +
                          varied_factors(s) + ")");
  const SweepFactor& factor = s.factors[static_cast<std::size_t>(fi)];
  const std::string axis = r.choice("axis", "", {"per-episode", "per-environment-step"});
  q.axis = axis == "per-episode" ? QuestionAxis::kPerEpisode : QuestionAxis::kPerEnvironmentStep;
  q.axis_mark = r.mark_of("axis");
  if (r.has("direction")) {
    q.lower_is_better = r.choice("direction", "", {"lower", "higher"}) == "lower";
    q.direction_mark = r.mark_of("direction");
  }
  q.against = r.text("against", "");
  if (r.has("against") && !has_label(factor, q.against))
    throw ConfigError(r.mark_of("against"), path + ".against",
                      "'" + excerpt(q.against) + "' is not a level of " + factor.name + " (" +
                          labels_of(factor) + ")");
  if (const Value* at = r.raw("at")) {
    if (!at->is_map()) throw ConfigError(at->mark, path + ".at", "expected a map of factor: level");
    for (std::size_t i = 0; i < at->map.size(); ++i) {
      const auto& [name, level] = at->map[i];
      const std::string apath = path + ".at." + name;
      const int ai = factor_index(s, name);
      if (ai < 0)
        throw ConfigError(at->key_marks[i], apath,
                          "'" + excerpt(name) + "' is not a factor of this sweep");
      if (ai == fi)
        throw ConfigError(at->key_marks[i], apath,
                          "the question compares the levels of " + name + ": it cannot hold it");
      const SweepFactor& held = s.factors[static_cast<std::size_t>(ai)];
      if (!level.is_scalar() || !has_label(held, level.scalar))
        throw ConfigError(level.mark, apath,
                          "expected a level of " + name + " (" + labels_of(held) + ")");
      q.at.emplace_back(name, level.scalar);
    }
  }
  q.goal = r.text("goal", "");
  r.finish();
  return q;
}

/// a x b, or UINT64_MAX when it overflows.
std::uint64_t times(std::uint64_t a, std::uint64_t b) {
  std::uint64_t out = 0;
  return __builtin_mul_overflow(a, b, &out) ? UINT64_MAX : out;
}

/// Refuses a sweep of more than kMaxSweepJobs jobs, before anything is enumerated.
void check_job_count(const Sweep& s, const std::vector<std::uint64_t>& seeds, const Mark& where,
                     const std::string& path) {
  std::uint64_t configurations = 1;
  std::string product;
  for (const auto& f : s.factors) {
    configurations = times(configurations, f.values.size());
    product += std::to_string(f.values.size()) + " x ";
  }
  const std::uint64_t jobs = times(configurations, seeds.size());
  if (jobs <= kMaxSweepJobs) return;
  const std::string total = jobs == UINT64_MAX ? "more than 2^64 - 2" : std::to_string(jobs);
  throw ConfigError(where, path,
                    product + std::to_string(seeds.size()) + " seeds = " + total +
                        " jobs, over the limit of " + std::to_string(kMaxSweepJobs) + " jobs");
}

}  // namespace

void validate_sweep(const Sweep& s, const std::vector<SweepOverride>& extra) {
  // The world file (and its extends chain) is read once; each configuration copies its tree.
  const Value tree = load_world_tree(s.world);
  std::vector<std::size_t> index(s.factors.size(), 0);
  while (true) {
    std::vector<SweepOverride> all = s.set;
    all.insert(all.end(), extra.begin(), extra.end());
    for (std::size_t f = 0; f < s.factors.size(); ++f) {
      const auto& o = s.factors[f].values[index[f]].overrides;
      all.insert(all.end(), o.begin(), o.end());
    }
    // Each override is blamed on its value's place in the sweep file.
    std::vector<Override> overrides;
    overrides.reserve(all.size());
    for (const auto& o : all) overrides.push_back(Override::at(o.mark, o.assignment));
    read_world_tree(tree, s.world, overrides);
    std::size_t f = 0;
    for (; f < index.size(); ++f) {
      if (++index[f] < s.factors[f].values.size()) break;
      index[f] = 0;
    }
    if (f == index.size()) break;
  }
}

namespace {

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
  if (const std::string why = name_problem(s.name); !why.empty())
    throw ConfigError(r.has("name") ? r.mark_of("name") : Mark{name, 0, 0}, "name",
                      "'" + shown_name(s.name) + "' cannot name a sweep: " + why);
  const std::string world = r.text("world", "");
  if (world.empty() || world.find('\0') != std::string::npos)
    throw ConfigError(r.mark_of("world"), "world", "expected the path of a world file");
  fs::path wp(world);
  if (wp.is_relative()) wp = fs::path(base_dir) / wp;
  s.world = wp.lexically_normal().string();
  // Only stat()ed here: a FIFO or a device is refused without being opened.
  if (const std::string problem = file_problem(s.world); !problem.empty()) {
    if (problem.rfind("cannot open", 0) == 0)
      throw ConfigError(r.mark_of("world"), "world", "no such world file: " + s.world);
    throw ConfigError(r.mark_of("world"), "world", s.world + ": " + problem);
  }
  if (const Value* set = r.raw("set")) s.set = read_assignments(*set, "set");
  if (const Value* vary = r.raw("vary")) {
    if (!vary->is_map()) throw ConfigError(vary->mark, "vary", "expected a map of factor: {...}");
    for (std::size_t i = 0; i < vary->map.size(); ++i)
      s.factors.push_back(read_factor(vary->map[i].first, vary->key_marks[i], vary->map[i].second,
                                      "vary." + vary->map[i].first));
  }
  s.seeds = read_seeds(*r.raw("seeds"), "seeds");
  if (const Value* questions = r.raw("questions")) {
    if (!questions->is_seq())
      throw ConfigError(questions->mark, "questions",
                        "expected a list of questions ({figure: F, factor: X, axis: A})");
    for (std::size_t i = 0; i < questions->seq.size(); ++i) {
      const std::string qpath = "questions." + std::to_string(i);
      SweepQuestion q = read_question(questions->seq[i], qpath, s);
      for (const SweepQuestion& other : s.questions)
        if (other.figure == q.figure && other.factor == q.factor && other.against == q.against &&
            other.at == q.at && other.axis == q.axis)
          throw ConfigError(q.mark, qpath, "asks the same question as " + other.path);
      s.questions.push_back(std::move(q));
    }
  }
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
  const Value* vary = r.raw("vary");
  const Mark count_mark = vary ? vary->mark : r.mark_of("seeds");
  const std::string count_path = vary ? "vary" : "seeds";
  check_job_count(s, s.seeds, count_mark, count_path);
  if (s.quick.present && !s.quick.seeds.empty())
    check_job_count(s, s.quick.seeds, r.mark_of("quick"), "quick.seeds");
  validate_sweep(s, {});
  if (s.quick.present) validate_sweep(s, s.quick.set);
  return s;
}

}  // namespace

std::string flow_yaml(const Value& v) {
  switch (v.kind) {
    case Value::Kind::kNull:
      return "null";
    case Value::Kind::kScalar:
      return v.quoted || !plain_is_safe(v.scalar) ? quote(v.scalar) : v.scalar;
    case Value::Kind::kSeq: {
      std::string out = "[";
      for (std::size_t i = 0; i < v.seq.size(); ++i) out += (i ? ", " : "") + flow_yaml(v.seq[i]);
      return out + "]";
    }
    case Value::Kind::kMap: {
      std::string out = "{";
      for (std::size_t i = 0; i < v.map.size(); ++i)
        out += (i ? ", " : "") +
               (plain_is_safe(v.map[i].first) ? v.map[i].first : quote(v.map[i].first)) + ": " +
               flow_yaml(v.map[i].second);
      return out + "}";
    }
  }
  return "null";
}

std::string axis_name(QuestionAxis axis) {
  return axis == QuestionAxis::kPerEpisode ? "per-episode" : "per-environment-step";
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
