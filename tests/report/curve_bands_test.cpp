// The report's learning-curve numbers (tools/report/report_images.h curve_bands) on hand-made
// runs: each run's trailing moving average over its kind's window (keepaway: 300 episodes), a
// "no measurement" value never averaged in, and episodes as they are for window 1.
#include <gtest/gtest.h>

#include <vector>

#include "tools/report/report_images.h"
#include "tools/runs/kinds.h"

namespace pitch::report {
namespace {

ReportRun run_of(worlds::ExperimentKind kind, const std::string& column,
                 const std::vector<double>& values) {
  ReportRun r;
  r.files.world.kind = kind;
  r.metrics.names = {column};
  r.metrics.columns[column] = values;
  return r;
}

ReportExperiment experiment_of(const std::vector<const ReportRun*>& runs) {
  ReportExperiment e;
  e.kind = "k";
  ReportConfig c;
  c.label = "c";
  c.runs = runs;
  e.configs.push_back(c);
  return e;
}

TEST(CurveBands, AKeepawayCurveIsEachRunsTrailingMovingAverage) {
  const int window = runs::kind_spec(worlds::ExperimentKind::kKeepaway).curve_window;
  ASSERT_EQ(window, 300);
  std::vector<double> a(700), b(700);
  for (int i = 0; i < 700; ++i) {
    a[static_cast<std::size_t>(i)] = i % 7;            // 0..6 repeating
    b[static_cast<std::size_t>(i)] = i < 350 ? 2 : 4;  // a step
  }
  const ReportRun ra = run_of(worlds::ExperimentKind::kKeepaway, "episode_duration", a);
  const ReportRun rb = run_of(worlds::ExperimentKind::kKeepaway, "episode_duration", b);
  const ReportExperiment e = experiment_of({&ra, &rb});
  const std::vector<CurveBand> bands = curve_bands(e, "episode_duration");
  ASSERT_EQ(bands.size(), 1u);
  ASSERT_EQ(bands[0].mean.size(), 700u);
  const auto trailing = [&](const std::vector<double>& v, std::size_t i) {
    const std::size_t from = i + 1 >= static_cast<std::size_t>(window) ? i + 1 - window : 0;
    double s = 0;
    for (std::size_t k = from; k <= i; ++k) s += v[k];
    return s / static_cast<double>(i + 1 - from);
  };
  for (std::size_t i : {0u, 1u, 298u, 299u, 300u, 349u, 350u, 500u, 649u, 699u}) {
    SCOPED_TRACE(i);
    const double want = (trailing(a, i) + trailing(b, i)) / 2;
    EXPECT_NEAR(bands[0].mean[i], want, 1e-9);
    EXPECT_LE(bands[0].lower[i], bands[0].mean[i]);
    EXPECT_GE(bands[0].upper[i], bands[0].mean[i]);
  }
  // After the step has left the window, run b's average is 4 exactly.
  EXPECT_NEAR(bands[0].mean[699], (trailing(a, 699) + 4.0) / 2, 1e-9);
}

TEST(CurveBands, WindowOneIsEveryEpisodeAndMissingValuesAreLeftOut) {
  // Ball finding's greedy_steps is -1 where no greedy path reached the ball.
  const ReportRun r =
      run_of(worlds::ExperimentKind::kBallFinding, "greedy_steps", {-1, 30, 20, -1, 17});
  const ReportExperiment e = experiment_of({&r});
  const std::vector<CurveBand> bands = curve_bands(e, "greedy_steps");
  ASSERT_EQ(bands.size(), 1u);
  EXPECT_EQ(bands[0].episode, (std::vector<double>{2, 3, 5}));
  EXPECT_EQ(bands[0].mean, (std::vector<double>{30, 20, 17}));
}

}  // namespace
}  // namespace pitch::report
