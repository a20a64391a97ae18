// Environment light as the renderer draws it (docs/lighting.md "Environment light").
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <numbers>

#include "image/color.h"
#include "image/environment_map.h"
#include "render/render_test_support.h"
#include "render/renderer.h"
#include "test_paths.h"

namespace quatcam::render {
namespace {

using test::context;
using test::square;

constexpr int kSide = 32;

// A plane facing the camera (normal +Z), filling the view, of material `m`, lit by
// `environment` alone.
image::Image render_plane(const Material& m, const Environment& environment) {
  DrawList list;
  list.camera.intrinsics = camera::intrinsics_from_fov_y(std::numbers::pi / 2.0, kSide, kSide);
  list.items.push_back({square(10.0f, -2.0f), Eigen::Affine3d::Identity(), m});
  list.environment = environment;
  Renderer renderer(context());
  return renderer.render(list, {kSide, kSide, 1});
}

Environment uniform(float c) {
  Environment environment;
  environment.enabled = true;
  environment.irradiance_sh = image::uniform_irradiance_sh9(Eigen::Vector3f::Constant(c));
  return environment;
}

TEST(Environment, UniformEnvironmentLightsADiffuseSurfaceByItsRadianceTimesAlbedo) {
  // Irradiance pi c, times albedo / pi: the outgoing radiance is c * albedo, whatever the normal.
  Material m;
  m.base_color = {0.5f, 0.8f, 0.25f};
  m.metallic = 0.0f;
  const float c = 0.6f;
  const image::Image img = render_plane(m, uniform(c));
  for (const auto& [x, y] : {std::pair{0, 0}, std::pair{kSide / 2, kSide / 2}, std::pair{kSide - 1, 3}}) {
    for (int ch = 0; ch < 3; ++ch) {
      const float expected = 255.0f * image::linear_to_srgb(c * m.base_color[ch]);
      EXPECT_NEAR(img.row(y)[3 * x + ch], expected, 1.0f) << x << "," << y << " channel " << ch;
    }
  }
}

TEST(Environment, DisabledEnvironmentGivesNoLight) {
  Material m;
  Environment off = uniform(0.6f);
  off.enabled = false;
  const image::Image img = render_plane(m, off);
  EXPECT_EQ(img.row(kSide / 2)[3 * (kSide / 2)], 0);
}

TEST(Environment, RotationTurnsTheSkysSunAwayFromTheSurface) {
  // The bundled sky's sun is towards +X+Z at 35 degrees elevation: it lights a plane facing +Z;
  // turned by 180 degrees about +Y it is behind the plane, which only the sky and ground light.
  Environment sky;
  sky.enabled = true;
  sky.irradiance_sh = image::irradiance_sh9(
      image::decode_radiance_file(std::filesystem::path(quatcam::test::kAssetsDir) / "environments/sky.hdr"));
  Material m;
  m.base_color = {0.5f, 0.5f, 0.5f};
  const int facing = render_plane(m, sky).row(kSide / 2)[3 * (kSide / 2)];
  sky.rotation_rad = std::numbers::pi_v<float>;
  const int turned = render_plane(m, sky).row(kSide / 2)[3 * (kSide / 2)];
  // Integrating the map exactly: irradiance 1.43 facing the sun, 0.88 turned away, so 0.5 E / pi
  // encodes to 130 and 105 of 255.
  EXPECT_NEAR(facing, 130, 3);
  EXPECT_NEAR(turned, 105, 3);
}

}  // namespace
}  // namespace quatcam::render
