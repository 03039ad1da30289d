// pitch::learning: the one schedule type of the exploration rate (epsilon) and the step size
// (alpha), a pure function of the episode index (and, for 1/n, the visit count), so a trainer's
// position is just its episode; the ranges and rules of alpha.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "learning/algorithm.h"
#include "learning/names.h"

namespace pitch::learning {

/// How a schedule changes over training, as a world file's `decay` names it: held constant,
/// decaying linearly or exponentially from `start` to `end` over `episodes`, or (alpha only) 1/n
/// by visit count with `end` as its floor.
enum class ScheduleDecay { Constant, Linear, Exponential, Visits };

/// The one spelling of every schedule decay; the first three are those of epsilon.
inline constexpr Named<ScheduleDecay> kScheduleDecayNames[] = {
    {ScheduleDecay::Constant, "constant"},
    {ScheduleDecay::Linear, "linear"},
    {ScheduleDecay::Exponential, "exponential"},
    {ScheduleDecay::Visits, "visits"}};

/// The decays an alpha schedule takes (all four).
constexpr std::span<const Named<ScheduleDecay>> alpha_decay_names() {
  return kScheduleDecayNames;
}
/// The decays an epsilon schedule takes (constant, linear, exponential).
constexpr std::span<const Named<ScheduleDecay>> epsilon_decay_names() {
  return std::span<const Named<ScheduleDecay>>(kScheduleDecayNames).first(3);
}

/// "constant", "linear", "exponential", "visits".
std::string_view to_string(ScheduleDecay decay);
/// Whether `decay` goes from start to end over episodes (linear, exponential).
constexpr bool decays(ScheduleDecay decay) {
  return decay == ScheduleDecay::Linear || decay == ScheduleDecay::Exponential;
}

/// Which hyperparameter a schedule drives: the step size alpha, in (0, 1] (and the only one that
/// may be 1/n by visits), or the exploration rate epsilon, in [0, 1].
enum class ScheduleOf { Alpha, Epsilon };

/// A hyperparameter over training, alpha or epsilon: as a world file writes it (`learning.alpha`,
/// `learning.epsilon`: a number, `visits`, or {start, end, decay, episodes}; the loader fills it)
/// and as a trainer reads it (`at`, a pure function of the episode index and, for 1/n, the visit
/// count, so a trainer's position is just its episode). The makers validate and normalise it.
struct Schedule {
  ScheduleDecay decay = ScheduleDecay::Constant;
  double start = 0.1;          ///< the value in episode 0 (the value when constant; 1 for visits)
  double end = 0.1;            ///< the value from episode `episodes` on (visits: the floor of 1/n)
  std::uint64_t episodes = 1;  ///< episodes over which the value goes from start to end
  friend bool operator==(const Schedule&, const Schedule&) = default;

  /// A constant alpha in (0, 1].
  static Schedule alpha(double value);
  /// A constant epsilon in [0, 1].
  static Schedule epsilon(double value);
  /// `start` at episode 0 down to `end` at episode `episodes` and after, linearly or
  /// exponentially (start * (end/start)^(k/N), which needs end > 0); alpha 0 < end <= start <= 1,
  /// epsilon 0 <= end <= start <= 1, episodes > 0.
  static Schedule decaying(ScheduleOf of, double start, double end, std::uint64_t episodes,
                           ScheduleDecay decay);
  /// Alpha = max(1/n, floor) with n the visit count of the updated entry (n >= 1); floor in
  /// [0, 1].
  static Schedule visit_count(double floor = 0.0);
  /// `def` (as the loader filled it) as a schedule of `of`, made by the maker of its decay:
  /// std::invalid_argument naming the setting ("alpha_min must ...") when it is not one.
  static Schedule checked(ScheduleOf of, const Schedule& def);

  /// The value at `episode` for an entry now visited `visits` times (visits counts this update;
  /// only 1/n reads it).
  double at(std::uint64_t episode, std::uint64_t visits = 1) const;
  /// Whether at() depends on visit counts (the trainer then keeps counts).
  bool needs_visits() const { return decay == ScheduleDecay::Visits; }
  /// A one-line description, e.g. "0.5", "1/n (min 0.125)" or "0.5->0.25 exponential over 1000
  /// episodes" (values as learning::format_value writes them).
  std::string describe() const;
};

/// Throws std::invalid_argument("<name> must be in <range> (got <value>)") unless lo <= v <= hi
/// (lo < v when lo_open); NaN is always refused.
void check_range(std::string_view name, double value, double lo, double hi, bool lo_open = false);

/// The one range of a step size (every alpha: constant, a decay's start and floor, linear
/// SARSA(lambda)'s, a world file's `learning.alpha`): (0, 1].
struct AlphaRange {
  static constexpr double kLo = 0.0;  ///< excluded
  static constexpr double kHi = 1.0;  ///< included
};

/// The one rule of alpha 1/n (decay `visits`): it needs visit counts, which sarsa-lambda (linear
/// over tiles, or unit tiles over a table) does not keep. Why `algo` cannot take `alpha_decay`
/// ("sarsa-lambda keeps no visit counts: ..."), "" when it can.
std::string visits_refusal(Algorithm algo, ScheduleDecay alpha_decay);

/// check_range(name, alpha, AlphaRange): std::invalid_argument unless alpha is in (0, 1].
void check_alpha(std::string_view name, double alpha);

}  // namespace pitch::learning
