#include "image/ground_truth_files.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdint>

#include "base/error.h"
#include "image/detail/exr_encode.h"

namespace quatcam::image {
namespace {

void check_array(const char* function, std::size_t size, int width, int height, int channels) {
  if (width < 1 || height < 1 || channels < 1 ||
      size != static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * static_cast<std::size_t>(channels)) {
    throw PreconditionError(function, fmt::format("{} values for {}x{} pixels of {} channels", size, width, height, channels));
  }
}

void append_le(std::string& out, const void* data, std::size_t bytes) {
  // The machines quatcam builds for are little-endian (x86-64, aarch64), as .npy '<f4' and .flo need.
  static_assert(std::endian::native == std::endian::little);
  out.append(static_cast<const char*>(data), bytes);
}

}  // namespace

std::string encode_npy(const std::vector<float>& values, int width, int height, int channels) {
  check_array("encode_npy", values.size(), width, height, channels);
  const std::string shape = channels == 1 ? fmt::format("({}, {})", height, width)
                                          : fmt::format("({}, {}, {})", height, width, channels);
  std::string header = fmt::format("{{'descr': '<f4', 'fortran_order': False, 'shape': {}, }}", shape);
  // Magic (6) + version (2) + header length (2) + header + '\n', padded with spaces to 64 bytes.
  const std::size_t unpadded = 10 + header.size() + 1;
  header.append((64 - unpadded % 64) % 64, ' ');
  header += '\n';
  std::string out("\x93NUMPY\x01\x00", 8);
  const auto length = static_cast<std::uint16_t>(header.size());
  append_le(out, &length, 2);
  out += header;
  append_le(out, values.data(), values.size() * sizeof(float));
  return out;
}

std::string encode_exr(std::span<const float> values, int width, int height, int pixel_stride_floats,
                       const std::vector<std::string>& channel_names, ExrCompression compression) {
  const int channels = static_cast<int>(channel_names.size());
  if (channels < 1 || channels > 4 || channels > pixel_stride_floats) {
    throw PreconditionError("encode_exr", fmt::format("{} channels in pixels of {} floats; 1 to 4 are written, at most the stride",
                                                      channels, pixel_stride_floats));
  }
  check_array("encode_exr", values.size(), width, height, pixel_stride_floats);
  return detail::encode_exr_file(values.data(), width, height, pixel_stride_floats, channel_names,
                                 compression == ExrCompression::zip ? detail::kExrZipLevel : 0);
}

std::string encode_exr(const std::vector<float>& values, int width, int height,
                       const std::vector<std::string>& channel_names, ExrCompression compression) {
  return encode_exr(std::span<const float>(values), width, height, static_cast<int>(channel_names.size()), channel_names,
                    compression);
}

std::string encode_flo(const std::vector<float>& flow, int width, int height) {
  check_array("encode_flo", flow.size(), width, height, 2);
  std::string out;
  out.reserve(12 + flow.size() * 4);
  const float tag = 202021.25f;  // "PIEH" read as a little-endian float
  const std::int32_t w = width;
  const std::int32_t h = height;
  append_le(out, &tag, 4);
  append_le(out, &w, 4);
  append_le(out, &h, 4);
  append_le(out, flow.data(), flow.size() * sizeof(float));
  return out;
}

namespace {

bool known(float du, float dv) {
  return std::isfinite(du) && std::isfinite(dv) && std::abs(du) <= 1e9f && std::abs(dv) <= 1e9f;
}

/// Middlebury's colour wheel: 55 hues in six ramps (RY 15, YG 6, GC 4, CB 11, BM 13, MR 6).
std::vector<std::array<double, 3>> colour_wheel() {
  std::vector<std::array<double, 3>> wheel;
  const auto ramp = [&](int n, auto colour) {
    for (int i = 0; i < n; ++i) wheel.push_back(colour(255.0 * i / n));
  };
  ramp(15, [](double t) { return std::array<double, 3>{255, t, 0}; });
  ramp(6, [](double t) { return std::array<double, 3>{255 - t, 255, 0}; });
  ramp(4, [](double t) { return std::array<double, 3>{0, 255, t}; });
  ramp(11, [](double t) { return std::array<double, 3>{0, 255 - t, 255}; });
  ramp(13, [](double t) { return std::array<double, 3>{t, 0, 255}; });
  ramp(6, [](double t) { return std::array<double, 3>{255, 0, 255 - t}; });
  return wheel;
}

}  // namespace

Image flow_picture(const std::vector<float>& flow, int width, int height, double* max_length) {
  check_array("flow_picture", flow.size(), width, height, 2);
  static const std::vector<std::array<double, 3>> wheel = colour_wheel();
  const auto ncols = static_cast<int>(wheel.size());
  double largest = 0.0;
  for (std::size_t p = 0; p < flow.size(); p += 2) {
    if (known(flow[p], flow[p + 1])) largest = std::max(largest, std::hypot(double(flow[p]), double(flow[p + 1])));
  }
  if (max_length) *max_length = largest;
  Image out(width, height, 3);
  const double scale = largest > 0.0 ? 1.0 / largest : 0.0;
  for (int v = 0; v < height; ++v) {
    std::uint8_t* row = out.row(v);
    for (int u = 0; u < width; ++u, row += 3) {
      const std::size_t p = 2 * (static_cast<std::size_t>(v) * static_cast<std::size_t>(width) + static_cast<std::size_t>(u));
      if (!known(flow[p], flow[p + 1])) {
        row[0] = row[1] = row[2] = 0;
        continue;
      }
      const double fu = flow[p] * scale;
      const double fv = flow[p + 1] * scale;
      const double rad = std::min(1.0, std::hypot(fu, fv));
      const double a = std::atan2(-fv, -fu) / M_PI;
      const double fk = (a + 1.0) / 2.0 * (ncols - 1);
      const int k0 = static_cast<int>(fk);
      const int k1 = (k0 + 1) % ncols;
      const double f = fk - k0;
      for (int c = 0; c < 3; ++c) {
        const double col0 = wheel[static_cast<std::size_t>(k0)][static_cast<std::size_t>(c)] / 255.0;
        const double col1 = wheel[static_cast<std::size_t>(k1)][static_cast<std::size_t>(c)] / 255.0;
        const double col = 1.0 - rad * (1.0 - ((1.0 - f) * col0 + f * col1));  // saturation by length
        row[c] = static_cast<std::uint8_t>(std::lround(255.0 * col));
      }
    }
  }
  return out;
}

}  // namespace quatcam::image
