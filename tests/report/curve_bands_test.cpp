// The report's learning-curve numbers (tools/report/report_images.h curve_bands) on hand-made
// runs: each run's trailing moving average over its kind's window (keepaway: 300 episodes), a
// "no measurement" value never averaged in, and episodes as they are for window 1; keepaway's
// curve per seed with its IQM band and each configuration's own benchmark lines (seed_curves).
#include <gtest/gtest.h>

#include <vector>

#include "tools/stats/stats.h"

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

// Keepaway's curve: one line per seed against its own simulated hours, the IQM over seeds at
// each point, and the benchmark lines of each configuration's runs, not the experiment's mean
// (the pass changes the benchmarks).
TEST(CurveBands, KeepawaySeedCurvesHaveAnIqmBandAndBenchmarksPerConfiguration) {
  const auto kind = worlds::ExperimentKind::kKeepaway;
  std::vector<ReportRun> runs;
  for (int k = 0; k < 8; ++k) {
    std::vector<double> d(400), h(400);
    double hours = 0;
    for (std::size_t i = 0; i < d.size(); ++i) {
      d[i] = 2.0 + k + (i % 3);  // seed k: k + 2 .. k + 4
      hours += d[i] / 3600;
      h[i] = hours;
    }
    ReportRun r = run_of(kind, "episode_duration", d);
    r.metrics.names.push_back("simulated_hours");
    r.metrics.columns["simulated_hours"] = h;
    const bool dribbler = k >= 4;
    r.files.summary["episode_duration_hand_coded"] = dribbler ? 6.5 + k : 2.0 + k;
    r.files.summary["episode_duration_random"] = dribbler ? 4.0 : 3.0;
    runs.push_back(std::move(r));
  }
  ReportExperiment e;
  e.kind = "keepaway";
  for (int c = 0; c < 2; ++c) {
    ReportConfig config;
    config.label = c == 0 ? "walk-round" : "dribbler";
    for (int k = 4 * c; k < 4 * c + 4; ++k)
      config.runs.push_back(&runs[static_cast<std::size_t>(k)]);
    e.configs.push_back(config);
  }
  const std::vector<SeedCurves> curves =
      seed_curves(e, "episode_duration", CurveAxis::kSimulatedHours);
  ASSERT_EQ(curves.size(), 2u);
  for (std::size_t c = 0; c < 2; ++c) {
    SCOPED_TRACE(c);
    const SeedCurves& sc = curves[c];
    ASSERT_EQ(sc.run_x.size(), 4u);
    ASSERT_EQ(sc.iqm.size(), 400u);  // 400 episodes: no thinning
    // The last point: each seed's trailing 300-episode mean, against its own hours.
    std::vector<double> at_end;
    for (std::size_t k = 0; k < 4; ++k) {
      const ReportRun& r = *e.configs[c].runs[k];
      EXPECT_EQ(sc.run_x[k].back(), r.metrics.columns.at("simulated_hours").back());
      double sum = 0;
      for (std::size_t i = 100; i < 400; ++i) sum += r.metrics.columns.at("episode_duration")[i];
      EXPECT_NEAR(sc.run_y[k].back(), sum / 300, 1e-9);
      at_end.push_back(sum / 300);
    }
    EXPECT_NEAR(sc.iqm.back(), stats::iqm(at_end), 1e-9);
    EXPECT_LE(sc.lower.back(), sc.iqm.back());
    EXPECT_GE(sc.upper.back(), sc.iqm.back());
    // Benchmarks: this configuration's mean, in the kind's order (hand-coded, random, hold).
    ASSERT_EQ(sc.references.size(), 2u);  // no run has episode_duration_hold
    const double hand = c == 0 ? (2 + 3 + 4 + 5) / 4.0 : (10.5 + 11.5 + 12.5 + 13.5) / 4.0;
    EXPECT_DOUBLE_EQ(sc.references[0].second, hand);
    EXPECT_DOUBLE_EQ(sc.references[1].second, c == 0 ? 3.0 : 4.0);
  }
  // Against episodes every seed shares the x axis.
  const std::vector<SeedCurves> per_episode =
      seed_curves(e, "episode_duration", CurveAxis::kEpisodes);
  EXPECT_EQ(per_episode[0].x.back(), 400.0);
  // No run has env_steps: no line against them.
  EXPECT_TRUE(seed_curves(e, "episode_duration", CurveAxis::kEnvironmentSteps)[0].iqm.empty());
}

}  // namespace
}  // namespace pitch::report
