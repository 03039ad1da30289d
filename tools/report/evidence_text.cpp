#include "tools/report/evidence_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pitch::report {

std::string num(double x) {
  if (std::isnan(x)) return "n/a";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  const double mag = x == 0.0 ? 0.0 : std::floor(std::log10(std::fabs(x)));
  if (std::fabs(x) < 1e15 && x == std::round(x)) {
    std::snprintf(buf, sizeof buf, "%.0f", x);
  } else if (mag >= 2.0 && mag < 15.0) {
    // 3 significant digits without an exponent: 18,870.4 as 18900, 246.7 as 247.
    const double unit = std::pow(10.0, mag - 2.0);
    std::snprintf(buf, sizeof buf, "%.0f", std::round(x / unit) * unit);
  } else {
    std::snprintf(buf, sizeof buf, "%.3g", x);
  }
  return buf;
}

std::string pval(double p) {
  if (std::isnan(p)) return "n/a";
  if (p < 0.001) return "< 0.001";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", p);
  return buf;
}

std::string p_relation(double p) {
  const std::string v = pval(p);
  return v.rfind("<", 0) == 0 ? v : "= " + v;
}

std::string power_note(const stats::FactorComparison& c, bool censored) {
  // Power figures are about means: a rank-only comparison (failures, censored runs) has none.
  if (censored || c.rank_only) return "";
  std::string t;
  const std::string level =
      "two-sided alpha = " + num(c.alpha) +
      (c.alpha < 0.05 ? " (0.05 over the family, as Holm applies it first)" : "");
  if (std::isfinite(c.mdd))
    t += "; at these seeds and " + level + " only a difference of about " + num(c.mdd) +
         " would be detected with 80% power";
  const double seeds_run =
      c.paired ? static_cast<double>(c.pairs) : static_cast<double>(std::min(c.n_a, c.n_b));
  if (!std::isfinite(c.seeds_needed)) return t;
  if (c.seeds_needed > seeds_run)
    return t + "; the observed difference (" + num(std::fabs(c.difference)) +
           ") would need about " + num(c.seeds_needed) + " seeds per configuration";
  // The seeds suffice by the normal approximation at that level, yet the rank test's
  // corrected p does not: its exact distribution at few seeds is coarser than the approximation.
  return t + "; the observed difference (" + num(std::fabs(c.difference)) +
         ") is above that by its mean and spread, but the rank test's corrected p (Holm p " +
         p_relation(c.p_holm) +
         ") does not reach 0.05: the spread is uneven or the seeds too few " + "for the exact test";
}

}  // namespace pitch::report
