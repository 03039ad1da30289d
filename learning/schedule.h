// pitch::learning: exploration (epsilon) and step-size (alpha) schedules, pure functions of the
// episode index (and, for 1/n, the visit count), so a trainer's position is just its episode.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>

#include "learning/algorithm.h"
#include "learning/names.h"

namespace pitch::learning {

/// How a decaying schedule goes from its start value to its floor.
enum class Decay { Linear, Exponential };

/// How a schedule setting changes over training, as a world file's `decay` names it: held
/// constant, decaying linearly or exponentially, or (alpha only) 1/n by visit count.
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
/// The Decay of a linear or exponential schedule decay; nullopt for constant and visits.
std::optional<Decay> decay_shape(ScheduleDecay decay);

/// "linear" / "exponential" (the names of kScheduleDecayNames).
std::string_view to_string(Decay decay);
/// Parses "linear" / "exponential"; throws std::invalid_argument naming the accepted values.
Decay decay_from_string(std::string_view name);

/// Epsilon per episode: constant, or "hybrid greedy" decay from eps0 to eps_min over N episodes.
class EpsilonSchedule {
 public:
  friend bool operator==(const EpsilonSchedule&, const EpsilonSchedule&) = default;
  /// Kind of schedule.
  enum class Kind { Constant, Decaying };

  /// Constant epsilon in [0, 1].
  static EpsilonSchedule constant(double epsilon);
  /// eps0 at episode 0 down to eps_min at episode `episodes` and after (linear, or exponential
  /// eps0 * (eps_min/eps0)^(k/N), which needs eps_min > 0); 0 <= eps_min <= eps0 <= 1, episodes >
  /// 0.
  static EpsilonSchedule decaying(double eps0, double eps_min, std::uint64_t episodes, Decay decay);

  /// Epsilon for 0-based episode `episode`.
  double at(std::uint64_t episode) const;
  /// Kind of schedule.
  Kind kind() const { return kind_; }
  /// Start value.
  double start() const { return start_; }
  /// Floor value (== start() when constant).
  double floor() const { return floor_; }
  /// Episodes over which it decays (0 when constant).
  std::uint64_t episodes() const { return episodes_; }
  /// Decay shape (Linear when constant).
  Decay decay() const { return decay_; }
  /// A one-line description, e.g. "0.1" or "0.5->0.01 exponential over 1000 episodes".
  std::string describe() const;

 private:
  EpsilonSchedule() = default;
  Kind kind_ = Kind::Constant;
  double start_ = 0.1, floor_ = 0.1;
  std::uint64_t episodes_ = 0;
  Decay decay_ = Decay::Linear;
};

/// Alpha per update: constant, 1/n(s,a) by visit count, or decaying per episode.
class AlphaSchedule {
 public:
  friend bool operator==(const AlphaSchedule&, const AlphaSchedule&) = default;
  /// Kind of schedule.
  enum class Kind { Constant, VisitCount, Decaying };

  /// Constant alpha in (0, 1].
  static AlphaSchedule constant(double alpha);
  /// alpha = max(1/n, alpha_min) with n the visit count of the updated entry (n >= 1);
  /// alpha_min in [0, 1].
  static AlphaSchedule visit_count(double alpha_min = 0.0);
  /// alpha0 at episode 0 down to alpha_min at episode `episodes` (linear or exponential);
  /// 0 < alpha_min <= alpha0 <= 1, episodes > 0.
  static AlphaSchedule decaying(double alpha0, double alpha_min, std::uint64_t episodes,
                                Decay decay);

  /// Alpha at `episode` for an entry now visited `visits` times (visits counts this update).
  double at(std::uint64_t episode, std::uint64_t visits = 1) const;
  /// Whether at() depends on visit counts (the trainer then keeps counts).
  bool needs_visits() const { return kind_ == Kind::VisitCount; }
  /// Kind of schedule.
  Kind kind() const { return kind_; }
  /// Start value (1 for VisitCount).
  double start() const { return start_; }
  /// Floor value.
  double floor() const { return floor_; }
  /// Episodes over which it decays (0 unless Decaying).
  std::uint64_t episodes() const { return episodes_; }
  /// Decay shape.
  Decay decay() const { return decay_; }
  /// A one-line description.
  std::string describe() const;

 private:
  AlphaSchedule() = default;
  Kind kind_ = Kind::Constant;
  double start_ = 0.5, floor_ = 0.5;
  std::uint64_t episodes_ = 0;
  Decay decay_ = Decay::Linear;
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
