#include "tools/runs/run_reader.h"

#include <charconv>
#include <cmath>
#include <set>
#include <sstream>

#include "tools/runs/errors.h"
#include "tools/runs/experiment.h"
#include "tools/runs/kinds.h"
#include "tools/runs/output_files.h"
#include "tools/runs/state_visits_file.h"
#include "worlds/world_loader.h"

namespace pitch::runs {
namespace fs = std::filesystem;
namespace {

[[noreturn]] void refuse(const fs::path& path, const std::string& where, const std::string& why) {
  throw InputError(path.string() + (where.empty() ? "" : ": " + where) + ": " + why);
}

/// The value of `--record-episodes` in a recorded command line, or the default.
std::string recorded_list(const std::string& command) {
  std::istringstream in(command);
  std::string word, list = ExperimentOptions{}.record_episodes;
  while (in >> word) {
    if (word == "--record-episodes") {
      if (in >> word) list = word;
    } else if (word.rfind("--record-episodes=", 0) == 0) {
      list = word.substr(std::string("--record-episodes=").size());
    }
  }
  return list;
}

/// The episode number of a recorded file name episode_NNNN[_suffix].csv, or 0; `main` tells
/// whether it is a trajectory itself (not its `_areas` companion).
std::uint64_t episode_of(const std::string& name, bool& main) {
  const std::string prefix = "episode_";
  if (name.rfind(prefix, 0) != 0 || name.size() < prefix.size() + 5 ||
      name.compare(name.size() - 4, 4, ".csv") != 0)
    return 0;
  const char* b = name.data() + prefix.size();
  const char* end = name.data() + name.size() - 4;
  std::uint64_t e = 0;
  const auto [ptr, ec] = std::from_chars(b, end, e);
  if (ec != std::errc() || ptr == b) return 0;
  const std::string rest(ptr, end);
  if (!rest.empty() && rest != "_areas" && rest != "_team") return 0;
  main = rest != "_areas";
  return e;
}

void check_trajectories(const RunFiles& run, std::uint64_t episodes) {
  if (!kind_spec(run.world.kind).trajectories) return;
  const std::string command = run.manifest.value("command_line", std::string());
  std::vector<std::uint64_t> wanted;
  try {
    wanted = parse_episode_list(recorded_list(command), episodes, true);
  } catch (const InputError&) {
    return;  // a command line pitch cannot read back: nothing to compare with
  }
  const fs::path dir = run.dir / "trajectories";
  const std::set<std::uint64_t> expected(wanted.begin(), wanted.end());
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) {
    if (expected.empty()) return;
    refuse(dir, "",
           "missing (manifest.json /command_line records " + std::to_string(expected.size()) +
               " episodes, the first " + std::to_string(*expected.begin()) + ")");
  }
  std::set<std::uint64_t> found;
  for (const auto& entry : fs::directory_iterator(dir, ec)) {
    const std::string name = entry.path().filename().string();
    bool main = false;
    const std::uint64_t e = episode_of(name, main);
    if (e == 0) continue;  // greedy.csv and files of others
    if (!expected.count(e))
      refuse(entry.path(), "",
             "a trajectory of episode " + std::to_string(e) +
                 ", which the run never recorded (manifest.json /command_line records " +
                 recorded_list(command) + " of " + std::to_string(episodes) + " episodes)");
    if (main) found.insert(e);
  }
  for (std::uint64_t e : expected)
    if (!found.count(e)) refuse(dir, "", "no trajectory of recorded episode " + std::to_string(e));
}

}  // namespace

const std::vector<double>& MetricsColumns::at(const std::string& name) const {
  const auto it = columns.find(name);
  if (it == columns.end())
    throw InputError((path.empty() ? std::string("metrics.csv") : path) + ":1: no column '" + name +
                     "'");
  return it->second;
}

nlohmann::json read_json(const fs::path& path, std::uint64_t max_bytes) {
  const std::string text = read_file(path, max_bytes);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": not valid JSON: " + e.what());
  }
}

