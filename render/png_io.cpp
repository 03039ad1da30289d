// pitch::render PNG files, on libpng 1.6: the classic API for writing (to set the zlib level and
// filter), the simplified API for reading (converts any PNG to RGBA without setjmp).
#include "render/png_io.h"

#include <png.h>

#include <cerrno>
#include <csetjmp>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <iterator>
#include <stdexcept>
#include <string>

namespace pitch::render {
namespace {

struct WriteState {
  std::vector<std::uint8_t>* out = nullptr;
  char message[256] = {};
};

void on_png_error(png_structp png, png_const_charp message) {
  auto* state = static_cast<WriteState*>(png_get_error_ptr(png));
  std::snprintf(state->message, sizeof state->message, "%s", message);
  png_longjmp(png, 1);
}

void on_png_warning(png_structp, png_const_charp) {}

void on_png_write(png_structp png, png_bytep data, png_size_t length) {
  auto* state = static_cast<WriteState*>(png_get_io_ptr(png));
  state->out->insert(state->out->end(), data, data + length);
}

void on_png_flush(png_structp) {}

bool fully_opaque(const Image& image) {
  for (std::size_t i = 3; i < image.rgba.size(); i += 4) {
    if (image.rgba[i] != 255) return false;
  }
  return true;
}

// Streams rows (RGB packed on the fly through one row buffer, which stays in cache) into libpng.
// Kept free of objects with destructors between setjmp and any longjmp.
bool encode_rows(const Image& image, bool rgb, std::uint8_t* row_buffer, WriteState* state) {
  png_structp png =
      png_create_write_struct(PNG_LIBPNG_VER_STRING, state, on_png_error, on_png_warning);
  if (png == nullptr) return false;
  png_infop info = png_create_info_struct(png);
  if (info == nullptr || setjmp(png_jmpbuf(png))) {
    png_destroy_write_struct(&png, &info);
    return false;
  }
  png_set_write_fn(png, state, on_png_write, on_png_flush);
  png_set_compression_level(png, 1);
  png_set_filter(png, PNG_FILTER_TYPE_BASE, PNG_FILTER_NONE);
  png_set_IHDR(png, info, image.width, image.height, 8,
               rgb ? PNG_COLOR_TYPE_RGB : PNG_COLOR_TYPE_RGBA, PNG_INTERLACE_NONE,
               PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* src = image.at(0, y);
    if (rgb) {
      for (int x = 0; x < image.width; ++x) {
        row_buffer[3 * x] = src[4 * x];
        row_buffer[3 * x + 1] = src[4 * x + 1];
        row_buffer[3 * x + 2] = src[4 * x + 2];
      }
      png_write_row(png, row_buffer);
    } else {
      png_write_row(png, const_cast<png_bytep>(src));
    }
  }
  png_write_end(png, nullptr);
  png_destroy_write_struct(&png, &info);
  return true;
}

}  // namespace

std::vector<std::uint8_t> encode_png(const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4) {
    throw std::invalid_argument("encode_png: image size does not match its pixel buffer");
  }
  const bool rgb = fully_opaque(image);
  std::vector<std::uint8_t> row(static_cast<std::size_t>(image.width) * 3);
  std::vector<std::uint8_t> out;
  out.reserve(image.rgba.size() / 16);
  WriteState state;
  state.out = &out;
  if (!encode_rows(image, rgb, row.data(), &state)) {
    throw std::runtime_error(std::string("PNG encoding failed: ") + state.message);
  }
  return out;
}

Image decode_png(std::span<const std::uint8_t> bytes) {
  png_image decoder;
  std::memset(&decoder, 0, sizeof decoder);
  decoder.version = PNG_IMAGE_VERSION;
  if (!png_image_begin_read_from_memory(&decoder, bytes.data(), bytes.size())) {
    throw std::runtime_error(std::string("PNG decoding failed: ") + decoder.message);
  }
  decoder.format = PNG_FORMAT_RGBA;
  Image image;
  image.width = static_cast<int>(decoder.width);
  image.height = static_cast<int>(decoder.height);
  image.rgba.resize(PNG_IMAGE_SIZE(decoder));
  if (!png_image_finish_read(&decoder, nullptr, image.rgba.data(), 0, nullptr)) {
    const std::string message = decoder.message;
    png_image_free(&decoder);
    throw std::runtime_error("PNG decoding failed: " + message);
  }
  return image;
}

Image read_png(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot read '" + path.string() + "': " + std::strerror(errno));
  const std::vector<std::uint8_t> bytes((std::istreambuf_iterator<char>(in)),
                                        std::istreambuf_iterator<char>());
  try {
    return decode_png(bytes);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("'" + path.string() + "': " + e.what());
  }
}

}  // namespace pitch::render
