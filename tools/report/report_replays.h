// pitch report replays: the replay pages of the best and the worst seed of every configuration
// of an experiment, written beside report.html so that it links them with relative paths.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "tools/report/report_data.h"

namespace pitch::report {

/// One replay page written for the report.
struct ReportReplay {
  std::string config;          ///< configuration label
  std::string which;           ///< "best" or "worst"
  std::string run;             ///< the run's id
  double value = 0.0;          ///< its primary figure
  std::filesystem::path file;  ///< the page, inside the report directory
};

/// Writes `out_dir`/<kind>_<config>_<best|worst>.html for every configuration of `e` whose runs
/// record trajectories: the runs with the best and the worst value of `primary` (one page when a
/// configuration has one run). Runs whose kind records nothing to replay are left out.
std::vector<ReportReplay> write_config_replays(const ReportExperiment& e, const Figure& primary,
                                               const std::filesystem::path& out_dir);

}  // namespace pitch::report
