// Spot cones and point/spot ranges as the renderer draws them (docs/lighting.md).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "render/renderer.h"
#include "render/render_test_support.h"

namespace quatcam::render {
namespace {

using test::context;
using test::square;

constexpr int kSide = 64;
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr double kPlaneDistance = 2.0;

// The camera at the origin looking down -Z (90 degree field of view) at a white plane 2 m
// away, lit by `light` alone.
image::Image render_plane(const Light& light) {
  DrawList list;
  list.camera.intrinsics = camera::intrinsics_from_fov_y(std::numbers::pi / 2.0, kSide, kSide);
  Material m;
  m.base_color = {1.0f, 1.0f, 1.0f};
  m.roughness = 1.0f;
  list.items.push_back({square(10.0f, static_cast<float>(-kPlaneDistance)), Eigen::Affine3d::Identity(), m});
  list.lights = {light};
  Renderer renderer(context());
  return renderer.render(list, {kSide, kSide, 1});
}

// The angle between the view axis and pixel (x, y)'s ray, and the distance to its plane point.
double angle_of(int x, int y) {
  const double c = (kSide - 1) / 2.0;
  const double f = (kSide / 2.0) / std::tan(std::numbers::pi / 4.0);
  return std::atan(std::hypot(x - c, y - c) / f);
}

int red(const image::Image& img, int x, int y) { return img.row(y)[3 * x]; }

TEST(Lights, SpotLightsInnerConeIsLitAndBeyondItsOuterConeIsDark) {
  Light spot;
  spot.type = Light::Type::spot;
  spot.position_world = Eigen::Vector3d::Zero();
  spot.direction_world = Eigen::Vector3d(0, 0, -1);
  spot.inner_cone_rad = static_cast<float>(15 * kDeg);
  spot.outer_cone_rad = static_cast<float>(25 * kDeg);
  spot.intensity = 8.0f;
  const image::Image img = render_plane(spot);
  int inside = 0, outside = 0, rim = 0;
  for (int y = 0; y < kSide; ++y) {
    for (int x = 0; x < kSide; ++x) {
      const double a = angle_of(x, y);
      if (a < 14 * kDeg) {
        EXPECT_GT(red(img, x, y), 100) << x << "," << y;
        ++inside;
      } else if (a > 26 * kDeg) {
        EXPECT_EQ(red(img, x, y), 0) << x << "," << y;
        ++outside;
      } else {
        ++rim;
      }
    }
  }
  EXPECT_GT(inside, 100);
  EXPECT_GT(outside, 1000);
  // Across the rim the light falls smoothly: along the row through the centre, the pixel at 17
  // degrees is brighter than the one at 23, which is still lit (t^2 > 0).
  const int y = kSide / 2;
  const auto x_at = [](double deg) { return static_cast<int>(std::lround((kSide - 1) / 2.0 + kSide / 2.0 * std::tan(deg * kDeg))); };
  EXPECT_GT(red(img, x_at(17), y), red(img, x_at(23), y) + 20);
  EXPECT_GT(red(img, x_at(23), y), 0);
  EXPECT_GT(rim, 0);
}

TEST(Lights, RangeEndsAPointLight) {
  Light bulb;
  bulb.type = Light::Type::point;
  bulb.position_world = Eigen::Vector3d::Zero();
  bulb.intensity = 8.0f;
  bulb.range_m = 2.5f;  // reaches the plane (2 m away) out to sqrt(2.5^2 - 2^2) = 1.5 m off axis
  const image::Image limited = render_plane(bulb);
  bulb.range_m = 0.0f;
  const image::Image unlimited = render_plane(bulb);
  for (int y = 0; y < kSide; ++y) {
    for (int x = 0; x < kSide; ++x) {
      const double d = kPlaneDistance / std::cos(angle_of(x, y));
      if (d > 2.55) {
        EXPECT_EQ(red(limited, x, y), 0) << x << "," << y;
      }
      if (d < 2.1) {
        EXPECT_GT(red(limited, x, y), 20) << x << "," << y;
      }
      EXPECT_LE(red(limited, x, y), red(unlimited, x, y));
    }
  }
  EXPECT_GT(red(unlimited, 2, 2), 0);  // without a range the corners are lit
}

}  // namespace
}  // namespace quatcam::render
