// pitch::report PNG files: the bytes on disk are exactly render::encode_png's, written by the
// one atomic writer (replaces, refuses naming the path, keeps the old file, no temporary left).
#include "tools/report/png_file.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "learning/atomic_file.h"
#include "render/png_io.h"
#include "tools/runs/errors.h"

namespace pitch::report {
namespace {

namespace fs = std::filesystem;

render::Image pattern(int w, int h) {
  render::Image image = render::Image::filled(w, h, 0, 0, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.at(x, y);
      p[0] = static_cast<std::uint8_t>(x * 11);
      p[1] = static_cast<std::uint8_t>(y * 5);
      p[2] = static_cast<std::uint8_t>(x ^ y);
      p[3] = static_cast<std::uint8_t>(255 - x);
    }
  }
  return image;
}

std::vector<std::uint8_t> slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

class PngFileTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("pitch_png_file_test_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::vector<std::string> names() const {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir_)) out.push_back(e.path().filename().string());
    return out;
  }
  fs::path dir_;
};

TEST_F(PngFileTest, TheFileHoldsExactlyTheEncodedBytesAndReplacesAnOldOne) {
  const fs::path p = dir_ / "a.png";
  write_png(p, pattern(5, 4));
  const render::Image image = pattern(13, 6);
  write_png(p, image);
  EXPECT_EQ(slurp(p), render::encode_png(image));
  EXPECT_EQ(render::read_png(p).rgba, image.rgba);
  EXPECT_EQ(names(), std::vector<std::string>{"a.png"});
}

TEST_F(PngFileTest, ARefusedPathThrowsARuntimeErrorNamingItAndKeepsTheOldFile) {
  const fs::path p = dir_ / "a.png";
  write_png(p, pattern(5, 4));
  const std::vector<std::uint8_t> old = slurp(p);
  // A directory in the way: refused by the writing rule before anything is written (exit 2).
  fs::create_directories(dir_ / "busy" / "x");
  try {
    write_png(dir_ / "busy", pattern(3, 3));
    FAIL() << "expected InputError";
  } catch (const runs::InputError& e) {
    EXPECT_NE(std::string(e.what()).find((dir_ / "busy").string() + ": will not write: it is a "
                                                                    "directory"),
              std::string::npos)
        << e.what();
  }
  // A directory that cannot take the temporary file: the machine refuses (exit 1).
  fs::create_directories(dir_ / "ro");
  fs::permissions(dir_ / "ro", fs::perms::owner_read | fs::perms::owner_exec);
  if (::geteuid() != 0) {  // root writes anyway
    try {
      write_png(dir_ / "ro" / "c.png", pattern(3, 3));
      FAIL() << "expected FileWriteError";
    } catch (const learning::FileWriteError& e) {  // a std::runtime_error: the CLI's exit 1
      EXPECT_EQ(e.path(), (dir_ / "ro" / "c.png").string());
    }
  }
  fs::permissions(dir_ / "ro", fs::perms::owner_all);
  fs::remove_all(dir_ / "ro");
  EXPECT_THROW(write_png(dir_ / "a.png" / "b.png", pattern(3, 3)), std::runtime_error);
  EXPECT_EQ(slurp(p), old);
  auto left = names();
  std::sort(left.begin(), left.end());
  EXPECT_EQ(left, (std::vector<std::string>{"a.png", "busy"}));
}

}  // namespace
}  // namespace pitch::report
