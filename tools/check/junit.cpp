#include "tools/check/junit.h"

#include <cstdio>
#include <map>
#include <sstream>

namespace pitch::check {
namespace {

std::string seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", s);
  return buf;
}

}  // namespace

std::string xml_escape(const std::string& text) {
  std::string out;
  for (char c : text) {
    const auto u = static_cast<unsigned char>(c);
    switch (c) {
      case '&':
        out += "&amp;";
        break;
      case '<':
        out += "&lt;";
        break;
      case '>':
        out += "&gt;";
        break;
      case '"':
        out += "&quot;";
        break;
      case '\'':
        out += "&apos;";
        break;
      default:
        if (u >= 0x20 || c == '\t' || c == '\n' || c == '\r') out += c;
    }
  }
  return out;
}

std::string junit_xml(const CheckReport& report, const std::string& timestamp,
                      const std::string& hostname) {
  // Suites in order of first appearance.
  std::vector<std::string> order;
  std::map<std::string, std::vector<const ExpectationOutcome*>> suites;
  for (const auto& o : report.outcomes) {
    if (!suites.count(o.check)) order.push_back(o.check);
    suites[o.check].push_back(&o);
  }
  std::ostringstream x;
  x << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
  x << kJunitMarker << " (docs/checks.md): one testsuite per check, one testcase per "
    << "expectation -->\n";
  // The Ant schema's <testsuites> has no attributes: the totals are the suites' sums.
  x << "<testsuites>\n";
  int id = 0;
  for (const std::string& name : order) {
    const auto& cases = suites[name];
    std::size_t failed = 0;
    double time = 0.0;
    for (const auto* o : cases) {
      failed += !o->passed;
      time += o->seconds;
    }
    const std::string package = xml_escape(cases.front()->file);
    x << "  <testsuite name=\"" << xml_escape(name) << "\" package=\"" << package << "\" id=\""
      << id++ << "\" tests=\"" << cases.size() << "\" failures=\"" << failed
      << "\" errors=\"0\" skipped=\"0\" time=\"" << seconds(time) << "\" timestamp=\""
      << xml_escape(timestamp) << "\" hostname=\"" << xml_escape(hostname) << "\">\n";
    x << "    <properties>\n";
    x << "      <property name=\"check_file\" value=\"" << package << "\"/>\n";
    // A drift passed, but is worth seeing: a property per drifted test case (the Ant schema
    // gives a testcase no output of its own) and its lines in the suite's system-out.
    std::string drift_out;
    for (std::size_t i = 0; i < cases.size(); ++i) {
      const ExpectationOutcome& o = *cases[i];
      if (!o.drift) continue;
      x << "      <property name=\"drift." << i << "\" value=\""
        << xml_escape(o.statement + ": " + o.measured) << "\"/>\n";
      drift_out += outcome_line(o) + "\n";
      for (const auto& d : o.details) drift_out += "     " + d + "\n";
      for (const auto& im : o.images) drift_out += "     image: " + im.string() + "\n";
      for (const auto& r : o.replays) drift_out += "     replay: " + r.string() + "\n";
    }
    x << "    </properties>\n";
    for (const auto* o : cases) {
      x << "    <testcase name=\"" << xml_escape(o->statement) << "\" classname=\""
        << xml_escape(name) << "\" time=\"" << seconds(o->seconds) << "\"";
      if (o->passed) {
        x << "/>\n";
        continue;
      }
      x << ">\n      <failure message=\"measured " << xml_escape(o->measured) << "; bound "
        << xml_escape(o->bound) << "\" type=\"expectation\">";
      std::string body;
      for (const auto& d : o->details) body += d + "\n";
      for (const auto& i : o->images) body += "image: " + i.string() + "\n";
      for (const auto& r : o->replays) body += "replay: " + r.string() + "\n";
      x << xml_escape(body) << "</failure>\n    </testcase>\n";
    }
    if (drift_out.empty())
      x << "    <system-out/>\n";
    else
      x << "    <system-out>" << xml_escape(drift_out) << "</system-out>\n";
    x << "    <system-err/>\n  </testsuite>\n";
  }
  x << "</testsuites>\n";
  return x.str();
}

}  // namespace pitch::check
