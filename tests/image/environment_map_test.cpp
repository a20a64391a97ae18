// Radiance .hdr environments and their spherical-harmonic irradiance (docs/lighting.md).
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <string>

#include "base/error.h"
#include "image/environment_map.h"
#include "support/expect_error.h"
#include "test_paths.h"

namespace {

using namespace quatcam::image;
namespace fs = std::filesystem;

const fs::path kSky = fs::path(quatcam::test::kAssetsDir) / "environments/sky.hdr";
constexpr float kPi = std::numbers::pi_v<float>;

Eigen::Vector3f irradiance(const std::array<Eigen::Vector3f, 9>& sh, const Eigen::Vector3f& n) {
  const std::array<float, 9> y = sh9_basis(n.normalized());
  Eigen::Vector3f e = Eigen::Vector3f::Zero();
  for (int k = 0; k < 9; ++k) e += sh[k] * y[k];
  return e;
}

TEST(EnvironmentMap, UniformMapHasTheUniformIrradiancePiTimesItsRadiance) {
  RadianceMap map;
  map.width = 64;
  map.height = 32;
  map.rgb.assign(64 * 32 * 3, 0.5f);
  const auto sh = irradiance_sh9(map);
  const auto exact = uniform_irradiance_sh9(Eigen::Vector3f::Constant(0.5f));
  // Exact solid angles, the basis at pixel centres: a quadrature error of ~0.03 % of c_00.
  for (int k = 0; k < 9; ++k) EXPECT_LT((sh[k] - exact[k]).norm(), 1e-3f * exact[0].norm()) << k;
  for (const Eigen::Vector3f& n : {Eigen::Vector3f(0, 1, 0), Eigen::Vector3f(1, -2, 3), Eigen::Vector3f(0, 0, -1)}) {
    EXPECT_NEAR(irradiance(exact, n).x(), 0.5f * kPi, 1e-4f);
  }
}

TEST(EnvironmentMap, BundledSkyDecodesAndIsBrightestTowardsItsSun) {
  const RadianceMap map = decode_radiance_file(kSky);
  EXPECT_EQ(map.width, 128);
  EXPECT_EQ(map.height, 64);
  const auto sh = irradiance_sh9(map);
  // The sun is at elevation 35 degrees towards +X+Z (make_sky_hdr.py).
  const float e = std::cos(35.0f * kPi / 180.0f);
  const Eigen::Vector3f sun(e * std::sqrt(0.5f), std::sin(35.0f * kPi / 180.0f), e * std::sqrt(0.5f));
  const float towards = irradiance(sh, sun).x();
  EXPECT_GT(towards, 2.0f * irradiance(sh, -sun).x());
  EXPECT_GT(irradiance(sh, Eigen::Vector3f(0, 1, 0)).z(), irradiance(sh, Eigen::Vector3f(0, -1, 0)).z());
}

TEST(EnvironmentMap, MapThatIsNotTwoToOneIsAnInputError) {
  const fs::path file = fs::path(quatcam::test::kBinaryDir) / "environment_3x2.hdr";
  {
    std::ofstream out(file, std::ios::binary);
    out << "#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n-Y 2 +X 3\n" << std::string(3 * 2 * 4, '\x80');
  }
  quatcam::test::expect_input_error([&] { (void)decode_radiance_file(file); }, {}, "twice as wide as it is high");
  fs::remove(file);
}

TEST(EnvironmentMap, FileThatIsNoRadianceHdrIsAnInputError) {
  const fs::path png = fs::path(quatcam::test::kAssetsDir) / "environments/make_sky_hdr.py";
  quatcam::test::expect_input_error([&] { (void)decode_radiance_file(png); }, {}, "not a Radiance .hdr");
  quatcam::test::expect_input_error([&] { (void)decode_radiance_file("no/such/sky.hdr"); }, {}, "cannot read environment");
}

}  // namespace
