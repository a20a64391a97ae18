#include "image/srgb_encoder.h"

#include <algorithm>
#include <bit>
#include <limits>

#include "image/color.h"

namespace quatcam::image {

float half_to_float(std::uint16_t half_bits) noexcept {
  const std::uint32_t sign = static_cast<std::uint32_t>(half_bits & 0x8000u) << 16;
  const std::uint32_t exponent = (half_bits >> 10) & 0x1fu;
  std::uint32_t mantissa = half_bits & 0x3ffu;
  std::uint32_t bits = 0;
  if (exponent == 0x1f) {
    bits = sign | 0x7f800000u | (mantissa << 13);  // infinity or NaN
  } else if (exponent != 0) {
    bits = sign | ((exponent + 127 - 15) << 23) | (mantissa << 13);
  } else if (mantissa != 0) {
    // Subnormal half m * 2^-24: normalise the mantissa into a float's implicit leading one.
    int shift = 0;
    while ((mantissa & 0x400u) == 0) {
      mantissa <<= 1;
      ++shift;
    }
    bits = sign | (static_cast<std::uint32_t>(127 - 15 + 1 - shift) << 23) | ((mantissa & 0x3ffu) << 13);
  } else {
    bits = sign;  // +-0
  }
  return std::bit_cast<float>(bits);
}

Srgb8Encoder::Srgb8Encoder() {
  // Non-negative floats order as their bit patterns do, so the smallest float of [0, 1] that
  // encodes to v or more is found by bisection over the patterns of [0, 1].
  const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
  for (int v = 1; v < 256; ++v) {
    std::uint32_t lo = 0, hi = one;  // linear_to_srgb8(hi) = 255 >= v
    while (lo < hi) {
      const std::uint32_t mid = lo + (hi - lo) / 2;
      if (linear_to_srgb8(std::bit_cast<float>(mid)) >= v) {
        hi = mid;
      } else {
        lo = mid + 1;
      }
    }
    thresholds_[static_cast<std::size_t>(v)] = std::bit_cast<float>(lo);
  }
  nan_value_ = linear_to_srgb8(std::numeric_limits<float>::quiet_NaN());
  for (std::uint32_t h = 0; h < 65536; ++h) {
    half_table_[h] = linear_to_srgb8(half_to_float(static_cast<std::uint16_t>(h)));
  }
}

const Srgb8Encoder& Srgb8Encoder::instance() {
  static const Srgb8Encoder encoder;
  return encoder;
}

std::uint8_t Srgb8Encoder::encode(float linear) const noexcept {
  // NaN passes linear_to_srgb8's clamp and reaches lround: its sample is whatever that gave.
  if (linear != linear) return nan_value_;
  // The number of thresholds <= linear.
  const auto first = thresholds_.begin() + 1;
  return static_cast<std::uint8_t>(std::upper_bound(first, thresholds_.end(), linear) - first);
}

}  // namespace quatcam::image
