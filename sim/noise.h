// pitch::sim physics noise: the tiny seeded generator the optional `noise` of a world is drawn
// from (kick-off jitter, wheel command noise; sim::NoiseDef). Portable and explicit: no global
// state, no std:: distributions (their output differs between standard libraries), and sim/
// does not depend on learning/'s generator.
#pragma once

#include <cstdint>

namespace pitch::sim {

/// splitmix64: bit-identical on every platform for one seed. Its stream is salted, so the
/// same seed gives other numbers than learning::Rng's streams (drivers, learners).
class NoiseRng {
 public:
  /// A generator whose whole sequence is fixed by `seed`.
  explicit constexpr NoiseRng(std::uint64_t seed = 0) : state_(seed ^ kSalt) {}

  /// The next 64 random bits.
  constexpr std::uint64_t next() {
    std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
  }

  /// Uniform double in [0, 1) with 53 random bits.
  constexpr double unit() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }

  /// Uniform double in [-a, a).
  constexpr double symmetric(double a) { return a * (2.0 * unit() - 1.0); }

 private:
  static constexpr std::uint64_t kSalt = 0x6E6F697365ULL;  // "noise"
  std::uint64_t state_;
};

}  // namespace pitch::sim
