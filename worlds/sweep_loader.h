// pitch::worlds sweep files: a world, the values to vary and the seeds of a `pitch sweep`,
// read strictly (every error a ConfigError naming file, line, column and key path).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "worlds/config_error.h"
#include "worlds/yaml_tree.h"

namespace pitch::worlds {

/// The most jobs one sweep may describe: (product of the factors' value counts) x seeds, for its
/// seeds and for its `quick:` seeds. Checked (without overflow) before anything is enumerated.
inline constexpr std::uint64_t kMaxSweepJobs = 100'000;

/// One "key.path=value" override of the world, with where it was written in the sweep file.
struct SweepOverride {
  std::string assignment;  ///< as for `--set`: value in YAML flow form
  Mark mark;               ///< the value's position in the sweep file
};

/// One value of a factor: its label (in job ids and the report) and the overrides it sets.
struct SweepValue {
  std::string label;
  std::vector<SweepOverride> overrides;
};

/// One thing varied: a name and its values, in file order.
struct SweepFactor {
  std::string name;
  std::vector<SweepValue> values;
};

/// The `quick:` variant of a sweep (for `pitch reproduce --quick`).
struct SweepQuick {
  bool present = false;
  std::vector<std::uint64_t> seeds;  ///< empty: the sweep's seeds
  std::vector<SweepOverride> set;    ///< applied after the sweep's `set`
};

/// The budget a question compares the arms at: equal training episodes, or equal environment
/// steps (the data the runs cost).
enum class QuestionAxis { kPerEpisode, kPerEnvironmentStep };

/// One question a sweep asks (`questions:`): which level of `factor` is better on `figure`,
/// the other factors held equal. Each question is one test, corrected within its own family
/// (its comparisons); the report's bottom line answers exactly the declared questions.
/// Structure is checked when the sweep is read; the figure against the kind's registry by
/// runs::check_questions.
struct SweepQuestion {
  std::string path;    ///< its key path, `questions.0`
  Mark mark;           ///< the question's map in the sweep file
  std::string figure;  ///< a compared figure of the kind (converged_episode, final steps, ...)
  Mark figure_mark;
  std::string factor;   ///< the swept factor whose levels are compared
  std::string against;  ///< a level of `factor`: only comparisons with it ("" = every pair)
  /// Other factors held at these levels (factor -> label); absent factors: every level.
  std::vector<std::pair<std::string, std::string>> at;
  QuestionAxis axis = QuestionAxis::kPerEpisode;
  Mark axis_mark;
  /// `direction: lower | higher`; unset: the figure registry's.
  std::optional<bool> lower_is_better;
  Mark direction_mark;
  std::string goal;  ///< words for the bottom line; "" = made from the figure and axis
};

/// The question's axis as a sweep file spells it ("per-episode", "per-environment-step").
std::string axis_name(QuestionAxis axis);

/// A sweep file.
struct Sweep {
  std::string path;                  ///< the sweep file
  std::string name;                  ///< `name`, default the file stem
  std::string world;                 ///< the world file, resolved against the sweep's folder
  std::vector<SweepOverride> set;    ///< overrides for every job
  std::vector<SweepFactor> factors;  ///< `vary`, in file order
  std::vector<std::uint64_t> seeds;  ///< distinct, in file order
  SweepQuick quick;
  std::vector<SweepQuestion> questions;  ///< `questions:`, in file order (empty: none declared)
};

/// Reads and validates a sweep file: every configuration is loaded as a world once, so a bad
/// value is reported at its line in the sweep file; more than kMaxSweepJobs jobs are refused
/// first. Throws ConfigError.
Sweep load_sweep(const std::string& path);

/// Reads a sweep from YAML text; `name` labels errors and `base_dir` resolves `world`.
Sweep load_sweep_text(const std::string& text, const std::string& name,
                      const std::string& base_dir);

/// Replaces seeds and appends the quick overrides when the sweep has a `quick:` section.
Sweep quick_variant(const Sweep& sweep);

/// Reads a map of key path -> value (a sweep's `set`, a check's `set`) as overrides; refuses
/// `seed` and `extends`. Throws ConfigError at `path`.
std::vector<SweepOverride> read_assignments(const Value& v, const std::string& path);

/// Reads `seeds`: a list of distinct seeds or {first: F, count: N}. Throws ConfigError.
std::vector<std::uint64_t> read_seeds(const Value& v, const std::string& path);

/// Loads every configuration of `sweep` (with `extra` overrides after its `set`) once, so that a
/// bad value fails now, at its line in the file it was written in. Throws ConfigError.
void validate_sweep(const Sweep& sweep, const std::vector<SweepOverride>& extra = {});

/// The YAML flow text of a parsed value ({a: 1, b: [2, 3]}), for override assignments.
std::string flow_yaml(const Value& value);

}  // namespace pitch::worlds
