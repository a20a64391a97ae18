// Google Benchmark: quatcam's OpenEXR writer (image::encode_exr: OpenEXRCore, ZIP chunks deflated
// by ISA-L's igzip where built with it, else libdeflate) beside the baseline measured in the same
// run, libopenexr's C++ writer (Imf::OutputFile, ZIP at zlib level 2: quatcam's writer before
// libdeflate), on a 1920x1080 depth frame (1 float channel Z) and a normal frame (3 float
// channels R, G, B). CPU time of the encoding thread. A ZIP row is swept over libdeflate levels,
// which is how its level was chosen (docs/performance.md); the normals are also written from RGBA pixels
// (a pixel stride of 4 floats, as a read-back of RGBA gives them). Ends with a table: CPU ms per
// frame and bytes, each as a ratio to the baseline.
//
// The frames: EXR_DEPTH=file.depth.exr EXR_NORMAL=file.normal.exr (e.g. frame 5 of the scene of
// bench/ground_truth.sh rendered with --outputs color,depth,normal), read back with Imf; without
// them a synthetic frame of the same kind: a sphere in front of a tilted floor over the lower
// half, zeros (nothing) above.
// Run: build/bench/exr_bench [--benchmark_min_time=0.5]

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfIO.h>
#include <ImfInputFile.h>
#include <ImfOutputFile.h>
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <iterator>
#include <stdexcept>
#include <cstring>
#include <map>
#include <string>
#include <vector>

#include "encode_measure.h"
#include "image/detail/exr_encode.h"
#include "image/ground_truth_files.h"

namespace {

using namespace quatcam;

constexpr int kWidth = 1920;
constexpr int kHeight = 1080;
constexpr std::int64_t kLevels[] = {1, 2, 4, 6, 9};  // libdeflate's levels tried for ZIP

struct Frame {
  std::vector<float> values;  ///< names.size() floats a pixel
  std::vector<std::string> names;
  std::string source;
};

Frame read_exr(const char* path, const std::vector<std::string>& names) {
  Imf::InputFile in(path);
  const Imath::Box2i window = in.header().dataWindow();
  const int w = window.max.x - window.min.x + 1;
  const int h = window.max.y - window.min.y + 1;
  if (w != kWidth || h != kHeight) throw std::runtime_error(fmt::format("{}: {}x{}, not {}x{}", path, w, h, kWidth, kHeight));
  Frame frame{std::vector<float>(static_cast<std::size_t>(w * h) * names.size()), names, path};
  Imf::FrameBuffer buffer;
  const std::size_t pixel = 4 * names.size();
  for (std::size_t c = 0; c < names.size(); ++c) {
    buffer.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(frame.values.data() + c), pixel,
                                       pixel * static_cast<std::size_t>(w)));
  }
  in.setFrameBuffer(buffer);
  in.readPixels(window.min.y, window.max.y);
  return frame;
}

/// Depth (metres along the optical axis) or camera-frame normals of a unit sphere 3 m ahead
/// over a floor 1 m below the camera, tilted away; the upper half of the frame sees nothing (0).
Frame synthetic(bool normals) {
  Frame frame{std::vector<float>(static_cast<std::size_t>(kWidth * kHeight) * (normals ? 3 : 1), 0.0f),
              normals ? std::vector<std::string>{"R", "G", "B"} : std::vector<std::string>{"Z"}, "synthetic"};
  const double f = kHeight / 2 / std::tan(0.35);  // 40 degrees vertical field of view
  for (int v = 0; v < kHeight; ++v) {
    for (int u = 0; u < kWidth; ++u) {
      const double x = (u - (kWidth - 1) / 2.0) / f, y = (v - (kHeight - 1) / 2.0) / f;  // the ray (x, y, 1), OpenCV
      double z = 0.0, n[3] = {0, 0, 0};
      // Sphere of radius 0.8 at (0, 0.2, 3): |t (x, y, 1) - c|^2 = r^2.
      const double a = x * x + y * y + 1, b = -2 * (0.2 * y + 3), c = 0.2 * 0.2 + 9 - 0.64;
      const double disc = b * b - 4 * a * c;
      if (disc >= 0) {
        const double t = (-b - std::sqrt(disc)) / (2 * a);
        z = t;
        n[0] = t * x / 0.8, n[1] = (t * y - 0.2) / 0.8, n[2] = (t - 3) / 0.8;
      } else if (y > 0.02) {
        // Floor: the plane 1 m below the camera (y down), tilted by 0.05 in depth.
        const double t = 1.0 / (y + 0.05);
        z = t, n[0] = 0, n[1] = -0.9988, n[2] = -0.0499;
      }
      const std::size_t p = static_cast<std::size_t>(v * kWidth + u);
      if (normals) {
        for (int k = 0; k < 3; ++k) frame.values[3 * p + static_cast<std::size_t>(k)] = z > 0 ? static_cast<float>(n[k]) : 0.0f;
      } else {
        frame.values[p] = static_cast<float>(z);
      }
    }
  }
  return frame;
}

