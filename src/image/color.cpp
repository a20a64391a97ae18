#include "image/color.h"

#include <algorithm>
#include <cmath>

namespace quatcam::image {

float srgb_to_linear(float srgb) {
  return srgb <= 0.04045f ? srgb / 12.92f : std::pow((srgb + 0.055f) / 1.055f, 2.4f);
}

Eigen::Vector3f srgb_to_linear(const Eigen::Vector3f& srgb) {
  Eigen::Vector3f out;
  for (int c = 0; c < 3; ++c) out[c] = srgb_to_linear(srgb[c]);
  return out;
}

float linear_to_srgb(float linear) {
  return linear <= 0.0031308f ? 12.92f * linear : 1.055f * std::pow(linear, 1.0f / 2.4f) - 0.055f;
}

Eigen::Vector3f linear_to_srgb(const Eigen::Vector3f& linear) {
  Eigen::Vector3f out;
  for (int c = 0; c < 3; ++c) out[c] = linear_to_srgb(linear[c]);
  return out;
}

std::uint8_t linear_to_srgb8(float linear) {
  const float encoded = linear_to_srgb(std::clamp(linear, 0.0f, 1.0f));
  return static_cast<std::uint8_t>(std::lround(encoded * 255.0f));
}

Rgb linear_to_srgb8(const Eigen::Vector3f& linear) {
  return {linear_to_srgb8(linear.x()), linear_to_srgb8(linear.y()), linear_to_srgb8(linear.z())};
}

std::optional<Eigen::Vector3f> parse_hex_srgb(std::string_view text) {
  auto hex = [](char c) -> int {
    if (c >= '0' && c <= '9') return c - '0';
    if (c >= 'a' && c <= 'f') return c - 'a' + 10;
    if (c >= 'A' && c <= 'F') return c - 'A' + 10;
    return -1;
  };
  bool ok = text.size() == 7 && text[0] == '#';
  for (std::size_t i = 1; ok && i < 7; ++i) ok = hex(text[i]) >= 0;
  if (!ok) return std::nullopt;
  Eigen::Vector3f srgb;
  for (int c = 0; c < 3; ++c) {
    const auto i = static_cast<std::size_t>(1 + 2 * c);
    srgb[c] = static_cast<float>(hex(text[i]) * 16 + hex(text[i + 1])) / 255.0f;
  }
  return srgb;
}

}  // namespace quatcam::image
