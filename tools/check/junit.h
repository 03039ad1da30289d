// pitch::check JUnit XML of a `pitch check`: one <testsuite> per check, one <testcase> per
// expectation (its time: its share of the check's training plus its own decision), a <failure>
// with the measured value and the bound for each that failed, a drift (`allow: equal_cost`) as
// a suite property and system-out lines; valid against the Ant JUnit schema
// (tests/check/junit.xsd) that Jenkins, GitLab and other CI systems read.
#pragma once

#include <string>

#include "tools/check/check_run.h"

namespace pitch::check {

/// The comment that opens every JUnit file pitch writes: what proves a file is one of pitch's
/// (`--junit` replaces no other file).
inline constexpr const char* kJunitMarker = "<!-- pitch check JUnit XML";

/// The XML document (UTF-8); `timestamp` is ISO 8601 ("2026-12-21T20:00:00"), `hostname` the
/// machine's name.
std::string junit_xml(const CheckReport& report, const std::string& timestamp,
                      const std::string& hostname);

/// Text with &, <, >, " and ' escaped, control characters (but tab and line breaks) dropped.
std::string xml_escape(const std::string& text);

}  // namespace pitch::check