const Frame& frame(bool normals) {
  static std::map<bool, Frame> frames;
  auto it = frames.find(normals);
  if (it != frames.end()) return it->second;
  const char* path = std::getenv(normals ? "EXR_NORMAL" : "EXR_DEPTH");
  Frame f = path ? read_exr(path, normals ? std::vector<std::string>{"R", "G", "B"} : std::vector<std::string>{"Z"})
                 : synthetic(normals);
  return frames.emplace(normals, std::move(f)).first->second;
}

/// The baseline: libopenexr's C++ writer into memory, ZIP at zlib level 2 (or no compression).
class MemoryStream : public Imf::OStream {
 public:
  MemoryStream() : Imf::OStream("memory") {}
  void write(const char c[], int n) override {
    const auto end = pos_ + static_cast<std::uint64_t>(n);
    if (end > data_.size()) data_.resize(end);
    std::memcpy(data_.data() + pos_, c, static_cast<std::size_t>(n));
    pos_ = end;
  }
  std::uint64_t tellp() override { return pos_; }
  void seekp(std::uint64_t pos) override { pos_ = pos; }
  std::string take() { return std::move(data_); }

 private:
  std::string data_;
  std::uint64_t pos_ = 0;
};

std::string imf_encode(const Frame& f, bool zip) {
  Imf::Header header(kWidth, kHeight);
  header.compression() = zip ? Imf::ZIP_COMPRESSION : Imf::NO_COMPRESSION;
  header.zipCompressionLevel() = 2;
  Imf::FrameBuffer buffer;
  const std::size_t pixel = 4 * f.names.size();
  for (std::size_t c = 0; c < f.names.size(); ++c) {
    header.channels().insert(f.names[c], Imf::Channel(Imf::FLOAT));
    char* base = reinterpret_cast<char*>(const_cast<float*>(f.values.data() + c));
    buffer.insert(f.names[c], Imf::Slice(Imf::FLOAT, base, pixel, pixel * kWidth));
  }
  MemoryStream stream;
  {
    Imf::OutputFile file(stream, header, /*numThreads=*/0);
    file.setFrameBuffer(buffer);
    file.writePixels(kHeight);
  }
  return stream.take();
}

using bench::encode_results;
using bench::measure_encode;

const char* kind(bool normals) { return normals ? "normal" : "depth"; }

