// format_value (exact round trip) and format_figure (for people).
#include "learning/format_value.h"

#include <gtest/gtest.h>

#include <limits>
#include <string>

namespace pitch::learning {
namespace {

TEST(FormatFigure, FourSignificantDigitsWithoutTrailingZeros) {
  EXPECT_EQ(format_figure(-254.6399999999997), "-254.6");
  EXPECT_EQ(format_figure(0.0125), "0.0125");
  EXPECT_EQ(format_figure(1.0 / 3), "0.3333");
  EXPECT_EQ(format_figure(0.99999), "1");
  EXPECT_EQ(format_figure(2.5, 2), "2.5");
}

TEST(FormatFigure, WholeNumbersStayWhole) {
  EXPECT_EQ(format_figure(35), "35");
  EXPECT_EQ(format_figure(22924), "22924");
  EXPECT_EQ(format_figure(0), "0");
  EXPECT_EQ(format_figure(12345.678), "12346");
}

TEST(FormatFigure, ExponentOnlyForTinyAndHuge) {
  EXPECT_EQ(format_figure(1e-7), "1e-07");
  EXPECT_EQ(format_figure(2e16), "2e+16");
  EXPECT_EQ(format_figure(std::numeric_limits<double>::infinity()), "inf");
  EXPECT_EQ(format_figure(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(format_figure(std::numeric_limits<double>::quiet_NaN()), "nan");
}

TEST(FormatValue, RoundTrips) {
  const double v = -254.6399999999997;
  EXPECT_EQ(std::stod(format_value(v)), v);
}

}  // namespace
}  // namespace pitch::learning
