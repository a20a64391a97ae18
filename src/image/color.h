#pragma once
// Colour encoding: the sRGB transfer function of IEC 61966-2-1 between sRGB values and linear
// light (both 0…1), and 8-bit sRGB colours.

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <optional>
#include <string_view>

namespace quatcam::image {

/// An 8-bit RGB colour, (r, g, b) in that order.
using Rgb = std::array<std::uint8_t, 3>;

/// sRGB value to linear light (IEC 61966-2-1): v / 12.92 for v <= 0.04045, else
/// ((v + 0.055) / 1.055)^2.4, in float. No clamping: values outside 0…1 follow the same formula.
float srgb_to_linear(float srgb);
/// srgb_to_linear of each channel, (r, g, b).
Eigen::Vector3f srgb_to_linear(const Eigen::Vector3f& srgb);

/// Linear light to sRGB value (IEC 61966-2-1), the inverse of srgb_to_linear: 12.92 c for
/// c <= 0.0031308, else 1.055 c^(1/2.4) - 0.055, in float. No clamping.
float linear_to_srgb(float linear);
/// linear_to_srgb of each channel, (r, g, b).
Eigen::Vector3f linear_to_srgb(const Eigen::Vector3f& linear);

/// Linear light to an 8-bit sRGB sample: clamped to 0…1, linear_to_srgb, then
/// round(v * 255) (halves away from zero). Never throws.
std::uint8_t linear_to_srgb8(float linear);
/// linear_to_srgb8 of each channel, (r, g, b).
Rgb linear_to_srgb8(const Eigen::Vector3f& linear);

/// The sRGB colour (r, g, b in 0…1) of the text '#rrggbb' (hex digits in either case); nullopt
/// for any other text.
std::optional<Eigen::Vector3f> parse_hex_srgb(std::string_view text);

}  // namespace quatcam::image
