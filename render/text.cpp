// pitch::render text through FreeType. Glyphs are rendered unhinted horizontally (light hinting)
// and placed with their linear advances, so widths match text_width() used for layout.
#include "render/text.h"

#include <ft2build.h>
#include FT_FREETYPE_H

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>

namespace pitch::render {
namespace {

// DejaVu Sans advances in font units (2048 per em) for ASCII 32..126.
constexpr std::array<int, 95> kAsciiAdvance = {
    651,  821,  942,  1716, 1303, 1946, 1597, 563,  799,  799,  1024, 1716, 651,  739,  651,  690,
    1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 1303, 690,  690,  1716, 1716, 1716, 1087,
    2048, 1401, 1405, 1430, 1577, 1294, 1178, 1587, 1540, 604,  604,  1343, 1141, 1767, 1532, 1612,
    1235, 1612, 1423, 1300, 1251, 1499, 1401, 2025, 1403, 1251, 1403, 799,  690,  799,  1716, 1024,
    1024, 1255, 1300, 1126, 1300, 1260, 721,  1300, 1298, 569,  569,  1186, 569,  1995, 1298, 1253,
    1300, 1300, 842,  1067, 803,  1298, 1212, 1675, 1212, 1212, 1075, 1303, 690,  1303, 1716};
constexpr double kUnitsPerEm = 2048.0;
constexpr int kDigitAdvance = 1303;

struct Glyph {
  int left = 0;  // bitmap offset from the pen, pixels
  int top = 0;   // bitmap top above the baseline, pixels
  int width = 0;
  int height = 0;
  double advance = 0.0;  // pixels
  std::vector<std::uint8_t> pixels;
};

}  // namespace

std::vector<char32_t> decode_utf8(std::string_view s) {
  std::vector<char32_t> out;
  out.reserve(s.size());
  std::size_t i = 0;
  while (i < s.size()) {
    const auto c = static_cast<unsigned char>(s[i]);
    int extra = 0;
    char32_t cp = c;
    if (c >= 0x80) {
      if ((c >> 5) == 0x6) {
        extra = 1, cp = c & 0x1f;
      } else if ((c >> 4) == 0xe) {
        extra = 2, cp = c & 0x0f;
      } else if ((c >> 3) == 0x1e) {
        extra = 3, cp = c & 0x07;
      } else {
        extra = -1;
      }
    }
    bool ok = extra >= 0 && i + extra < s.size();
    for (int k = 1; ok && k <= extra; ++k) {
      const auto cc = static_cast<unsigned char>(s[i + k]);
      ok = (cc & 0xc0) == 0x80;
      cp = (cp << 6) | (cc & 0x3f);
    }
    if (!ok) {
      out.push_back(0xfffd);
      ++i;
      continue;
    }
    out.push_back(cp);
    i += extra + 1;
  }
  return out;
}

double text_width(std::string_view utf8, double size_px) {
  int units = 0;
  for (char32_t cp : decode_utf8(utf8)) {
    units += (cp >= 32 && cp < 127) ? kAsciiAdvance[cp - 32] : kDigitAdvance;
  }
  return units * size_px / kUnitsPerEm;
}

std::filesystem::path find_font_file() {
  std::vector<std::filesystem::path> candidates;
  if (const char* env = std::getenv("PITCH_FONT"); env != nullptr && *env != '\0') {
    candidates.emplace_back(env);
  }
  for (const char* p :
       {"/usr/share/fonts/truetype/dejavu/DejaVuSans.ttf", "/usr/share/fonts/TTF/DejaVuSans.ttf",
        "/usr/share/fonts/dejavu/DejaVuSans.ttf", "/usr/local/share/fonts/DejaVuSans.ttf"}) {
    candidates.emplace_back(p);
  }
  std::string tried;
  for (const auto& c : candidates) {
    std::error_code ec;
    if (std::filesystem::is_regular_file(c, ec)) return c;
    tried += (tried.empty() ? "" : ", ") + c.string();
  }
  throw std::runtime_error(
      "DejaVu Sans font not found (install fonts-dejavu-core or set PITCH_FONT); tried: " + tried);
}

struct Font::Impl {
  FT_Library library = nullptr;
  FT_Face face = nullptr;
  long size_26_6 = 0;
  std::map<std::pair<char32_t, long>, Glyph> cache;

