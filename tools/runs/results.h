// pitch run results as typed figures: what a finished training reports, one struct per
// experiment kind beside the figures every run has. JSON only at the run-directory boundary:
// to_json() is summary.json's content (docs/file_formats.md) and result_from_json() reads it
// back strictly.
#pragma once

#include <array>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include <nlohmann/json.hpp>

#include "agents/ball_finding_eval.h"
#include "agents/shoot_eval.h"
#include "worlds/world.h"

namespace pitch::runs {

/// The greedy rollout of a textbook gridworld after training.
struct GridworldResult {
  std::uint64_t greedy_steps = 0;  ///< decisions (cut after rows x cols x 4: it loops)
  bool greedy_success = false;     ///< the goal was reached
  double greedy_return = 0.0;
  std::vector<std::array<int, 2>> greedy_path;  ///< cells [row, col], the start first
  bool operator==(const GridworldResult&) const = default;
};

/// The greedy policy from K seeded random placements (`--placements K`): agents' one type.
using PlacementsResult = agents::GreedySummary;

/// Ball finding on the physics.
struct BallFindingResult {
  std::uint64_t faults = 0;
  double epoch_success_share = 1.0;  ///< movement epochs that reached their target cell
  std::optional<std::uint64_t> converged_episode;  ///< first episode with an optimal greedy path
  double physics_seconds = 0.0;
  /// Decisions of the greedy path from the fixed start to the ball; -1 when it does not get
  /// there (a loop, or the decision cap).
  std::int64_t greedy_steps = 0;
  bool greedy_success = false;
  bool greedy_optimal = false;
  /// The greedy path came back to a state it had visited: it would cycle for ever (values of
  /// barely tried actions still near their initial value). greedy_area_path ends at the revisit.
  bool greedy_loop = false;
  std::int64_t greedy_loop_length = 0;  ///< decisions in that cycle (0 without a loop)
  std::int64_t optimal_steps = 0;
  std::vector<std::int64_t> greedy_area_path;
  std::optional<PlacementsResult> placements;
  bool operator==(const BallFindingResult&) const = default;
};

/// One policy's evaluation episodes of a shooting run: agents' one type.
using ShotEvaluation = agents::ShootEvaluation;

/// Shooting against a scripted goalkeeper.
struct ShootResult {
  std::uint64_t training_goals = 0;
  std::uint64_t states = 0;  ///< of the shooting environment
  std::uint64_t possession_states = 0;
  ShotEvaluation greedy, random, scripted;  ///< on the same placements
  std::uint64_t eval_episodes = 0;
  bool operator==(const ShootResult&) const = default;
};

/// Mean figures of the evaluation episodes of team play (one home policy).
struct TeamFigures {
  double possession_ratio_home = 0.0;
  double possession_ratio_away = 0.0;
  double steal_ratio_home = 0.0;
  double steal_ratio_away = 0.0;
  double goals_home = 0.0;
  double goals_away = 0.0;
  double goal_difference = 0.0;  ///< goals_home - goals_away per episode
  double with_ball_share = 0.0;  ///< of the home learners' decisions
  bool operator==(const TeamFigures&) const = default;
};

/// One point of the training curve of team play.
struct CurvePoint {
  std::uint64_t episode = 0;
  TeamFigures figures;
  bool operator==(const CurvePoint&) const = default;
};

/// Team play (2v2, 3v3).
struct ConfrontationResult {
  std::string opponent;  ///< "scripted" or "learning-<algo>"
  std::uint64_t team_size = 0;
  std::uint64_t learners = 0;
  std::uint64_t physics_steps_per_epoch = 0;
  double physics_steps_per_second = 0.0;  ///< a wall-clock figure
  std::uint64_t eval_episodes = 0;
  std::vector<CurvePoint> curve;
  std::optional<TeamFigures> final_figures;  ///< the last curve point's (none without a curve)
  /// The baselines on the same evaluation kick-offs, written as <figure>_random and
  /// <figure>_scripted (present with final_figures): a random-action home team and the scripted
  /// team's behaviour on the home side; <figure>_chase: a home team whose learners always take
  /// action 0 (go for the ball, then with-ball action 0), absent in runs made before it existed.
  std::optional<TeamFigures> random_figures, scripted_figures, chase_figures;
  bool operator==(const ConfrontationResult&) const = default;
};

/// One keeper policy over the evaluation kick-offs of a keepaway run.
struct KeepawayPolicyFigures {
  std::uint64_t episodes = 0;
  double mean_duration = 0.0;  ///< summary.json's episode_duration_<policy>, s
  double sd_duration = 0.0;
  double mean_passes = 0.0;
  double taker_rate = 0.0;
  double out_rate = 0.0;
  bool operator==(const KeepawayPolicyFigures&) const = default;
};

/// Keepaway N v N-1 (the learned keepers against the study's benchmark policies).
struct KeepawayResult {
  std::uint64_t keepers = 0;
  std::uint64_t takers = 0;
  double simulated_hours = 0.0;  ///< of training play
  std::uint64_t weights = 0;     ///< tile-coding table size
  std::uint64_t eval_episodes = 0;
  /// On the same kick-offs: greedy learned, random, always hold, hand-coded.
  KeepawayPolicyFigures learned, random, hold, hand_coded;
  /// Hash of the evaluation kick-offs (agents::KeepawayEvaluation::kickoffs), the same for
  /// the four policies (summary.json's eval_kickoffs; 0 in files written before it).
  std::uint64_t kickoffs = 0;
  bool operator==(const KeepawayResult&) const = default;
};

/// Learned over benchmark mean duration on the same kick-offs (summary.json's
/// ratio_learned_<benchmark>); NaN when the benchmark's is not positive.
double keepaway_ratio(const KeepawayPolicyFigures& learned, const KeepawayPolicyFigures& benchmark);

/// The figures of one kind.
using KindResult = std::variant<GridworldResult, BallFindingResult, ShootResult,
                                ConfrontationResult, KeepawayResult>;

/// A finished training: what every run has, then its kind's figures.
struct RunResult {
  std::string world;
  std::string algo;
  std::uint64_t seed = 0;
  std::uint64_t episodes = 0;
  std::uint64_t entities = 0;
  std::uint64_t decisions = 0;  ///< of all entities
  std::uint64_t physics_steps = 0;
  std::uint64_t successes = 0;  ///< successful training episodes (entity 0)
  double wall_seconds = 0.0;
  double decisions_per_second = 0.0;
  std::uint64_t states = 0;
  std::uint64_t actions = 0;
  std::uint64_t table_bytes = 0;
  KindResult kind;
  bool operator==(const RunResult&) const = default;
};

/// summary.json's content.
nlohmann::json to_json(const RunResult& result);

/// Reads the figures every run has from a summary.json; InputError "<path>: /<key>: <why>" for
/// a missing or mistyped key (other keys are ignored). The kind's figures are read by its
/// KindResultType (runs::result_from_json in kinds.h reads both).
RunResult common_result_from_json(const nlohmann::json& summary, const std::filesystem::path& path);

/// Reads the figures of kind result R (an alternative of KindResult) from a summary.json into
/// `result.kind`, checked against the common figures already in `result`.
template <class R>
void read_kind_result(const nlohmann::json& summary, const std::filesystem::path& path,
                      RunResult& result);

/// The index of R among the alternatives of KindResult.
template <class R, std::size_t I = 0>
constexpr std::size_t kind_result_index() {
  static_assert(I < std::variant_size_v<KindResult>, "not a kind result");
  if constexpr (std::is_same_v<std::variant_alternative_t<I, KindResult>, R>)
    return I;
  else
    return kind_result_index<R, I + 1>();
}

/// One kind's result type: its alternative of KindResult and how summary.json gives it.
struct KindResultType {
  std::size_t index = std::variant_npos;  ///< npos: a kind without results (kind none)
  void (*read)(const nlohmann::json& summary, const std::filesystem::path& path,
               RunResult& result) = nullptr;
  /// A result of the kind with its optional figures present: the scalar figures its
  /// summary.json can hold (what a check may bound).
  KindResult (*example)() = nullptr;
};

/// KindResultType::example of R.
template <class R>
KindResult example_kind_result();

/// The KindResultType of R.
template <class R>
constexpr KindResultType kind_result_type() {
  return {kind_result_index<R>(), read_kind_result<R>, example_kind_result<R>};
}

/// A curve point as summary.json and checkpoints hold it.
nlohmann::json to_json(const CurvePoint& point);
/// Reads a curve point; InputError "<where>: /<key>: <why>".
CurvePoint curve_point_from_json(const nlohmann::json& point, const std::string& where);

}  // namespace pitch::runs
