#include "sim/match_state.h"

#include <bit>

namespace pitch::sim {
namespace {

// FNV-1a over 64-bit words, then a splitmix64 finaliser so that nearby states spread out.
class Hasher {
 public:
  void add(std::uint64_t word) {
    for (int i = 0; i < 8; ++i) {
      h_ ^= (word >> (8 * i)) & 0xFFu;
      h_ *= 0x100000001B3ULL;
    }
  }
  void add(double d) { add(std::bit_cast<std::uint64_t>(d)); }
  void add(int i) { add(static_cast<std::uint64_t>(static_cast<std::int64_t>(i))); }
  void add(Vec2 v) {
    add(v.x);
    add(v.y);
  }
  std::uint64_t value() const {
    std::uint64_t z = h_;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

 private:
  std::uint64_t h_ = 0xCBF29CE484222325ULL;
};

}  // namespace

const char* to_string(Fault fault) {
  switch (fault) {
    case Fault::kNone:
      return "none";
    case Fault::kNanCommand:
      return "nan_command";
    case Fault::kNonFinite:
      return "non_finite";
    case Fault::kOverSpeed:
      return "over_speed";
    case Fault::kBallEscaped:
      return "ball_escaped";
    case Fault::kRobotEscaped:
      return "robot_escaped";
  }
  return "unknown";
}

std::uint64_t hash_state(const MatchState& s) {
  Hasher h;
  h.add(static_cast<std::uint64_t>(s.tick));
  h.add(s.time);
  h.add(s.ball.position);
  h.add(s.ball.velocity);
  h.add(s.robot_count);
  for (const RobotState& r : s.robot_span()) {
    h.add(r.team);
    h.add(r.pose.x);
    h.add(r.pose.y);
    h.add(r.pose.heading);
    h.add(r.velocity);
    h.add(r.angular_velocity);
    // Only a grip is hashed, so worlds without a dribbler keep the hashes they had.
    if (r.holding) h.add(std::uint64_t{0x4452494242});
  }
  h.add(s.score[0]);
  h.add(s.score[1]);
  h.add(s.possession.robot);
  h.add(s.possession.team);
  h.add(s.events.goal_team);
  h.add(s.events.steal_team);
  h.add(static_cast<int>(s.events.possession_changed));
  h.add(static_cast<int>(s.fault));
  return h.value();
}

}  // namespace pitch::sim
