// pitch::report PNG files: an image encoded in memory by pitch::render (render::encode_png) and
// written by the project's one atomic writer (learning/atomic_file.h, through
// runs::write_file_atomic), so that images follow the same durability rule as every other file.
#pragma once

#include <filesystem>

#include "render/image.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace pitch::report {

/// Writes `image` as a PNG file (temporary file, fsync, rename, directory fsync); throws
/// learning::FileWriteError (a std::runtime_error) naming the path when the machine refuses.
void write_png(const std::filesystem::path& path, const render::Image& image);

/// Renders `scene` with `renderer` and writes it as write_png does.
void render_png(render::Renderer& renderer, const render::Scene& scene,
                const std::filesystem::path& path);

}  // namespace pitch::report
