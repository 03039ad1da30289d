// pitch::render PNG files: fast writing (zlib level 1, no filter), atomic file replacement,
// reading.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "render/image.h"

namespace pitch::render {

/// Encodes an image as PNG bytes (zlib level 1, filter none; RGB when fully opaque, else RGBA).
std::vector<std::uint8_t> encode_png(const Image& image);

/// Writes an image as a PNG file atomically (temporary file, then rename); throws
/// std::runtime_error naming the path when it cannot.
void write_png(const std::filesystem::path& path, const Image& image);

/// Decodes PNG bytes of any colour type to RGBA8; throws std::runtime_error on bad data.
Image decode_png(std::span<const std::uint8_t> bytes);

/// Reads a PNG file to RGBA8; throws std::runtime_error naming the path on failure.
Image read_png(const std::filesystem::path& path);

/// Writes bytes to a file atomically (temporary file in the same directory, then rename);
/// throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

}  // namespace pitch::render
