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
  const auto s = EpsilonSchedule::constant(0.1);
  EXPECT_DOUBLE_EQ(s.at(0), 0.1);
  EXPECT_DOUBLE_EQ(s.at(1'000'000), 0.1);
}

TEST(EpsilonSchedule, LinearDecayReachesTheFloorAfterNEpisodes) {
  const auto s = EpsilonSchedule::decaying(0.5, 0.1, 100, Decay::Linear);
  EXPECT_DOUBLE_EQ(s.at(0), 0.5);
  EXPECT_NEAR(s.at(25), 0.4, 1e-12);
  EXPECT_NEAR(s.at(50), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(s.at(100), 0.1);
  EXPECT_DOUBLE_EQ(s.at(5000), 0.1);
}

TEST(EpsilonSchedule, ExponentialDecayIsGeometric) {
  const auto s = EpsilonSchedule::decaying(1.0, 0.01, 100, Decay::Exponential);
  EXPECT_DOUBLE_EQ(s.at(0), 1.0);
  EXPECT_NEAR(s.at(50), 0.1, 1e-12);
  EXPECT_NEAR(s.at(25), std::sqrt(0.1), 1e-12);
  EXPECT_DOUBLE_EQ(s.at(100), 0.01);
  EXPECT_DOUBLE_EQ(s.at(101), 0.01);
}

TEST(EpsilonSchedule, RefusesBadValues) {
  expect_invalid([] { EpsilonSchedule::constant(1.5); }, "epsilon", "1.5");
  expect_invalid([] { EpsilonSchedule::constant(-0.1); }, "epsilon", "-0.1");
  expect_invalid([] { EpsilonSchedule::constant(std::nan("")); }, "epsilon", "nan");
  expect_invalid([] { EpsilonSchedule::decaying(0.1, 0.5, 10, Decay::Linear); }, "epsilon_min",
                 "0.5");
  expect_invalid([] { EpsilonSchedule::decaying(0.5, 0.1, 0, Decay::Linear); }, "episodes", "0");
  expect_invalid([] { EpsilonSchedule::decaying(0.5, 0.0, 10, Decay::Exponential); }, "epsilon_min",
                 "0");
}

TEST(AlphaSchedule, ConstantVisitCountAndDecaying) {
  EXPECT_DOUBLE_EQ(AlphaSchedule::constant(0.5).at(123, 9), 0.5);
  const auto n = AlphaSchedule::visit_count();
  EXPECT_TRUE(n.needs_visits());
  EXPECT_DOUBLE_EQ(n.at(0, 1), 1.0);
  EXPECT_DOUBLE_EQ(n.at(0, 4), 0.25);
  EXPECT_DOUBLE_EQ(AlphaSchedule::visit_count(0.1).at(0, 1000), 0.1);
  const auto d = AlphaSchedule::decaying(0.5, 0.1, 10, Decay::Linear);
  EXPECT_FALSE(d.needs_visits());
  EXPECT_NEAR(d.at(5), 0.3, 1e-12);
  EXPECT_DOUBLE_EQ(d.at(10), 0.1);
}

TEST(AlphaSchedule, RefusesBadValues) {
  expect_invalid([] { AlphaSchedule::constant(0.0); }, "alpha", "(got 0)");
  expect_invalid([] { AlphaSchedule::constant(1.25); }, "alpha", "1.25");
  expect_invalid([] { AlphaSchedule::visit_count(2.0); }, "alpha_min", "2");
  expect_invalid([] { AlphaSchedule::decaying(0.5, 0.0, 10, Decay::Linear); }, "alpha_min", "0");
  EXPECT_NO_THROW(AlphaSchedule::constant(1.0));
}

TEST(Decay, ParsesNames) {
  EXPECT_EQ(decay_from_string("linear"), Decay::Linear);
  EXPECT_EQ(decay_from_string("exponential"), Decay::Exponential);
  expect_invalid([] { decay_from_string("cubic"); }, "decay", "cubic");
}

}  // namespace
}  // namespace pitch::learning
