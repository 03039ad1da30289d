// pitch::render colours.
#include "render/palette.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>

namespace pitch::render {
namespace {

constexpr std::array<std::uint32_t, 8> kLightPalette = {0x0072B2, 0xD55E00, 0x009E73, 0xE69F00,
                                                        0xCC79A7, 0x56B4E9, 0xF0E442, 0x000000};
constexpr std::array<std::uint32_t, 8> kFieldPalette = {0xE69F00, 0x56B4E9, 0xF0E442, 0xCC79A7,
                                                        0xFFFFFF, 0xD55E00, 0x0072B2, 0x009E73};

// Viridis sampled at 9 evenly spaced points (matplotlib's table).
constexpr std::array<std::uint32_t, 9> kViridis = {0x440154, 0x472D7B, 0x3B528B, 0x2C728E, 0x21918C,
                                                   0x28AE80, 0x5EC962, 0xADDC30, 0xFDE725};

int wrap(int i, int n) {
  return ((i % n) + n) % n;
}

}  // namespace

Color palette(int i) {
  return rgb(kLightPalette[wrap(i, 8)]);
}

Color field_palette(int i) {
  return rgb(kFieldPalette[wrap(i, 8)]);
}

Color mix(Color a, Color b, double t) {
  const auto f = static_cast<float>(t);
  return {a.r + (b.r - a.r) * f, a.g + (b.g - a.g) * f, a.b + (b.b - a.b) * f,
          a.a + (b.a - a.a) * f};
}

Color viridis(double t) {
  if (!(t >= 0.0)) t = 0.0;  // also NaN
  t = std::min(t, 1.0);
  const double pos = t * (kViridis.size() - 1);
  const auto i = std::min(static_cast<std::size_t>(pos), kViridis.size() - 2);
  return mix(rgb(kViridis[i]), rgb(kViridis[i + 1]), pos - static_cast<double>(i));
}

}  // namespace pitch::render
