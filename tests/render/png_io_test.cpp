// Tests of PNG encoding and reading (render writes no files; tests/cli/png_file_test.cpp
// covers the PNG files pitch writes).
#include "render/png_io.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "learning/atomic_file.h"

namespace pitch::render {
namespace {

std::filesystem::path temp_dir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("pitch_render_png_test_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

Image pattern(int w, int h, bool translucent) {
  Image image = Image::filled(w, h, 0, 0, 0);
  for (int y = 0; y < h; ++y) {
    for (int x = 0; x < w; ++x) {
      std::uint8_t* p = image.at(x, y);
      p[0] = static_cast<std::uint8_t>(x * 7);
      p[1] = static_cast<std::uint8_t>(y * 13);
      p[2] = static_cast<std::uint8_t>((x + y) * 3);
      p[3] = translucent ? static_cast<std::uint8_t>(x + y) : 255;
    }
  }
  return image;
}

TEST(PngTest, RoundTripOpaqueAndTranslucent) {
  const auto dir = temp_dir();
  for (bool translucent : {false, true}) {
    const Image image = pattern(37, 23, translucent);
    const auto path = dir / (translucent ? "rgba.png" : "rgb.png");
    learning::write_file_atomic(path, encode_png(image));
    const Image back = read_png(path);
    EXPECT_EQ(back.width, 37);
    EXPECT_EQ(back.height, 23);
    EXPECT_EQ(back.rgba, image.rgba) << (translucent ? "rgba" : "rgb");
  }
  std::filesystem::remove_all(dir);
}

TEST(PngTest, EncodesToMemoryAndDecodes) {
  const Image image = pattern(64, 16, false);
  const std::vector<std::uint8_t> bytes = encode_png(image);
  ASSERT_GT(bytes.size(), 8u);
  EXPECT_EQ(bytes[1], 'P');
  EXPECT_EQ(bytes[2], 'N');
  EXPECT_EQ(bytes[3], 'G');
  EXPECT_EQ(decode_png(bytes).rgba, image.rgba);
}

TEST(PngTest, EncodingIsDeterministicAndRgbOnlyWhenOpaque) {
  const Image opaque = pattern(9, 7, false);
  EXPECT_EQ(encode_png(opaque), encode_png(opaque));
  // IHDR colour type (byte 25): 2 RGB, 6 RGBA.
  EXPECT_EQ(encode_png(opaque)[25], 2);
  EXPECT_EQ(encode_png(pattern(9, 7, true))[25], 6);
}

TEST(PngTest, BadInputThrows) {
  EXPECT_THROW(read_png("/nonexistent_dir_pitch/missing.png"), std::runtime_error);
  const std::vector<std::uint8_t> junk = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10};
  EXPECT_THROW(decode_png(junk), std::runtime_error);
  Image bad;
  bad.width = 3;
  bad.height = 3;
  EXPECT_THROW(encode_png(bad), std::invalid_argument);
  const auto dir = temp_dir();
  const auto path = dir / "junk.png";
  std::ofstream(path) << "not a png";
  try {
    read_png(path);
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(path.string()), std::string::npos);
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace pitch::render
