// pitch::learning tile coding (CMAC, Albus 1975; as in the keepaway study of Stone, Sutton and
// Kuhlmann 2005): several offset tilings over groups of state variables, hashed into a
// fixed-size weight table. A point activates exactly one tile per tiling of every group; the
// tiles of action a are disjoint from those of every other action (the action is hashed in).
#pragma once

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace pitch::learning {

/// One group of state variables tiled together (a single variable in the keepaway study).
struct TileGroup {
  std::vector<int> variables;  ///< indices into the state vector
  std::vector<double> widths;  ///< tile width per variable (same units), > 0
  int tilings = 1;             ///< offset tilings; tiling t is shifted by t/tilings of a width
  /// Optional: the tiles per variable when every coordinate floor((x - 0) / width + offset) is
  /// known to lie in [0, counts[i]) (then, if every group has counts and they all fit the
  /// table, indices are dense, collision free, instead of hashed). Empty: unbounded, hashed.
  std::vector<int> counts;

  friend bool operator==(const TileGroup&, const TileGroup&) = default;
};

/// What a TileCoder codes: the groups, the state size, the actions and the table size.
struct TileCodingSpec {
  int num_variables = 0;
  int num_actions = 1;
  std::vector<TileGroup> groups;
  std::uint32_t table_size = 1u << 16;  ///< weights; hashed indices are taken modulo this

  friend bool operator==(const TileCodingSpec&, const TileCodingSpec&) = default;
};

/// Throws std::invalid_argument naming the bad field (no group, a variable out of range, a
/// width not positive or not finite, tilings < 1, counts of the wrong length or < 1, a table
/// of size 0, actions < 1).
void validate(const TileCodingSpec& spec);

/// Maps (state, action) to its active tiles: one per tiling of every group.
class TileCoder {
 public:
  /// Validates `spec` (std::invalid_argument).
  explicit TileCoder(TileCodingSpec spec);

  /// The spec.
  const TileCodingSpec& spec() const { return spec_; }
  /// Active tiles of a point: sum over groups of their tilings.
  int tiles_per_point() const { return tiles_per_point_; }
  /// Weights in the table.
  std::uint32_t table_size() const { return spec_.table_size; }
  /// Whether indices are dense (collision free) rather than hashed.
  bool dense() const { return dense_; }

  /// Writes the tiles_per_point() indices of (state, action) into `out` (resized), each in
  /// [0, table_size()). `state` has spec().num_variables values; action < num_actions.
  void tiles(const double* state, int action, std::vector<std::uint32_t>& out) const;

 private:
  TileCodingSpec spec_;
  int tiles_per_point_ = 0;
  bool dense_ = false;
  std::vector<std::uint64_t> group_base_;   ///< dense: first index of each group's tiles
  std::vector<std::uint64_t> group_tiles_;  ///< dense: tiles of one tiling of each group
  std::uint64_t per_action_ = 0;            ///< dense: tiles of one action
  mutable std::vector<std::int64_t> coords_;
};

/// The hash of one tile's coordinates (group, tiling, action, integer coordinates): splitmix64
/// finalisers chained, so that neighbouring tiles land far apart.
std::uint64_t tile_hash(int group, int tiling, int action, const std::int64_t* coords, int n);

}  // namespace pitch::learning
