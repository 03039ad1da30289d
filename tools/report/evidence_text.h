// pitch::report evidence text: how the report prints numbers and p values, and what it says
// about a comparison that did not reach evidence (the power figures, and whether the seeds or
// the correction over many comparisons withheld it).
#pragma once

#include <string>

#include "tools/stats/comparisons.h"

namespace pitch::report {

/// Numbers as the report prints them: integers plainly, others with 3 significant digits and
/// no exponent from 100 up (18900, 247, 0.842); "n/a" for NaN, "inf" / "-inf".
std::string num(double x);

/// A p value: three decimals, "< 0.001" below, "n/a" for NaN.
std::string pval(double p);

/// "= 0.012" or "< 0.001", to follow a "p".
std::string p_relation(double p);

/// The clauses after "Evidence: none" for comparison `c` (each starting "; "): the minimum
/// detectable difference at these seeds, and either the seeds the observed difference would
/// need or, when the seeds already suffice, whether the test alone found it (the correction
/// over all of the report's comparisons withheld it) or did not. Empty for a censored figure
/// (its placeholders would distort means).
std::string power_note(const stats::FactorComparison& c, bool censored);

}  // namespace pitch::report
