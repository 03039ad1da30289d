// libFuzzer target: the run-directory readers of `pitch eval`, `pitch render`, `pitch report`.
// The first byte picks the reader: 0 read_metrics, 1 read_trajectory (the rest split at a line
// "#areas" into the trajectory and its _areas.csv), 2 read_json, 3 read_run (the rest split at
// lines "#file" into config.yaml, summary.json, manifest.json). Only InputError (or the
// world loader's ConfigError for config.yaml) may come out.
#include <cstdint>
#include <string>

#include "tools/fuzz/fuzz_common.h"
#include "tools/runs/errors.h"
#include "tools/runs/run_reader.h"
#include "tools/runs/trajectory_file.h"
#include "worlds/config_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  namespace fs = std::filesystem;
  if (size == 0) return 0;
  const int which = data[0] % 4;
  const std::string input(reinterpret_cast<const char*>(data) + 1, size - 1);
  const fs::path& dir = pitch::fuzz::scratch_dir();
  try {
    switch (which) {
      case 0:
        pitch::fuzz::put_file(dir / "metrics.csv", input);
        (void)pitch::runs::read_metrics(dir / "metrics.csv");
        break;
      case 1: {
        const auto parts = pitch::fuzz::split_at(input, "\n#areas\n");
        pitch::fuzz::put_file(dir / "episode_0001.csv", parts[0]);
        fs::remove(dir / "episode_0001_areas.csv");
        if (parts.size() > 1) pitch::fuzz::put_file(dir / "episode_0001_areas.csv", parts[1]);
        (void)pitch::runs::read_trajectory(dir / "episode_0001.csv");
        break;
      }
      case 2:
        pitch::fuzz::put_file(dir / "summary.json", input);
        (void)pitch::runs::read_json(dir / "summary.json");
        break;
      default: {
        const auto parts = pitch::fuzz::split_at(input, "\n#file\n");
        const fs::path run = dir / "run";
        fs::create_directories(run);
        const char* names[] = {"config.yaml", "summary.json", "manifest.json"};
        for (std::size_t i = 0; i < 3; ++i) {
          if (i < parts.size())
            pitch::fuzz::put_file(run / names[i], parts[i]);
          else
            fs::remove(run / names[i]);
        }
        (void)pitch::runs::read_run(run);
        break;
      }
    }
  } catch (const pitch::runs::InputError&) {
  } catch (const pitch::worlds::ConfigError&) {
  }
  return 0;
}