  const Glyph& glyph(char32_t cp, long size) {
    auto key = std::make_pair(cp, size);
    if (auto it = cache.find(key); it != cache.end()) return it->second;
    if (size != size_26_6) {
      FT_Set_Char_Size(face, 0, size, 72, 72);
      size_26_6 = size;
    }
    Glyph g;
    FT_UInt index = FT_Get_Char_Index(face, cp);
    if (index == 0) index = FT_Get_Char_Index(face, 0xfffd);
    if (FT_Load_Glyph(face, index, FT_LOAD_RENDER | FT_LOAD_TARGET_LIGHT) == 0) {
      const FT_GlyphSlot slot = face->glyph;
      g.left = slot->bitmap_left;
      g.top = slot->bitmap_top;
      g.width = static_cast<int>(slot->bitmap.width);
      g.height = static_cast<int>(slot->bitmap.rows);
      g.advance = slot->linearHoriAdvance / 65536.0;
      g.pixels.resize(static_cast<std::size_t>(g.width) * g.height);
      for (int y = 0; y < g.height; ++y) {
        const unsigned char* row = slot->bitmap.buffer + static_cast<long>(y) * slot->bitmap.pitch;
        std::copy(row, row + g.width, g.pixels.begin() + static_cast<long>(y) * g.width);
      }
    }
    return cache.emplace(key, std::move(g)).first->second;
  }
};

Font::Font(const std::filesystem::path& file) : impl_(std::make_unique<Impl>()) {
  if (FT_Init_FreeType(&impl_->library) != 0)
    throw std::runtime_error("FreeType initialisation failed");
  if (FT_New_Face(impl_->library, file.c_str(), 0, &impl_->face) != 0) {
    FT_Done_FreeType(impl_->library);
    throw std::runtime_error("cannot load font '" + file.string() + "'");
  }
}

Font::~Font() {
  FT_Done_Face(impl_->face);
  FT_Done_FreeType(impl_->library);
}

TextBitmap Font::rasterize(std::string_view utf8, double size_px) {
  size_px = std::clamp(size_px, 4.0, 256.0);
  const long size = std::lround(size_px * 64.0);
  const std::vector<char32_t> codes = decode_utf8(utf8);
  TextBitmap bitmap;
  bitmap.pad = static_cast<int>(std::ceil(size_px * 0.25)) + 1;
  double pen = 0.0;
  for (char32_t cp : codes) pen += impl_->glyph(cp, size).advance;
  bitmap.box_width = pen;
  bitmap.box_height = text_height(size_px);
  bitmap.width = static_cast<int>(std::ceil(pen)) + 2 * bitmap.pad;
  bitmap.height = static_cast<int>(std::ceil(bitmap.box_height)) + 2 * bitmap.pad;
  bitmap.alpha.assign(static_cast<std::size_t>(bitmap.width) * bitmap.height, 0);
  const int baseline = bitmap.pad + static_cast<int>(std::lround(kFontAscender * size_px));
  pen = bitmap.pad;
  for (char32_t cp : codes) {
    const Glyph& g = impl_->glyph(cp, size);
    const int x0 = static_cast<int>(std::lround(pen)) + g.left;
    const int y0 = baseline - g.top;
    for (int y = 0; y < g.height; ++y) {
      const int ty = y0 + y;
      if (ty < 0 || ty >= bitmap.height) continue;
      for (int x = 0; x < g.width; ++x) {
        const int tx = x0 + x;
        if (tx < 0 || tx >= bitmap.width) continue;
        std::uint8_t& dst = bitmap.alpha[static_cast<std::size_t>(ty) * bitmap.width + tx];
        dst = std::max(dst, g.pixels[static_cast<std::size_t>(y) * g.width + x]);
      }
    }
    pen += g.advance;
  }
  return bitmap;
}

}  // namespace pitch::render
