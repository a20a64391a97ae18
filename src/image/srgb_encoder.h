#pragma once
// Fast, exact 8-bit sRGB encoding of rendered frames: the samples linear_to_srgb8 (color.h)
// gives, by table look-up and thresholds instead of a powf and an lroundf per channel.

#include <array>
#include <cstdint>

namespace quatcam::image {

/// linear_to_srgb8 by look-up, equal to it for every input (tested for every float of [0, 1],
/// and for negatives, values above 1, infinities and NaN):
///  - encode(float): 255 thresholds, t_v the smallest float that linear_to_srgb8 maps to v or
///    more (found by bisection over the float bit patterns, linear_to_srgb8 being monotone), so
///    encode(x) = the number of thresholds <= x (beyond [0, 1] that clamps, as there; NaN gives
///    what linear_to_srgb8 gives);
///  - encode_half(h): a 65536-entry table indexed by an IEEE 754 binary16 bit pattern (the
///    renderer's RGBA16F samples), built as linear_to_srgb8(half_to_float(h)).
/// Built once (a few milliseconds), immutable afterwards, shareable between threads.
class Srgb8Encoder {
 public:
  /// The encoder of the process, built on first use (thread-safe).
  static const Srgb8Encoder& instance();

  /// linear_to_srgb8(linear), exactly. Never throws.
  std::uint8_t encode(float linear) const noexcept;
  /// linear_to_srgb8(half_to_float(half_bits)), exactly. Never throws.
  std::uint8_t encode_half(std::uint16_t half_bits) const noexcept { return half_table_[half_bits]; }

  Srgb8Encoder();

 private:
  std::array<float, 256> thresholds_{};  // [v] = smallest float with linear_to_srgb8 >= v; [0] unused
  std::array<std::uint8_t, 65536> half_table_{};
  std::uint8_t nan_value_ = 0;  // linear_to_srgb8(NaN)
};

/// An IEEE 754 binary16 bit pattern (sign, 5 exponent bits, 10 mantissa bits) as the float of
/// the same value, exactly: subnormals, infinities and NaN (quiet, payload kept) included.
float half_to_float(std::uint16_t half_bits) noexcept;

}  // namespace quatcam::image
