// pitch::render PNG: fast encoding to memory (zlib level 1, no filter) and decoding, reading a
// file. render writes no files: callers write encode_png's bytes with the project's one atomic
// writer (learning/atomic_file.h; pitch::report's write_png), render depending on sim only.
#pragma once

#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

#include "render/image.h"

namespace pitch::render {

/// Encodes an image as PNG bytes (zlib level 1, filter none; RGB when fully opaque, else RGBA).
std::vector<std::uint8_t> encode_png(const Image& image);

/// Decodes PNG bytes of any colour type to RGBA8; throws std::runtime_error on bad data.
Image decode_png(std::span<const std::uint8_t> bytes);

/// Reads a PNG file to RGBA8; throws std::runtime_error naming the path on failure.
Image read_png(const std::filesystem::path& path);

}  // namespace pitch::render
