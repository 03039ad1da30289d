#include "worlds/check_loader.h"

#include <algorithm>
#include <filesystem>
#include <set>

#include "worlds/map_reader.h"
#include "worlds/name_rule.h"
#include "worlds/world_loader.h"

namespace pitch::worlds {
namespace {

namespace fs = std::filesystem;

constexpr const char* kSeedPattern = "{seed}";

std::string check_name(const std::string& name, const Mark& mark, const std::string& path) {
  if (const std::string why = name_problem(name); !why.empty())
    throw ConfigError(mark, path,
                      "check name '" + shown_name(name) + "' cannot name a check: " + why);
  return name;
}

std::string resolve(const std::string& file, const std::string& base_dir) {
  fs::path p(file);
  if (p.is_relative()) p = fs::path(base_dir) / p;
  return p.lexically_normal().string();
}

/// The bound of a figure: a number, or the name of another figure of the same run.
void read_bound(const Value& v, const std::string& path, Expectation& e) {
  if (!v.is_scalar()) throw ConfigError(v.mark, path, "expected a number or a figure's name");
  const char c = v.scalar.empty() ? ' ' : v.scalar[0];
  if (!v.quoted &&
      (std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '+' || c == '.')) {
    e.bound = parse_number(v, path);
    return;
  }
  if (v.scalar.empty() || v.scalar.find_first_of(" \t") != std::string::npos)
    throw ConfigError(v.mark, path, "expected a number or a figure's name");
  e.bound_figure = v.scalar;
}

/// `seeds: k` of a per-seed statement: it holds in at least k of the check's n seeds.
void read_seed_count(MapReader& r, const Check& c, Expectation& e) {
  if (!r.has("seeds")) return;
  const auto n = static_cast<std::int64_t>(c.sweep.seeds.size());
  e.seeds_at_least = r.integer("seeds", n, 1, n);
  e.across = AcrossSeeds::kAtLeast;
}

/// The golden's file and the seeds it is compared in.
void read_golden(MapReader& r, const std::string& key, const Check& c, const std::string& base_dir,
                 Expectation& e) {
  const std::string file = r.text(key, "");
  e.golden_mark = r.mark_of(key);
  if (file.empty() || file.find('\0') != std::string::npos)
    throw ConfigError(e.golden_mark, r.path_of(key), "expected the path of a golden file");
  e.golden = resolve(file, base_dir);
  if (file.find(kSeedPattern) != std::string::npos) {
    if (r.has("seed"))
      throw ConfigError(r.mark_of("seed"), r.path_of("seed"),
                        "the file name holds {seed}: the golden is compared in every seed of the "
                        "check (drop `seed`, or name one file)");
    e.golden_seeds = c.sweep.seeds;
    return;
  }
  const std::int64_t seed =
      r.integer("seed", static_cast<std::int64_t>(c.sweep.seeds.front()), 0, kMaxSeed);
  if (std::find(c.sweep.seeds.begin(), c.sweep.seeds.end(), static_cast<std::uint64_t>(seed)) ==
      c.sweep.seeds.end())
    throw ConfigError(r.mark_of("seed"), r.path_of("seed"),
                      "seed " + std::to_string(seed) + " is not one of the check's seeds");
  e.golden_seeds = {static_cast<std::uint64_t>(seed)};
}

/// `allow: exact` (the default) or `allow: equal_cost` of a path or trajectory expectation.
bool read_allow(MapReader& r) {
  const std::string allow = r.text("allow", "exact");
  if (allow != "exact" && allow != "equal_cost")
    throw ConfigError(r.mark_of("allow"), r.path_of("allow"),
                      "expected exact or equal_cost, not '" + excerpt(allow) + "'");
  return allow == "equal_cost";
}

Expectation read_expectation(const Value& v, const std::string& path, const Check& c,
                             const std::string& base_dir) {
  if (!v.is_map())
    throw ConfigError(v.mark, path,
                      "expected a map such as {figure: greedy_steps, at_most: optimal_steps}, "
                      "{converged_by: 20}, {golden_path: FILE}, {golden_trajectory: FILE, "
                      "within: 0.05} or {golden_table: FILE, max_differing: 0}");
  Expectation e;
  e.mark = v.mark;
  e.path = path;
  MapReader r(&v, path, v.mark);
  const char* kinds[] = {"figure", "converged_by", "golden_path", "golden_trajectory",
                         "golden_table"};
  std::vector<std::string> present;
  for (const char* k : kinds)
    if (v.find(k)) present.emplace_back(k);
  if (present.size() != 1)
    throw ConfigError(v.mark, path,
                      present.empty() ? "an expectation names one of figure, converged_by, "
                                        "golden_path, golden_trajectory, golden_table"
                                      : "an expectation names one of " + present[0] + " and " +
                                            present[1] + ", not both (write two expectations)");
  const std::string& kind = present[0];
  if (kind == "figure") {
    e.kind = ExpectKind::kFigure;
    e.figure = r.text("figure", "");
    if (e.figure.empty()) throw ConfigError(r.mark_of("figure"), path + ".figure", "empty name");
    const char* bounds[] = {"at_least", "at_most", "equals", "interval_low_at_least",
                            "interval_high_at_most"};
    std::vector<std::string> given;
    for (const char* b : bounds)
      if (v.find(b)) given.emplace_back(b);
    if (given.size() != 1)
      throw ConfigError(v.mark, path,
                        given.empty()
                            ? "a figure needs one bound: at_least, at_most, equals, "
                              "interval_low_at_least or interval_high_at_most"
                            : "one bound per expectation (" + given[0] + " and " + given[1] + ")");
    const std::string& b = given[0];
    if (b == "interval_low_at_least" || b == "interval_high_at_most") {
      e.across =
          b == "interval_low_at_least" ? AcrossSeeds::kIntervalLow : AcrossSeeds::kIntervalHigh;
      e.comparison = b == "interval_low_at_least" ? Comparison::kAtLeast : Comparison::kAtMost;
      e.bound = r.number(b, 0.0);
      e.level = r.number("level", 0.95, Range{0.0, 1.0, true, true});
      if (c.sweep.seeds.size() < 2)
        throw ConfigError(r.mark_of(b), r.path_of(b),
                          "an interval of the mean needs at least 2 seeds (the check has 1)");
    } else {
      e.comparison = b == "at_least"  ? Comparison::kAtLeast
                     : b == "at_most" ? Comparison::kAtMost
                                      : Comparison::kEquals;
      read_bound(*r.raw(b), r.path_of(b), e);
      read_seed_count(r, c, e);
    }
  } else if (kind == "converged_by") {
    e.kind = ExpectKind::kConverged;
    e.episode = r.integer("converged_by", 1, 1, kMaxSeed);
    read_seed_count(r, c, e);
  } else if (kind == "golden_path") {
    e.kind = ExpectKind::kGoldenPath;
    read_golden(r, kind, c, base_dir, e);
    e.allow_equal_cost = read_allow(r);
  } else if (kind == "golden_trajectory") {
    e.kind = ExpectKind::kGoldenTrajectory;
    r.require("within");
    read_golden(r, kind, c, base_dir, e);
    e.within = r.number("within", 0.0, kNonNegative);
    e.allow_equal_cost = read_allow(r);
  } else {
    e.kind = ExpectKind::kGoldenTable;
    read_golden(r, kind, c, base_dir, e);
    if (r.has("allow"))
      throw ConfigError(r.mark_of("allow"), r.path_of("allow"),
                        "a table has no cost to compare: a tolerance on a table is "
                        "max_differing or max_visit_share");
    if (r.has("max_visit_share")) {
      if (r.has("max_differing"))
        throw ConfigError(r.mark_of("max_visit_share"), r.path_of("max_visit_share"),
                          "one bound per table expectation (max_differing and max_visit_share: "
                          "write two expectations)");
      e.max_visit_share = r.number("max_visit_share", 0.0, Range{0.0, 1.0});
    } else {
      e.max_differing = r.integer("max_differing", 0, 0, kMaxSeed);
    }
  }
  r.finish();
  return e;
}

Check read_check(const Value& v, const std::string& path, const std::string& file,
                 const std::string& base_dir) {
  if (!v.is_map())
    throw ConfigError(v.mark, path, "a check is a map (name, world, set, seeds, expect)");
  Check c;
  c.mark = v.mark;
  MapReader r(&v, path, v.mark);
  r.require("name");
  r.require("world");
  r.require("seeds");
  r.require("expect");
  c.name = check_name(r.text("name", ""), r.mark_of("name"), path + ".name");
  c.sweep.path = file;
  c.sweep.name = c.name;
  const std::string world = r.text("world", "");
  if (world.empty() || world.find('\0') != std::string::npos)
    throw ConfigError(r.mark_of("world"), path + ".world", "expected the path of a world file");
  c.sweep.world = resolve(world, base_dir);
  if (const std::string problem = file_problem(c.sweep.world); !problem.empty())
    throw ConfigError(r.mark_of("world"), path + ".world",
                      problem.rfind("cannot open", 0) == 0 ? "no such world file: " + c.sweep.world
                                                           : c.sweep.world + ": " + problem);
  if (const Value* set = r.raw("set")) c.sweep.set = read_assignments(*set, path + ".set");
  c.sweep.seeds = read_seeds(*r.raw("seeds"), path + ".seeds");
  if (c.sweep.seeds.size() > kMaxSweepJobs)
    throw ConfigError(r.mark_of("seeds"), path + ".seeds", "too many seeds");
  const Value* expect = r.raw("expect");
  if (!expect->is_seq() || expect->seq.empty())
    throw ConfigError(expect->mark, path + ".expect", "expected a non-empty list of expectations");
  if (expect->seq.size() > kMaxExpectations)
    throw ConfigError(expect->mark, path + ".expect",
                      "more than " + std::to_string(kMaxExpectations) + " expectations");
  r.finish();
  validate_sweep(c.sweep);
  for (std::size_t i = 0; i < expect->seq.size(); ++i)
    c.expect.push_back(
        read_expectation(expect->seq[i], path + ".expect." + std::to_string(i), c, base_dir));
  return c;
}

CheckFile read_checks(const Value& root, const std::string& name, const std::string& base_dir) {
  if (!root.is_map()) throw ConfigError(root.mark, "", "a check file is a map with `checks`");
  CheckFile f;
  f.path = name;
  MapReader r(root);
  r.require("checks");
  const Value* checks = r.raw("checks");
  r.finish();
  if (!checks->is_seq() || checks->seq.empty())
    throw ConfigError(checks->mark, "checks", "expected a non-empty list of checks");
  if (checks->seq.size() > kMaxChecks)
    throw ConfigError(checks->mark, "checks",
                      "more than " + std::to_string(kMaxChecks) + " checks");
  std::set<std::string> names;
  for (std::size_t i = 0; i < checks->seq.size(); ++i) {
    const std::string path = "checks." + std::to_string(i);
    f.checks.push_back(read_check(checks->seq[i], path, name, base_dir));
    if (!names.insert(f.checks.back().name).second)
      throw ConfigError(f.checks.back().mark, path + ".name",
                        "check '" + f.checks.back().name + "' is named twice");
  }
  return f;
}

}  // namespace

std::string golden_file_for(const Expectation& e, std::uint64_t seed) {
  std::string file = e.golden;
  for (std::size_t at = file.find(kSeedPattern); at != std::string::npos;
       at = file.find(kSeedPattern, at))
    file.replace(at, std::char_traits<char>::length(kSeedPattern), std::to_string(seed));
  return file;
}

std::vector<SweepOverride> command_line_set(const std::vector<std::string>& assignments) {
  std::vector<SweepOverride> out;
  for (std::size_t i = 0; i < assignments.size(); ++i) {
    const Mark mark{"--set", static_cast<int>(i + 1), 1};
    const std::string& a = assignments[i];
    const std::size_t eq = a.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError(mark, "", "expected key.path=value, not '" + excerpt(a) + "'");
    const std::string key = a.substr(0, eq);
    if (key == "seed" || key == "extends")
      throw ConfigError(
          mark, key,
          key == "seed" ? "seeds come from each check's `seeds`" : "cannot be overridden");
    out.push_back({a, mark});
  }
  return out;
}

void add_overrides(std::vector<CheckFile>& files, const std::vector<SweepOverride>& extra) {
  if (extra.empty()) return;
  for (auto& f : files)
    for (auto& c : f.checks) {
      c.sweep.set.insert(c.sweep.set.end(), extra.begin(), extra.end());
      validate_sweep(c.sweep);
    }
}

CheckFile load_checks(const std::string& path) {
  return read_checks(load_yaml_file(path), path, fs::path(path).parent_path().string());
}

CheckFile load_checks_text(const std::string& text, const std::string& name,
                           const std::string& base_dir) {
  return read_checks(parse_yaml(text, name), name, base_dir);
}

}  // namespace pitch::worlds
