// The environment drawn behind the scene as the renderer draws it (docs/lighting.md
// "Environment light").
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <memory>
#include <numbers>

#include "image/color.h"
#include "image/environment_map.h"
#include "render/ground_truth.h"
#include "render/environment_test_support.h"
#include "render/render_test_support.h"
#include "render/renderer.h"

namespace quatcam::render {
namespace {

using test::background_of;
using test::chain_of;
using test::context;
using test::expect_pixel;
using test::smooth_radiance;

constexpr int kWidth = 64;
constexpr int kHeight = 48;

/// The camera turned 40 degrees about +Y and tilted 20 degrees up, the environment by 30 degrees.
DrawList turned_view(const Environment& environment) {
  DrawList list;
  list.camera.intrinsics = camera::intrinsics_from_fov_y(70.0 * std::numbers::pi / 180.0, kWidth, kHeight);
  list.camera.world_from_camera.linear() =
      (Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()) * Eigen::AngleAxisd(0.35, Eigen::Vector3d::UnitX())).toRotationMatrix();
  list.environment = environment;
  list.environment.rotation_rad = 0.5f;
  return list;
}

TEST(EnvironmentBackground, EachPixelShowsTheRadianceAlongItsViewRay) {
  const DrawList list = turned_view(background_of(chain_of(64, smooth_radiance)));
  Renderer renderer(context());
  const image::Image img = renderer.render(list, {kWidth, kHeight, 1});
  const camera::Intrinsics& k = list.camera.intrinsics;
  const Eigen::Matrix3f env_from_world = Eigen::AngleAxisf(-0.5f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{kWidth / 2, kHeight / 2}, std::pair{kWidth - 1, 5},
                             std::pair{7, kHeight - 1}, std::pair{50, 30}}) {
    // The OpenCV ray (u - cx) / fx, (v - cy) / fy, 1 in the GL camera frame (y and z negated).
    const Eigen::Vector3d ray_gl((x - k.cx) / k.fx, -(y - k.cy) / k.fy, -1.0);
    const Eigen::Vector3f d = env_from_world * (list.camera.world_from_camera.linear() * ray_gl).normalized().cast<float>();
    expect_pixel(img, x, y, smooth_radiance(d), 2.0f);
  }
}

TEST(EnvironmentBackground, OrthographicCameraSeesOneDirectionEverywhere) {
  DrawList list = turned_view(background_of(chain_of(64, smooth_radiance)));
  list.camera.projection = camera::Projection::orthographic;
  Renderer renderer(context());
  const image::Image img = renderer.render(list, {kWidth, kHeight, 1});
  const Eigen::Matrix3f env_from_world = Eigen::AngleAxisf(-0.5f, Eigen::Vector3f::UnitY()).toRotationMatrix();
  const Eigen::Vector3f d = env_from_world * (list.camera.world_from_camera.linear() * -Eigen::Vector3d::UnitZ()).cast<float>();
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{kWidth - 1, kHeight - 1}, std::pair{20, 30}}) {
    expect_pixel(img, x, y, smooth_radiance(d), 2.0f);
  }
}

TEST(EnvironmentBackground, StaysBehindTheSceneAndOutOfTheGroundTruth) {
  Environment environment = background_of(chain_of(64, smooth_radiance));
  DrawList list;
  list.camera.intrinsics = camera::intrinsics_from_fov_y(std::numbers::pi / 2.0, kWidth, kHeight);
  list.environment = environment;
  Material unlit;
  unlit.unlit = true;
  unlit.base_color = {1.0f, 0.0f, 0.0f};
  // A red square over the left half of the view, 2 m away.
  auto mesh = test::square(1.0f, 0.0f);
  list.items.push_back({mesh, Eigen::Affine3d(Eigen::Translation3d(-1.0, 0.0, -2.0)), unlit});
  Renderer renderer(context());
  const image::Image img = renderer.render(list, {kWidth, kHeight, 1});
  EXPECT_EQ(img.row(kHeight / 2)[3 * 10 + 0], 255);
  EXPECT_EQ(img.row(kHeight / 2)[3 * 10 + 1], 0);
  // Right half: the sky straight ahead, -Z, is (0.5, 0.5, 0.1), away from the camera plane's edge.
  const Eigen::Vector3d ray((48 - list.camera.intrinsics.cx) / list.camera.intrinsics.fx, 0.0, -1.0);
  expect_pixel(img, 48, kHeight / 2 - 1, smooth_radiance(Eigen::Vector3d(ray.normalized()).cast<float>()), 3.0f);
  const GroundTruthImage truth = renderer.render_ground_truth(list, {kWidth, kHeight, 1}, GroundTruthRequest{});
  const std::size_t right = static_cast<std::size_t>((kHeight / 2) * kWidth + 48);
  const std::size_t left = static_cast<std::size_t>((kHeight / 2) * kWidth + 10);
  EXPECT_EQ(truth.depth[right], 0.0f);  // no surface: depth 0
  EXPECT_NEAR(truth.depth[left], 2.0f, 1e-4f);
}

TEST(EnvironmentBackground, BlurReadsARougherLevel) {
  // Top half bright, bottom half dark: looking at the horizon, the sharp map shows the edge
  // a pixel wide, the blurred one a gradient across the whole view.
  const auto split = [](const Eigen::Vector3f& d) -> Eigen::Vector3f { return Eigen::Vector3f::Constant(d.y() > 0.0f ? 0.8f : 0.05f); };
  Environment environment = background_of(chain_of(128, split));
  DrawList list;
  list.camera.intrinsics = camera::intrinsics_from_fov_y(std::numbers::pi / 3.0, kWidth, kHeight);
  list.environment = environment;
  Renderer renderer(context());
  const image::Image sharp = renderer.render(list, {kWidth, kHeight, 1});
  list.environment.background_blur = 1.0f;
  const image::Image blurred = renderer.render(list, {kWidth, kHeight, 1});
  const int top = 2;
  const int bottom = kHeight - 3;
  const int x = kWidth / 2;
  EXPECT_NEAR(sharp.row(top)[3 * x], 255.0f * image::linear_to_srgb(0.8f), 2.0f);
  EXPECT_NEAR(sharp.row(bottom)[3 * x], 255.0f * image::linear_to_srgb(0.05f), 2.0f);
  const int sharp_contrast = sharp.row(top)[3 * x] - sharp.row(bottom)[3 * x];
  const int blurred_contrast = blurred.row(top)[3 * x] - blurred.row(bottom)[3 * x];
  EXPECT_GT(blurred_contrast, 0);
  EXPECT_LT(blurred_contrast, sharp_contrast / 2);
}


}  // namespace
}  // namespace quatcam::render
