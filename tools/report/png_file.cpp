// pitch::report PNG files: render::encode_png + the one atomic writer.
#include "tools/report/png_file.h"

#include <cstdint>
#include <span>
#include <vector>

#include "render/png_io.h"
#include "tools/runs/output_files.h"

namespace pitch::report {

void write_png(const std::filesystem::path& path, const render::Image& image) {
  const std::vector<std::uint8_t> bytes = render::encode_png(image);
  runs::write_file_atomic(path, std::span<const std::uint8_t>(bytes));
}

void render_png(render::Renderer& renderer, const render::Scene& scene,
                const std::filesystem::path& path) {
  write_png(path, renderer.render(scene));
}

}  // namespace pitch::report
