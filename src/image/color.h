#pragma once
// Colour vocabulary shared by every module that touches pixels: 8-bit RGB triples and the sRGB
// transfer function of IEC 61966-2-1 (scene colours are sRGB, the renderer lights in linear light).

#include <Eigen/Core>

#include <array>
#include <cstdint>

namespace quatcam::image {

/// An 8-bit sRGB colour, (r, g, b).
using Rgb = std::array<std::uint8_t, 3>;

/// sRGB (0…1) to linear light, per channel: c / 12.92 up to 0.04045, else ((c + 0.055) / 1.055)^2.4.
Eigen::Vector3f srgb_to_linear(const Eigen::Vector3f& srgb);

}  // namespace quatcam::image
