// Google Benchmark: quatcam's PNG encoder (image::encode_png, libdeflate) at each
// --png-compression setting beside the baseline measured in the same run, plain libpng at zlib
// 6 with its adaptive filters (bench/libpng_plain.h: the floor's encoder, and quatcam's before
// libdeflate), on real frames: glmark2-data's bunny rendered by quatcam at 640x480 and
// 1920x1080 (samples 1, frame 3 of an 8-frame turntable). CPU time of the encoding thread.
// Ends with a table: CPU ms per frame and bytes, each as a ratio to the baseline.
// Run: build/bench/png_bench [--benchmark_min_time=0.5]   (BUNNY=path overrides the model)

#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cstdlib>
#include <map>
#include <string>
#include <vector>

#include "encode_measure.h"
#include "image/png_io.h"
#include "libpng_plain.h"
#include "pipeline/scene_input.h"
#include "render/context.h"
#include "render/renderer.h"
#include "scene/pose_sequence.h"
#include "scene/scene.h"

namespace {

using namespace quatcam;

const image::Image& frame(int width, int height) {
  static std::map<std::pair<int, int>, image::Image> frames;
  auto it = frames.find({width, height});
  if (it != frames.end()) return it->second;
  pipeline::InputOptions options;
  const char* bunny = std::getenv("BUNNY");
  options.input = bunny ? bunny : "/usr/share/glmark2/models/bunny.obj";
  options.turntable = 8;
  options.samples = 1;
  options.width = width;
  options.height = height;
  const pipeline::PreparedScene prepared = pipeline::prepare_scene(options);
  const anim::Timeline timeline = scene::timeline(prepared.scene);
  const std::vector<scene::ScenePoses> poses = scene::frame_poses(prepared.scene, timeline, anim::FrameRange{3, 4});
  render::Context context;
  render::Renderer renderer(context);
  const render::DrawList list = scene::build_draw_list(prepared.scene, poses.front(), width, height);
  return frames.emplace(std::pair{width, height}, renderer.render(list, prepared.out.size)).first->second;
}

using bench::encode_results;
using bench::measure_encode;

void libpng(benchmark::State& state) {
  const image::Image& f = frame(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  measure_encode(state, fmt::format("{}x{} libpng", f.width, f.height),
          [&] { return bench::libpng_zlib6(f.width, f.height, [&](int y) { return f.row(y); }); });
}

void quatcam_png(benchmark::State& state, image::PngCompression compression) {
  const image::Image& f = frame(static_cast<int>(state.range(0)), static_cast<int>(state.range(1)));
  measure_encode(state, fmt::format("{}x{} {}", f.width, f.height, image::png_compression_name(compression)),
          [&] { return image::encode_png(f, {}, std::nullopt, compression); });
}

void sizes(benchmark::internal::Benchmark* b) {
  b->Args({640, 480})->Args({1920, 1080})->Unit(benchmark::kMillisecond);
}

BENCHMARK(libpng)->Apply(sizes);
BENCHMARK_CAPTURE(quatcam_png, fast, image::PngCompression::fast)->Apply(sizes);
BENCHMARK_CAPTURE(quatcam_png, default, image::PngCompression::standard)->Apply(sizes);
BENCHMARK_CAPTURE(quatcam_png, small, image::PngCompression::small)->Apply(sizes);

}  // namespace

int main(int argc, char** argv) {
  if (!quatcam::bench::run_benchmarks(argc, argv, "libpng zlib 6")) return 1;
  for (const char* size : {"640x480", "1920x1080"}) {
    const auto base = encode_results().find(fmt::format("{} libpng", size));
    if (base == encode_results().end()) continue;
    for (const char* name : {"libpng", "fast", "default", "small"}) {
      quatcam::bench::print_row(size,
                                std::string(name) == "libpng" ? "libpng, zlib 6, adaptive filters" : fmt::format("quatcam `{}`", name),
                                fmt::format("{} {}", size, name), base->second);
    }
  }
  return 0;
}
