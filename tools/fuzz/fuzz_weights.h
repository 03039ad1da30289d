// The linear learner of fuzz_weights_file and make_weights_seeds: two variables, two tilings,
// 64 weights, 3 actions (small, so that a valid file is 32 + 512 + 8 bytes).
#pragma once

#include "learning/linear_sarsa.h"

namespace pitch::fuzz {

/// The tile coding both the fuzz target and its seed maker use.
inline learning::TileCodingSpec weights_coding(std::uint32_t table = 64) {
  learning::TileCodingSpec spec;
  spec.num_variables = 2;
  spec.num_actions = 3;
  spec.table_size = table;
  spec.groups.push_back({{0, 1}, {0.5, 0.25}, 2, {}});
  return spec;
}

}  // namespace pitch::fuzz
