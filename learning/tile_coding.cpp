// pitch::learning tile coding: validation, dense and hashed tile indices.
#include "learning/tile_coding.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace pitch::learning {
namespace {

constexpr std::uint64_t mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

[[noreturn]] void bad(const std::string& what) {
  throw std::invalid_argument("tile coding: " + what);
}

}  // namespace

std::uint64_t tile_hash(int group, int tiling, int action, const std::int64_t* coords, int n) {
  std::uint64_t h = mix(0x9e3779b97f4a7c15ULL ^ static_cast<std::uint64_t>(group));
  h = mix(h ^ (static_cast<std::uint64_t>(tiling) << 20) ^ static_cast<std::uint64_t>(action));
  for (int i = 0; i < n; ++i)
    h = mix(h + 0x9e3779b97f4a7c15ULL + static_cast<std::uint64_t>(coords[i]));
  return h;
}

/// The largest tile coordinate, in magnitude (2^52: exact in a double, far inside int64).
constexpr double kMaxCoord = 4503599627370496.0;

void validate(const TileCodingSpec& spec) {
  if (spec.num_variables < 1) bad("num_variables " + std::to_string(spec.num_variables) + " < 1");
  if (spec.num_actions < 1) bad("num_actions " + std::to_string(spec.num_actions) + " < 1");
  if (spec.table_size == 0) bad("table_size 0");
  if (spec.groups.empty()) bad("no tile group");
  for (std::size_t g = 0; g < spec.groups.size(); ++g) {
    const TileGroup& group = spec.groups[g];
    const std::string at = "group " + std::to_string(g) + ": ";
    if (group.variables.empty()) bad(at + "no variable");
    if (group.widths.size() != group.variables.size())
      bad(at + std::to_string(group.widths.size()) + " widths for " +
          std::to_string(group.variables.size()) + " variables");
    if (!group.counts.empty() && group.counts.size() != group.variables.size())
      bad(at + std::to_string(group.counts.size()) + " counts for " +
          std::to_string(group.variables.size()) + " variables");
    if (group.tilings < 1) bad(at + "tilings " + std::to_string(group.tilings) + " < 1");
    for (std::size_t i = 0; i < group.variables.size(); ++i) {
      if (group.variables[i] < 0 || group.variables[i] >= spec.num_variables)
        bad(at + "variable " + std::to_string(group.variables[i]) + " outside [0, " +
            std::to_string(spec.num_variables) + ")");
      if (!(group.widths[i] > 0.0) || !std::isfinite(group.widths[i]))
        bad(at + "width " + std::to_string(group.widths[i]) + " not positive and finite");
      if (!group.counts.empty() && group.counts[i] < 1)
        bad(at + "count " + std::to_string(group.counts[i]) + " < 1");
    }
  }
}

TileCoder::TileCoder(TileCodingSpec spec) : spec_(std::move(spec)) {
  validate(spec_);
  std::size_t most = 0;
  dense_ = true;
  std::uint64_t total = 0;
  for (const TileGroup& g : spec_.groups) {
    tiles_per_point_ += g.tilings;
    most = std::max(most, g.variables.size());
    if (g.counts.empty()) {
      dense_ = false;
      continue;
    }
    std::uint64_t per_tiling = 1;
    // An offset tiling can reach one tile past the last: counts[i] + 1 per variable.
    for (int c : g.counts) per_tiling *= static_cast<std::uint64_t>(c) + (g.tilings > 1 ? 1 : 0);
    group_base_.push_back(total);
    group_tiles_.push_back(per_tiling);
    total += per_tiling * static_cast<std::uint64_t>(g.tilings);
  }
  per_action_ = total;
  if (dense_ && total * static_cast<std::uint64_t>(spec_.num_actions) > spec_.table_size)
    dense_ = false;
  coords_.resize(most);
}

void TileCoder::tiles(const double* state, int action, std::vector<std::uint32_t>& out) const {
  out.resize(static_cast<std::size_t>(tiles_per_point_));
  std::size_t k = 0;
  for (std::size_t g = 0; g < spec_.groups.size(); ++g) {
    const TileGroup& group = spec_.groups[g];
    const int n = static_cast<int>(group.variables.size());
    for (int t = 0; t < group.tilings; ++t) {
      // Tiling t is displaced by t / tilings of a tile, times (1, 3, 5, ...) per dimension
      // (Miller and Glanz's asymmetric offsets), modulo one tile.
      for (int i = 0; i < n; ++i) {
        const double offset = std::fmod(static_cast<double>(t) * (2 * i + 1) / group.tilings, 1.0);
        // Clamped before the cast: a huge or non-finite quotient would be undefined behaviour.
        const double c = std::floor(state[group.variables[static_cast<std::size_t>(i)]] /
                                        group.widths[static_cast<std::size_t>(i)] +
                                    offset);
        coords_[static_cast<std::size_t>(i)] =
            std::isnan(c) ? 0 : static_cast<std::int64_t>(std::clamp(c, -kMaxCoord, kMaxCoord));
      }
      std::uint64_t index = 0;
      if (dense_) {
        std::uint64_t local = 0;
        bool inside = true;
        for (int i = n - 1; i >= 0; --i) {
          const std::int64_t span =
              group.counts[static_cast<std::size_t>(i)] + (group.tilings > 1 ? 1 : 0);
          const std::int64_t c = coords_[static_cast<std::size_t>(i)];
          inside = inside && c >= 0 && c < span;
          local = local * static_cast<std::uint64_t>(span) +
                  static_cast<std::uint64_t>(std::clamp<std::int64_t>(c, 0, span - 1));
        }
        if (!inside)
          throw std::out_of_range("tile coding: a point outside the counts of group " +
                                  std::to_string(g));
        index = static_cast<std::uint64_t>(action) * per_action_ + group_base_[g] +
                static_cast<std::uint64_t>(t) * group_tiles_[g] + local;
      } else {
        index = tile_hash(static_cast<int>(g), t, action, coords_.data(), n) % spec_.table_size;
      }
      out[k++] = static_cast<std::uint32_t>(index);
    }
  }
}

}  // namespace pitch::learning
