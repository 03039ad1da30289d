// Test helpers of tests/check: the check file of one check on the 402-area world that the
// in-process tests (check_goldens_test.cpp) and the binary's exit-code tests (check_cli_test.cpp)
// both run, and a file writer.
#pragma once

#include <filesystem>
#include <fstream>
#include <string>

namespace pitch::testing {

/// The 402-area world the checks train on.
inline const std::string kCheckWorld =
    std::string(PITCH_SOURCE_DIR) + "/worlds/ball_finding_402.yaml";

/// A check file of one check named `name` on `world`, 12 episodes (`set` appends overrides:
/// ", key: value"), seeds 1 and 2, a figure and three golden expectations.
inline std::string check_file(const std::string& name, const std::string& world,
                              const std::string& set) {
  return "checks:\n  - name: " + name + "\n    world: " + world +
         "\n    set: {training.episodes: 12" + set +
         "}\n"
         "    seeds: [1, 2]\n"
         "    expect:\n"
         "      - {figure: successes, at_least: 1}\n"
         "      - {golden_path: \"golden/bf_s{seed}.path\"}\n"
         "      - {golden_trajectory: golden/bf_s1.trajectory, within: 0.01}\n"
         "      - {golden_table: golden/bf_s1.table}\n";
}

/// Writes `text` to `file` (replacing it).
inline void write(const std::filesystem::path& file, const std::string& text) {
  std::ofstream(file) << text;
}

}  // namespace pitch::testing
