#include "tools/runs/state_visits_file.h"

#include <charconv>
#include <sstream>

#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"

namespace pitch::runs {
namespace {

constexpr const char* kHeader = "state,visits";
/// A table of 2^32 states has at most that many rows of about 20 bytes.
constexpr std::uint64_t kMaxBytes = std::uint64_t{1} << 36;

}  // namespace

std::string state_visits_name(const std::string& table_name) {
  const std::string suffix = ".qtable";
  if (table_name.size() > suffix.size() &&
      table_name.compare(table_name.size() - suffix.size(), suffix.size(), suffix) == 0)
    return table_name.substr(0, table_name.size() - suffix.size()) + ".visits.csv";
  return table_name + ".visits.csv";
}

std::string state_visits_text(const learning::VisitCounts& visits) {
  std::string out = std::string(kHeader) + "\n";
  for (const auto& [state, n] : visits.nonzero())
    out += std::to_string(state) + "," + std::to_string(n) + "\n";
  return out;
}

std::map<std::uint64_t, std::uint64_t> read_state_visits(const std::filesystem::path& file,
                                                         std::uint64_t states) {
  const std::string text = read_file(file, kMaxBytes);
  std::istringstream in(text);
  std::map<std::uint64_t, std::uint64_t> out;
  std::string line;
  std::uint64_t number = 0;
  auto bad = [&](const std::string& why) {
    throw InputError(file.string() + ":" + std::to_string(number) + ": " + why);
  };
  bool has_last = false;
  std::uint64_t last = 0;
  constexpr std::uint64_t kMaxDecisions = std::uint64_t{1} << 53;
  std::uint64_t total = 0;
  while (std::getline(in, line)) {
    ++number;
    if (number == 1) {
      if (line != kHeader)
        bad("not a state visits file (the header must be '" + std::string(kHeader) + "')");
      continue;
    }
    const std::size_t comma = line.find(',');
    std::uint64_t state = 0, n = 0;
    if (comma == std::string::npos || !parse_whole(line.substr(0, comma), state) ||
        !parse_whole(line.substr(comma + 1), n))
      bad("expected 'state,visits' (two unsigned integers), got '" + line + "'");
    if (state >= states)
      bad("state " + std::to_string(state) + " outside the table's " + std::to_string(states) +
          " states");
    if (has_last && state <= last) bad("states must be ascending, each once");
    if (n == 0) bad("a zero count (only visited states are listed)");
    // The counts sum to the run's decisions: past 2^53 (no run makes so many, and a double no
    // longer holds it) they are forged, and a wrapped sum would read as a few decisions.
    if (n > kMaxDecisions - total)
      bad("the visit counts sum past 2^53 decisions (corrupt or forged counts)");
    total += n;
    out.emplace(state, n);
    has_last = true;
    last = state;
  }
  if (number == 0) bad("empty file");
  if (!text.empty() && text.back() != '\n') bad("the last line has no newline (truncated?)");
  return out;
}

}  // namespace pitch::runs