void imf_zip2(benchmark::State& state) {
  const bool normals = state.range(0) != 0;
  const Frame& f = frame(normals);  // read or made before the clock starts
  measure_encode(state, fmt::format("{} imf zip2", kind(normals)), [&] { return imf_encode(f, true); });
}
void imf_none(benchmark::State& state) {
  const bool normals = state.range(0) != 0;
  const Frame& f = frame(normals);
  measure_encode(state, fmt::format("{} imf none", kind(normals)), [&] { return imf_encode(f, false); });
}
void quatcam_exr(benchmark::State& state) {
  const bool normals = state.range(0) != 0;
  const auto compression = state.range(1) != 0 ? image::ExrCompression::zip : image::ExrCompression::none;
  const Frame& f = frame(normals);
  measure_encode(state, fmt::format("{} quatcam {}", kind(normals), state.range(1) != 0 ? "zip" : "none"), [&] {
    return image::encode_exr(f.values, kWidth, kHeight, f.names, compression);
  });
}
/// The normals as an RGBA read-back gives them (4 floats a pixel, A not written).
void quatcam_rgba(benchmark::State& state) {
  const Frame& f = frame(true);
  std::vector<float> rgba(static_cast<std::size_t>(kWidth * kHeight) * 4, 1.0f);
  for (std::size_t p = 0; p < static_cast<std::size_t>(kWidth * kHeight); ++p) {
    for (std::size_t c = 0; c < 3; ++c) rgba[4 * p + c] = f.values[3 * p + c];
  }
  const auto compression = state.range(0) != 0 ? image::ExrCompression::zip : image::ExrCompression::none;
  measure_encode(state, fmt::format("normal quatcam rgba {}", state.range(0) != 0 ? "zip" : "none"),
                 [&] { return image::encode_exr(rgba, kWidth, kHeight, 4, f.names, compression); });
}
void libdeflate_level(benchmark::State& state) {
  const bool normals = state.range(0) != 0;
  const int level = static_cast<int>(state.range(1));
  const Frame& f = frame(normals);
  measure_encode(state, fmt::format("{} level {}", kind(normals), level), [&] {
    return image::detail::encode_exr_file(f.values.data(), kWidth, kHeight, static_cast<int>(f.names.size()), f.names, level,
                                          image::detail::ZipDeflater::libdeflate);
  });
}

BENCHMARK(imf_zip2)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(quatcam_exr)->Args({0, 1})->Args({1, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(quatcam_rgba)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(libdeflate_level)->ArgsProduct({{0, 1}, {std::begin(kLevels), std::end(kLevels)}})->Unit(benchmark::kMillisecond);
BENCHMARK(imf_none)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(quatcam_exr)->Args({0, 0})->Args({1, 0})->Unit(benchmark::kMillisecond);
BENCHMARK(quatcam_rgba)->Arg(0)->Unit(benchmark::kMillisecond);

}  // namespace

int main(int argc, char** argv) {
  if (!quatcam::bench::run_benchmarks(argc, argv, "Imf ZIP zlib 2")) return 1;
  for (const bool normals : {false, true}) {
    const auto base = encode_results().find(fmt::format("{} imf zip2", kind(normals)));
    if (base == encode_results().end()) continue;
    const std::string label = fmt::format("{} ({})", kind(normals), frame(normals).source);
    std::vector<std::string> names = {"imf zip2", "quatcam zip", "quatcam rgba zip"};
    for (const std::int64_t level : kLevels) names.push_back(fmt::format("level {}", level));
    names.insert(names.end(), {"imf none", "quatcam none", "quatcam rgba none"});
    for (const std::string& name : names) {
      const std::string encoder =
          name == "imf zip2"       ? "Imf::OutputFile, ZIP, zlib level 2 (before)"
          : name == "quatcam zip"  ? (image::detail::have_isal() ? std::string("quatcam `zip`: OpenEXRCore, ISA-L igzip level 1") : fmt::format("quatcam `zip`: OpenEXRCore, libdeflate level {}", image::detail::kExrZipLevel))
          : name == "imf none"     ? "Imf::OutputFile, no compression"
          : name == "quatcam none" ? "quatcam `none`: OpenEXRCore"
          : name == "quatcam rgba zip" ? "quatcam `zip` from RGBA pixels (stride 4)"
          : name == "quatcam rgba none" ? "quatcam `none` from RGBA pixels (stride 4)"
                                   : fmt::format("OpenEXRCore, libdeflate {}", name);
      quatcam::bench::print_row(label, encoder, fmt::format("{} {}", kind(normals), name), base->second);
    }
  }
  return 0;
}