RunFiles read_run(const fs::path& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw InputError(dir.string() + ": not a run directory");
  for (const char* f : {"manifest.json", "config.yaml", "summary.json", "metrics.csv"})
    if (!fs::exists(dir / f, ec))
      throw InputError(dir.string() + ": not a complete pitch run directory (no " + f + ")");
  RunFiles run;
  run.dir = dir;
  const fs::path manifest_path = dir / "manifest.json";
  run.manifest = read_json(manifest_path, 1 << 20);
  const std::string why = manifest_problem(run.manifest, "run");
  if (!why.empty()) throw InputError(manifest_path.string() + ": " + why);
  if (run.manifest.value("complete", true) != true || !run.manifest.contains("world"))
    throw InputError(manifest_path.string() +
                     ": the mark of a run that never got past its start (no /world)");
  for (const char* key : {"command_line", "world", "world_content_hash"})
    if (!run.manifest.contains(key) || !run.manifest[key].is_string())
      refuse(manifest_path, std::string("/") + key, "missing or not a string");

  run.world = worlds::load_world((dir / "config.yaml").string());
  if (run.manifest["world_content_hash"] != hex64(run.world.content_hash))
    refuse(manifest_path, "/world_content_hash",
           run.manifest["world_content_hash"].get<std::string>() + " is not config.yaml's " +
               hex64(run.world.content_hash) + " (config.yaml was changed after training)");

  const fs::path summary_path = dir / "summary.json";
  run.summary = read_json(summary_path);
  run.result = result_from_json(run.summary, summary_path, run.world.kind);
  const std::uint64_t episodes = run.result.episodes;
  if (run.result.world != run.world.name)
    refuse(summary_path, "/world", "is not config.yaml's name '" + run.world.name + "'");
  if (run.result.seed != run.world.seed)
    refuse(summary_path, "/seed", "is not config.yaml's seed " + std::to_string(run.world.seed));
  if (episodes != static_cast<std::uint64_t>(run.world.training.episodes))
    refuse(summary_path, "/episodes",
           std::to_string(episodes) + ", config.yaml's training.episodes says " +
               std::to_string(run.world.training.episodes));

  run.metrics = read_metrics(dir / "metrics.csv");
  const std::string metrics_path = (dir / "metrics.csv").string();
  if (run.metrics.rows() != episodes)
    throw InputError(metrics_path + ":" + std::to_string(run.metrics.rows() + 1) + ": " +
                     std::to_string(run.metrics.rows()) + " episode rows, summary.json /episodes " +
                     "says " + std::to_string(episodes));
  const auto& numbers = run.metrics.at("episode");
  for (std::size_t i = 0; i < numbers.size(); ++i)
    if (numbers[i] != static_cast<double>(i + 1))
      throw InputError(metrics_path + ":" + std::to_string(i + 2) + ": episode " +
                       format_double(numbers[i]) + " where episode " + std::to_string(i + 1) +
                       " belongs");
  check_trajectories(run, episodes);
  return run;
}

std::string run_problem(const fs::path& dir) {
  try {
    (void)read_run(dir);
    return "";
  } catch (const std::exception& e) {
    return e.what();
  }
}

MetricsColumns read_metrics(const fs::path& path) {
  std::istringstream in(read_file(path));
  std::string line;
  MetricsColumns m;
  m.path = path.string();
  if (!std::getline(in, line) || line.empty())
    throw InputError(path.string() + ":1: empty metrics file");
  {
    std::stringstream header(line);
    std::string name;
    while (std::getline(header, name, ',')) {
      if (name.empty() || m.columns.count(name))
        throw InputError(path.string() + ":1: empty or repeated column name '" + name + "'");
      m.names.push_back(name);
      m.columns[name];
    }
  }
  if (m.names.empty() || line.back() == ',')
    throw InputError(path.string() + ":1: empty column name at the end of the header");
  int number = 1;
  while (std::getline(in, line)) {
    ++number;
    std::size_t start = 0;
    for (std::size_t i = 0; i < m.names.size(); ++i) {
      const std::size_t comma = i + 1 < m.names.size() ? line.find(',', start) : line.size();
      double x = 0;
      const char* b = line.data() + start;
      const char* e = line.data() + (comma == std::string::npos ? line.size() : comma);
      const auto [ptr, ec] = std::from_chars(b, e, x);
      if (comma == std::string::npos || ec != std::errc() || ptr != e)
        throw InputError(path.string() + ":" + std::to_string(number) +
                         ": malformed value in column '" + m.names[i] + "'");
      if (!std::isfinite(x))  // pitch writes no NaN or infinity: the figures would be poisoned
        throw InputError(path.string() + ":" + std::to_string(number) + ": value " +
                         std::string(b, e) + " in column '" + m.names[i] + "' is not finite");
      m.columns[m.names[i]].push_back(x);
      start = comma + 1;
    }
  }
  return m;
}

std::map<std::uint64_t, std::uint64_t> run_state_visits(const RunFiles& run) {
  const fs::path file = run.dir / state_visits_name("q.qtable");
  if (!fs::exists(file)) return {};
  return read_state_visits(file, run.result.states);
}

}  // namespace pitch::runs
