#pragma once
// Shared by the render module's environment tests: environments made in code, prefiltered as
// the scene prefilters a file, and a pixel check in sRGB levels.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <memory>
#include <vector>

#include "image/color.h"
#include "image/environment_map.h"
#include "image/image.h"
#include "render/draw_list.h"

namespace quatcam::render::test {

/// A smooth environment: radiance (0.5 + 0.4 x, 0.5 + 0.4 y, 0.5 + 0.4 z) in direction (x, y, z).
inline Eigen::Vector3f smooth_radiance(const Eigen::Vector3f& d) { return Eigen::Vector3f::Constant(0.5f) + 0.4f * d; }

/// The prefiltered chain (image::prefilter_specular) of a width x width/2 map of `radiance`
/// sampled at the pixel centres.
inline std::shared_ptr<const std::vector<image::RadianceMap>> chain_of(int width, Eigen::Vector3f (*radiance)(const Eigen::Vector3f&)) {
  image::RadianceMap map;
  map.width = width;
  map.height = width / 2;
  for (int j = 0; j < map.height; ++j) {
    for (int i = 0; i < map.width; ++i) {
      const Eigen::Vector3f c = radiance(image::equirect_direction((static_cast<float>(i) + 0.5f) / static_cast<float>(map.width),
                                                                  (static_cast<float>(j) + 0.5f) / static_cast<float>(map.height)));
      map.rgb.insert(map.rgb.end(), {c.x(), c.y(), c.z()});
    }
  }
  return std::make_shared<const std::vector<image::RadianceMap>>(image::prefilter_specular(map));
}

/// An enabled environment of that chain (its irradiance from level 0), drawn as the background.
inline Environment background_of(std::shared_ptr<const std::vector<image::RadianceMap>> chain) {
  Environment environment;
  environment.enabled = true;
  environment.irradiance_sh = image::irradiance_sh9(chain->front());
  environment.specular = std::move(chain);
  environment.background = true;
  return environment;
}

/// Pixel (x, y) of an 8-bit RGB image is the sRGB encoding of `linear`, within `levels`.
inline void expect_pixel(const image::Image& img, int x, int y, const Eigen::Vector3f& linear, float levels) {
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(img.row(y)[3 * x + c], 255.0f * image::linear_to_srgb(linear[c]), levels)
        << "pixel " << x << "," << y << " channel " << c;
  }
}

}  // namespace quatcam::render::test
