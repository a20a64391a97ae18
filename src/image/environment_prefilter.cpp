// The prefiltered specular radiance of an environment (image/environment_map.h
// prefilter_specular; docs/lighting.md "Environment light").
#include <fmt/format.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <numbers>

#include "base/error.h"
#include "image/environment_map.h"

namespace quatcam::image {
namespace {

constexpr float kPi = std::numbers::pi_v<float>;

/// Van der Corput's radical inverse in base 2: the second coordinate of Hammersley's points.
float radical_inverse(std::uint32_t bits) {
  bits = (bits << 16u) | (bits >> 16u);
  bits = ((bits & 0x55555555u) << 1u) | ((bits & 0xAAAAAAAAu) >> 1u);
  bits = ((bits & 0x33333333u) << 2u) | ((bits & 0xCCCCCCCCu) >> 2u);
  bits = ((bits & 0x0F0F0F0Fu) << 4u) | ((bits & 0xF0F0F0F0u) >> 4u);
  bits = ((bits & 0x00FF00FFu) << 8u) | ((bits & 0xFF00FF00u) >> 8u);
  return static_cast<float>(bits) * 2.3283064365386963e-10f;  // / 2^32
}

/// One GGX sample in the tangent frame of N (z = N), with N = V: the light direction, its
/// weight n.l and the base-level texel count its solid angle spans (as log2, before the
/// direction's own texel size is known).
struct LobeSample {
  Eigen::Vector3f l;
  float n_dot_l;
  float log2_solid_angle;  ///< log2 of 1 / (samples * pdf(l))
};

std::vector<LobeSample> ggx_lobe(float roughness, int samples) {
  const float a = roughness * roughness;
  const float a2 = a * a;
  std::vector<LobeSample> lobe;
  for (int i = 0; i < samples; ++i) {
    const float xi1 = (static_cast<float>(i) + 0.5f) / static_cast<float>(samples);
    const float xi2 = radical_inverse(static_cast<std::uint32_t>(i));
    // Half vector from GGX's D(h) (n.h): cos^2 theta_h = (1 - xi) / (1 + (a^2 - 1) xi).
    const float phi = 2.0f * kPi * xi1;
    const float cos_h = std::sqrt((1.0f - xi2) / (1.0f + (a2 - 1.0f) * xi2));
    const float sin_h = std::sqrt(std::max(0.0f, 1.0f - cos_h * cos_h));
    const Eigen::Vector3f h(sin_h * std::cos(phi), sin_h * std::sin(phi), cos_h);
    // l = reflect(-v, h) with v = n = z.
    const Eigen::Vector3f l = 2.0f * cos_h * h - Eigen::Vector3f::UnitZ();
    if (l.z() <= 0.0f) continue;
    // pdf(l) = D(h) (n.h) / (4 v.h) = D(h) / 4, since n = v makes n.h = v.h.
    const float dd = cos_h * cos_h * (a2 - 1.0f) + 1.0f;
    const float d = a2 / (kPi * dd * dd);
    const float pdf = d / 4.0f;
    lobe.push_back({l, l.z(), -std::log2(static_cast<float>(samples) * pdf)});
  }
  return lobe;
}

/// Trilinear radiance of a pyramid (level 0 finest) at direction d and level lod.
Eigen::Vector3f sample_pyramid(const std::vector<RadianceMap>& pyramid, const Eigen::Vector3f& d, float lod) {
  const Eigen::Vector2f uv = equirect_uv(d);
  lod = std::clamp(lod, 0.0f, static_cast<float>(pyramid.size() - 1));
  const auto l0 = static_cast<std::size_t>(lod);
  const float f = lod - static_cast<float>(l0);
  const Eigen::Vector3f c0 = sample_bilinear(pyramid[l0], uv.x(), uv.y());
  if (f <= 0.0f || l0 + 1 >= pyramid.size()) return c0;
  return c0 + f * (sample_bilinear(pyramid[l0 + 1], uv.x(), uv.y()) - c0);
}

}  // namespace

int specular_samples(int level) { return std::min(kSpecularSamples, 8 << std::clamp(level, 1, 4)); }

Eigen::Vector3f equirect_direction(float u, float v) {
  const float theta = kPi * v;
  const float phi = 2.0f * kPi * u;
  return {std::sin(theta) * std::cos(phi), std::cos(theta), std::sin(theta) * std::sin(phi)};
}

Eigen::Vector2f equirect_uv(const Eigen::Vector3f& unit_d) {
  float u = std::atan2(unit_d.z(), unit_d.x()) / (2.0f * kPi);
  if (u < 0.0f) u += 1.0f;
  if (u >= 1.0f) u = 0.0f;  // -0 + 1 may round up
  const float v = std::acos(std::clamp(unit_d.y(), -1.0f, 1.0f)) / kPi;
  return {u, v};
}

Eigen::Vector3f sample_bilinear(const RadianceMap& map, float u, float v) {
  const float x = u * static_cast<float>(map.width) - 0.5f;
  const float y = std::clamp(v * static_cast<float>(map.height) - 0.5f, 0.0f, static_cast<float>(map.height - 1));
  const float xf = std::floor(x);
  const float yf = std::floor(y);
  const float fx = x - xf;
  const float fy = y - yf;
  const int x0 = ((static_cast<int>(xf) % map.width) + map.width) % map.width;
  const int x1 = (x0 + 1) % map.width;
  const int y0 = static_cast<int>(yf);
  const int y1 = std::min(y0 + 1, map.height - 1);
  const auto at = [&](int i, int j) {
    const float* p = &map.rgb[3 * (static_cast<std::size_t>(j) * static_cast<std::size_t>(map.width) + static_cast<std::size_t>(i))];
    return Eigen::Vector3f(p[0], p[1], p[2]);
  };
  const Eigen::Vector3f top = at(x0, y0) * (1.0f - fx) + at(x1, y0) * fx;
  const Eigen::Vector3f bottom = at(x0, y1) * (1.0f - fx) + at(x1, y1) * fx;
  return top * (1.0f - fy) + bottom * fy;
}

RadianceMap halve(const RadianceMap& map) {
  if (map.width < 2 || map.height < 2) {
    throw PreconditionError("image::halve", fmt::format("a {}x{} map cannot be halved", map.width, map.height));
  }
  RadianceMap out;
  out.width = map.width / 2;
  out.height = map.height / 2;
  out.rgb.resize(3 * static_cast<std::size_t>(out.width) * static_cast<std::size_t>(out.height));
  const auto w = static_cast<std::size_t>(map.width);
  for (std::size_t j = 0; j < static_cast<std::size_t>(out.height); ++j) {
    for (std::size_t i = 0; i < static_cast<std::size_t>(out.width); ++i) {
      for (std::size_t c = 0; c < 3; ++c) {
        const std::size_t a = 3 * ((2 * j) * w + 2 * i) + c;
        const std::size_t b = a + 3 * w;
        out.rgb[3 * (j * static_cast<std::size_t>(out.width) + i) + c] =
            0.25f * (map.rgb[a] + map.rgb[a + 3] + map.rgb[b] + map.rgb[b + 3]);
      }
    }
  }
  return out;
}

std::vector<RadianceMap> prefilter_specular(const RadianceMap& map) {
  if (map.width != 2 * map.height || map.height < 1 ||
      map.rgb.size() != 3 * static_cast<std::size_t>(map.width) * static_cast<std::size_t>(map.height)) {
    throw PreconditionError("image::prefilter_specular",
                            fmt::format("a {}x{} map of {} floats is not an equirectangular RGB map", map.width,
                                        map.height, map.rgb.size()));
  }
  RadianceMap base = map;
  while (base.width > kMaxSpecularBaseWidth) base = halve(base);
  // The box-filtered pyramid the samples read from, down to 2 x 1.
  std::vector<RadianceMap> pyramid{base};
  while (pyramid.back().height >= 2) pyramid.push_back(halve(pyramid.back()));

  const int levels = std::min(kMaxSpecularLevels, static_cast<int>(pyramid.size()));
  std::vector<RadianceMap> chain{std::move(base)};
  // A base texel at polar angle theta spans (2 pi / W)(pi / H) sin theta of solid angle.
  const float log2_texel_equator =
      std::log2(2.0f * kPi * kPi / (static_cast<float>(pyramid[0].width) * static_cast<float>(pyramid[0].height)));
  for (int k = 1; k < levels; ++k) {
    const float roughness = static_cast<float>(k) / static_cast<float>(levels - 1);
    // The narrow lobes of the first levels, on their larger maps, need fewer samples: each reads
    // a correspondingly coarser pyramid level, and the cost stays at a few samples per base pixel.
    const std::vector<LobeSample> lobe = ggx_lobe(roughness, specular_samples(k));
    RadianceMap level;
    level.width = pyramid[0].width >> k;
    level.height = pyramid[0].height >> k;
    level.rgb.resize(3 * static_cast<std::size_t>(level.width) * static_cast<std::size_t>(level.height));
    for (int j = 0; j < level.height; ++j) {
      for (int i = 0; i < level.width; ++i) {
        const Eigen::Vector3f n = equirect_direction((static_cast<float>(i) + 0.5f) / static_cast<float>(level.width),
                                                     (static_cast<float>(j) + 0.5f) / static_cast<float>(level.height));
        const Eigen::Vector3f up = std::abs(n.y()) < 0.999f ? Eigen::Vector3f::UnitY() : Eigen::Vector3f::UnitX();
        const Eigen::Vector3f t = up.cross(n).normalized();
        const Eigen::Vector3f b = n.cross(t);
        Eigen::Vector3f sum = Eigen::Vector3f::Zero();
        float weight = 0.0f;
        for (const LobeSample& s : lobe) {
          const Eigen::Vector3f l = (t * s.l.x() + b * s.l.y() + n * s.l.z()).normalized();
          const float sin_theta = std::max(std::sqrt(std::max(0.0f, 1.0f - l.y() * l.y())), 1e-3f);
          // lod = 1/2 log2(solid angle of the sample / that of a texel there) + 1 (Krivanek's bias).
          const float lod = 0.5f * (s.log2_solid_angle - log2_texel_equator - std::log2(sin_theta)) + 1.0f;
          sum += sample_pyramid(pyramid, l, lod) * s.n_dot_l;
          weight += s.n_dot_l;
        }
        const Eigen::Vector3f mean = weight > 0.0f ? Eigen::Vector3f(sum / weight) : Eigen::Vector3f::Zero();
        float* p = &level.rgb[3 * (static_cast<std::size_t>(j) * static_cast<std::size_t>(level.width) + static_cast<std::size_t>(i))];
        p[0] = mean.x();
        p[1] = mean.y();
        p[2] = mean.z();
      }
    }
    chain.push_back(std::move(level));
  }
  return chain;
}

}  // namespace quatcam::image
