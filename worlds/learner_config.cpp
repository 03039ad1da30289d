#include "worlds/learner_config.h"

namespace pitch::worlds {

learning::LearnerConfig to_learner_config(const LearningDef& def) {
  using learning::ScheduleDecay;
  learning::LearnerConfig c;
  c.algo = def.algo;
  const ScheduleDef& a = def.alpha;
  if (a.decay == ScheduleDecay::Constant)
    c.alpha = learning::AlphaSchedule::constant(a.start);
  else if (a.decay == ScheduleDecay::Visits)
    c.alpha = learning::AlphaSchedule::visit_count(a.end);
  else
    c.alpha =
        learning::AlphaSchedule::decaying(a.start, a.end, static_cast<std::uint64_t>(a.episodes),
                                          learning::decay_shape(a.decay).value());
  c.gamma = def.gamma;
  const ScheduleDef& e = def.epsilon;
  if (e.decay == ScheduleDecay::Constant)
    c.epsilon = learning::EpsilonSchedule::constant(e.start);
  else
    c.epsilon =
        learning::EpsilonSchedule::decaying(e.start, e.end, static_cast<std::uint64_t>(e.episodes),
                                            learning::decay_shape(e.decay).value());
  c.entities = static_cast<int>(def.entities);
  c.beta = def.beta;
  c.lambda = def.lambda;
  c.table = def.table;
  c.initial_q = static_cast<float>(def.initial_q);
  c.max_table_bytes = static_cast<std::uint64_t>(def.max_table_mb) << 20;
  return c;
}

}  // namespace pitch::worlds
