#include "tools/check/check_run.h"

#include <chrono>
#include <cmath>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <tuple>

#include "tools/check/file_guard.h"
#include "tools/check/golden_file.h"
#include "tools/check/greedy_policy.h"
#include "tools/check/path_compare.h"
#include "tools/check/path_overlay.h"
#include "tools/check/table_policy.h"
#include "tools/report/replay_html.h"
#include "tools/report/report_kinds.h"
#include "tools/runs/errors.h"
#include "tools/runs/figure_values.h"
#include "tools/runs/kinds.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_reader.h"
#include "tools/runs/sweep_run.h"
#include "tools/runs/trajectory_file.h"
#include "tools/stats/stats.h"
#include "worlds/kind_table.h"
#include "worlds/map_reader.h"
#include "worlds/world_loader.h"

namespace pitch::check {

using report::GridPaths;
using report::report_kind;
using report::write_replay;
using stats::Interval;
using stats::mean;
using stats::mean_ci;
namespace {

namespace fs = std::filesystem;

/// "1 area", "3 areas".
std::string count_of(std::int64_t n, const std::string& noun) {
  return std::to_string(n) + " " + noun + (n == 1 ? "" : "s");
}
using runs::format_double;
using worlds::AcrossSeeds;
using worlds::Comparison;
using worlds::ExpectKind;

/// The world of one seed of a check, as its job trains it.
worlds::World world_of(const worlds::Check& c, std::uint64_t seed) {
  for (const runs::SweepJob& job : runs::plan_jobs(c.sweep))
    if (job.seed == seed) return worlds::load_world(c.sweep.world, job.overrides);
  throw std::logic_error("seed not in the check");
}

/// The world a check names for one seed, without the check's `set`: what a golden is of.
std::uint64_t world_file_hash(const worlds::Check& c, std::uint64_t seed) {
  return worlds::load_world(c.sweep.world, {"seed=" + std::to_string(seed)}).content_hash;
}

/// The scalar figures summary.json holds for runs of the world's kind (numbers, booleans, null):
/// those of the kind's example result (runs::KindResultType::example).
std::set<std::string> figure_names(const worlds::World& world) {
  const runs::KindSpec& spec = runs::kind_spec(world.kind);
  if (!spec.result.example) return {};
  runs::RunResult r;
  r.kind = spec.result.example();
  std::set<std::string> names;
  const nlohmann::json summary = runs::to_json(r);  // bound: items() of a temporary dangles
  for (const auto& [k, v] : summary.items()) {
    const runs::FigureSpec* spec_of = runs::figure_spec(spec.kind, k);
    if ((v.is_number() || v.is_boolean() || v.is_null()) && !(spec_of && spec_of->wall_clock))
      names.insert(k);
  }
  return names;
}

std::string list_names(const std::set<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

GoldenType golden_type(ExpectKind kind) {
  return kind == ExpectKind::kGoldenPath         ? GoldenType::kPath
         : kind == ExpectKind::kGoldenTrajectory ? GoldenType::kTrajectory
                                                 : GoldenType::kTable;
}

bool is_golden(ExpectKind kind) {
  return kind == ExpectKind::kGoldenPath || kind == ExpectKind::kGoldenTrajectory ||
         kind == ExpectKind::kGoldenTable;
}

std::string op_text(Comparison c) {
  return c == Comparison::kAtLeast ? ">=" : c == Comparison::kAtMost ? "<=" : "==";
}

std::string seeds_text(const worlds::Expectation& e, std::size_t n) {
  return e.across == AcrossSeeds::kAtLeast ? " in at least " + std::to_string(e.seeds_at_least) +
                                                 " of " + std::to_string(n) + " seeds"
                                           : " in every seed (" + std::to_string(n) + ")";
}

std::string statement(const worlds::Expectation& e, std::size_t seeds, std::uint64_t seed) {
  const std::string file = fs::path(worlds::golden_file_for(e, seed)).filename().string();
  switch (e.kind) {
    case ExpectKind::kFigure:
      if (e.across == AcrossSeeds::kIntervalLow || e.across == AcrossSeeds::kIntervalHigh)
        return std::string(e.across == AcrossSeeds::kIntervalLow ? "lower" : "upper") +
               " end of the " + format_double(std::round(e.level * 1e6) / 1e4) +
               "% interval of the mean of " + e.figure + " " + op_text(e.comparison) + " " +
               format_double(e.bound);
      return e.figure + " " + op_text(e.comparison) + " " +
             (e.bound_figure.empty() ? format_double(e.bound) : e.bound_figure) +
             seeds_text(e, seeds);
    case ExpectKind::kConverged:
      return "converged by episode " + std::to_string(e.episode) + seeds_text(e, seeds);
    case ExpectKind::kGoldenPath:
      return "greedy path equals golden " + file + (e.allow_equal_cost ? " or is no worse" : "") +
             " (seed " + std::to_string(seed) + ")";
    case ExpectKind::kGoldenTrajectory:
      return "greedy trajectory within " + format_double(e.within) + " m (Frechet) of golden " +
             file + (e.allow_equal_cost ? " or optimal" : "") + " (seed " + std::to_string(seed) +
             ")";
    case ExpectKind::kGoldenTable:
      return (e.max_visit_share >= 0
                  ? "states whose greedy action differs from golden " + file + " hold at most " +
                        format_double(e.max_visit_share) + " of the decisions"
                  : "at most " + std::to_string(e.max_differing) +
                        " states' greedy action differ from golden " + file) +
             " (seed " + std::to_string(seed) + ")";
  }
  return "";
}

/// A figure of a finished run through the one value layer (runs::figure_reading): booleans as
/// 0/1; nullopt for a figure that is not a number (absent, null, a failure such as a greedy path
/// that never reaches the ball, a censored "time to"), which never holds an expectation.
std::optional<double> figure_value(const runs::RunFiles& run, const std::string& name) {
  const runs::FigureReading r = runs::figure_reading(run, name);
  if (!r.measured()) return std::nullopt;
  return r.value;
}

bool compare(double x, Comparison c, double bound) {
  return c == Comparison::kAtLeast  ? x >= bound
         : c == Comparison::kAtMost ? x <= bound
                                    : x == bound;
}

Golden golden_of(GoldenType type, const runs::RunFiles& run, std::uint64_t world_hash,
                 const std::string& source) {
  Golden g;
  g.type = type;
  g.pitch_version = run.manifest.value("pitch_version", std::string("?"));
  g.world = run.world.name;
  g.world_hash = world_hash;
  g.run_hash = run.world.content_hash;
  g.seed = run.world.seed;
  g.source = source;
  switch (type) {
    case GoldenType::kPath:
      g.path = greedy_areas(run);
      std::tie(g.grid_cols, g.grid_rows) = area_grid_of(run.world);
      if (const auto* gw = std::get_if<runs::GridworldResult>(&run.result.kind))
        g.greedy_return = gw->greedy_return;
      break;
    case GoldenType::kTrajectory:
      g.trajectory = greedy_points(run);
      break;
    case GoldenType::kTable:
      g.states = run.result.states;
      g.actions = run.result.actions;
      g.greedy_actions = run_greedy_actions(run);
      break;
  }
  return g;
}

/// Refuses a golden that was not made from this world content and seed.
void check_golden_origin(const Golden& g, const fs::path& file, const worlds::Check& c,
                         std::uint64_t seed) {
  if (g.seed != seed)
    throw runs::InputError(file.string() + ": a golden of seed " + std::to_string(g.seed) +
                           ", compared in seed " + std::to_string(seed) +
                           ": refusing to compare (name the file with {seed}, or set `seed`)");
  const std::uint64_t hash = world_file_hash(c, seed);
  if (g.world_hash != hash)
    throw runs::InputError(
        file.string() + ": made from another world content (world " + g.world + ", hash " +
        runs::hex64(g.world_hash) + "); this check's world " + c.sweep.world + " for seed " +
        std::to_string(seed) + " hashes to " + runs::hex64(hash) +
        ": refusing to compare; if the world's change is intended, re-record it with pitch check "
        "--update-golden");
}

void validate_expectation(const worlds::Check& c, const worlds::Expectation& e,
                          const worlds::World& world, bool update_golden) {
  const runs::KindSpec& spec_of_kind = runs::kind_spec(world.kind);
  const GridPaths* paths = report_kind(world).paths;
  const std::set<std::string> names = figure_names(world);
  auto refuse = [&](const std::string& why) { throw worlds::ConfigError(e.mark, e.path, why); };
  switch (e.kind) {
    case ExpectKind::kFigure:
      for (const std::string& f : {e.figure, e.bound_figure}) {
        if (f.empty()) continue;
        const runs::FigureSpec* spec = runs::figure_spec(spec_of_kind.kind, f);
        if (spec && spec->wall_clock)
          refuse("'" + f + "' is measured on the machine's clock: it changes with the " +
                 "machine and its load, so a bound on it passes on one machine and fails on " +
                 "another; bound a figure of what was learned instead");
        if (!names.count(f)) {
          const std::string guess =
              worlds::closest_match(f, std::vector<std::string>(names.begin(), names.end()));
          refuse("'" + f + "' is not a figure of " + spec_of_kind.name + " runs" +
                 (guess.empty() ? "" : " (did you mean '" + guess + "'?)") +
                 "; summary.json: " + list_names(names));
        }
      }
      return;
    case ExpectKind::kConverged:
      if (!names.count("converged_episode"))
        refuse("converged_by needs a ball_finding world (converged_episode)");
      return;
    case ExpectKind::kGoldenPath:
      if (!paths) refuse("golden_path needs a ball_finding or gridworld world (a greedy path)");
      break;
    case ExpectKind::kGoldenTrajectory:
      if (!paths || !paths->physical)
        refuse("golden_trajectory needs a ball_finding world (a physical greedy trajectory)");
      break;
    case ExpectKind::kGoldenTable:
      if (!report_kind(world).one_table || world.learning.algo == learning::Algorithm::Td0)
        refuse("golden_table needs a world with one Q table (q.qtable): not team play or td0");
      break;
  }
  for (std::uint64_t seed : e.golden_seeds) {
    const fs::path file = worlds::golden_file_for(e, seed);
    if (update_golden) {
      if (const std::string p = golden_write_problem(file, c.sweep.path); !p.empty())
        throw worlds::ConfigError(e.golden_mark, e.path,
                                  "--update-golden: " + file.string() + " " + p);
      continue;
    }
    std::error_code ec;
    if (fs::symlink_status(file, ec).type() == fs::file_type::not_found)
      throw worlds::ConfigError(
          e.golden_mark, e.path,
          "no golden file " + file.string() + " (record it with pitch check --update-golden)");
    if (const std::string p = input_file_problem(file); !p.empty())
      throw runs::InputError(file.string() + ": " + p + " (a golden is a regular file)");
    const Golden g = read_golden(file, golden_type(e.kind));
    check_golden_origin(g, file, c, seed);
    if (e.kind != ExpectKind::kGoldenPath) continue;
    const auto [cols, rows] = area_grid_of(world);
    if (g.grid_cols == 0) {
      // A format 1 path numbers today's grid: an area beyond it names no place.
      for (std::int64_t a : g.path)
        if (a >= std::int64_t{cols} * rows)
          throw runs::InputError(file.string() + ": area " + std::to_string(a) +
                                 " is beyond this check's " + std::to_string(cols) + " x " +
                                 std::to_string(rows) + " grid (a format 1 golden numbers " +
                                 "today's grid): refusing to compare");
    }
    if (e.allow_equal_cost && paths->path_return && !g.greedy_return)
      throw worlds::ConfigError(e.golden_mark, e.path,
                                "allow: equal_cost compares a gridworld path's return, and " +
                                    file.string() +
                                    " records none (recorded before pitch wrote it): re-record "
                                    "it with pitch check --update-golden");
  }
}

/// Whether today's greedy path `today` is no worse than the golden's: it reaches the ball (the
/// goal) without a loop and, when the golden reached it too, in no more decisions; for a
/// gridworld also with no lower return. A golden that did not get there (it ends elsewhere than
/// today's successful path, which ends at the ball or goal) is beaten by any path that does.
/// "no worse: ..." or "worse: ..." with the figures.
std::string no_worse_path(const runs::RunFiles& run, const Golden& g,
                          const std::vector<std::int64_t>& today) {
  const std::size_t golden_decisions = g.path.empty() ? 0 : g.path.size() - 1;
  const std::size_t decisions = today.empty() ? 0 : today.size() - 1;
  const std::string counts =
      std::to_string(decisions) + " decisions, the golden's " + std::to_string(golden_decisions);
  const GridPaths& paths = *report_kind(run.world).paths;
  const std::string target = paths.target;
  if (const auto* b = std::get_if<runs::BallFindingResult>(&run.result.kind)) {
    if (b->greedy_loop) return "worse: today's greedy path loops";
    if (!b->greedy_success) return "worse: today's greedy path does not reach the ball";
  } else if (!std::get<runs::GridworldResult>(run.result.kind).greedy_success) {
    return "worse: today's greedy path does not reach the goal";
  }
  if (g.path.empty() || today.empty() || g.path.back() != today.back())
    return "no worse: reaches " + target + " in " + std::to_string(decisions) +
           " decisions, the golden's path did not";
  if (decisions > golden_decisions) return "worse: longer, " + counts;
  if (!paths.path_return) return "no worse: reaches " + target + " in " + counts;
  const double today_return = std::get<runs::GridworldResult>(run.result.kind).greedy_return;
  const double golden_return = g.greedy_return.value_or(0.0);
  const std::string returns =
      "return " + format_double(today_return) + ", the golden's " + format_double(golden_return);
  if (today_return < golden_return) return "worse: " + returns;
  return "no worse: reaches the goal in " + counts + ", " + returns;
}

struct RunData {
  std::uint64_t seed = 0;
  std::optional<runs::RunFiles> files;
  std::string problem;
};

class CheckRunner {
 public:
  CheckRunner(const worlds::CheckFile& file, const worlds::Check& check, const CheckOptions& o,
              CheckReport& report)
      : file_(file), c_(check), o_(o), report_(report) {}

  /// Decides every expectation on the check's finished sweep (`outcome` of run_sweeps_locally).
  void decide_all(const runs::SweepOutcome& outcome) {
    const fs::path dir = o_.out / c_.name;
    seconds_ = outcome.wall_seconds;
    report_.failed_jobs += outcome.failed;
    for (const runs::SweepJob& job : runs::plan_jobs(c_.sweep)) {
      RunData d;
      d.seed = job.seed;
      try {
        d.files = runs::read_run(dir / "runs" / job.id);
      } catch (const std::exception& e) {
        d.problem = e.what();
      }
      runs_.push_back(std::move(d));
    }
    const std::size_t first = report_.outcomes.size();
    for (std::size_t i = 0; i < c_.expect.size(); ++i) {
      const auto t0 = std::chrono::steady_clock::now();
      const std::size_t before = report_.outcomes.size();
      decide(i, c_.expect[i]);
      // An expectation of several seeds made several outcomes: its decision time is theirs.
      const double took =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const std::size_t made = report_.outcomes.size() - before;
      for (std::size_t k = before; k < report_.outcomes.size(); ++k)
        report_.outcomes[k].seconds = took / static_cast<double>(made);
    }
    // The training time shared out over the check's outcomes.
    const std::size_t n = report_.outcomes.size() - first;
    for (std::size_t k = first; k < report_.outcomes.size(); ++k)
      report_.outcomes[k].seconds += seconds_ / static_cast<double>(n);
  }

 private:
  ExpectationOutcome outcome(const worlds::Expectation& e, std::uint64_t seed) const {
    ExpectationOutcome out;
    out.file = file_.path;
    out.check = c_.name;
    out.statement = statement(e, c_.sweep.seeds.size(), seed);
    return out;
  }

  const RunData& run_of(std::uint64_t seed) const {
    for (const auto& r : runs_)
      if (r.seed == seed) return r;
    throw std::logic_error("no run of seed");
  }

  void decide(std::size_t index, const worlds::Expectation& e) {
    if (is_golden(e.kind)) {
      for (std::uint64_t seed : e.golden_seeds) {
        ExpectationOutcome out = outcome(e, seed);
        const RunData& run = run_of(seed);
        if (!run.files) {
          out.measured = "no finished run of seed " + std::to_string(seed);
          out.details.push_back(run.problem);
        } else if (o_.update_golden) {
          update(e, seed, *run.files, out);
        } else {
          compare_golden(index, e, seed, *run.files, out);
        }
        report_.outcomes.push_back(std::move(out));
      }
      return;
    }
    ExpectationOutcome out = outcome(e, c_.sweep.seeds.front());
    if (e.kind == ExpectKind::kFigure &&
        (e.across == AcrossSeeds::kIntervalLow || e.across == AcrossSeeds::kIntervalHigh))
      decide_interval(e, out);
    else
      decide_per_seed(e, out);
    report_.outcomes.push_back(std::move(out));
  }

  void decide_per_seed(const worlds::Expectation& e, ExpectationOutcome& out) {
    const std::size_t n = runs_.size();
    const std::size_t need =
        e.across == AcrossSeeds::kAtLeast ? static_cast<std::size_t>(e.seeds_at_least) : n;
    std::size_t held = 0;
    for (const RunData& r : runs_) {
      const std::string seed = "seed " + std::to_string(r.seed) + ": ";
      if (!r.files) {
        out.details.push_back(seed + "no finished run: " + r.problem);
        continue;
      }
      if (e.kind == ExpectKind::kConverged) {
        const auto& b = std::get<runs::BallFindingResult>(r.files->result.kind);
        if (b.converged_episode && static_cast<std::int64_t>(*b.converged_episode) <= e.episode)
          ++held;
        else
          out.details.push_back(
              seed + (b.converged_episode
                          ? "converged at episode " + std::to_string(*b.converged_episode)
                          : "did not converge in " + std::to_string(r.files->result.episodes) +
                                " episodes"));
        continue;
      }
      const std::optional<double> x = figure_value(*r.files, e.figure);
      const std::optional<double> bound = e.bound_figure.empty()
                                              ? std::optional<double>(e.bound)
                                              : figure_value(*r.files, e.bound_figure);
      if (!x || !bound) {
        out.details.push_back(seed + (!x ? e.figure : e.bound_figure) + " has no measurement");
        continue;
      }
      if (compare(*x, e.comparison, *bound))
        ++held;
      else
        out.details.push_back(
            seed + e.figure + " = " + format_double(*x) +
            (e.bound_figure.empty() ? "" : ", " + e.bound_figure + " = " + format_double(*bound)));
    }
    out.passed = held >= need;
    out.measured = "holds in " + std::to_string(held) + " of " + std::to_string(n) + " seeds";
    out.bound = "at least " + std::to_string(need);
  }

  void decide_interval(const worlds::Expectation& e, ExpectationOutcome& out) {
    std::vector<double> xs;
    for (const RunData& r : runs_) {
      const std::string seed = "seed " + std::to_string(r.seed) + ": ";
      std::optional<double> x;
      if (r.files) x = figure_value(*r.files, e.figure);
      if (!x)
        out.details.push_back(
            seed + (r.files ? e.figure + " has no measurement" : "no finished run: " + r.problem));
      else
        xs.push_back(*x);
    }
    out.bound = op_text(e.comparison) + " " + format_double(e.bound);
    if (xs.size() != runs_.size() || xs.size() < 2) {
      out.measured = "no interval: " + std::to_string(xs.size()) + " of " +
                     std::to_string(runs_.size()) + " seeds measured";
      return;
    }
    const stats::Interval ci = mean_ci(xs, e.level);
    const double end = e.across == AcrossSeeds::kIntervalLow ? ci.lo : ci.hi;
    out.passed = compare(end, e.comparison, e.bound);
    out.measured = format_double(end) + " (mean " + format_double(mean(xs)) + ", interval [" +
                   format_double(ci.lo) + ", " + format_double(ci.hi) + "], " +
                   std::to_string(xs.size()) + " seeds)";
  }

  std::string source() const { return fs::path(file_.path).filename().string() + " " + c_.name; }

  void update(const worlds::Expectation& e, std::uint64_t seed, const runs::RunFiles& run,
              ExpectationOutcome& out) {
    const fs::path file = worlds::golden_file_for(e, seed);
    const Golden g = golden_of(golden_type(e.kind), run, world_file_hash(c_, seed), source());
    bool same = false;
    if (fs::exists(file)) {
      try {
        same = same_golden_content(read_golden(file, g.type), g);
      } catch (const std::exception&) {
        same = false;  // unreadable or another type: rewritten
      }
    }
    out.passed = true;
    if (same) {
      out.measured = "golden unchanged (--update-golden): " + file.string();
      return;
    }
    if (!file.parent_path().empty()) fs::create_directories(file.parent_path());
    runs::write_file_atomic(file, golden_text(g));
    report_.updated_goldens.push_back(file);
    out.measured = "golden written (--update-golden): " + file.string();
  }

  fs::path image_path(std::size_t index, std::uint64_t seed) const {
    return o_.out / "images" /
           (c_.name + "_expect" + std::to_string(index) + "_s" + std::to_string(seed) + ".png");
  }

  void compare_golden(std::size_t index, const worlds::Expectation& e, std::uint64_t seed,
                      const runs::RunFiles& run, ExpectationOutcome& out) {
    const fs::path file = worlds::golden_file_for(e, seed);
    const Golden g = read_golden(file, golden_type(e.kind));
    check_golden_origin(g, file, c_, seed);
    if (g.run_hash != run.world.content_hash)
      out.details.push_back("the check's overrides changed since the golden was made (run hash " +
                            runs::hex64(g.run_hash) + " then, " +
                            runs::hex64(run.world.content_hash) + " now)");
    const std::string run_note = "run: " + run.dir.string();
    switch (e.kind) {
      case ExpectKind::kGoldenPath: {
        const std::vector<std::int64_t> today = greedy_areas(run);
        const auto [cols, rows] = area_grid_of(run.world);
        const std::string unit = report_kind(run.world).paths->unit;
        // A format 1 golden did not record its grid: its areas are taken as today's.
        const int g_cols = g.grid_cols ? g.grid_cols : cols,
                  g_rows = g.grid_cols ? g.grid_rows : rows;
        const std::vector<sim::Vec2> golden_points =
            area_centres(run.world, g.path, g_cols, g_rows);
        const OverlayPath golden{"golden path (" + g.pitch_version + ", " + std::to_string(g_cols) +
                                     " x " + std::to_string(g_rows) + " grid)",
                                 golden_points};
        out.bound = "equal";
        if (g_cols != cols || g_rows != rows) {
          // The check's `set` changed the grid: area numbers of two grids name different places.
          out.passed = false;
          const double frechet = frechet_distance(golden_points, area_centres(run.world, today));
          out.measured = "the golden numbers areas of a " + std::to_string(g_cols) + " x " +
                         std::to_string(g_rows) + " grid, today's path a " + std::to_string(cols) +
                         " x " + std::to_string(rows) + " grid: not compared area by area; " +
                         "Frechet " + format_double(std::round(frechet * 1e4) / 1e4) + unit +
                         " between their area centres";
          draw(index, seed, run, golden,
               {"today's greedy path (area centres)", area_centres(run.world, today)}, out);
          break;
        }
        const std::int64_t at = first_divergence(g.path, today);
        out.passed = at < 0;
        if (out.passed) {
          out.measured = "equal (" + std::to_string(today.size()) + " areas)";
          return;
        }
        const auto area = [](const std::vector<std::int64_t>& p, std::int64_t i) {
          return i < static_cast<std::int64_t>(p.size()) ? std::to_string(p[i]) : "end";
        };
        const std::vector<sim::Vec2> today_points = area_centres(run.world, today);
        const double frechet = frechet_distance(golden_points, today_points);
        out.measured = "differs at decision " + std::to_string(at) + " (golden " +
                       area(g.path, at) + ", today " + area(today, at) + "), edit distance " +
                       count_of(edit_distance(g.path, today), "area") + ", Frechet " +
                       format_double(std::round(frechet * 1e4) / 1e4) + unit;
        if (e.allow_equal_cost) {
          out.bound = "equal, or no worse";
          const std::string cost = no_worse_path(run, g, today);
          out.passed = out.drift = cost.rfind("no worse", 0) == 0;
          out.measured += "; " + cost;
        }
        // Like with like: both paths as the centres of their areas (the golden holds no
        // physics trajectory).
        draw(index, seed, run, golden, {"today's greedy path (area centres)", today_points}, out);
        if (out.drift) out.details.push_back(run_note);
        break;
      }
      case ExpectKind::kGoldenTrajectory: {
        const std::vector<sim::Vec2> today = greedy_points(run);
        const double d = frechet_distance(g.trajectory, today);
        out.bound = "<= " + format_double(e.within) + " m";
        out.passed = d <= e.within;
        out.measured = "Frechet " + format_double(std::round(d * 1e4) / 1e4) + " m";
        if (!out.passed && e.allow_equal_cost) {
          // The golden holds no decision count: no worse means today's path is optimal.
          const auto& b = std::get<runs::BallFindingResult>(run.result.kind);
          out.bound += ", or an optimal greedy path";
          out.passed = out.drift = b.greedy_optimal && b.greedy_success && !b.greedy_loop;
          out.measured +=
              out.drift
                  ? "; no worse: today's greedy path is optimal (" +
                        std::to_string(b.greedy_steps) + " decisions)"
                  : "; worse: today's greedy path " +
                        (b.greedy_success
                             ? "takes " + std::to_string(b.greedy_steps) +
                                   " decisions, the optimum " + std::to_string(b.optimal_steps)
                             : std::string(b.greedy_loop ? "loops" : "misses the ball"));
        }
        if (!out.passed || out.drift) {
          draw(index, seed, run, {"golden trajectory (" + g.pitch_version + ")", g.trajectory},
               {"today's greedy trajectory", greedy_points(run)}, out);
          if (out.drift) out.details.push_back(run_note);
        }
        break;
      }
      case ExpectKind::kGoldenTable: {
        const bool by_visits = e.max_visit_share >= 0;
        out.bound = "<= " + (by_visits ? format_double(e.max_visit_share) + " of the decisions"
                                       : std::to_string(e.max_differing));
        if (g.states != run.result.states || g.actions != run.result.actions) {
          // The check's `set` changed the table's dimensions: nothing state by state to compare.
          out.measured = "a table of " + std::to_string(run.result.states) + " x " +
                         std::to_string(run.result.actions) + ", the golden's is " +
                         std::to_string(g.states) + " x " + std::to_string(g.actions);
          break;
        }
        const auto diff = differing_states(g.greedy_actions, run_greedy_actions(run));
        // Counted over the states either table learned about.
        out.passed = static_cast<std::int64_t>(diff.size()) <= e.max_differing;
        const auto today_actions = run_greedy_actions(run);
        out.measured = std::to_string(diff.size()) + " states' greedy action differ (the golden " +
                       "learned about " + std::to_string(g.greedy_actions.size()) +
                       " states, today's run " + std::to_string(today_actions.size()) + ")";
        const auto visits = runs::run_state_visits(run);
        if (by_visits && visits.empty()) {
          out.passed = false;
          out.measured += "; the run has no state visits (q.visits.csv) to weigh them by";
        } else if (!visits.empty()) {
          // Today's decisions made in the differing states: how much of what the agent does
          // the change touches.
          const VisitShare share = visit_share(visits, diff);
          if (by_visits) out.passed = share.share() <= e.max_visit_share;
          out.measured += "; they hold " + std::to_string(share.in) + " of today's " +
                          std::to_string(share.total) + " decisions (" +
                          format_double(std::round(share.share() * 1e4) / 1e4) + ")";
        }
        if (!diff.empty()) {
          std::string first;
          for (std::size_t i = 0; i < diff.size() && i < 10; ++i)
            first += (i ? ", " : "") + std::to_string(diff[i]);
          out.details.push_back("first differing states: " + first);
        }
        break;
      }
      default:
        break;
    }
    if (!out.passed) out.details.push_back(run_note);
  }

  void draw(std::size_t index, std::uint64_t seed, const runs::RunFiles& run,
            const OverlayPath& golden, const OverlayPath& today, ExpectationOutcome& out) {
    const fs::path file = image_path(index, seed);
    write_path_overlay(run.world, golden, today,
                       c_.name + " seed " + std::to_string(seed) + ": golden vs today", file);
    out.images.push_back(file);
    // The run's recorded training episodes in the browser (docs/replays.md), beside the image;
    // a gridworld records no trajectories to replay (the overlay shows its cells).
    if (!report_kind(run.world).paths->physical) return;
    fs::path replay = file;
    replay.replace_extension(".html");
    write_replay(run.dir, "", replay);
    out.replays.push_back(replay);
  }

  const worlds::CheckFile& file_;
  const worlds::Check& c_;
  const CheckOptions& o_;
  CheckReport& report_;
  double seconds_ = 0.0;
  std::vector<RunData> runs_;
};

}  // namespace

void validate_checks(const std::vector<worlds::CheckFile>& files, bool update_golden) {
  std::set<std::string> names;
  for (const auto& f : files)
    for (const auto& c : f.checks) {
      if (!names.insert(c.name).second)
        throw worlds::ConfigError(c.mark, "name",
                                  "check '" + c.name + "' is named in two check files (each " +
                                      "check's runs go to <out>/<name>)");
      runs::check_sweep_names(c.sweep);
      const worlds::World world = world_of(c, c.sweep.seeds.front());
      if (!worlds::kind_entry(world).read)
        throw worlds::ConfigError(c.mark, "world", c.sweep.world + " has no experiment to train");
      for (const auto& e : c.expect) validate_expectation(c, e, world, update_golden);
    }
}

CheckReport run_checks(const std::vector<worlds::CheckFile>& files, const CheckOptions& o) {
  validate_checks(files, o.update_golden);
  runs::prepare_output_dir(o.out, "check");
  // One sweep per check, every job of every check on one pool of threads.
  std::vector<std::pair<const worlds::CheckFile*, const worlds::Check*>> checks;
  std::vector<worlds::Sweep> sweeps;
  std::vector<runs::SweepOptions> options;
  std::mutex log_mutex;
  for (const auto& f : files)
    for (const auto& c : f.checks) {
      checks.emplace_back(&f, &c);
      sweeps.push_back(c.sweep);
      runs::SweepOptions so;
      so.out = o.out / c.name;
      so.command = o.command;
      if (o.log)
        so.log = [&o, &log_mutex, name = c.name](const std::string& line) {
          std::lock_guard<std::mutex> lock(log_mutex);
          o.log(name + ": " + line);
        };
      options.push_back(std::move(so));
    }
  CheckReport report;
  const auto t0 = std::chrono::steady_clock::now();
  const std::vector<runs::SweepOutcome> outcomes =
      runs::run_sweeps_locally(sweeps, options, o.jobs);
  for (std::size_t i = 0; i < checks.size(); ++i)
    CheckRunner(*checks[i].first, *checks[i].second, o, report).decide_all(outcomes[i]);
  report.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return report;
}

std::string outcome_line(const ExpectationOutcome& o) {
  std::string line = std::string(o.drift    ? "DRIFT "
                                 : o.passed ? "PASS "
                                            : "FAIL ") +
                     o.check + ": " + o.statement + ": " + o.measured;
  if (!o.bound.empty()) line += " (bound " + o.bound + ")";
  return line;
}

}  // namespace pitch::check
