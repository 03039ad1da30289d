// pitch::worlds -> learning: the `learning` section of a world as a learning::LearnerConfig.
#pragma once

#include "learning/trainer.h"
#include "worlds/world.h"

namespace pitch::worlds {

/// The learner a world's `learning` section describes (already range-checked by the loader).
learning::LearnerConfig to_learner_config(const LearningDef& def);

}  // namespace pitch::worlds
