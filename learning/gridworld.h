// pitch::learning: the textbook gridworlds (Sutton & Barto examples 6.5 windy gridworld and
// 6.6 cliff walking) as an Environment; no physics.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "learning/environment.h"

namespace pitch::learning {

/// A grid cell; row 0 at the top.
struct Cell {
  int row = 0;
  int col = 0;
  /// Cells are equal when row and column are.
  friend bool operator==(const Cell&, const Cell&) = default;
};

/// A gridworld, as written in a world file's `experiment:` section.
struct GridworldSpec {
  int rows = 7;
  int cols = 10;
  Cell start{3, 0};
  Cell goal{3, 7};
  std::vector<int> wind;    ///< per column, pushes toward row 0; empty = no wind
  std::vector<Cell> cliff;  ///< cliff cells
  double step_reward = -1.0;
  double cliff_reward = -100.0;
  bool cliff_returns_to_start = true;  ///< else stepping on the cliff ends the episode
  int max_steps = 100000;              ///< the episode is truncated after this many steps

  friend bool operator==(const GridworldSpec&, const GridworldSpec&) = default;
};

/// A spec that fails validation: field() is the spec field ("rows", "start", "wind", "cliff[2]",
/// ...), what() is "<field>: <message>".
class SpecError : public std::invalid_argument {
 public:
  /// An error about `field`.
  SpecError(std::string field, const std::string& message)
      : std::invalid_argument(field + ": " + message),
        field_(std::move(field)),
        message_(message) {}
  /// The offending field.
  const std::string& field() const { return field_; }
  /// The message without the field.
  const std::string& message() const { return message_; }

 private:
  std::string field_;
  std::string message_;
};

/// Throws SpecError for the first problem: sizes positive, start/goal/cliff inside the grid,
/// wind empty or one non-negative entry per column, start != goal, goal and start not on the cliff,
/// max_steps positive.
void validate(const GridworldSpec& spec);

/// The book's windy gridworld (example 6.5): 7 x 10, start [3,0], goal [3,7], wind 0001112210.
GridworldSpec windy_gridworld_spec();
/// The book's cliff walking (example 6.6): 4 x 12, start [3,0], goal [3,11], cliff [3,1..10].
GridworldSpec cliff_walking_spec();

/// Actions of a Gridworld.
enum GridAction : std::uint32_t { kUp = 0, kDown = 1, kLeft = 2, kRight = 3 };

/// A gridworld environment; state = row * cols + col.
class Gridworld : public Environment {
 public:
  /// Validates `spec` (SpecError) and builds the world.
  explicit Gridworld(GridworldSpec spec);

  /// rows * cols.
  std::uint32_t num_states() const override;
  /// 4: up, down, left, right.
  std::uint32_t num_actions() const override { return 4; }
  /// Puts the agent on the start cell.
  std::uint32_t reset(Rng& rng) override;
  /// One move: wind of the current column added toward row 0, result clipped to the grid.
  Step step(std::uint32_t action, Rng& rng) override;
  /// Adds "cliff_falls" of the episode just ended.
  void episode_metrics(Metrics& out) const override;
  /// {"cliff_falls"}.
  std::vector<std::string> metric_names() const override { return {"cliff_falls"}; }

  /// The spec.
  const GridworldSpec& spec() const { return spec_; }
  /// State of a cell.
  std::uint32_t state_of(Cell c) const {
    return static_cast<std::uint32_t>(c.row * spec_.cols + c.col);
  }
  /// Cell of a state.
  Cell cell_of(std::uint32_t s) const {
    return {static_cast<int>(s) / spec_.cols, static_cast<int>(s) % spec_.cols};
  }
  /// Whether c is a cliff cell.
  bool is_cliff(Cell c) const { return cliff_mask_[state_of(c)] != 0; }
  /// The agent's cell.
  Cell position() const { return pos_; }

 private:
  GridworldSpec spec_;
  std::vector<char> cliff_mask_;
  Cell pos_{};
  int steps_ = 0;
  int cliff_falls_ = 0;
};

}  // namespace pitch::learning
