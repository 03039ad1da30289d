#include "learning/schedule.h"
#include "learning/format_value.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace pitch::learning {

namespace {

double decay_value(double start, double floor, std::uint64_t episodes, Decay decay,
                   std::uint64_t episode) {
  if (episode >= episodes) return floor;
  const double t = static_cast<double>(episode) / static_cast<double>(episodes);
  if (decay == Decay::Linear) return start + (floor - start) * t;
  return start * std::pow(floor / start, t);
}

void check_decay(std::string_view what, double start, double floor, std::uint64_t episodes,
                 Decay decay) {
  if (floor > start)
    throw std::invalid_argument(std::string(what) + "_min must not exceed " + std::string(what) +
                                "0 (got " + format_value(floor) + " > " + format_value(start) +
                                ")");
  if (episodes == 0)
    throw std::invalid_argument(std::string(what) + " decay episodes must be positive (got 0)");
  if (decay == Decay::Exponential && !(floor > 0.0))
    throw std::invalid_argument(std::string(what) + "_min must be > 0 for exponential decay (got " +
                                format_value(floor) + ")");
}

std::string describe_decay(double start, double floor, std::uint64_t episodes, Decay decay) {
  return format_value(start) + "->" + format_value(floor) + " " + std::string(to_string(decay)) +
         " over " + std::to_string(episodes) + " episodes";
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

std::optional<Decay> decay_shape(ScheduleDecay decay) {
  if (decay == ScheduleDecay::Linear) return Decay::Linear;
  if (decay == ScheduleDecay::Exponential) return Decay::Exponential;
  return std::nullopt;
}

std::string_view to_string(Decay decay) {
  return to_string(decay == Decay::Linear ? ScheduleDecay::Linear : ScheduleDecay::Exponential);
}

Decay decay_from_string(std::string_view name) {
  if (const auto d = value_in(alpha_decay_names(), name))
    if (const auto shape = decay_shape(*d)) return *shape;
  throw std::invalid_argument("decay must be '" + std::string(to_string(Decay::Linear)) + "' or '" +
                              std::string(to_string(Decay::Exponential)) + "' (got '" +
                              std::string(name) + "')");
}

EpsilonSchedule EpsilonSchedule::constant(double epsilon) {
  check_range("epsilon", epsilon, 0.0, 1.0);
  EpsilonSchedule s;
  s.start_ = s.floor_ = epsilon;
  return s;
}

EpsilonSchedule EpsilonSchedule::decaying(double eps0, double eps_min, std::uint64_t episodes,
                                          Decay decay) {
  check_range("epsilon0", eps0, 0.0, 1.0);
  check_range("epsilon_min", eps_min, 0.0, 1.0);
  check_decay("epsilon", eps0, eps_min, episodes, decay);
  EpsilonSchedule s;
  s.kind_ = Kind::Decaying;
  s.start_ = eps0;
  s.floor_ = eps_min;
  s.episodes_ = episodes;
  s.decay_ = decay;
  return s;
}

double EpsilonSchedule::at(std::uint64_t episode) const {
  if (kind_ == Kind::Constant) return start_;
  return std::clamp(decay_value(start_, floor_, episodes_, decay_, episode), floor_, start_);
}

std::string EpsilonSchedule::describe() const {
  if (kind_ == Kind::Constant) return format_value(start_);
  return describe_decay(start_, floor_, episodes_, decay_);
}

AlphaSchedule AlphaSchedule::constant(double alpha) {
  check_alpha("alpha", alpha);
  AlphaSchedule s;
  s.start_ = s.floor_ = alpha;
  return s;
}

AlphaSchedule AlphaSchedule::visit_count(double alpha_min) {
  check_range("alpha_min", alpha_min, 0.0, 1.0);
  AlphaSchedule s;
  s.kind_ = Kind::VisitCount;
  s.start_ = 1.0;
  s.floor_ = alpha_min;
  return s;
}

AlphaSchedule AlphaSchedule::decaying(double alpha0, double alpha_min, std::uint64_t episodes,
                                      Decay decay) {
  check_alpha("alpha0", alpha0);
  check_alpha("alpha_min", alpha_min);
  check_decay("alpha", alpha0, alpha_min, episodes, decay);
  AlphaSchedule s;
  s.kind_ = Kind::Decaying;
  s.start_ = alpha0;
  s.floor_ = alpha_min;
  s.episodes_ = episodes;
  s.decay_ = decay;
  return s;
}

double AlphaSchedule::at(std::uint64_t episode, std::uint64_t visits) const {
  switch (kind_) {
    case Kind::Constant:
      return start_;
    case Kind::VisitCount:
      return std::max(1.0 / static_cast<double>(std::max<std::uint64_t>(visits, 1)), floor_);
    case Kind::Decaying:
      return std::clamp(decay_value(start_, floor_, episodes_, decay_, episode), floor_, start_);
  }
  return start_;
}

std::string AlphaSchedule::describe() const {
  switch (kind_) {
    case Kind::Constant:
      return format_value(start_);
    case Kind::VisitCount:
      return floor_ > 0.0 ? "1/n (min " + format_value(floor_) + ")" : std::string("1/n");
    case Kind::Decaying:
      return describe_decay(start_, floor_, episodes_, decay_);
  }
  return {};
}

}  // namespace pitch::learning
