// pitch report documents: the decision report (report.md, a self-contained report.html and
// report.json with every number) for run and sweep directories.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace pitch::report {

/// What to write.
struct ReportOptions {
  std::vector<std::filesystem::path> inputs;  ///< run or sweep directories
  std::filesystem::path out;                  ///< report directory (images/ beside the files)
  bool quiet = false;
  /// The inputs are a quick run (`pitch reproduce --quick`): the report says so at the top.
  bool quick = false;
};

/// Writes OUT/report.md, OUT/report.html, OUT/report.json and OUT/images/*.png; returns
/// report.json. runs::InputError for inputs that are not run or sweep directories.
nlohmann::json write_report(const ReportOptions& options);

}  // namespace pitch::report
