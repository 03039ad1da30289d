// pitch::render text: DejaVu Sans through FreeType, rasterized to alpha bitmaps for the renderer,
// plus font metrics that scene builders use for layout without loading the font.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <string_view>
#include <vector>

namespace pitch::render {

/// DejaVu Sans ascender (above the baseline) as a fraction of the font size.
inline constexpr double kFontAscender = 1901.0 / 2048.0;
/// DejaVu Sans descender (below the baseline) as a fraction of the font size.
inline constexpr double kFontDescender = 483.0 / 2048.0;

/// The DejaVu Sans file: $PITCH_FONT if set, else the usual Debian/fontconfig locations; throws
/// std::runtime_error listing the places tried (install fonts-dejavu-core) if none exists.
std::filesystem::path find_font_file();

/// Width in pixels of a one-line UTF-8 text at size_px, from DejaVu Sans advances (no kerning,
/// as the renderer draws it); characters outside ASCII count as one digit width.
double text_width(std::string_view utf8, double size_px);

/// Height in pixels of a text line's box (ascender + descender).
inline double text_height(double size_px) {
  return (kFontAscender + kFontDescender) * size_px;
}

/// A rasterized line of text: coverage 0-255, row 0 on top. The text box (the anchor frame,
/// text_width x text_height) starts at (pad, pad); the baseline is at row pad + ascender.
struct TextBitmap {
  int width = 0;
  int height = 0;
  int pad = 0;
  double box_width = 0.0;
  double box_height = 0.0;
  std::vector<std::uint8_t> alpha;
};

/// A loaded font face with a glyph cache; one per renderer (not thread-safe).
class Font {
 public:
  /// Loads the font file; throws std::runtime_error naming the file if FreeType cannot.
  explicit Font(const std::filesystem::path& file = find_font_file());
  ~Font();
  Font(const Font&) = delete;
  Font& operator=(const Font&) = delete;

  /// Rasterizes one line of UTF-8 text at size_px (clamped to [4, 256]).
  TextBitmap rasterize(std::string_view utf8, double size_px);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Decodes UTF-8 to code points; invalid bytes become U+FFFD.
std::vector<char32_t> decode_utf8(std::string_view utf8);

}  // namespace pitch::render
