// Shared by fuzz_summary and fuzz_metrics: a real run directory (from the seed
// tools/fuzz/seeds/run_files/run and .../metrics) with one of its files replaced by the fuzz
// input, read back the way `pitch report` reads it: load_report_runs, group_runs, every
// figure's value and the statistics over them.
#pragma once

#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include "tools/fuzz/fuzz_common.h"
#include "tools/report/report_data.h"
#include "tools/runs/errors.h"
#include "tools/stats/stats.h"
#include "worlds/config_error.h"

namespace pitch::fuzz {

/// The seed run's files: config.yaml, summary.json, manifest.json, metrics.csv.
struct BaseRun {
  std::string config, summary, manifest, metrics;
};

/// The seed run, read once from the source tree.
inline const BaseRun& base_run() {
  static const BaseRun run = [] {
    const std::string seeds = std::string(PITCH_SOURCE_DIR) + "/tools/fuzz/seeds/run_files/";
    BaseRun r;
    const auto parts = split_at(get_file(seeds + "run").substr(1), "\n#file\n");
    r.config = parts.at(0);
    r.summary = parts.at(1);
    r.manifest = parts.at(2);
    r.metrics = get_file(seeds + "metrics").substr(1);
    return r;
  }();
  return run;
}

/// Writes `run` as a run directory `dir` and reads it back as `pitch report` does. Only
/// runs::InputError (and ConfigError for config.yaml) are accepted outcomes: they propagate
/// only as those types, anything else escapes to libFuzzer as a finding.
inline void report_pipeline(const std::filesystem::path& dir, const BaseRun& run) {
  std::filesystem::create_directories(dir);
  put_file(dir / "config.yaml", run.config);
  put_file(dir / "summary.json", run.summary);
  put_file(dir / "manifest.json", run.manifest);
  put_file(dir / "metrics.csv", run.metrics);
  std::vector<std::string> warnings;
  try {
    // Twice the same run: the report groups them into one configuration of two seeds.
    const auto runs = pitch::report::load_report_runs({dir, dir}, warnings);
    for (const auto& e : pitch::report::group_runs(runs)) {
      for (const auto& f : e.figures) {
        // As report_document: per configuration the values of the runs that have the figure
        // (NaN left out), its mean and CI; tests between consecutive configurations.
        std::vector<std::vector<double>> per_config;
        for (const auto& c : e.configs) {
          std::vector<double> values;
          for (const auto* r : c.runs) {
            const double x = pitch::report::figure_value(*r, f);
            if (!std::isnan(x)) values.push_back(x);
            (void)pitch::report::converged(*r);
          }
          (void)pitch::stats::mean_ci(values);
          per_config.push_back(std::move(values));
        }
        for (std::size_t i = 1; i < per_config.size(); ++i) {
          (void)pitch::stats::welch_t_test(per_config[i - 1], per_config[i]);
          (void)pitch::stats::mann_whitney_u(per_config[i - 1], per_config[i]);
        }
      }
      for (const auto& curve : e.curves)
        for (const auto& c : e.configs)
          for (const auto* r : c.runs) (void)pitch::report::final_mean(r->metrics.at(curve));
    }
  } catch (const pitch::runs::InputError&) {
  } catch (const pitch::worlds::ConfigError&) {
  }
}

}  // namespace pitch::fuzz
