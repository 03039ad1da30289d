#include "worlds/key_use.h"

#include <algorithm>
#include <functional>
#include <string>
#include <utility>
#include <vector>

#include "worlds/config_error.h"
#include "worlds/kind_table.h"
#include "worlds/map_reader.h"

namespace pitch::worlds {
namespace {

/// Why `key` does not apply to `w`, or "" when it does (null: never on its own).
struct Rule {
  const char* path;
  std::function<std::string(const World& w)> unused;
};

bool shares(learning::Algorithm algo) {
  return algo == learning::Algorithm::OptimizedSarsa;
}

/// "only optimized-sarsa " (the algorithm that shares experience).
std::string only_sharing() {
  return "only " + std::string(learning::to_string(learning::Algorithm::OptimizedSarsa)) + " ";
}

/// A rule of its own per key, after the kind's objection (KindEntry::unused_key); null: the
/// kind's alone.
const std::vector<Rule>& rules() {
  static const std::vector<Rule> r = {
      {"learning.entities",
       [](const World& w) -> std::string {
         if (!shares(w.learning.algo))
           return "not used by " + algo_text(w) + " (" + only_sharing() + "runs entities)";
         return "";
       }},
      {"learning.beta",
       [](const World& w) -> std::string {
         const bool opponent_shares =
             w.confrontation.opponent_learns && shares(w.confrontation.opponent_algo);
         if (shares(w.learning.algo) || opponent_shares) return "";
         return "not used by " + algo_text(w) + " (" + only_sharing() + "shares experience)";
       }},
      {"experiment.opponent.algo",
       [](const World& w) -> std::string {
         return w.confrontation.opponent_learns
                    ? ""
                    : "not used by a scripted opponent (experiment.opponent.kind: learning)";
       }},
      {"experiment.opponent.skill",
       [](const World& w) -> std::string {
         return w.confrontation.opponent_learns ? "not used by a learning opponent" : "";
       }},
      {"ball.position", nullptr},
      {"referee.reset_on_goal", nullptr},
      {"noise.kickoff_jitter", nullptr},
      {"learning.lambda",
       [](const World& w) -> std::string {
         return w.learning.algo == learning::Algorithm::SarsaLambda
                    ? ""
                    : "not used by " + algo_text(w) + " (only sarsa-lambda has traces)";
       }},
      {"learning.table",
       [](const World& w) -> std::string {
         if (w.learning.algo != learning::Algorithm::SarsaLambda) return "";
         return "not used by " + algo_text(w) +
                " (its unit-tile weights are one dense vector of every (state, action), and "
                "its q.qtable is dense)";
       }},
      {"learning.max_table_mb", nullptr},
      {"experiment.pass_arrival_speed",
       [](const World& w) -> std::string {
         return w.keepaway.pass == agents::KeepawayPassStyle::kDribbler
                    ? ""
                    : "not used by experiment.pass 'walk-round' (its kick gives pass_speed)";
       }},
      {"evaluation.placements",
       [](const World& w) -> std::string {
         // After the kind's objection (gridworld: gridworld_unused_key).
         return kind_entry(w).read == nullptr
                    ? "not used by a world without an experiment (nothing is evaluated)"
                    : "";
       }},
      // Issue 24: the linear team learners' keys (confrontation_unused_key; keepaway always
      // uses its own).
      {"experiment.tiles", nullptr},
      {"experiment.learners", nullptr},
      {"experiment.opponent.keeper",
       [](const World& w) -> std::string {
         return w.confrontation.opponent_learns ? "not used by a learning opponent" : "";
       }},
  };
  return r;
}

/// The node at dotted `path` and the mark of its key, or null.
const Value* find_path(const Value& root, const std::string& path, Mark& key_mark) {
  const Value* v = &root;
  std::size_t start = 0;
  while (v != nullptr) {
    const std::size_t dot = path.find('.', start);
    const std::string key = path.substr(start, dot == std::string::npos ? dot : dot - start);
    if (!v->is_map()) return nullptr;
    const int i = v->index_of(key);
    if (i < 0) return nullptr;
    key_mark = v->key_marks.size() > static_cast<std::size_t>(i) ? v->key_marks[i] : v->mark;
    v = &v->map[static_cast<std::size_t>(i)].second;
    if (dot == std::string::npos) return v;
    start = dot + 1;
  }
  return nullptr;
}

/// The sections of the physics world, unused by a world without physics (gridworld).
constexpr const char* kPhysicsSections[] = {"physics", "field",   "ball", "robot",
                                            "teams",   "referee", "noise"};

/// Where a robot's dribbler (robot.dribbler, teams.<team>.robots.<i>.dribbler), or the
/// `suffix` key inside it (".enabled"), is written in `tree`: its mark and key path, the shared
/// robot section first. Nothing found: an empty path.
std::pair<Mark, std::string> find_dribbler_key(const Value& tree, const std::string& suffix) {
  Mark mark;
  if (find_path(tree, "robot.dribbler" + suffix, mark)) return {mark, "robot.dribbler" + suffix};
  for (const char* team : {"home", "away"}) {
    const std::string robots = std::string("teams.") + team + ".robots";
    const Value* list = find_path(tree, robots, mark);
    if (!list || list->kind != Value::Kind::kSeq) continue;
    for (std::size_t i = 0; i < list->seq.size(); ++i)
      if (find_path(list->seq[i], "dribbler" + suffix, mark))
        return {mark, robots + "." + std::to_string(i) + ".dribbler" + suffix};
  }
  return {Mark{}, ""};
}

/// Issue 24: only team play and keepaway's dribbler pass spin a dribbler; where the kind says
/// it would do nothing (KindEntry::unused_key of "robot.dribbler"), a robot's `dribbler`
/// (robot.dribbler, teams.<team>.robots.<i>.dribbler) is refused at its place; where the kind
/// sets the dribblers on and off itself (its unused_key of "robot.dribbler.enabled": keepaway's
/// dribbler pass), a written `enabled` is refused the same way.
void refuse_unused_dribbler(const Value& tree, const World& world) {
  const KindEntry& kind = kind_entry(world);
  if (!kind.unused_key) return;
  for (const char* suffix : {"", ".enabled"}) {
    // The kind's objection (a gridworld refuses the whole robot section as it is).
    const std::string why = kind.unused_key(world, std::string("robot.dribbler") + suffix);
    if (why.empty()) continue;
    const auto [mark, path] = find_dribbler_key(tree, suffix);
    if (!path.empty()) throw ConfigError(mark, path, why);
  }
}

}  // namespace

void refuse_unused_keys(const Value& tree, const World& world) {
  Mark mark;
  const KindEntry& kind = kind_entry(world);
  if (!kind.physics)
    for (const char* section : kPhysicsSections)
      if (find_path(tree, section, mark))
        throw ConfigError(mark, section, not_used_by_kind(world, "a gridworld has no physics"));
  refuse_unused_dribbler(tree, world);
  for (const Rule& rule : rules()) {
    if (!find_path(tree, rule.path, mark)) continue;
    std::string why = kind.unused_key ? kind.unused_key(world, rule.path) : "";
    if (why.empty() && rule.unused) why = rule.unused(world);
    if (!why.empty()) throw ConfigError(mark, rule.path, why);
  }
}

std::vector<std::string> accepted_key_paths(const std::string& path,
                                            const std::vector<Override>& overrides) {
  KeyPathRecorder recorder;
  load_world_labelled(path, overrides);
  auto in = [](const std::vector<std::string>& list, const std::string& p) {
    return std::find(list.begin(), list.end(), p) != list.end();
  };
  // A key only asked about (`has`) is a key unless it is a section (`if has("experiment")`).
  std::vector<std::string> keys = recorder.values;
  for (const std::string& p : recorder.probes)
    if (!in(keys, p) && !in(recorder.sections, p)) keys.push_back(p);
  return keys;
}

}  // namespace pitch::worlds
