// The environment's prefiltered specular radiance on glTF surfaces as the renderer draws it
// (docs/lighting.md "Environment light").
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>

#include "diagram/primitives.h"
#include "render/environment_test_support.h"
#include "render/render_test_support.h"
#include "render/renderer.h"

namespace quatcam::render {
namespace {

using test::background_of;
using test::chain_of;
using test::context;
using test::expect_pixel;

constexpr int kSphereSide = 64;

/// Upper hemisphere (y > 0) of one colour, lower of another, as linear radiance.
Eigen::Vector3f two_colour(const Eigen::Vector3f& d) {
  return d.y() > 0.0f ? Eigen::Vector3f(0.1f, 0.3f, 0.9f) : Eigen::Vector3f(0.7f, 0.4f, 0.05f);
}

/// A metal sphere (glTF BRDF, white base colour, metallic 1) of radius 1 at 3 m in front of the
/// camera, filling most of a 64 x 64 view, under the two-colour environment alone.
image::Image render_metal_sphere(float roughness) {
  Environment environment = background_of(chain_of(64, two_colour));
  environment.background = false;
  DrawList list;
  list.camera.intrinsics = camera::intrinsics_from_fov_y(std::numbers::pi / 4.0, kSphereSide, kSphereSide);
  Material m;
  m.brdf = Brdf::gltf;
  m.base_color = {1.0f, 1.0f, 1.0f};
  m.metallic = 1.0f;
  m.roughness = roughness;
  Eigen::Affine3d pose(Eigen::Translation3d(0.0, 0.0, -3.0));
  pose.scale(2.0);  // make_sphere has diameter 1
  list.items.push_back({diagram::make_sphere(128, 64), pose, m});
  list.environment = environment;
  Renderer renderer(context());
  return renderer.render(list, {kSphereSide, kSphereSide, 1});
}

/// The mirror direction at pixel (x, y) of that sphere: the pixel's ray through the intrinsics,
/// intersected with the exact sphere and reflected about its normal there.
Eigen::Vector3f mirror_direction(int x, int y) {
  const camera::Intrinsics k = camera::intrinsics_from_fov_y(std::numbers::pi / 4.0, kSphereSide, kSphereSide);
  const Eigen::Vector3d ray = Eigen::Vector3d((x - k.cx) / k.fx, -(y - k.cy) / k.fy, -1.0).normalized();
  const Eigen::Vector3d centre(0.0, 0.0, -3.0);
  // |s ray - c|^2 = 1: the nearer root.
  const double b = ray.dot(centre);
  const double s = b - std::sqrt(b * b - centre.squaredNorm() + 1.0);
  const Eigen::Vector3d n = (s * ray - centre).normalized();
  return (ray - 2.0 * ray.dot(n) * n).cast<float>();
}

TEST(EnvironmentSpecular, MirrorSphereShowsTheUpperColourOnTopAndTheLowerBelow) {
  const image::Image img = render_metal_sphere(0.0f);
  // Metallic 1 with a white base colour: Karis' environment BRDF sums to exactly 1 at roughness
  // 0, so a mirror pixel is the radiance in its mirror direction.
  for (const auto& [x, y] : {std::pair{32, 18}, std::pair{28, 22}, std::pair{32, 46}, std::pair{36, 42}}) {
    const Eigen::Vector3f r = mirror_direction(x, y);
    ASSERT_GT(std::abs(r.y()), 0.3f) << "pixel " << x << "," << y << " looks too close to the horizon";
    expect_pixel(img, x, y, two_colour(r), 2.0f);
  }
}

TEST(EnvironmentSpecular, RoughnessBlursTheReflection) {
  const auto contrast = [](const image::Image& img) {
    int c = 0;
    for (int ch = 0; ch < 3; ++ch) c += std::abs(img.row(18)[3 * 32 + ch] - img.row(46)[3 * 32 + ch]);
    return c;
  };
  const int mirror = contrast(render_metal_sphere(0.0f));
  const int rough = contrast(render_metal_sphere(0.7f));
  EXPECT_GT(mirror, 150);
  EXPECT_LT(rough, mirror * 3 / 4);
}

}  // namespace
}  // namespace quatcam::render
