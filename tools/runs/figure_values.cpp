#include "tools/runs/figure_values.h"

#include <algorithm>
#include <cmath>

#include "tools/runs/output_files.h"

namespace pitch::runs {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

FigureReading measured(double x) {
  return {ValueState::kMeasured, x, kNaN};
}

const BallFindingResult* ball_finding(const RunFiles& run) {
  return std::get_if<BallFindingResult>(&run.result.kind);
}

/// The episode a ball-finding run converged at (its greedy path became optimal), if it did.
std::optional<std::uint64_t> converged_at(const RunFiles& run) {
  const BallFindingResult* b = ball_finding(run);
  return b ? b->converged_episode : std::nullopt;
}

/// A "time to convergence" figure: the value at the converged episode of a per-episode
/// cumulative budget (`spent`: what each episode cost), censored at its total otherwise.
FigureReading time_to(const RunFiles& run, const std::vector<double>& spent) {
  double total = 0.0, at = kNaN;
  const std::optional<std::uint64_t> c = converged_at(run);
  for (std::size_t i = 0; i < spent.size(); ++i) {
    total += spent[i];
    if (c && i + 1 == *c) at = total;
  }
  if (c && !std::isnan(at)) return {ValueState::kMeasured, at, total};
  return {ValueState::kCensored, kNaN, total};
}

}  // namespace

double ranked_median(std::vector<double> values) {
  if (values.empty()) return kNaN;
  std::sort(values.begin(), values.end());
  const std::size_t n = values.size();
  if (n % 2 == 1) return values[n / 2];
  const double lo = values[n / 2 - 1], hi = values[n / 2];
  return lo == hi ? lo : 0.5 * (lo + hi);  // two equal failures stay a failure
}

double final_mean(std::span<const double> column) {
  if (column.empty()) return kNaN;
  const std::size_t n = std::max<std::size_t>(1, column.size() / 10);
  double s = 0.0;
  for (std::size_t i = column.size() - n; i < column.size(); ++i) s += column[i];
  return s / static_cast<double>(n);
}

FigureReading figure_reading(const RunFiles& run, const std::string& name) {
  const std::string final_prefix = "final ";
  if (name.rfind(final_prefix, 0) == 0) {
    const auto it = run.metrics.columns.find(name.substr(final_prefix.size()));
    if (it == run.metrics.columns.end() || it->second.empty()) return {};
    return measured(final_mean(it->second));
  }
  if (name == "decisions_to_convergence") {
    const auto it = run.metrics.columns.find("env_steps");
    if (!ball_finding(run) || it == run.metrics.columns.end()) return {};
    return time_to(run, it->second);
  }
  if (name == "seconds_to_convergence") {
    if (!ball_finding(run) || run.result.episodes == 0) return {};
    // Wall seconds are known per run, not per episode: spread evenly over its episodes.
    const std::vector<double> each(
        run.result.episodes, run.result.wall_seconds / static_cast<double>(run.result.episodes));
    return time_to(run, each);
  }
  if (name == "converged_episode" && ball_finding(run)) {
    const auto episodes = static_cast<double>(run.result.episodes);
    const std::optional<std::uint64_t> c = converged_at(run);
    if (c) return {ValueState::kMeasured, static_cast<double>(*c), episodes};
    return {ValueState::kCensored, kNaN, episodes};
  }
  const auto& s = run.summary;
  if (!s.contains(name)) return {};
  const auto& v = s[name];
  double x = 0.0;
  if (v.is_boolean())
    x = v.get<bool>() ? 1.0 : 0.0;
  else if (v.is_number())
    x = v.get<double>();
  else
    return {};
  const FigureSpec* f = figure_spec(run.world.kind, name);
  if (!f) return measured(x);
  if (!std::isnan(f->missing) && x == f->missing) return {ValueState::kFailed, kNaN, kNaN};
  if (!f->failed_unless.empty() && s.contains(f->failed_unless) &&
      s[f->failed_unless].is_boolean() && !s[f->failed_unless].get<bool>())
    return {ValueState::kFailed, kNaN, kNaN};
  return measured(x);
}

FigureReading column_reading(const KindSpec& kind, const std::string& column, double raw) {
  const double missing = missing_value(kind.kind, column);
  if (!std::isnan(missing) && raw == missing) return {ValueState::kFailed, kNaN, kNaN};
  if (std::isnan(raw)) return {};
  return measured(raw);
}

double ranked_value(const FigureReading& r, bool lower_is_better) {
  switch (r.state) {
    case ValueState::kMeasured:
      return r.value;
    case ValueState::kFailed:
      return lower_is_better ? kInf : -kInf;
    case ValueState::kCensored:
      return kInf;
    case ValueState::kAbsent:
      break;
  }
  return kNaN;
}

std::string reading_words(const FigureReading& r, const std::string& name) {
  switch (r.state) {
    case ValueState::kMeasured:
      return "";
    case ValueState::kFailed:
      return name.rfind("greedy", 0) == 0 ? "greedy path failed" : "failed";
    case ValueState::kCensored: {
      const std::string unit = name == "converged_episode"
                                   ? (r.horizon == 1.0 ? " episode" : " episodes")
                               : name == "decisions_to_convergence" ? " decisions"
                               : name == "seconds_to_convergence"   ? " s"
                                                                    : "";
      return "not reached in " + format_double(r.horizon) + unit;
    }
    case ValueState::kAbsent:
      break;
  }
  return "--";
}

}  // namespace pitch::runs
