// Tests of text: font lookup, metrics and rasterization (FreeType, no GL).
#include "render/text.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace pitch::render {
namespace {

TEST(TextTest, FindsDejaVuSans) {
  const std::filesystem::path file = find_font_file();
  EXPECT_TRUE(std::filesystem::exists(file));
  EXPECT_NE(file.filename().string().find("DejaVuSans"), std::string::npos);
}

TEST(TextTest, WidthFromAdvances) {
  EXPECT_DOUBLE_EQ(text_width("", 12.0), 0.0);
  EXPECT_NEAR(text_width("0", 2048.0), 1303.0, 1e-9);
  EXPECT_NEAR(text_width("10", 20.0), 2 * 1303.0 * 20.0 / 2048.0, 1e-9);
  EXPECT_GT(text_width("WWW", 12.0), text_width("iii", 12.0));
  EXPECT_NEAR(text_width("a", 24.0), 2.0 * text_width("a", 12.0), 1e-12);
}

TEST(TextTest, DecodesUtf8) {
  EXPECT_EQ(decode_utf8("a\xc3\xa9\xe2\x80\x94"),
            (std::vector<char32_t>{U'a', U'\u00e9', U'\u2014'}));
  EXPECT_EQ(decode_utf8("\xff"
                        "b"),
            (std::vector<char32_t>{0xfffd, U'b'}));
  EXPECT_EQ(decode_utf8("\xe2\x80"), (std::vector<char32_t>{0xfffd, 0xfffd}));  // truncated
}

TEST(TextTest, RasterizedBoxMatchesTheLayoutMetrics) {
  Font font;
  for (const char* s : {"0.25", "episode", "Learning curve (95% CI)"}) {
    const TextBitmap bitmap = font.rasterize(s, 14.0);
    EXPECT_NEAR(bitmap.box_width, text_width(s, 14.0), 0.05) << s;
    EXPECT_NEAR(bitmap.box_height, text_height(14.0), 1e-9);
    EXPECT_EQ(bitmap.alpha.size(), static_cast<std::size_t>(bitmap.width) * bitmap.height);
    EXPECT_GE(bitmap.width, static_cast<int>(bitmap.box_width));
    const int inked = static_cast<int>(std::count_if(bitmap.alpha.begin(), bitmap.alpha.end(),
                                                     [](std::uint8_t a) { return a > 128; }));
    EXPECT_GT(inked, 10) << s;
  }
  const TextBitmap space = font.rasterize(" ", 14.0);
  EXPECT_TRUE(
      std::all_of(space.alpha.begin(), space.alpha.end(), [](std::uint8_t a) { return a == 0; }));
}

TEST(TextTest, LargerTextHasMoreInk) {
  Font font;
  auto ink = [&](double size) {
    const TextBitmap b = font.rasterize("Ag", size);
    long sum = 0;
    for (std::uint8_t a : b.alpha) sum += a;
    return sum;
  };
  EXPECT_GT(ink(24.0), 3 * ink(12.0));
}

TEST(TextTest, MissingFontFileIsAClearError) {
  try {
    Font font("/nonexistent/font.ttf");
    FAIL() << "expected an exception";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/font.ttf"), std::string::npos);
  }
}

}  // namespace
}  // namespace pitch::render
