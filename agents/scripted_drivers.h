// pitch::agents scripted drivers: whole-team behaviours without learning, for
// `pitch simulate`, smoke tests and as simple opponents.
#pragma once

#include <cstdint>
#include <memory>
#include <span>
#include <string_view>

#include "sim/command.h"
#include "sim/match_state.h"
#include "sim/world_def.h"

namespace pitch::agents {

/// Decides every robot's wheel commands from the latest snapshot.
class Driver {
 public:
  virtual ~Driver() = default;
  /// Fills out (one entry per robot, home then away) with the commands for the next step.
  virtual void commands(const sim::MatchState& state, std::span<sim::WheelCommand> out) = 0;
  /// Restarts the driver's own state (random streams) as at construction.
  virtual void reset() {}
};

/// The names make_driver accepts: "idle", "random", "chase".
std::span<const std::string_view> driver_names();

/// A driver by name for world def; seed fixes every random choice. Throws std::invalid_argument
/// for an unknown name.
///  - idle: all wheels stopped.
///  - random: each robot draws new wheel speeds in [-max, max] about every 0.5 s.
///  - chase: each robot gets behind the ball (seen from the goal it attacks) and pushes it in.
std::unique_ptr<Driver> make_driver(std::string_view name, const sim::WorldDef& def,
                                    std::uint64_t seed);

/// What a chaser does once it is behind the ball (seen from the goal it attacks).
enum class ChaseStyle {
  kPush,     ///< drive through the ball toward the goal, kicker armed (the "chase" driver)
  kCollect,  ///< drive up to the ball gently and stop touching it, so the referee gives control
};

/// The chase driver with `style` for every robot of def.
std::unique_ptr<Driver> make_chase_driver(const sim::WorldDef& def, ChaseStyle style);

}  // namespace pitch::agents
