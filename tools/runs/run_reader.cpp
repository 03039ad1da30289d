#include "tools/runs/run_reader.h"

#include <charconv>
#include <sstream>

#include "tools/runs/errors.h"
#include "tools/runs/output_files.h"
#include "worlds/world_loader.h"

namespace pitch::runs {

const std::vector<double>& MetricsColumns::at(const std::string& name) const {
  const auto it = columns.find(name);
  if (it == columns.end()) throw InputError("metrics.csv has no column '" + name + "'");
  return it->second;
}

nlohmann::json read_json(const std::filesystem::path& path) {
  const std::string text = read_file(path);
  try {
    return nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(path.string() + ": not valid JSON: " + e.what());
  }
}

RunFiles read_run(const std::filesystem::path& dir) {
  if (!std::filesystem::is_directory(dir)) throw InputError(dir.string() + ": not a run directory");
  for (const char* f : {"config.yaml", "manifest.json", "summary.json"})
    if (!std::filesystem::exists(dir / f))
      throw InputError(dir.string() + ": not a complete pitch run directory (no " + f + ")");
  RunFiles run;
  run.dir = dir;
  run.world = worlds::load_world((dir / "config.yaml").string());
  run.summary = read_json(dir / "summary.json");
  run.manifest = read_json(dir / "manifest.json");
  if (!run.summary.is_object() || !run.manifest.is_object())
    throw InputError(dir.string() + ": summary.json and manifest.json must be JSON objects");
  return run;
}

MetricsColumns read_metrics(const std::filesystem::path& path) {
  std::istringstream in(read_file(path));
  std::string line;
  MetricsColumns m;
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
      m.columns[m.names[i]].push_back(x);
      start = comma + 1;
    }
  }
  return m;
}

}  // namespace pitch::runs
