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

/// The unit direction that equirectangular coordinates (u, v) in [0, 1] look along (u = phi /
/// 2 pi, v = theta / pi; the layout of RadianceMap), and back: u in [0, 1), v in [0, 1].
Eigen::Vector3f equirect_direction(float u, float v);
Eigen::Vector2f equirect_uv(const Eigen::Vector3f& unit_d);

/// Bilinear radiance of `map` at equirectangular (u, v): wraps in u, clamps in v, pixel centres
/// at ((i + 0.5) / W, (j + 0.5) / H).
Eigen::Vector3f sample_bilinear(const RadianceMap& map, float u, float v);

/// Half the width and height, each pixel the mean of the 2 x 2 it covers (an odd row or column
/// is left out). The map must be at least 2 x 2.
RadianceMap halve(const RadianceMap& map);

/// Limits of prefilter_specular.
inline constexpr int kMaxSpecularLevels = 6;
inline constexpr int kMaxSpecularBaseWidth = 1024;
inline constexpr int kSpecularSamples = 64;

/// The GGX samples per pixel of level k >= 1 of prefilter_specular: 16, 32, then 64
/// (kSpecularSamples) from level 3 on.
int specular_samples(int level);

/// The split-sum prefiltered radiance of `map` (Karis, "Real Shading in Unreal Engine 4", 2013):
/// level k of n = min(kMaxSpecularLevels, floor(log2 H) + 1) levels is the map of roughness
/// r_k = k / (n - 1), of size (W >> k) x (H >> k), each pixel the GGX-weighted mean radiance
/// around its direction d with N = V = R = d: sum L(l) (n.l) / sum (n.l) over specular_samples(k)
/// half vectors importance-sampled from GGX with alpha = r_k^2 (Hammersley points), each read
/// from the box-filtered pyramid of the map at the level whose texel matches the sample's solid
/// angle (filtered importance sampling, Krivanek & Colbert, GPU Gems 3 ch. 20, 2007), so that few
/// samples give a smooth result. Level 0 is the map itself, halved first while it is wider
/// than kMaxSpecularBaseWidth. A uniform map gives the same radiance at every level. The map
/// must be 2:1 and at least 2 x 1.
std::vector<RadianceMap> prefilter_specular(const RadianceMap& map);

}  // namespace quatcam::image
