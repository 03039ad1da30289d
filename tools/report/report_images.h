// pitch report images: learning curves with 95% bands, policy maps, state-visit heat maps and
// the trajectory images of representative runs, all drawn with render/.
#pragma once

#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

#include "render/renderer.h"
#include "tools/report/report_data.h"
#include "tools/stats/bootstrap.h"
#include "tools/stats/stats.h"

namespace pitch::report {

/// Fewer runs than this in a configuration: its performance profile has no bootstrap band (it
/// would cover most of [0, 1]); the steps are drawn with a dot at each instead.
inline constexpr std::size_t kMinProfileBandRuns = 5;

/// One curve's numbers per configuration: per-episode mean and 95% CI over seeds.
struct CurveBand {
  std::string config;
  std::vector<double> episode, mean, lower, upper;
  /// The column can hold a failure (greedy_steps -1): `mean` is then the median over seeds
  /// with failures ranked worst, and episodes where half the runs or more failed have no point.
  bool failures_ranked = false;
  /// Mean over seeds of the environment steps spent up to and including each episode (empty
  /// when the runs have no env_steps column).
  std::vector<double> env_steps;
  /// Mean over seeds of the simulated hours of play up to and including each episode (empty
  /// when the runs have no simulated_hours column: keepaway has one).
  std::vector<double> simulated_hours;
};

/// The per-episode mean and 95% band of `column` for every configuration (episodes up to the
/// shortest run of each configuration). The band is a seeded percentile bootstrap of the mean
/// (200 resamples per episode), so it stays inside what the column can take.
std::vector<CurveBand> curve_bands(const ReportExperiment& e, const std::string& column);

/// The budget axis a curve is drawn against.
enum class CurveAxis { kEpisodes, kEnvironmentSteps, kSimulatedHours };

/// Keepaway's curve of one configuration as the study draws it: each seed's trailing moving
/// average (the kind's window) against the axis, the interquartile mean over seeds with its 95%
/// bootstrap band (200 seeded resamples per point), and the benchmark lines of this
/// configuration's own runs (each CurveReference figure's mean over them: a configuration that
/// changes the benchmark, such as the pass, gets its own lines). Points are thinned to at most
/// about 1500 per line (every k-th episode, the last one kept).
struct SeedCurves {
  std::string config;
  std::vector<std::vector<double>> run_x, run_y;           ///< one line per run
  std::vector<double> x, iqm, lower, upper;                ///< x: the mean over runs at each point
  std::vector<std::pair<std::string, double>> references;  ///< label, value
};

/// The SeedCurves of every configuration of `e` for `column` against `axis` (a run without the
/// axis's column, or an axis no run has, gives no line).
std::vector<SeedCurves> seed_curves(const ReportExperiment& e, const std::string& column,
                                    CurveAxis axis);

/// Draws the learning curve of `column` (one colour per configuration, log y for step counts
/// spanning over a decade) against `axis` to `path`. Keepaway's is seed_curves': the seeds as
/// thin lines, the IQM band, and each configuration's benchmark lines in its colour.
void draw_curve(render::Renderer& r, const ReportExperiment& e, const std::string& column,
                const std::filesystem::path& path, CurveAxis axis = CurveAxis::kEpisodes);

/// The values of figure `f` of a configuration's runs that a performance profile counts:
/// runs without the figure are left out; a censored run (never converged) holds a value past
/// every threshold.
std::vector<double> profile_sample(const ReportConfig& config, const Figure& f);

/// The thresholds of `f`'s profile in experiment `e`: every distinct measured value of its
/// runs (censored placeholders left out), sorted, and the figure's natural threshold.
std::vector<double> profile_thresholds(const ReportExperiment& e, const Figure& f);

/// Draws the performance profile of `f` (a step curve per configuration: the share of runs at
/// or better than each value, with a 95% bootstrap band; the natural threshold as a grey line)
/// to `path`; false (nothing drawn) when no run has a measured value.
bool draw_performance_profile(render::Renderer& r, const ReportExperiment& e, const Figure& f,
                              const std::filesystem::path& path);

/// Draws the greedy action of every cell for the ball's area from the run's q.qtable; false
/// (nothing drawn) when the run is not ball finding.
bool draw_policy_map(render::Renderer& r, const ReportRun& run, const std::filesystem::path& path);

/// Draws how many decisions the agent made in each area over every training episode of the
/// configuration's runs (their q.visits.csv); false when no run has one or it is not ball
/// finding.
bool draw_visit_heat_map(render::Renderer& r, const ReportConfig& config,
                         const std::filesystem::path& path);

/// The run whose primary figure is the median of its configuration (ties: the first).
const ReportRun& representative_run(const ReportConfig& config, const Figure& primary);

/// The trajectory images of `run` (its images/ or, when absent, drawn into `out_dir`):
/// the overlay of recorded episodes and the greedy path. Empty for runs render cannot draw.
std::vector<std::filesystem::path> trajectory_images(const ReportRun& run,
                                                     const std::filesystem::path& out_dir);

}  // namespace pitch::report
