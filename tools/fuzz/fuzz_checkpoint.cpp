// libFuzzer target: the checkpoint reader of `pitch train --resume` (read_checkpoint, then
// restore_checkpoint into a fresh trainer and the experiment's restore_state).
// Input: byte 0 picks the world (bits 0-1, see checkpoint_world) and whether the harness
// rewrites the size and FNV-1a hash of every file checkpoint.json names to match the files
// given (bit 2; without it the fuzzer could hardly get past the hash check). The rest is
// checkpoint.json, then parts separated by a line "#file", each a file name, a newline and the
// file's bytes. Only InputError and TableFileError (both exit 2 in the CLI) may come out;
// anything else is a finding.
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "learning/table_file.h"
#include "learning/trainer.h"
#include "tools/fuzz/fuzz_checkpoint.h"
#include "tools/fuzz/fuzz_common.h"
#include "tools/runs/checkpoint.h"
#include "tools/runs/errors.h"
#include "tools/runs/experiment.h"
#include "tools/runs/output_files.h"
#include "worlds/learner_config.h"

namespace {

namespace fs = std::filesystem;

/// A file name the harness may create: a plain name inside the scratch directory.
bool safe_name(const std::string& name) {
  if (name.empty() || name.size() > 64 || name == "." || name == "..") return false;
  for (const char c : name)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '-' || c == '_'))
      return false;
  return true;
}

/// Rewrites bytes and fnv1a64 of the entries of `text`'s "files" naming a file in `dir`.
std::string fix_hashes(const std::string& text, const fs::path& dir) {
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded() || !j.is_object() || !j.contains("files") || !j["files"].is_array())
    return text;
  for (auto& f : j["files"]) {
    if (!f.is_object() || !f.contains("name") || !f["name"].is_string()) continue;
    const std::string name = f["name"].get<std::string>();
    if (!safe_name(name) || !fs::is_regular_file(dir / name)) continue;
    const std::string bytes = pitch::fuzz::get_file(dir / name);
    f["bytes"] = bytes.size();
    f["fnv1a64"] = pitch::runs::hex64(pitch::learning::fnv1a64(bytes.data(), bytes.size()));
  }
  return j.dump();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const int which = data[0] & 3;
  const bool fix = (data[0] & 4) != 0;
  const std::string input(reinterpret_cast<const char*>(data) + 1, size - 1);
  const fs::path dir = pitch::fuzz::scratch_dir() / "checkpoint";
  fs::remove_all(dir);
  fs::create_directories(dir);
  const auto parts = pitch::fuzz::split_at(input, pitch::fuzz::kFileSeparator);
  for (std::size_t i = 1; i < parts.size(); ++i) {
    const std::size_t nl = parts[i].find('\n');
    const std::string name = parts[i].substr(0, nl);
    if (!safe_name(name) || name == pitch::runs::kCheckpointFile) continue;
    pitch::fuzz::put_file(dir / name, nl == std::string::npos ? "" : parts[i].substr(nl + 1));
  }
  pitch::fuzz::put_file(dir / pitch::runs::kCheckpointFile,
                        fix ? fix_hashes(parts[0], dir) : parts[0]);

  const pitch::worlds::World& world = pitch::fuzz::checkpoint_world(which);
  try {
    const pitch::runs::Checkpoint c = pitch::runs::read_checkpoint(dir);
    const auto experiment = pitch::runs::make_experiment(world);
    const auto config = pitch::worlds::to_learner_config(world.learning);
    pitch::learning::Trainer trainer(config, experiment->factory(), world.seed);
    pitch::runs::restore_checkpoint(dir, c, trainer);
    experiment->restore_state(c.meta.experiment);
    // The restored trainer must be usable: one more episode.
    (void)trainer.run_episode();
  } catch (const pitch::runs::InputError&) {
  } catch (const pitch::learning::TableFileError&) {  // the CLI's exit 2 with the table's name
  }
  return 0;
}
