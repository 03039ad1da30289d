// pitch::learning: a tabular Environment as a one-variable FeatureEnvironment; the unit tiles.
#include "learning/tabular_features.h"

#include <limits>
#include <stdexcept>

#include "learning/table_errors.h"

namespace pitch::learning {

std::uint64_t unit_tile_bytes(std::uint64_t states, std::uint64_t actions) {
  return saturating_mul(saturating_mul(states, actions), 2 * sizeof(double) + sizeof(float));
}

TileCodingSpec unit_tile_coding(std::uint32_t states, std::uint32_t actions) {
  const std::uint64_t size = static_cast<std::uint64_t>(states) * actions;
  if (states == 0 || actions == 0 || size > std::numeric_limits<std::uint32_t>::max() ||
      states > static_cast<std::uint32_t>(std::numeric_limits<int>::max()))  // TileGroup::counts
    throw std::invalid_argument("unit tiles: " + std::to_string(states) + " states x " +
                                std::to_string(actions) +
                                " actions do not fit a 32-bit tile index");
  TileCodingSpec spec;
  spec.num_variables = 1;
  spec.num_actions = static_cast<int>(actions);
  spec.table_size = static_cast<std::uint32_t>(size);
  spec.groups.push_back({{0}, {1.0}, 1, {static_cast<int>(states)}});
  return spec;
}

FeatureStep TabularFeatures::step(std::uint32_t action, Rng& rng, std::span<double> next) {
  const Step st = env_->step(action, rng);
  next[0] = static_cast<double>(st.next_state);
  FeatureStep out;
  out.reward = st.reward;
  out.terminal = st.terminal;
  out.truncated = st.truncated;
  out.success = st.success;
  return out;
}

}  // namespace pitch::learning
