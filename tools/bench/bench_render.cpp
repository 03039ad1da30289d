// pitch-bench: rendering figures. An 800 x 560 field with the 1602-area grid (40 x 40 cells),
// a robot, the ball and a 200-point trajectory: render + readback, and with PNG encoding.
// CPU time is the whole process's, so it includes llvmpipe's rasterizer threads
// (LP_NUM_THREADS, default one per core); wall time depends on how busy the machine is.
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "render/png_io.h"
#include "render/renderer.h"
#include "render/scene_builders.h"

namespace {

using namespace pitch::render;

Scene trajectory_scene() {
  FieldStyle style;
  style.width_px = 800;
  style.height_px = 560;
  style.grid_cols = 40;
  style.grid_rows = 40;
  Scene scene = field_scene(pitch::sim::WorldDef{}, style);
  std::vector<Pose> path;
  for (int i = 0; i < 200; ++i) {
    const double t = i / 199.0;
    path.push_back({-1.0 + 2.0 * t, -0.5 + t + 0.45 * std::sin(2.0 * std::numbers::pi * t), 0.0});
  }
  add_trajectory(scene, std::span<const Pose>(path));
  add_robot(scene, path.back(), 0.075, rgb(0x56B4E9));
  add_ball(scene, {1.0, 0.5}, 0.0213);
  return scene;
}

void BM_RenderTrajectory(benchmark::State& state) {
  Renderer renderer;
  const Scene scene = trajectory_scene();
  Image image;
  for (auto _ : state) {
    renderer.render(scene, image);
    benchmark::DoNotOptimize(image.rgba.data());
  }
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RenderTrajectory)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_RenderTrajectoryPng(benchmark::State& state) {
  Renderer renderer;
  const Scene scene = trajectory_scene();
  std::size_t bytes = 0;
  Image image;
  for (auto _ : state) {
    renderer.render(scene, image);
    const std::vector<std::uint8_t> png = encode_png(image);
    bytes = png.size();
    benchmark::DoNotOptimize(png.data());
  }
  state.counters["png_bytes"] = static_cast<double>(bytes);
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_RenderTrajectoryPng)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime();

void BM_RenderPngEncodeOnly(benchmark::State& state) {
  Renderer renderer;
  const Image image = renderer.render(trajectory_scene());
  for (auto _ : state) {
    const std::vector<std::uint8_t> png = encode_png(image);
    benchmark::DoNotOptimize(png.data());
  }
}
BENCHMARK(BM_RenderPngEncodeOnly)->Unit(benchmark::kMillisecond);

void BM_RenderContextCreate(benchmark::State& state) {
  for (auto _ : state) {
    GlContext context;
    benchmark::DoNotOptimize(&context);
  }
}
BENCHMARK(BM_RenderContextCreate)->Unit(benchmark::kMillisecond)->Iterations(10);

}  // namespace
