// pitch::render image: an 8-bit RGBA pixel buffer, rows top to bottom.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace pitch::render {

/// An RGBA8 image; row 0 is the top row, 4 bytes per pixel, no row padding.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgba;

  /// A width x height image filled with one colour.
  static Image filled(int width, int height, std::uint8_t r, std::uint8_t g, std::uint8_t b,
                      std::uint8_t a = 255) {
    Image image{width, height, {}};
    image.rgba.resize(static_cast<std::size_t>(width) * height * 4);
    for (std::size_t i = 0; i < image.rgba.size(); i += 4) {
      image.rgba[i] = r;
      image.rgba[i + 1] = g;
      image.rgba[i + 2] = b;
      image.rgba[i + 3] = a;
    }
    return image;
  }
  /// The address of pixel (x, y)'s red byte.
  std::uint8_t* at(int x, int y) { return &rgba[(static_cast<std::size_t>(y) * width + x) * 4]; }
  /// The address of pixel (x, y)'s red byte.
  const std::uint8_t* at(int x, int y) const {
    return &rgba[(static_cast<std::size_t>(y) * width + x) * 4];
  }
};

}  // namespace pitch::render
