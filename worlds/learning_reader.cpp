// Reads and checks the `learning` and `training` sections.
#include "worlds/section_readers.h"

#include "learning/learner_defaults.h"

namespace pitch::worlds {
namespace {

/// A number, or {start, end, decay, episodes}; `alpha` also takes `visits` (1/n) as decay.
void read_schedule(MapReader& parent, std::string_view key, learning::Schedule& def, Range range,
                   bool allow_visits) {
  using learning::ScheduleDecay;
  const Value* v = parent.raw(key);
  if (!v) return;
  if (!v->is_map()) {
    if (allow_visits && v->is_scalar() && v->scalar == learning::to_string(ScheduleDecay::Visits)) {
      def = {ScheduleDecay::Visits, 1.0, 0.0, 1};
      return;
    }
    def.start = def.end = parent.number(key, def.start, range);
    def.decay = ScheduleDecay::Constant;
    return;
  }
  MapReader s = parent.child(key);
  def.decay =
      s.choice("decay", ScheduleDecay::Exponential,
               allow_visits ? learning::alpha_decay_names() : learning::epsilon_decay_names());
  const bool visits = def.decay == ScheduleDecay::Visits;
  def.start = s.number("start", visits ? 1.0 : def.start, range);
  def.end = s.number("end", visits ? 0.0 : def.start, kUnit);
  def.episodes = static_cast<std::uint64_t>(
      s.integer("episodes", static_cast<std::int64_t>(def.episodes), 1, 1'000'000'000));
  if (learning::decays(def.decay) && def.end > def.start)
    throw ConfigError(s.mark_of("end"), s.path_of("end"), "a decay must not grow: end > start");
  if (def.decay == ScheduleDecay::Exponential && def.end <= 0.0)
    throw ConfigError(s.mark_of("end"), s.path_of("end"), "an exponential decay needs end > 0");
  s.finish();
}

}  // namespace

void read_learning(MapReader& r, LearningDef& def) {
  def.algo = r.choice("algo", def.algo, learning::algorithm_names());
  constexpr Range kAlpha{learning::AlphaRange::kLo, learning::AlphaRange::kHi, true, false};
  read_schedule(r, "alpha", def.alpha, kAlpha, true);
  def.gamma = r.number("gamma", def.gamma, kUnit);
  read_schedule(r, "epsilon", def.epsilon, kUnit, false);
  def.entities = r.integer("entities", def.entities, 1, 64);
  def.beta = r.number("beta", def.beta, kNonNegative);
  def.lambda = r.number("lambda", def.lambda, kUnit);
  def.table = r.choice("table", def.table, learning::table_kind_names());
  // Tables hold float32: a larger initial value would be infinite.
  def.initial_q = r.number("initial_q", def.initial_q, {-3.0e38, 3.0e38, false, false});
  def.max_table_mb = r.integer("max_table_mb", def.max_table_mb, 1, 1 << 20);
}

void read_training(MapReader& r, TrainingDef& def) {
  def.episodes = r.integer("episodes", def.episodes, 1, learning::kMaxEpisodes);
  def.checkpoint_every =
      r.integer("checkpoint_every", def.checkpoint_every, 0, learning::kMaxEpisodes);
}

}  // namespace pitch::worlds
