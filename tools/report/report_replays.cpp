#include "tools/report/report_replays.h"

#include <cmath>
#include <limits>

#include "tools/report/replay_html.h"
#include "tools/report/report_kinds.h"

namespace pitch::report {
namespace {

namespace fs = std::filesystem;

/// A label as a file name: letters, digits, '.', '-' and '_' kept, anything else '_'.
std::string file_part(const std::string& s) {
  std::string o;
  for (char c : s) {
    const bool keep = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                      c == '.' || c == '-' || c == '_';
    o += keep ? c : '_';
  }
  return o.empty() ? "_" : o;
}

bool replays(const ReportRun& run) {
  return report_kind(run.files.world).replay != nullptr;
}

}  // namespace

std::vector<ReportReplay> write_config_replays(const ReportExperiment& e, const Figure& primary,
                                               const fs::path& out_dir) {
  std::vector<ReportReplay> out;
  for (const auto& c : e.configs) {
    // A missing value (a censored "time to" figure: never got there) ranks last.
    const double missing = primary.lower_is_better ? std::numeric_limits<double>::infinity()
                                                   : -std::numeric_limits<double>::infinity();
    const ReportRun* best = nullptr;
    const ReportRun* worst = nullptr;
    double best_v = 0, worst_v = 0;
    for (const ReportRun* run : c.runs) {
      if (!replays(*run)) continue;
      double v = figure_value(*run, primary);
      if (std::isnan(v)) v = missing;
      const auto better = [&](double a, double b) {
        return primary.lower_is_better ? a < b : a > b;
      };
      if (!best || better(v, best_v)) best = run, best_v = v;
      if (!worst || better(worst_v, v)) worst = run, worst_v = v;
    }
    if (!best) continue;
    std::vector<std::pair<std::string, const ReportRun*>> picks = {{"best", best}};
    if (worst != best) picks.push_back({"worst", worst});
    for (const auto& [which, run] : picks) {
      const fs::path file =
          out_dir / (file_part(e.id()) + "_" + file_part(c.label) + "_" + which + ".html");
      fs::create_directories(out_dir);
      write_replay(run->files.dir, "", file);
      out.push_back({c.label, which, run->id, figure_value(*run, primary), file});
    }
  }
  return out;
}

}  // namespace pitch::report
