#pragma once
// Environment light (docs/lighting.md "Environment light"): an equirectangular Radiance .hdr
// decoded to linear RGB floats, and its irradiance as 9 spherical-harmonic coefficients
// (Ramamoorthi & Hanrahan, "An Efficient Representation for Irradiance Environment Maps", 2001).

#include <Eigen/Core>

#include <array>
#include <filesystem>
#include <vector>

namespace quatcam::image {

/// Linear RGB radiance, rows top first, 3 floats a pixel. Equirectangular: pixel centre (i, j)
/// of a W x H map looks along theta = pi (j + 0.5) / H from +Y (up) and phi = 2 pi (i + 0.5) / W,
/// the direction (sin theta cos phi, cos theta, sin theta sin phi).
struct RadianceMap {
  int width = 0;
  int height = 0;
  std::vector<float> rgb;
};

/// Reads a Radiance .hdr (RGBE) file with stb_image's stbi_loadf (in texture_decode.cpp, the one
/// translation unit that compiles stb_image). Throws InputError "cannot read
/// environment 'FILE': REASON" or "cannot decode environment 'FILE': REASON" (also for a map that
/// is not twice as wide as it is high, or has a negative or non-finite value).
RadianceMap decode_radiance_file(const std::filesystem::path& file);

/// The 9 irradiance coefficients A_l L_lm (order Y00, Y1-1, Y10, Y11, Y2-2, Y2-1, Y20, Y21, Y22;
/// A = pi, 2 pi / 3, pi / 4) of `map`, each pixel weighted by its solid angle. The irradiance of
/// a surface of normal n is sum_k c_k Y_k(n) (see sh9_basis).
std::array<Eigen::Vector3f, 9> irradiance_sh9(const RadianceMap& map);

/// The coefficients of a uniform environment of radiance `color` (irradiance pi * color).
std::array<Eigen::Vector3f, 9> uniform_irradiance_sh9(const Eigen::Vector3f& color);

/// The real spherical harmonics Y00 … Y22 at unit direction d (x, y, z).
std::array<float, 9> sh9_basis(const Eigen::Vector3f& d);

}  // namespace quatcam::image
