// pitch::runs reproduce (reproduce.h): the paper's sweeps checked, then run.
#include "tools/runs/reproduce.h"

#include <map>

#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"

namespace pitch::runs {
namespace {

namespace fs = std::filesystem;

/// The sweep folder of a request, which must be a readable folder.
fs::path sweeps_dir(const ReproduceRequest& r) {
  const fs::path dir = r.sweeps.empty() ? default_sweeps_dir() : r.sweeps;
  std::error_code ec;
  const fs::file_status st = fs::status(dir, ec);  // a symlink loop: an error code
  if (ec && ec != std::errc::no_such_file_or_directory)
    throw InputError(dir.string() + ": cannot read the sweep folder: " + ec.message());
  if (!fs::is_directory(st)) throw InputError(dir.string() + ": no sweep folder (use --sweeps)");
  return dir;
}

/// Every paper sweep file in `dir`, loaded and checked (missing ones noted and skipped).
std::vector<worlds::Sweep> load_paper_sweeps(const fs::path& dir, const ReproduceRequest& r) {
  std::vector<worlds::Sweep> sweeps;
  for (const PaperSweep& paper : kPaperSweeps) {
    const fs::path file = dir / paper.file;
    std::error_code ec;
    const fs::file_status st = fs::status(file, ec);
    if (ec && ec != std::errc::no_such_file_or_directory)
      throw InputError(file.string() + ": cannot read the sweep file: " + ec.message());
    if (fs::exists(st) && !fs::is_regular_file(st))
      throw InputError(file.string() + ": not a regular file (a sweep file is needed)");
    if (!fs::exists(st)) {
      if (r.log) r.log("reproduce: " + file.string() + " not found, skipped");
      continue;
    }
    worlds::Sweep sweep = worlds::load_sweep(file.string());
    if (r.quick) sweep = worlds::quick_variant(sweep);
    check_sweep_names(sweep);
    sweeps.push_back(std::move(sweep));
  }
  if (sweeps.empty()) throw InputError(dir.string() + ": none of the paper's sweep files");
  return sweeps;
}

/// Every output folder found before the first job runs: two sweeps of one name would share a
/// folder, one named like the report's folder would collide with it, and each must be one
/// pitch may write (a sweep's own, to resume, or absent or empty).
void check_folders(const ReproducePlan& plan) {
  std::map<fs::path, std::string> folder_of;  // output folder -> sweep file
  for (std::size_t i = 0; i < plan.sweeps.size(); ++i) {
    const worlds::Sweep& sweep = plan.sweeps[i];
    const fs::path& dir = plan.dirs[i];
    if (dir.filename() == plan.report.filename())
      throw InputError(sweep.path + ": name '" + sweep.name + "' would write into " + dir.string() +
                       ", the report's folder; rename the sweep");
    const auto [it, fresh] = folder_of.emplace(dir, sweep.path);
    if (!fresh)
      throw InputError(sweep.path + ": name '" + sweep.name + "' is also the name of " +
                       it->second + " (both would write into " + dir.string() + "); rename one");
  }
  for (const fs::path& dir : plan.dirs) {
    const std::string why = output_dir_problem(dir, "sweep");
    if (!why.empty() && !fs::exists(dir / "sweep.json"))
      throw InputError(dir.string() + ": " + why);
  }
  if (const std::string why = output_dir_problem(plan.report, "report"); !why.empty())
    throw InputError(plan.report.string() + ": " + why);
}

}  // namespace

fs::path default_sweeps_dir() {
  if (fs::is_directory("worlds/sweeps")) return "worlds/sweeps";
  return fs::path(PITCH_SOURCE_DIR) / "worlds" / "sweeps";
}

ReproducePlan plan_reproduce(const ReproduceRequest& r) {
  ReproducePlan plan;
  plan.sweeps = load_paper_sweeps(sweeps_dir(r), r);
  plan.report = r.out / "report";
  for (const worlds::Sweep& sweep : plan.sweeps)
    plan.dirs.push_back(r.out / (sweep.name + (r.quick ? "-quick" : "")));
  check_folders(plan);
  return plan;
}

ReproduceOutcome run_reproduce(const ReproducePlan& plan, const ReproduceRequest& r) {
  ReproduceOutcome outcome;
  for (std::size_t i = 0; i < plan.sweeps.size(); ++i) {
    SweepOptions options;
    options.out = plan.dirs[i];
    options.jobs = r.jobs;
    options.log = r.log;
    options.resume = true;  // a rerun continues where an interrupted one stopped
    options.command = r.command;
    const SweepOutcome s = run_sweep(plan.sweeps[i], options);
    if (!s.writer) {
      outcome.writer = false;
      return outcome;  // an MPI rank other than 0: rank 0 writes the report
    }
    outcome.failed += s.failed;
    outcome.inputs.push_back(options.out);
  }
  return outcome;
}

}  // namespace pitch::runs
