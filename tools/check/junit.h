// pitch::report JUnit XML of a `pitch check`: one <testsuite> per check, one <testcase> per
// expectation, a <failure> with the measured value and the bound for each that failed, in the
// shape CI systems read (the Ant JUnit schema's required elements and attributes).
#pragma once

#include <string>

#include "tools/check/check_run.h"

namespace pitch::report {

/// The XML document (UTF-8); `timestamp` is ISO 8601 ("2026-12-21T20:00:00"), `hostname` the
/// machine's name.
std::string junit_xml(const CheckReport& report, const std::string& timestamp,
                      const std::string& hostname);

/// Text with &, <, >, " and ' escaped, control characters (but tab and line breaks) dropped.
std::string xml_escape(const std::string& text);

}  // namespace pitch::report
