// Epsilon and alpha schedules: values at given episodes, refusal of bad hyperparameters.
#include "learning/schedule.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

namespace pitch::learning {
namespace {

/// Expects `f` to throw std::invalid_argument whose message contains every fragment.
void expect_invalid(const std::function<void()>& f, const std::string& name,
                    const std::string& value) {
  try {
    f();
    ADD_FAILURE() << "no exception for " << name;
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(name), std::string::npos) << what;
    EXPECT_NE(what.find(value), std::string::npos) << what;
  }
}

TEST(EpsilonSchedule, ConstantIsConstant) {
  const auto s = Schedule::epsilon(0.1);
  EXPECT_DOUBLE_EQ(s.at(0), 0.1);
  EXPECT_DOUBLE_EQ(s.at(1'000'000), 0.1);
}

TEST(EpsilonSchedule, LinearDecayReachesTheFloorAfterNEpisodes) {
  const auto s = Schedule::decaying(ScheduleOf::Epsilon, 0.5, 0.1, 100, ScheduleDecay::Linear);
  EXPECT_DOUBLE_EQ(s.at(0), 0.5);
  EXPECT_NEAR(s.at(25), 0.4, 1e-12);
  EXPECT_NEAR(s.at(50), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(s.at(100), 0.1);
  EXPECT_DOUBLE_EQ(s.at(5000), 0.1);
}

TEST(EpsilonSchedule, ExponentialDecayIsGeometric) {
  const auto s =
      Schedule::decaying(ScheduleOf::Epsilon, 1.0, 0.01, 100, ScheduleDecay::Exponential);
  EXPECT_DOUBLE_EQ(s.at(0), 1.0);
  EXPECT_NEAR(s.at(50), 0.1, 1e-12);
  EXPECT_NEAR(s.at(25), std::sqrt(0.1), 1e-12);
  EXPECT_DOUBLE_EQ(s.at(100), 0.01);
  EXPECT_DOUBLE_EQ(s.at(101), 0.01);
}

TEST(EpsilonSchedule, RefusesBadValues) {
  expect_invalid([] { Schedule::epsilon(1.5); }, "epsilon", "1.5");
  expect_invalid([] { Schedule::epsilon(-0.1); }, "epsilon", "-0.1");
  expect_invalid([] { Schedule::epsilon(std::nan("")); }, "epsilon", "nan");
  expect_invalid(
      [] { Schedule::decaying(ScheduleOf::Epsilon, 0.1, 0.5, 10, ScheduleDecay::Linear); },
      "epsilon_min", "0.5");
  expect_invalid(
      [] { Schedule::decaying(ScheduleOf::Epsilon, 0.5, 0.1, 0, ScheduleDecay::Linear); },
      "episodes", "0");
  expect_invalid(
      [] { Schedule::decaying(ScheduleOf::Epsilon, 0.5, 0.0, 10, ScheduleDecay::Exponential); },
      "epsilon_min", "0");
}

TEST(AlphaSchedule, ConstantVisitCountAndDecaying) {
  EXPECT_DOUBLE_EQ(Schedule::alpha(0.5).at(123, 9), 0.5);
  const auto n = Schedule::visit_count();
  EXPECT_TRUE(n.needs_visits());
  EXPECT_DOUBLE_EQ(n.at(0, 1), 1.0);
  EXPECT_DOUBLE_EQ(n.at(0, 4), 0.25);
  EXPECT_DOUBLE_EQ(Schedule::visit_count(0.1).at(0, 1000), 0.1);
  const auto d = Schedule::decaying(ScheduleOf::Alpha, 0.5, 0.1, 10, ScheduleDecay::Linear);
  EXPECT_FALSE(d.needs_visits());
  EXPECT_NEAR(d.at(5), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(d.at(10), 0.1);
}

TEST(AlphaSchedule, RefusesBadValues) {
  expect_invalid([] { Schedule::alpha(0.0); }, "alpha", "(got 0)");
  expect_invalid([] { Schedule::alpha(1.25); }, "alpha", "1.25");
  expect_invalid([] { Schedule::visit_count(2.0); }, "alpha_min", "2");
  expect_invalid([] { Schedule::decaying(ScheduleOf::Alpha, 0.5, 0.0, 10, ScheduleDecay::Linear); },
                 "alpha_min", "0");
  EXPECT_NO_THROW(Schedule::alpha(1.0));
}

TEST(ScheduleDecay, OneSpellingEach) {
  for (const auto& n : kScheduleDecayNames) {
    EXPECT_EQ(to_string(n.value), n.name);
    EXPECT_EQ(value_in(alpha_decay_names(), n.name), n.value);
  }
  EXPECT_FALSE(value_in(epsilon_decay_names(), "visits"));
  EXPECT_TRUE(decays(ScheduleDecay::Linear));
  EXPECT_TRUE(decays(ScheduleDecay::Exponential));
  EXPECT_FALSE(decays(ScheduleDecay::Constant));
  EXPECT_FALSE(decays(ScheduleDecay::Visits));
}

TEST(Schedule, CheckedIsTheMakerOfItsDecay) {
  // A world file's schedule (as the loader fills it) becomes the maker's: a constant's end and
  // episodes are normalised away, a decay is kept.
  EXPECT_EQ(Schedule::checked(ScheduleOf::Alpha, {ScheduleDecay::Constant, 0.3, 0.9, 7}),
            Schedule::alpha(0.3));
  EXPECT_EQ(Schedule::checked(ScheduleOf::Epsilon, {ScheduleDecay::Constant, 0.0, 0.1, 1}),
            Schedule::epsilon(0.0));
  EXPECT_EQ(Schedule::checked(ScheduleOf::Alpha, {ScheduleDecay::Visits, 1.0, 0.01, 1}),
            Schedule::visit_count(0.01));
  const Schedule d{ScheduleDecay::Exponential, 0.5, 0.05, 20};
  EXPECT_EQ(Schedule::checked(ScheduleOf::Epsilon, d), d);
  // Each setting's range and names: epsilon may be 0, alpha may not; 1/n is alpha's.
  expect_invalid(
      [] {
        Schedule::checked(ScheduleOf::Alpha, {ScheduleDecay::Constant, 0, 0, 1});
      },
      "alpha", "(got 0)");
  expect_invalid(
      [] {
        Schedule::checked(ScheduleOf::Alpha, {ScheduleDecay::Linear, 0.5, 0.0, 10});
      },
      "alpha_min", "(got 0)");
  EXPECT_NO_THROW(Schedule::checked(ScheduleOf::Epsilon, {ScheduleDecay::Linear, 0.5, 0.0, 10}));
  expect_invalid(
      [] {
        Schedule::checked(ScheduleOf::Epsilon, {ScheduleDecay::Visits, 1.0, 0.0, 1});
      },
      "epsilon", "visits");
}

TEST(Schedule, DescribesItself) {
  // Values as learning::format_value writes them (round trip: 0.1 is 0.10000000000000001).
  EXPECT_EQ(Schedule::epsilon(0.5).describe(), "0.5");
  EXPECT_EQ(Schedule::epsilon(0.1).describe(), "0.10000000000000001");
  EXPECT_EQ(Schedule::visit_count().describe(), "1/n");
  EXPECT_EQ(Schedule::visit_count(0.125).describe(), "1/n (min 0.125)");
  EXPECT_EQ(Schedule::decaying(ScheduleOf::Epsilon, 0.5, 0.25, 1000, ScheduleDecay::Exponential)
                .describe(),
            "0.5->0.25 exponential over 1000 episodes");
}

}  // namespace
}  // namespace pitch::learning
