#include "tools/runs/results.h"

#include <cmath>
#include <limits>

#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"

namespace pitch::runs {
namespace {

using nlohmann::json;

/// Strict reads of the keys of one JSON object, every refusal "<where>: <pointer>/<key>: <why>".
class Fields {
 public:
  Fields(const json& object, std::string where, std::string pointer = "")
      : j_(object), where_(std::move(where)), pointer_(std::move(pointer)) {
    if (!j_.is_object()) fail("", "must be a JSON object");
  }

  const json& at(const std::string& key) const {
    if (!j_.contains(key)) fail(key, "missing");
    return j_[key];
  }
  bool has(const std::string& key) const { return j_.contains(key); }

  std::uint64_t unsigned_(const std::string& key) const {
    const json& v = at(key);
    if (!(v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0)))
      fail(key, "must be a non-negative integer");
    return v.get<std::uint64_t>();
  }
  std::int64_t integer(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_number_integer() ||
        (v.is_number_unsigned() &&
         v.get<std::uint64_t>() >
             static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())))
      fail(key, "must be an integer");
    return v.get<std::int64_t>();
  }
  double number(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_number()) fail(key, "must be a number");
    return v.get<double>();
  }
  bool boolean(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_boolean()) fail(key, "must be true or false");
    return v.get<bool>();
  }
  std::string string(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_string()) fail(key, "must be a string");
    return v.get<std::string>();
  }
  const json& array(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_array()) fail(key, "must be a list");
    return v;
  }
  /// The fields of an object under `key`.
  Fields object(const std::string& key) const {
    const json& v = at(key);
    if (!v.is_object()) fail(key, "must be an object");
    return Fields(v, where_, pointer_ + "/" + key);
  }
  /// The pointer of `key` for messages of the caller's own checks.
  [[noreturn]] void fail(const std::string& key, const std::string& why) const {
    const std::string p = key.empty() ? pointer_ : pointer_ + "/" + key;
    throw InputError(where_ + (p.empty() ? "" : ": " + p) + ": " + why);
  }

 private:
  const json& j_;
  std::string where_;
  std::string pointer_;
};

json figures_json(const TeamFigures& f) {
  return {{"possession_ratio_home", f.possession_ratio_home},
          {"possession_ratio_away", f.possession_ratio_away},
          {"steal_ratio_home", f.steal_ratio_home},
          {"steal_ratio_away", f.steal_ratio_away},
          {"goals_home", f.goals_home},
          {"goals_away", f.goals_away},
          {"goal_difference", f.goal_difference},
          {"with_ball_share", f.with_ball_share}};
}

TeamFigures figures_of(const Fields& f, const std::string& suffix = "") {
  TeamFigures t;
  t.possession_ratio_home = f.number("possession_ratio_home" + suffix);
  t.possession_ratio_away = f.number("possession_ratio_away" + suffix);
  t.steal_ratio_home = f.number("steal_ratio_home" + suffix);
  t.steal_ratio_away = f.number("steal_ratio_away" + suffix);
  t.goals_home = f.number("goals_home" + suffix);
  t.goals_away = f.number("goals_away" + suffix);
  t.goal_difference = f.number("goal_difference" + suffix);
  t.with_ball_share = f.number("with_ball_share" + suffix);
  return t;
}

CurvePoint point_of(const Fields& f) {
  return {f.unsigned_("episode"), figures_of(f)};
}

void put(json& s, const GridworldResult& r) {
  json cells = json::array();
  for (const auto& c : r.greedy_path) cells.push_back({c[0], c[1]});
  s["greedy_steps"] = r.greedy_steps;
  s["greedy_success"] = r.greedy_success;
  s["greedy_return"] = r.greedy_return;
  s["greedy_path"] = cells;
}

void put(json& s, const BallFindingResult& r) {
  s["faults"] = r.faults;
  s["epoch_success_share"] = r.epoch_success_share;
  s["converged_episode"] = r.converged_episode ? json(*r.converged_episode) : json(nullptr);
  s["physics_seconds"] = r.physics_seconds;
  s["greedy_steps"] = r.greedy_steps;
  s["greedy_success"] = r.greedy_success;
  s["greedy_optimal"] = r.greedy_optimal;
  s["greedy_loop"] = r.greedy_loop;
  s["greedy_loop_length"] = r.greedy_loop_length;
  s["optimal_steps"] = r.optimal_steps;
  s["greedy_area_path"] = r.greedy_area_path;
  if (r.placements) {
    const PlacementsResult& p = *r.placements;
    s["placements"] = {{"runs", p.runs},
                       {"success_rate", p.success_rate},
                       {"optimal_rate", p.optimal_rate},
                       {"mean_steps", p.mean_steps},
                       {"mean_optimal_steps", p.mean_optimal_steps},
                       {"mean_excess_steps", p.mean_excess_steps}};
  }
}

