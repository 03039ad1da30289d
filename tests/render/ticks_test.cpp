// Table-driven tests of axis ticks and labels.
#include "render/ticks.h"

#include <gtest/gtest.h>

#include <cmath>

namespace pitch::render {
namespace {

struct TickCase {
  double lo, hi;
  int target;
  std::vector<double> expected;
};

TEST(TicksTest, NiceTicksTable) {
  const std::vector<TickCase> cases = {
      {0.0, 1.0, 5, {0.0, 0.2, 0.4, 0.6, 0.8, 1.0}},
      {0.0, 100.0, 5, {0, 20, 40, 60, 80, 100}},
      {-3.7, 12.1, 5, {0, 5, 10}},
      {1.0, 100.0, 10, {10, 20, 30, 40, 50, 60, 70, 80, 90, 100}},
      {0.0, 5000.0, 5, {0, 1000, 2000, 3000, 4000, 5000}},
      {-1.0, 1.0, 4, {-1.0, -0.5, 0.0, 0.5, 1.0}},
      {0.013, 0.047, 4, {0.02, 0.03, 0.04}},
      {2.0, 2.0, 5, {2.0}},
      {12.0, 3.0, 3, {5.0, 10.0}},  // reversed limits
  };
  for (const TickCase& c : cases) {
    const std::vector<double> ticks = nice_ticks(c.lo, c.hi, c.target);
    ASSERT_EQ(ticks.size(), c.expected.size()) << c.lo << ".." << c.hi;
    for (std::size_t i = 0; i < ticks.size(); ++i) {
      EXPECT_NEAR(ticks[i], c.expected[i], 1e-9 * std::max(1.0, std::abs(c.expected[i])))
          << c.lo << ".." << c.hi << " tick " << i;
    }
  }
}

TEST(TicksTest, NiceStepIsOneTwoOrFiveTimesAPowerOfTen) {
  const std::vector<std::pair<double, double>> cases = {{10.0, 2.0}, {1.0, 0.2}, {7.3, 1.0},
                                                        {3.0, 0.5},  {1e6, 2e5}, {0.03, 0.005}};
  for (const auto& [range, step] : cases) {
    EXPECT_NEAR(nice_step(range, 5), step, step * 1e-9) << range;
  }
}

TEST(TicksTest, NoNegativeZero) {
  for (double t : nice_ticks(-1.0, 1.0, 4)) EXPECT_FALSE(t == 0.0 && std::signbit(t));
}

TEST(TicksTest, LogTicksTable) {
  const std::vector<std::pair<std::pair<double, double>, std::vector<double>>> cases = {
      {{1.0, 1e4}, {1, 10, 100, 1000, 10000}},
      {{3.0, 5e5}, {10, 100, 1000, 10000, 100000}},
      {{30.0, 3000.0}, {50, 100, 200, 500, 1000, 2000}},
      {{0.5, 9.0}, {0.5, 1, 2, 5}},
  };
  for (const auto& [range, expected] : cases) {
    const std::vector<double> ticks = log_ticks(range.first, range.second);
    ASSERT_EQ(ticks.size(), expected.size()) << range.first << ".." << range.second;
    for (std::size_t i = 0; i < ticks.size(); ++i) {
      EXPECT_NEAR(ticks[i], expected[i], expected[i] * 1e-9);
    }
  }
  EXPECT_TRUE(log_ticks(0.0, 10.0).empty());
  EXPECT_TRUE(log_ticks(-1.0, 10.0).empty());
}

TEST(TicksTest, FormatTickTable) {
  const std::vector<std::tuple<double, double, std::string>> cases = {
      {0.0, 0.2, "0"},      {0.4, 0.2, "0.4"},       {1.0, 0.2, "1.0"},       {20.0, 20.0, "20"},
      {-3.0, 1.0, "-3"},    {0.25, 0.05, "0.25"},    {1500.0, 500.0, "1500"}, {2e6, 1e6, "2e6"},
      {1e-5, 1e-5, "1e-5"}, {-2.5e7, 5e6, "-2.5e7"}, {1e-17, 0.1, "0"}};
  for (const auto& [value, step, text] : cases) {
    EXPECT_EQ(format_tick(value, step), text) << value << " step " << step;
  }
}

}  // namespace
}  // namespace pitch::render
