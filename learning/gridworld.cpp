#include "learning/gridworld.h"

#include <algorithm>

namespace pitch::learning {

namespace {

std::string cell_text(Cell c) {
  return "[" + std::to_string(c.row) + ", " + std::to_string(c.col) + "]";
}

void check_inside(const GridworldSpec& spec, Cell c, const std::string& field) {
  if (c.row < 0 || c.row >= spec.rows || c.col < 0 || c.col >= spec.cols)
    throw SpecError(field, "cell " + cell_text(c) + " is outside the " + std::to_string(spec.rows) +
                               " x " + std::to_string(spec.cols) + " grid");
}

}  // namespace

void validate(const GridworldSpec& spec) {
  if (spec.rows <= 0)
    throw SpecError("rows", "must be positive (got " + std::to_string(spec.rows) + ")");
  if (spec.cols <= 0)
    throw SpecError("cols", "must be positive (got " + std::to_string(spec.cols) + ")");
  if (static_cast<long long>(spec.rows) * spec.cols > (1LL << 31))
    throw SpecError("rows", "rows * cols is too large");
  check_inside(spec, spec.start, "start");
  check_inside(spec, spec.goal, "goal");
  if (spec.start == spec.goal)
    throw SpecError("goal", "must differ from start " + cell_text(spec.start));
  if (!spec.wind.empty()) {
    if (spec.wind.size() != static_cast<std::size_t>(spec.cols))
      throw SpecError("wind", "needs one entry per column (" + std::to_string(spec.cols) +
                                  "), got " + std::to_string(spec.wind.size()));
    for (std::size_t i = 0; i < spec.wind.size(); ++i)
      if (spec.wind[i] < 0)
        throw SpecError("wind[" + std::to_string(i) + "]",
                        "must be >= 0 (got " + std::to_string(spec.wind[i]) + ")");
  }
  for (std::size_t i = 0; i < spec.cliff.size(); ++i) {
    const std::string field = "cliff[" + std::to_string(i) + "]";
    check_inside(spec, spec.cliff[i], field);
    if (spec.cliff[i] == spec.goal)
      throw SpecError(field, "the goal " + cell_text(spec.goal) + " is on the cliff");
    if (spec.cliff[i] == spec.start)
      throw SpecError(field, "the start " + cell_text(spec.start) + " is on the cliff");
  }
  if (spec.max_steps <= 0)
    throw SpecError("max_steps", "must be positive (got " + std::to_string(spec.max_steps) + ")");
}

GridworldSpec windy_gridworld_spec() {
  GridworldSpec spec;
  spec.rows = 7;
  spec.cols = 10;
  spec.start = {3, 0};
  spec.goal = {3, 7};
  spec.wind = {0, 0, 0, 1, 1, 1, 2, 2, 1, 0};
  return spec;
}

GridworldSpec cliff_walking_spec() {
  GridworldSpec spec;
  spec.rows = 4;
  spec.cols = 12;
  spec.start = {3, 0};
  spec.goal = {3, 11};
  for (int c = 1; c <= 10; ++c) spec.cliff.push_back({3, c});
  return spec;
}

Gridworld::Gridworld(GridworldSpec spec) : spec_(std::move(spec)) {
  validate(spec_);
  cliff_mask_.assign(static_cast<std::size_t>(spec_.rows) * spec_.cols, 0);
  for (Cell c : spec_.cliff) cliff_mask_[state_of(c)] = 1;
  pos_ = spec_.start;
}

std::uint32_t Gridworld::num_states() const {
  return static_cast<std::uint32_t>(spec_.rows * spec_.cols);
}

std::uint32_t Gridworld::reset(Rng& /*rng*/) {
  pos_ = spec_.start;
  steps_ = 0;
  cliff_falls_ = 0;
  return state_of(pos_);
}

Step Gridworld::step(std::uint32_t action, Rng& /*rng*/) {
  static constexpr int kDr[4] = {-1, 1, 0, 0};
  static constexpr int kDc[4] = {0, 0, -1, 1};
  const int a = static_cast<int>(action % 4);
  const int wind = spec_.wind.empty() ? 0 : spec_.wind[pos_.col];
  Cell next{std::clamp(pos_.row + kDr[a] - wind, 0, spec_.rows - 1),
            std::clamp(pos_.col + kDc[a], 0, spec_.cols - 1)};
  ++steps_;
  Step out;
  out.reward = spec_.step_reward;
  if (is_cliff(next)) {
    ++cliff_falls_;
    out.reward = spec_.cliff_reward;
    if (spec_.cliff_returns_to_start) {
      next = spec_.start;
    } else {
      out.terminal = true;
    }
  } else if (next == spec_.goal) {
    out.terminal = true;
    out.success = true;
  }
  pos_ = next;
  out.next_state = state_of(pos_);
  if (!out.terminal && steps_ >= spec_.max_steps) out.truncated = true;
  return out;
}

void Gridworld::episode_metrics(Metrics& out) const {
  out.emplace_back("cliff_falls", static_cast<double>(cliff_falls_));
}

}  // namespace pitch::learning
