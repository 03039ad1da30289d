// Shared by the in-process tests of pitch::runs: the shipped worlds' directory, reading a file,
// and fresh directories under one per-process directory (other checkouts may run the same
// tests at once), removed when the process ends.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace pitch::runs::testing {

inline const std::string kWorlds = std::string(PITCH_SOURCE_DIR) + "/worlds/";

/// The whole file (empty when it cannot be read).
inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// This process's directory under the test temp dir, removed when the process ends.
inline const std::filesystem::path& process_dir() {
  static const struct Dir {
    std::filesystem::path path;
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  } dir{std::filesystem::path(::testing::TempDir()) /
        ("pitch_runs_tests_" + std::to_string(::getpid()))};
  return dir.path;
}

/// A fresh (absent) directory `name` under process_dir(); its parent exists.
inline std::filesystem::path fresh(const std::string& name) {
  const std::filesystem::path d = process_dir() / name;
  std::filesystem::remove_all(d);
  std::filesystem::create_directories(d.parent_path());
  return d;
}

}  // namespace pitch::runs::testing
