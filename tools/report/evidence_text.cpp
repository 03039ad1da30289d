#include "tools/report/evidence_text.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace pitch::report {

std::string num(double x) {
  if (std::isnan(x)) return "n/a";
  if (std::isinf(x)) return x > 0 ? "inf" : "-inf";
  char buf[64];
  if (std::fabs(x) < 1e9 && x == std::round(x))
    std::snprintf(buf, sizeof buf, "%.0f", x);
  else
    std::snprintf(buf, sizeof buf, "%.4g", x);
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

std::string power_note(const FactorComparison& c, bool censored) {
  // Power figures are about means, which the placeholders of censored runs would distort.
  if (censored) return "";
  std::string t;
  if (std::isfinite(c.mdd))
    t += "; at these seeds only a difference of about " + num(c.mdd) +
         " would be detected with 80% power";
  const double seeds_run =
      c.paired ? static_cast<double>(c.pairs) : static_cast<double>(std::min(c.n_a, c.n_b));
  if (!std::isfinite(c.seeds_needed)) return t;
  if (c.seeds_needed > seeds_run)
    return t + "; the observed one would need about " + num(c.seeds_needed) +
           " seeds per configuration";
  // The power figures are those of one test at 5%: these seeds suffice for a difference this
  // large, so either the correction over every comparison withheld it or the rank test did not
  // find what the mean and spread suggest.
  if (c.p_value < 0.05)
    return t + "; the observed difference is larger than that: this test alone finds it (p " +
           p_relation(c.p_value) + "), the correction over all of the report's comparisons " +
           "does not (Holm p " + p_relation(c.p_holm) +
           "); a study planned around this one comparison would need about " + num(c.seeds_needed) +
           " seeds per configuration";
  return t + "; by its mean and spread the observed difference would need about " +
         num(c.seeds_needed) + " seeds per configuration, but the rank test at these " +
         num(seeds_run) + " does not find it (p " + p_relation(c.p_value) + ")";
}

}  // namespace pitch::report
