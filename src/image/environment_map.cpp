#include "image/environment_map.h"

#include <cmath>
#include <numbers>

namespace quatcam::image {

std::array<float, 9> sh9_basis(const Eigen::Vector3f& d) {
  const float x = d.x();
  const float y = d.y();
  const float z = d.z();
  return {0.282095f,
          0.488603f * y,
          0.488603f * z,
          0.488603f * x,
          1.092548f * x * y,
          1.092548f * y * z,
          0.315392f * (3.0f * z * z - 1.0f),
          1.092548f * x * z,
          0.546274f * (x * x - y * y)};
}

namespace {

constexpr double kPi = std::numbers::pi;
// Ramamoorthi & Hanrahan's convolution of radiance with the clamped cosine, per band l.
constexpr float kBand[9] = {float(kPi), float(2.0 * kPi / 3.0), float(2.0 * kPi / 3.0), float(2.0 * kPi / 3.0),
                            float(kPi / 4.0), float(kPi / 4.0), float(kPi / 4.0), float(kPi / 4.0), float(kPi / 4.0)};

}  // namespace

std::array<Eigen::Vector3f, 9> irradiance_sh9(const RadianceMap& map) {
  std::array<Eigen::Vector3d, 9> sum;
  sum.fill(Eigen::Vector3d::Zero());
  const double d_theta = kPi / map.height;
  const double d_phi = 2.0 * kPi / map.width;
  for (int j = 0; j < map.height; ++j) {
    const double theta = (j + 0.5) * d_theta;
    // The exact solid angle of the row's pixels (cos theta0 - cos theta1) d_phi: sums to 4 pi.
    const double solid_angle = (std::cos(j * d_theta) - std::cos((j + 1) * d_theta)) * d_phi;
    for (int i = 0; i < map.width; ++i) {
      const double phi = (i + 0.5) * d_phi;
      const Eigen::Vector3f d(float(std::sin(theta) * std::cos(phi)), float(std::cos(theta)),
                              float(std::sin(theta) * std::sin(phi)));
      const std::array<float, 9> y = sh9_basis(d);
      const float* p = &map.rgb[3 * (static_cast<std::size_t>(j) * map.width + i)];
      const Eigen::Vector3d radiance(p[0], p[1], p[2]);
      for (int k = 0; k < 9; ++k) sum[k] += radiance * (y[k] * solid_angle);
    }
  }
  std::array<Eigen::Vector3f, 9> out;
  for (int k = 0; k < 9; ++k) out[k] = sum[k].cast<float>() * kBand[k];
  return out;
}

std::array<Eigen::Vector3f, 9> uniform_irradiance_sh9(const Eigen::Vector3f& color) {
  std::array<Eigen::Vector3f, 9> out;
  out.fill(Eigen::Vector3f::Zero());
  // L00 = color * Y00 * 4 pi; times A0 = pi.
  out[0] = color * float(0.282095 * 4.0 * kPi * kPi);
  return out;
}

}  // namespace quatcam::image
