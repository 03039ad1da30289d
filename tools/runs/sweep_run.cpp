#include "tools/runs/sweep_run.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"
#include "tools/runs/run_files.h"
#include "tools/runs/run_reader.h"
#include "tools/runs/sweep_cluster.h"
#include "tools/runs/sweep_questions.h"
#include "tools/runs/train_job.h"
#include "worlds/world_loader.h"

namespace pitch::runs {
namespace {

namespace fs = std::filesystem;

fs::path run_dir(const fs::path& sweep_dir, const SweepJob& job) {
  return sweep_dir / "runs" / job.id;
}

/// The sweep's identity, stored as sweep.json: a resumed sweep must be the same sweep.
nlohmann::json sweep_description(const worlds::Sweep& s) {
  nlohmann::json factors = nlohmann::json::array();
  for (const auto& f : s.factors) {
    nlohmann::json values = nlohmann::json::array();
    for (const auto& v : f.values) {
      nlohmann::json sets = nlohmann::json::array();
      for (const auto& o : v.overrides) sets.push_back(o.assignment);
      values.push_back({{"label", v.label}, {"set", sets}});
    }
    factors.push_back({{"name", f.name}, {"values", values}});
  }
  nlohmann::json set = nlohmann::json::array();
  for (const auto& o : s.set) set.push_back(o.assignment);
  return {
      {"name", s.name}, {"world", s.world}, {"set", set}, {"factors", factors}, {"seeds", s.seeds}};
}

std::string csv_cell(const nlohmann::json& v) {
  if (v.is_null()) return "";
  if (v.is_number_float()) return format_double(v.get<double>());
  if (v.is_string()) {
    std::string s = v.get<std::string>();
    if (s.find_first_of(",\"\n") == std::string::npos) return s;
    std::string q = "\"";
    for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  }
  return v.dump();
}

/// Checks or prepares the sweep directory on the writer; returns an error message or "".
/// The directory follows the one output-directory rule (output_dir_problem): it is marked with
/// a sweep manifest.json first, then gets runs/ and sweep.json (the sweep's identity).
std::string prepare_sweep_dir(const worlds::Sweep& sweep, const SweepOptions& o) {
  const nlohmann::json description = sweep_description(sweep);
  std::error_code ec;
  if (fs::exists(o.out / "sweep.json")) {
    nlohmann::json old;
    try {
      old = read_json(o.out / "sweep.json");
    } catch (const std::exception& e) {
      return e.what();
    }
    if (fs::exists(o.out / kManifestFile)) {
      const std::string why = output_dir_problem(o.out, "sweep");
      if (!why.empty()) return o.out.string() + ": " + why;
    }
    if (!o.resume)
      return o.out.string() +
             ": holds a sweep already; add --resume to continue it or choose "
             "another --out";
    if (old != description)
      return o.out.string() + ": holds a different sweep (" +
             (old.is_object() ? old.value("name", "?") : std::string("?")) +
             ", other values or seeds); choose another --out";
  } else {
    const std::string why = output_dir_problem(o.out, "sweep");
    if (!why.empty()) return o.out.string() + ": " + why;
  }
  try {
    fs::create_directories(o.out, ec);
    if (ec) return o.out.string() + ": cannot create directory: " + ec.message();
    if (!fs::exists(o.out / kManifestFile))
      write_json(o.out / kManifestFile, directory_manifest("sweep"));
    fs::create_directories(o.out / "runs", ec);
    if (ec) return o.out.string() + ": cannot create directory: " + ec.message();
    write_json(o.out / "sweep.json", description);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

/// Trains one job into its run directory (an unfinished attempt removed first); returns the
/// failure's message, or "" when it finished.
std::string run_job(const worlds::Sweep& sweep, const SweepJob& job, const SweepOptions& o) {
  try {
    const worlds::World world = worlds::load_world(sweep.world, job.overrides);
    std::error_code ec;
    fs::remove_all(run_dir(o.out, job), ec);  // an unfinished attempt
    TrainJob tj;
    tj.out = run_dir(o.out, job);
    tj.command = o.command;
    train_world(world, tj);
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

/// "[3/20] default_s3 done in 412 ms" (or "FAILED: why"), as the sweep log shows a finished job.
std::string job_line(const std::string& rank, int done, std::size_t total, const SweepJob& job,
                     const std::string& error, double secs) {
  std::ostringstream line;
  line << "[" << rank << done << "/" << total << "] " << job.id
       << (error.empty() ? " done in " + std::to_string(std::lround(secs * 1000.0)) + " ms"
                         : " FAILED: " + error);
  return line.str();
}

}  // namespace

std::vector<SweepJob> plan_jobs(const worlds::Sweep& sweep) {
  std::size_t configs = 1;
  for (const auto& f : sweep.factors) configs *= f.values.size();
  std::vector<SweepJob> jobs;
  for (std::size_t c = 0; c < configs; ++c) {
    // Mixed radix, the last factor varying fastest.
    std::vector<std::size_t> index(sweep.factors.size(), 0);
    std::size_t rest = c;
    for (std::size_t f = sweep.factors.size(); f-- > 0;) {
      index[f] = rest % sweep.factors[f].values.size();
      rest /= sweep.factors[f].values.size();
    }
    SweepJob base;
    for (const auto& o : sweep.set) base.overrides.push_back(o.assignment);
    for (std::size_t f = 0; f < sweep.factors.size(); ++f) {
      const auto& v = sweep.factors[f].values[index[f]];
      base.values.push_back({sweep.factors[f].name, v.label});
      base.config += (base.config.empty() ? "" : "_") + v.label;
      for (const auto& o : v.overrides) base.overrides.push_back(o.assignment);
    }
    if (base.config.empty()) base.config = "default";
    for (std::uint64_t seed : sweep.seeds) {
      SweepJob job = base;
      job.seed = seed;
      job.id = base.config + "_s" + std::to_string(seed);
      job.overrides.push_back("seed=" + std::to_string(seed));
      jobs.push_back(std::move(job));
    }
  }
  return jobs;
}

std::string job_problem(const fs::path& sweep_dir, const SweepJob& job) {
  return run_problem(run_dir(sweep_dir, job));
}

bool job_finished(const fs::path& sweep_dir, const SweepJob& job) {
  return job_problem(sweep_dir, job).empty();
}

void check_sweep_names(const worlds::Sweep& sweep) {
  check_path_name(sweep.name, sweep.path + ": name (the sweep's name, used for its directory)");
  for (const SweepJob& job : plan_jobs(sweep))
    check_path_name(job.id, sweep.path + ": job id (from the vary labels)");
  check_questions(sweep);
}

nlohmann::json build_index(const worlds::Sweep& sweep, const fs::path& dir,
                           const std::map<std::string, std::string>& errors) {
  nlohmann::json jobs = nlohmann::json::array();
  nlohmann::json factors = nlohmann::json::array();
  for (const auto& f : sweep.factors) factors.push_back(f.name);
  for (const SweepJob& job : plan_jobs(sweep)) {
    nlohmann::json values = nlohmann::json::object();
    for (const auto& [k, v] : job.values) values[k] = v;
    nlohmann::json row = {{"id", job.id},
                          {"config", job.config},
                          {"values", values},
                          {"seed", job.seed},
                          {"dir", "runs/" + job.id}};
    // The typed figures of a verifiably complete run (read_run), or why it is not one.
    std::optional<RunResult> result;
    std::string problem;
    try {
      result = read_run(run_dir(dir, job)).result;
    } catch (const std::exception& e) {
      problem = e.what();
    }
    if (result) {
      row["status"] = "done";
      row["summary"] = to_json(*result);
    } else if (errors.count(job.id)) {
      row["status"] = "failed";
      row["error"] = errors.at(job.id);
    } else if (fs::exists(run_dir(dir, job) / "summary.json")) {
      row["status"] = "failed";  // finished once, but no longer verifiably complete
      row["error"] = problem;
    } else {
      row["status"] = "pending";
    }
    jobs.push_back(row);
  }
  return {{"sweep", sweep.name},
          {"world", sweep.world},
          {"factors", factors},
          {"seeds", sweep.seeds},
          {"questions", questions_json(sweep)},
          {"jobs", jobs}};
}

void write_index(const fs::path& dir, const nlohmann::json& index) {
  write_json(dir / "index.json", index);
  // index.csv: the job columns, then every scalar summary figure in order of first appearance.
  std::vector<std::string> figures;
  for (const auto& job : index["jobs"])
    if (job.contains("summary"))
      for (const auto& [k, v] : job["summary"].items())
        if (v.is_primitive() && std::find(figures.begin(), figures.end(), k) == figures.end() &&
            std::find(index["factors"].begin(), index["factors"].end(), k) ==
                index["factors"].end())
          figures.push_back(k);
  std::ostringstream csv;
  csv << "job,config";
  for (const auto& f : index["factors"]) csv << "," << f.get<std::string>();
  csv << ",seed,status";
  for (const auto& f : figures) csv << "," << f;
  csv << "\n";
  for (const auto& job : index["jobs"]) {
    csv << job["id"].get<std::string>() << "," << job["config"].get<std::string>();
    for (const auto& f : index["factors"])
      csv << "," << csv_cell(job["values"][f.get<std::string>()]);
    csv << "," << job["seed"].get<std::uint64_t>() << "," << job["status"].get<std::string>();
    for (const auto& f : figures)
      csv << ","
          << (job.contains("summary") ? csv_cell(job["summary"].value(f, nlohmann::json())) : "");
    csv << "\n";
  }
  write_file_atomic(dir / "index.csv", csv.str());
}

namespace {

/// This rank's share of the jobs (job i on rank i mod size), without those a resume finds
/// finished (counted in outcome.skipped).
std::vector<const SweepJob*> jobs_of_rank(const std::vector<SweepJob>& all, const Cluster& cluster,
                                          const SweepOptions& o, SweepOutcome& outcome) {
  std::vector<const SweepJob*> mine;
  for (std::size_t i = 0; i < all.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(cluster.size)) == cluster.rank) {
      if (o.resume && job_finished(o.out, all[i]))
        ++outcome.skipped;
      else
        mine.push_back(&all[i]);
    }
  return mine;
}

/// Worker threads: --jobs, else the cores (one per rank under MPI), at most one per job.
int thread_count(const SweepOptions& o, const Cluster& cluster, std::size_t jobs) {
  const int threads =
      o.jobs > 0
          ? o.jobs
          : (cluster.mpi ? 1 : static_cast<int>(std::max(1u, std::thread::hardware_concurrency())));
  return std::max(1, std::min<int>(threads, static_cast<int>(jobs)));
}

/// The plan's line: "sweep NAME: N jobs (C configurations x S seeds), T threads".
std::string plan_line(const worlds::Sweep& sweep, std::size_t jobs, const Cluster& cluster,
                      int threads, bool resuming) {
  std::ostringstream line;
  line << "sweep " << sweep.name << ": " << jobs << " jobs (" << jobs / sweep.seeds.size()
       << " configurations x " << sweep.seeds.size() << " seeds), "
       << (cluster.mpi ? std::to_string(cluster.size) + " ranks x " : "") << threads << " threads"
       << (resuming ? ", resuming" : "");
  return line.str();
}

/// Runs `mine` on `threads` threads; the failed jobs' errors by job id. Locally the index is
/// rewritten after every job (a killed sweep shows how far it got).
std::map<std::string, std::string> run_jobs(const worlds::Sweep& sweep,
                                            const std::vector<const SweepJob*>& mine,
                                            const SweepOptions& o, const Cluster& cluster,
                                            int threads) {
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::map<std::string, std::string> errors;
  int done = 0;
  auto worker = [&] {
    for (std::size_t i = next++; i < mine.size(); i = next++) {
      const SweepJob& job = *mine[i];
      const auto t0 = std::chrono::steady_clock::now();
      const std::string error = run_job(sweep, job, o);
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::lock_guard<std::mutex> lock(mutex);
      ++done;
      if (!error.empty()) errors[job.id] = error;
      if (o.log)
        o.log(job_line(cluster.mpi ? "rank " + std::to_string(cluster.rank) + " " : "", done,
                       mine.size(), job, error, secs));
      if (!cluster.mpi) write_index(o.out, build_index(sweep, o.out, errors));
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  return errors;
}

/// Rank 0's totals over every rank: the errors (as JSON) and "ran skipped" counts gathered.
void add_gathered(const std::vector<std::string>& errors_json,
                  const std::vector<std::string>& counts,
                  std::map<std::string, std::string>& all_errors, SweepOutcome& outcome) {
  for (const auto& g : errors_json) {
    // Bind the parsed object: a range-for over parse(g).items() would iterate a destroyed
    // temporary (found by AddressSanitizer).
    const nlohmann::json errors = nlohmann::json::parse(g);
    for (const auto& [k, v] : errors.items()) all_errors[k] = v.get<std::string>();
  }
  outcome.ran = 0;
  outcome.skipped = 0;
  for (const auto& c : counts) {
    std::istringstream in(c);
    int r = 0, s = 0;
    in >> r >> s;
    outcome.ran += r;
    outcome.skipped += s;
  }
}

}  // namespace

SweepOutcome run_sweep(const worlds::Sweep& sweep, const SweepOptions& o) {
  std::string note;
  Cluster cluster = cluster_start(note);
  struct Stop {
    Cluster& c;
    ~Stop() { cluster_stop(c); }
  } stop{cluster};
  SweepOutcome outcome;
  outcome.writer = cluster.rank == 0;
  if (!note.empty() && cluster.rank == 0 && o.log) o.log(note);
  if (!note.empty() && cluster.rank != 0) {
    outcome.writer = false;
    return outcome;
  }
  check_sweep_names(sweep);  // every rank: before anything is written
  std::string message = cluster.rank == 0 ? prepare_sweep_dir(sweep, o) : "";
  if (!cluster_broadcast(cluster, message.empty(), message)) {
    if (cluster.rank == 0) throw InputError(message);
    outcome.writer = false;
    return outcome;
  }

  const std::vector<SweepJob> all = plan_jobs(sweep);
  outcome.total = static_cast<int>(all.size());
  const std::vector<const SweepJob*> mine = jobs_of_rank(all, cluster, o, outcome);
  const int threads = thread_count(o, cluster, mine.size());
  if (o.log && cluster.rank == 0)
    o.log(plan_line(sweep, all.size(), cluster, threads, outcome.skipped > 0));

  const auto start = std::chrono::steady_clock::now();
  const std::map<std::string, std::string> errors = run_jobs(sweep, mine, o, cluster, threads);

  // Failures travel to rank 0 as JSON; the finished runs are on the (shared) disk.
  const std::vector<std::string> gathered = cluster_gather(cluster, nlohmann::json(errors).dump());
  const int ran = static_cast<int>(mine.size()) - static_cast<int>(errors.size());
  const std::vector<std::string> counts =
      cluster_gather(cluster, std::to_string(ran) + " " + std::to_string(outcome.skipped));
  outcome.wall_seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  if (cluster.rank != 0) {
    outcome.writer = false;
    return outcome;
  }
  std::map<std::string, std::string> all_errors;
  add_gathered(gathered, counts, all_errors, outcome);
  // Success is what the disk proves: every job verifiably complete (a resumed sweep reran the
  // rest), not only "no job threw".
  const nlohmann::json index = build_index(sweep, o.out, all_errors);
  write_index(o.out, index);
  outcome.failed = 0;
  for (const auto& job : index["jobs"]) outcome.failed += job["status"] != "done";
  return outcome;
}

std::vector<SweepOutcome> run_sweeps_locally(const std::vector<worlds::Sweep>& sweeps,
                                             const std::vector<SweepOptions>& options, int jobs) {
  if (sweeps.size() != options.size()) throw std::logic_error("one SweepOptions per sweep");
  for (const auto& sweep : sweeps) check_sweep_names(sweep);
  for (std::size_t i = 0; i < sweeps.size(); ++i)
    if (const std::string message = prepare_sweep_dir(sweeps[i], options[i]); !message.empty())
      throw InputError(message);
  // Every job of every sweep, in order, on one pool.
  std::vector<std::pair<std::size_t, SweepJob>> all;
  std::vector<std::size_t> totals(sweeps.size(), 0);
  for (std::size_t i = 0; i < sweeps.size(); ++i)
    for (SweepJob& job : plan_jobs(sweeps[i])) {
      all.emplace_back(i, std::move(job));
      ++totals[i];
    }
  int threads =
      jobs > 0 ? jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  threads = std::max(1, std::min<int>(threads, static_cast<int>(all.size())));
  std::vector<SweepOutcome> outcomes(sweeps.size());
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    outcomes[i].total = static_cast<int>(totals[i]);
    if (options[i].log) {
      std::ostringstream line;
      line << "sweep " << sweeps[i].name << ": " << totals[i] << " jobs, on " << threads
           << " threads shared by " << sweeps.size() << " sweeps";
      options[i].log(line.str());
    }
  }
  const auto start = std::chrono::steady_clock::now();
  std::atomic<std::size_t> next{0};
  std::mutex mutex;
  std::vector<std::map<std::string, std::string>> errors(sweeps.size());
  std::vector<int> done(sweeps.size(), 0);
  std::vector<double> finished(sweeps.size(), 0.0);  // seconds from the start to its last job
  auto worker = [&] {
    for (std::size_t k = next++; k < all.size(); k = next++) {
      const auto& [i, job] = all[k];
      const auto t0 = std::chrono::steady_clock::now();
      const std::string error = run_job(sweeps[i], job, options[i]);
      const double secs =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      std::lock_guard<std::mutex> lock(mutex);
      ++done[i];
      finished[i] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      if (!error.empty()) errors[i][job.id] = error;
      if (options[i].log) options[i].log(job_line("", done[i], totals[i], job, error, secs));
      write_index(options[i].out, build_index(sweeps[i], options[i].out, errors[i]));
    }
  };
  std::vector<std::thread> pool;
  for (int t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  for (std::size_t i = 0; i < sweeps.size(); ++i) {
    const nlohmann::json index = build_index(sweeps[i], options[i].out, errors[i]);
    write_index(options[i].out, index);
    outcomes[i].ran = static_cast<int>(totals[i]) - static_cast<int>(errors[i].size());
    outcomes[i].wall_seconds = finished[i];
    for (const auto& job : index["jobs"]) outcomes[i].failed += job["status"] != "done";
  }
  return outcomes;
}

}  // namespace pitch::runs
