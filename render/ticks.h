// pitch::render axis ticks: "nice" steps (1, 2 or 5 x 10^k), log decades and tick labels.
#pragma once

#include <string>
#include <vector>

namespace pitch::render {

/// The nice step (1, 2 or 5 times a power of ten) closest to range / target; range > 0.
double nice_step(double range, int target);

/// Ticks at multiples of nice_step(hi - lo, target) inside [lo, hi] (ends included).
std::vector<double> nice_ticks(double lo, double hi, int target = 5);

/// Ticks for a log axis over [lo, hi] (lo > 0): the powers of ten inside, with 2 and 5 times
/// them added when fewer than three decades fit, and the nice linear ticks for tiny spans.
std::vector<double> log_ticks(double lo, double hi);

/// A label for a tick value on an axis whose ticks are `step` apart: as many decimals as the
/// step needs ("0.25", "10", "-3"), scientific for very large or small values ("2e6", "1e-5").
std::string format_tick(double value, double step);

}  // namespace pitch::render
