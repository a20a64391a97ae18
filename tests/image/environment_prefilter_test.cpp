// The prefiltered specular radiance of an environment (docs/lighting.md "Environment light").
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <algorithm>
#include <filesystem>

#include "image/environment_map.h"
#include "test_paths.h"

namespace {

using namespace quatcam::image;

RadianceMap uniform_map(int width, const Eigen::Vector3f& c) {
  RadianceMap map;
  map.width = width;
  map.height = width / 2;
  for (int p = 0; p < map.width * map.height; ++p) map.rgb.insert(map.rgb.end(), {c.x(), c.y(), c.z()});
  return map;
}

/// Top half (the directions above the horizon) `upper`, bottom half `lower`.
RadianceMap two_colour_map(int width, float upper, float lower) {
  RadianceMap map = uniform_map(width, Eigen::Vector3f::Constant(lower));
  std::fill(map.rgb.begin(), map.rgb.begin() + static_cast<std::ptrdiff_t>(map.rgb.size() / 2), upper);
  return map;
}

TEST(EnvironmentPrefilter, UniformMapIsUniformAtEveryLevelOfMipSizes) {
  const Eigen::Vector3f c(0.6f, 0.3f, 2.5f);
  const std::vector<RadianceMap> chain = prefilter_specular(uniform_map(128, c));
  ASSERT_EQ(chain.size(), 6u);
  for (std::size_t k = 0; k < chain.size(); ++k) {
    EXPECT_EQ(chain[k].width, 128 >> k);
    EXPECT_EQ(chain[k].height, 64 >> k);
    for (std::size_t i = 0; i < chain[k].rgb.size(); ++i) {
      ASSERT_NEAR(chain[k].rgb[i], c[static_cast<Eigen::Index>(i % 3)], 1e-5f * c.maxCoeff()) << "level " << k << " sample " << i;
    }
  }
}

TEST(EnvironmentPrefilter, LevelZeroIsTheMapAndRougherLevelsBlurTheHorizon) {
  const RadianceMap map = two_colour_map(128, 4.0f, 0.0f);
  const std::vector<RadianceMap> chain = prefilter_specular(map);
  ASSERT_EQ(chain.size(), 6u);
  EXPECT_EQ(chain[0].rgb, map.rgb);
  const auto texel = [](const RadianceMap& m, int j) { return m.rgb[3 * static_cast<std::size_t>(j * m.width)]; };
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const RadianceMap& level = chain[k];
    const float top = texel(level, 0);
    const float above = texel(level, level.height / 2 - 1);
    const float below = texel(level, level.height / 2);
    const float bottom = texel(level, level.height - 1);
    // Darker towards the ground, and mirror-symmetric about the horizon: a lobe at elevation e
    // sees as much sky as one at -e sees ground, so the two sum to the sky's 4 (the sample
    // pattern itself is not symmetric: within a few percent).
    EXPECT_GE(top, above) << "level " << k;
    EXPECT_GT(above, below) << "level " << k;
    EXPECT_GE(below, bottom) << "level " << k;
    EXPECT_NEAR(above + below, 4.0f, 0.2f) << "level " << k;
    EXPECT_NEAR(top + bottom, 4.0f, 0.2f) << "level " << k;
  }
  // Roughness 0.2: the texels nearest the poles (elevation 87 degrees) see their side only, but
  // for the pyramid level they read (texels shrink towards the poles, so a sample's solid angle
  // there spans a coarse level, whose texels reach the horizon): about 1 % leaks across. At
  // roughness 1 the lobe reaches across the horizon even from there.
  EXPECT_NEAR(texel(chain[1], 0), 4.0f, 0.06f);
  EXPECT_NEAR(texel(chain[1], chain[1].height - 1), 0.0f, 0.06f);
  EXPECT_LT(texel(chain[5], 0) - texel(chain[5], chain[5].height - 1), 0.8f * 4.0f);
}

TEST(EnvironmentPrefilter, WideMapsAreHalvedToTheBaseWidthFirst) {
  const std::vector<RadianceMap> chain = prefilter_specular(uniform_map(2 * kMaxSpecularBaseWidth, Eigen::Vector3f::Ones()));
  ASSERT_EQ(chain.size(), 6u);
  EXPECT_EQ(chain[0].width, kMaxSpecularBaseWidth);
  EXPECT_EQ(chain[5].width, kMaxSpecularBaseWidth >> 5);
}

TEST(EnvironmentPrefilter, EquirectangularCoordinatesRoundTrip) {
  for (const Eigen::Vector3f& d : {Eigen::Vector3f(1, 0, 0), Eigen::Vector3f(0, 0, 1), Eigen::Vector3f(-1, 0.5f, -0.2f),
                                   Eigen::Vector3f(0.1f, -0.9f, 0.3f)}) {
    const Eigen::Vector3f n = d.normalized();
    const Eigen::Vector2f uv = equirect_uv(n);
    EXPECT_TRUE(equirect_direction(uv.x(), uv.y()).isApprox(n, 1e-5f)) << n.transpose();
  }
  EXPECT_NEAR(equirect_uv(Eigen::Vector3f(0, 0, 1)).x(), 0.25f, 1e-6f);
  EXPECT_NEAR(equirect_uv(Eigen::Vector3f(0, 1, 0)).y(), 0.0f, 1e-6f);
}

}  // namespace
