#include "worlds/learner_config.h"

namespace pitch::worlds {

learning::LearnerConfig to_learner_config(const LearningDef& def) {
  learning::LearnerConfig c;
  c.algo = def.algo;
  c.alpha = learning::Schedule::checked(learning::ScheduleOf::Alpha, def.alpha);
  c.gamma = def.gamma;
  c.epsilon = learning::Schedule::checked(learning::ScheduleOf::Epsilon, def.epsilon);
  c.entities = static_cast<int>(def.entities);
  c.beta = def.beta;
  c.lambda = def.lambda;
  c.table = def.table;
  c.initial_q = static_cast<float>(def.initial_q);
  c.max_table_bytes = static_cast<std::uint64_t>(def.max_table_mb) << 20;
  return c;
}

}  // namespace pitch::worlds
