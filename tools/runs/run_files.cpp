#include "tools/runs/run_files.h"

#include "tools/runs/output_files.h"

namespace pitch::runs {

std::string command_line(int argc, const char* const* argv) {
  std::string out;
  for (int i = 0; i < argc; ++i) {
    if (i) out += ' ';
    out += argv[i];
  }
  return out;
}

nlohmann::json make_manifest(const worlds::World& world, const std::string& command,
                             const std::string& what) {
  return {{"format", kManifestFormat},
          {"what", "run"},
          {"pitch_version", PITCH_VERSION},
          {"git_revision", PITCH_GIT_REVISION},
          {"kind", what},
          {"seed", world.seed},
          {"command_line", command},
          {"world", world.name},
          {"world_path", world.path},
          {"world_content_hash", hex64(world.content_hash)}};
}

void MetricsTable::add(const learning::EpisodeRecord& r) {
  if (rows_ == 0) {
    header_ = "episode,steps,return,success,epsilon,env_steps";
    for (const auto& [name, value] : r.extra) header_ += "," + name;
    if (group_columns_) {
      header_ += ",mean_steps,mean_return,success_rate";
      for (const auto& [name, value] : r.extra_mean) header_ += ",mean_" + name;
    }
    header_ += "\n";
  }
  std::string line = std::to_string(r.episode + 1) + "," + std::to_string(r.steps) + "," +
                     format_double(r.ret) + "," + (r.success ? "1" : "0") + "," +
                     format_double(r.epsilon) + "," + std::to_string(r.env_steps);
  for (const auto& [name, value] : r.extra) line += "," + format_double(value);
  if (group_columns_) {
    line += "," + format_double(r.mean_steps) + "," + format_double(r.mean_return) + "," +
            format_double(r.success_rate);
    for (const auto& [name, value] : r.extra_mean) line += "," + format_double(value);
  }
  body_ += line + "\n";
  ++rows_;
}

const std::string& MetricsTable::csv() {
  text_ = header_ + body_;
  return text_;
}

namespace {

bool is_flat(const nlohmann::json& j) {
  for (const auto& item : j)
    if (item.is_structured() && !(item.is_array() && is_flat(item) && item.size() <= 4))
      return false;
  return true;
}

void dump(const nlohmann::json& j, int indent, std::string& out) {
  const std::string pad(static_cast<std::size_t>(indent), ' ');
  if (j.is_object() && !j.empty()) {
    out += "{\n";
    bool first = true;
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (!first) out += ",\n";
      first = false;
      out += pad + "  " + nlohmann::json(it.key()).dump() + ": ";
      dump(it.value(), indent + 2, out);
    }
    out += "\n" + pad + "}";
  } else if (j.is_array() && !j.empty() && !is_flat(j)) {
    out += "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      out += pad + "  ";
      dump(j[i], indent + 2, out);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += pad + "]";
  } else {
    out += j.dump();  // scalars and flat lists of numbers stay on one line
  }
}

}  // namespace

std::string pretty_json(const nlohmann::json& json) {
  std::string out;
  dump(json, 0, out);
  return out + "\n";
}

void write_json(const std::filesystem::path& path, const nlohmann::json& json) {
  write_file_atomic(path, pretty_json(json));
}

}  // namespace pitch::runs
