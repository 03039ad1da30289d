#include "learning/schedule.h"
#include "learning/format_value.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pitch::learning {

namespace {

double decay_value(double start, double end, std::uint64_t episodes, ScheduleDecay decay,
                   std::uint64_t episode) {
  if (episode >= episodes) return end;
  const double t = static_cast<double>(episode) / static_cast<double>(episodes);
  if (decay == ScheduleDecay::Linear) return start + (end - start) * t;
  return start * std::pow(end / start, t);
}

/// The setting's name in messages ("alpha", "epsilon").
std::string name_of(ScheduleOf of) {
  return of == ScheduleOf::Alpha ? "alpha" : "epsilon";
}

/// A start or end value of `of` in its range: alpha (0, 1], epsilon [0, 1].
void check_value(ScheduleOf of, const std::string& name, double value) {
  if (of == ScheduleOf::Alpha)
    check_alpha(name, value);
  else
    check_range(name, value, 0.0, 1.0);
}

void check_decay(const std::string& what, double start, double end, std::uint64_t episodes,
                 ScheduleDecay decay) {
  if (!decays(decay))
    throw std::invalid_argument(what + " decay must be '" +
                                std::string(to_string(ScheduleDecay::Linear)) + "' or '" +
                                std::string(to_string(ScheduleDecay::Exponential)) + "' (got '" +
                                std::string(to_string(decay)) + "')");
  if (end > start)
    throw std::invalid_argument(what + "_min must not exceed " + what + "0 (got " +
                                format_value(end) + " > " + format_value(start) + ")");
  if (episodes == 0) throw std::invalid_argument(what + " decay episodes must be positive (got 0)");
  if (decay == ScheduleDecay::Exponential && !(end > 0.0))
    throw std::invalid_argument(what + "_min must be > 0 for exponential decay (got " +
                                format_value(end) + ")");
}

}  // namespace

void check_range(std::string_view name, double value, double lo, double hi, bool lo_open) {
  const bool ok = lo_open ? (value > lo && value <= hi) : (value >= lo && value <= hi);
  if (!ok)
    throw std::invalid_argument(std::string(name) + " must be in " + (lo_open ? "(" : "[") +
                                format_value(lo) + ", " + format_value(hi) + "] (got " +
                                format_value(value) + ")");
}

std::string visits_refusal(Algorithm algo, ScheduleDecay alpha_decay) {
  if (algo != Algorithm::SarsaLambda || alpha_decay != ScheduleDecay::Visits) return "";
  return "sarsa-lambda keeps no visit counts: alpha 'visits' (1/n) is for the tabular "
         "algorithms (give a number or {start, end, decay, episodes})";
}

void check_alpha(std::string_view name, double alpha) {
  check_range(name, alpha, AlphaRange::kLo, AlphaRange::kHi, /*lo_open=*/true);
}

std::string_view to_string(ScheduleDecay decay) {
  return name_in(alpha_decay_names(), decay);
}

Schedule Schedule::alpha(double value) {
  check_alpha("alpha", value);
  return {ScheduleDecay::Constant, value, value, 0};
}

Schedule Schedule::epsilon(double value) {
  check_range("epsilon", value, 0.0, 1.0);
  return {ScheduleDecay::Constant, value, value, 0};
}

Schedule Schedule::decaying(ScheduleOf of, double start, double end, std::uint64_t episodes,
                            ScheduleDecay decay) {
  const std::string name = name_of(of);
  check_value(of, name + "0", start);
  check_value(of, name + "_min", end);
  check_decay(name, start, end, episodes, decay);
  return {decay, start, end, episodes};
}

Schedule Schedule::visit_count(double floor) {
  check_range("alpha_min", floor, 0.0, 1.0);
  return {ScheduleDecay::Visits, 1.0, floor, 0};
}

Schedule Schedule::checked(ScheduleOf of, const Schedule& def) {
  switch (def.decay) {
    case ScheduleDecay::Constant:
      return of == ScheduleOf::Alpha ? alpha(def.start) : epsilon(def.start);
    case ScheduleDecay::Visits:
      if (of != ScheduleOf::Alpha)
        throw std::invalid_argument("epsilon decay must not be 'visits' (1/n is alpha's)");
      return visit_count(def.end);
    case ScheduleDecay::Linear:
    case ScheduleDecay::Exponential:
      break;
  }
  return decaying(of, def.start, def.end, def.episodes, def.decay);
}

double Schedule::at(std::uint64_t episode, std::uint64_t visits) const {
  switch (decay) {
    case ScheduleDecay::Constant:
      return start;
    case ScheduleDecay::Visits:
      return std::max(1.0 / static_cast<double>(std::max<std::uint64_t>(visits, 1)), end);
    case ScheduleDecay::Linear:
    case ScheduleDecay::Exponential:
      break;
  }
  return std::clamp(decay_value(start, end, episodes, decay, episode), end, start);
}

std::string Schedule::describe() const {
  switch (decay) {
    case ScheduleDecay::Constant:
      return format_value(start);
    case ScheduleDecay::Visits:
      return end > 0.0 ? "1/n (min " + format_value(end) + ")" : std::string("1/n");
    case ScheduleDecay::Linear:
    case ScheduleDecay::Exponential:
      break;
  }
  return format_value(start) + "->" + format_value(end) + " " + std::string(to_string(decay)) +
         " over " + std::to_string(episodes) + " episodes";
}

}  // namespace pitch::learning