void put(json& s, const ShootResult& r) {
  s["training_goals"] = r.training_goals;
  s["states"] = r.states;
  s["possession_states"] = r.possession_states;
  const auto eval = [&](const char* name, const ShotEvaluation& e) {
    s[std::string("goal_rate_") + name] = e.goal_rate;
    s[std::string("eval_") + name] = {
        {"episodes", e.episodes},     {"goals", e.goals},
        {"saves", e.saves},           {"timeouts", e.timeouts},
        {"mean_shots", e.mean_shots}, {"mean_time_to_goal", e.mean_time_to_goal}};
  };
  eval("greedy", r.greedy);
  eval("random", r.random);
  eval("scripted", r.scripted);
  s["eval_episodes"] = r.eval_episodes;
}

void put(json& s, const ConfrontationResult& r) {
  s["opponent"] = r.opponent;
  s["team_size"] = r.team_size;
  s["learners"] = r.learners;
  s["physics_steps_per_epoch"] = r.physics_steps_per_epoch;
  s["physics_steps_per_second"] = r.physics_steps_per_second;
  s["eval_episodes"] = r.eval_episodes;
  json curve = json::array();
  for (const auto& p : r.curve) curve.push_back(to_json(p));
  s["curve"] = curve;
  if (r.final_figures) {
    const json finals = figures_json(*r.final_figures);
    for (const auto& [k, v] : finals.items()) s[k] = v;
  }
  const auto baseline = [&](const std::optional<TeamFigures>& b, const std::string& suffix) {
    if (!b) return;
    const json figures = figures_json(*b);
    for (const auto& [k, v] : figures.items()) s[k + suffix] = v;
  };
  baseline(r.random_figures, "_random");
  baseline(r.scripted_figures, "_scripted");
  baseline(r.chase_figures, "_chase");
}

constexpr const char* kKeepawayPolicies[] = {"learned", "random", "hold", "hand_coded"};

void put(json& s, const KeepawayResult& r) {
  s["keepers"] = r.keepers;
  s["takers"] = r.takers;
  s["simulated_hours"] = r.simulated_hours;
  s["weights"] = r.weights;
  s["eval_episodes"] = r.eval_episodes;
  const KeepawayPolicyFigures* all[] = {&r.learned, &r.random, &r.hold, &r.hand_coded};
  for (int i = 0; i < 4; ++i) {
    const KeepawayPolicyFigures& e = *all[i];
    const std::string name = kKeepawayPolicies[i];
    s["episode_duration_" + name] = e.mean_duration;
    s["eval_" + name] = {{"episodes", e.episodes},
                         {"sd_duration", e.sd_duration},
                         {"mean_passes", e.mean_passes},
                         {"taker_rate", e.taker_rate},
                         {"out_rate", e.out_rate}};
  }
  // The study's comparison is the ratio on one platform, from the same kick-offs.
  s["eval_kickoffs"] = hex64(r.kickoffs);
  const auto ratio = [&](const char* key, const KeepawayPolicyFigures& b) {
    const double x = keepaway_ratio(r.learned, b);
    if (std::isfinite(x)) s[key] = x;
  };
  ratio("ratio_learned_hand_coded", r.hand_coded);
  ratio("ratio_learned_random", r.random);
  ratio("ratio_learned_hold", r.hold);
}

GridworldResult gridworld_of(const Fields& f) {
  GridworldResult r;
  r.greedy_steps = f.unsigned_("greedy_steps");
  r.greedy_success = f.boolean("greedy_success");
  r.greedy_return = f.number("greedy_return");
  const json& path = f.array("greedy_path");
  for (std::size_t i = 0; i < path.size(); ++i) {
    const json& c = path[i];
    if (!c.is_array() || c.size() != 2 || !c[0].is_number_integer() || !c[1].is_number_integer() ||
        c[0].get<std::int64_t>() != c[0].get<int>() || c[1].get<std::int64_t>() != c[1].get<int>())
      f.fail("greedy_path/" + std::to_string(i), "must be a [row, col] pair of integers");
    r.greedy_path.push_back({c[0].get<int>(), c[1].get<int>()});
  }
  return r;
}

