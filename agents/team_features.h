// pitch::agents: the continuous state of a team-play learner (issue 24), the keepaway study's
// kind of state variables for the linear SARSA(lambda) learner: distances (m) and angles (rad,
// in the robot's own frame: 0 straight ahead, positive to its left) to the ball, both goals,
// every teammate and every opponent (each sorted by distance), the ball's position seen from
// the robot's team (mirrored for the away team, so both attack toward +x), who is nearer the
// ball, and three categorical variables: whether the robot holds the ball, the possession flag
// (me, teammate, opponent, free) and the role slot. The tile coding tiles every continuous
// variable together with (holds the ball, role), and (flag, role) together: the with-ball
// actions and the others get separate values, and each role its own.
#pragma once

#include <cstdint>
#include <span>

#include "learning/tile_coding.h"
#include "sim/match_state.h"
#include "sim/world_def.h"

namespace pitch::agents {

/// Tile coding of the team-play features (`experiment.tiles`).
struct TeamTiles {
  int tilings = 8;                      ///< offset tilings of every group
  double distance = 0.4;                ///< tile width of distances and positions, m
  double angle = 0.5235987755982988;    ///< tile width of angles, rad (30 degrees)
  std::uint32_t table_size = 1u << 17;  ///< weights per learner (hashed)

  friend bool operator==(const TeamTiles&, const TeamTiles&) = default;
};

/// Throws std::invalid_argument for a bad tiling (tilings < 1, widths not positive, size 0).
void validate(const TeamTiles& tiles);

/// Index of each named variable; after kRace come 2 per teammate then 2 per opponent (distance,
/// angle), each sorted by distance to the robot.
enum TeamFeature : int {
  kHasBall = 0,   ///< 1 when the referee gives the robot the ball, else 0
  kFlag = 1,      ///< possession flag 0 me, 1 teammate, 2 opponent, 3 free
  kRoleSlot = 2,  ///< role slot: 0 attacker, then supporter (3 or more robots), defender last
  kBallDistance = 3,
  kBallAngle = 4,
  kGoalDistance = 5,  ///< to the centre of the goal the robot attacks
  kGoalAngle = 6,
  kOwnGoalDistance = 7,
  kOwnGoalAngle = 8,
  kBallX = 9,  ///< ball position seen from the robot's team (attacking +x)
  kBallY = 10,
  kRace = 11,  ///< nearest opponent's distance to the ball minus the robot's, m
  kFirstMate = 12,
};

/// Number of variables for teams of `team_size`: 12 + 2 (team_size - 1) + 2 team_size.
int team_feature_count(int team_size);

/// Writes robot `robot`'s variables (team_feature_count values; robots 0..team_size-1 are home,
/// the rest away) of state `s` on `field`, given its possession flag and role slot.
void team_features(const sim::MatchState& s, const sim::FieldDef& field, int team_size, int robot,
                   int flag, int role_slot, std::span<double> out);

/// The tile coding of team_features for teams of `team_size` with `actions` actions.
learning::TileCodingSpec team_tile_coding(int team_size, std::uint32_t actions,
                                          const TeamTiles& tiles);

}  // namespace pitch::agents
