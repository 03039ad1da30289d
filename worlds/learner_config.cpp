#include "worlds/learner_config.h"

namespace pitch::worlds {
namespace {

learning::Decay decay_of(const std::string& name) {
  return name == "linear" ? learning::Decay::Linear : learning::Decay::Exponential;
}

}  // namespace

learning::LearnerConfig to_learner_config(const LearningDef& def) {
  learning::LearnerConfig c;
  c.algo = learning::algorithm_from_string(def.algo);
  if (def.alpha.decay == "constant")
    c.alpha = learning::AlphaSchedule::constant(def.alpha.start);
  else if (def.alpha.decay == "visits")
    c.alpha = learning::AlphaSchedule::visit_count(def.alpha.end);
  else
    c.alpha = learning::AlphaSchedule::decaying(def.alpha.start, def.alpha.end,
                                                static_cast<std::uint64_t>(def.alpha.episodes),
                                                decay_of(def.alpha.decay));
  c.gamma = def.gamma;
  if (def.epsilon.decay == "constant")
    c.epsilon = learning::EpsilonSchedule::constant(def.epsilon.start);
  else
    c.epsilon = learning::EpsilonSchedule::decaying(
        def.epsilon.start, def.epsilon.end, static_cast<std::uint64_t>(def.epsilon.episodes),
        decay_of(def.epsilon.decay));
  c.entities = static_cast<int>(def.entities);
  c.beta = def.beta;
  c.table = learning::table_kind_from_string(def.table);
  c.initial_q = static_cast<float>(def.initial_q);
  c.max_table_bytes = static_cast<std::uint64_t>(def.max_table_mb) << 20;
  return c;
}

}  // namespace pitch::worlds