BallFindingResult ball_finding_of(const Fields& f) {
  BallFindingResult r;
  r.faults = f.unsigned_("faults");
  r.epoch_success_share = f.number("epoch_success_share");
  if (!f.at("converged_episode").is_null()) r.converged_episode = f.unsigned_("converged_episode");
  r.physics_seconds = f.number("physics_seconds");
  r.greedy_steps = f.integer("greedy_steps");
  r.greedy_success = f.boolean("greedy_success");
  r.greedy_optimal = f.boolean("greedy_optimal");
  r.greedy_loop = f.boolean("greedy_loop");
  r.greedy_loop_length = f.integer("greedy_loop_length");
  r.optimal_steps = f.integer("optimal_steps");
  const json& path = f.array("greedy_area_path");
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (!path[i].is_number_integer())
      f.fail("greedy_area_path/" + std::to_string(i), "must be an integer");
    r.greedy_area_path.push_back(path[i].get<std::int64_t>());
  }
  if (f.has("placements")) {
    const Fields p = f.object("placements");
    PlacementsResult s;
    s.runs = p.unsigned_("runs");
    s.success_rate = p.number("success_rate");
    s.optimal_rate = p.number("optimal_rate");
    s.mean_steps = p.number("mean_steps");
    s.mean_optimal_steps = p.number("mean_optimal_steps");
    s.mean_excess_steps = p.number("mean_excess_steps");
    r.placements = s;
  }
  return r;
}

ShootResult shoot_of(const Fields& f) {
  ShootResult r;
  r.training_goals = f.unsigned_("training_goals");
  r.states = f.unsigned_("states");
  r.possession_states = f.unsigned_("possession_states");
  const auto eval = [&](const std::string& name) {
    ShotEvaluation e;
    e.goal_rate = f.number("goal_rate_" + name);
    const Fields o = f.object("eval_" + name);
    e.episodes = o.unsigned_("episodes");
    e.goals = o.unsigned_("goals");
    e.saves = o.unsigned_("saves");
    e.timeouts = o.unsigned_("timeouts");
    e.mean_shots = o.number("mean_shots");
    e.mean_time_to_goal = o.number("mean_time_to_goal");
    return e;
  };
  r.greedy = eval("greedy");
  r.random = eval("random");
  r.scripted = eval("scripted");
  r.eval_episodes = f.unsigned_("eval_episodes");
  return r;
}

ConfrontationResult confrontation_of(const Fields& f, const std::string& where) {
  ConfrontationResult r;
  r.opponent = f.string("opponent");
  r.team_size = f.unsigned_("team_size");
  r.learners = f.unsigned_("learners");
  r.physics_steps_per_epoch = f.unsigned_("physics_steps_per_epoch");
  r.physics_steps_per_second = f.number("physics_steps_per_second");
  r.eval_episodes = f.unsigned_("eval_episodes");
  const json& curve = f.array("curve");
  for (std::size_t i = 0; i < curve.size(); ++i)
    r.curve.push_back(point_of(Fields(curve[i], where, "/curve/" + std::to_string(i))));
  if (!r.curve.empty()) {
    r.final_figures = figures_of(f);
    r.random_figures = figures_of(f, "_random");
    r.scripted_figures = figures_of(f, "_scripted");
    if (f.has("goal_difference_chase")) r.chase_figures = figures_of(f, "_chase");
  }
  return r;
}

KeepawayResult keepaway_of(const Fields& f) {
  KeepawayResult r;
  r.keepers = f.unsigned_("keepers");
  r.takers = f.unsigned_("takers");
  r.simulated_hours = f.number("simulated_hours");
  r.weights = f.unsigned_("weights");
  r.eval_episodes = f.unsigned_("eval_episodes");
  KeepawayPolicyFigures* all[] = {&r.learned, &r.random, &r.hold, &r.hand_coded};
  for (int i = 0; i < 4; ++i) {
    const std::string name = kKeepawayPolicies[i];
    KeepawayPolicyFigures& e = *all[i];
    e.mean_duration = f.number("episode_duration_" + name);
    const Fields o = f.object("eval_" + name);
    e.episodes = o.unsigned_("episodes");
    e.sd_duration = o.number("sd_duration");
    e.mean_passes = o.number("mean_passes");
    e.taker_rate = o.number("taker_rate");
    e.out_rate = o.number("out_rate");
  }
  if (f.has("eval_kickoffs")) {
    const json& k = f.at("eval_kickoffs");
    const std::optional<std::uint64_t> h =
        k.is_string() ? parse_hex64(k.get<std::string>()) : std::nullopt;
    if (!h) f.fail("eval_kickoffs", "must be 16 hex digits");
    r.kickoffs = *h;
  }
  return r;
}

// The example of each kind result (KindResultType::example): every optional figure present.
GridworldResult example_of(GridworldResult*) {
  return {};
}
BallFindingResult example_of(BallFindingResult*) {
  BallFindingResult b;
  b.converged_episode = 1;
  return b;
}
ShootResult example_of(ShootResult*) {
  return {};
}
ConfrontationResult example_of(ConfrontationResult*) {
  ConfrontationResult t;
  t.final_figures = t.random_figures = t.scripted_figures = TeamFigures{};
  return t;
}
KeepawayResult example_of(KeepawayResult*) {
  return {};
}

// One reader per kind result, chosen by read_kind_result<R> (the pointer only selects).
GridworldResult result_of(const Fields& f, const std::string&, std::uint64_t, GridworldResult*) {
  return gridworld_of(f);
}
BallFindingResult result_of(const Fields& f, const std::string&, std::uint64_t episodes,
                            BallFindingResult*) {
  BallFindingResult r = ball_finding_of(f);
  if (const auto c = r.converged_episode; c && !(*c >= 1 && *c <= episodes))
    f.fail("converged_episode", "must be between 1 and /episodes");
  return r;
}
ShootResult result_of(const Fields& f, const std::string&, std::uint64_t, ShootResult*) {
  return shoot_of(f);
}
ConfrontationResult result_of(const Fields& f, const std::string& where, std::uint64_t,
                              ConfrontationResult*) {
  return confrontation_of(f, where);
}
KeepawayResult result_of(const Fields& f, const std::string&, std::uint64_t, KeepawayResult*) {
  return keepaway_of(f);
}

}  // namespace

double keepaway_ratio(const KeepawayPolicyFigures& learned,
                      const KeepawayPolicyFigures& benchmark) {
  return benchmark.mean_duration > 0 ? learned.mean_duration / benchmark.mean_duration
                                     : std::numeric_limits<double>::quiet_NaN();
}

nlohmann::json to_json(const RunResult& r) {
  json s = {{"world", r.world},
            {"algo", r.algo},
            {"seed", r.seed},
            {"episodes", r.episodes},
            {"entities", r.entities},
            {"decisions", r.decisions},
            {"physics_steps", r.physics_steps},
            {"successes", r.successes},
            {"wall_seconds", r.wall_seconds},
            {"decisions_per_second", r.decisions_per_second},
            {"states", r.states},
            {"actions", r.actions},
            {"table_bytes", r.table_bytes}};
  std::visit([&](const auto& k) { put(s, k); }, r.kind);
  return s;
}

RunResult common_result_from_json(const nlohmann::json& summary,
                                  const std::filesystem::path& path) {
  const std::string where = path.string();
  const Fields f(summary, where);
  RunResult r;
  r.world = f.string("world");
  r.algo = f.string("algo");
  r.seed = f.unsigned_("seed");
  r.episodes = f.unsigned_("episodes");
  r.entities = f.unsigned_("entities");
  r.decisions = f.unsigned_("decisions");
  r.physics_steps = f.unsigned_("physics_steps");
  r.successes = f.unsigned_("successes");
  r.wall_seconds = f.number("wall_seconds");
  r.decisions_per_second = f.number("decisions_per_second");
  r.states = f.unsigned_("states");
  r.actions = f.unsigned_("actions");
  r.table_bytes = f.unsigned_("table_bytes");
  if (r.successes > r.episodes) f.fail("successes", "more than /episodes");
  return r;
}

template <class R>
void read_kind_result(const nlohmann::json& summary, const std::filesystem::path& path,
                      RunResult& result) {
  const std::string where = path.string();
  const Fields f(summary, where);
  result.kind = result_of(f, where, result.episodes, static_cast<R*>(nullptr));
}

template <class R>
KindResult example_kind_result() {
  return example_of(static_cast<R*>(nullptr));
}

template KindResult example_kind_result<GridworldResult>();
template KindResult example_kind_result<BallFindingResult>();
template KindResult example_kind_result<ShootResult>();
template KindResult example_kind_result<ConfrontationResult>();
template KindResult example_kind_result<KeepawayResult>();

template void read_kind_result<GridworldResult>(const json&, const std::filesystem::path&,
                                                RunResult&);
template void read_kind_result<BallFindingResult>(const json&, const std::filesystem::path&,
                                                  RunResult&);
template void read_kind_result<ShootResult>(const json&, const std::filesystem::path&, RunResult&);
template void read_kind_result<ConfrontationResult>(const json&, const std::filesystem::path&,
                                                    RunResult&);
template void read_kind_result<KeepawayResult>(const json&, const std::filesystem::path&,
                                               RunResult&);

nlohmann::json to_json(const CurvePoint& p) {
  json j = figures_json(p.figures);
  j["episode"] = p.episode;
  return j;
}

CurvePoint curve_point_from_json(const nlohmann::json& point, const std::string& where) {
  return point_of(Fields(point, where));
}

}  // namespace pitch::runs
