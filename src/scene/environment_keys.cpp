#include <fmt/format.h>

#include <cmath>
#include <memory>
#include <numbers>

#include "base/error.h"
#include "document/values.h"
#include "image/environment_map.h"
#include "scene/detail/lights.h"

namespace quatcam::scene::detail {

namespace {

/// The side of the map that stands for a uniform environment (`color:`): its prefiltered chain
/// is uniform too, so the specular term and the background read the colour itself.
constexpr int kUniformMapWidth = 64;

}  // namespace

render::Environment parse_environment(const document::Value& value, const std::filesystem::path& dir,
                                      bool transparent_background) {
  const document::Map map(value, "environment",
                          {"file", "color", "intensity", "rotation_deg", "background", "background_blur"});
  if (map.has("file") == map.has("color")) {
    value.fail("environment: needs a file (an equirectangular Radiance .hdr) or a color ([r, g, b], linear RGB), one of them");
  }
  float intensity = 1.0f;
  if (auto v = map.find("intensity")) {
    const double i = v->as_double("intensity");
    if (i < 0.0) v->fail(fmt::format("intensity must not be negative, got {}", i));
    intensity = static_cast<float>(i);
  }
  render::Environment environment;
  environment.enabled = true;
  if (auto v = map.find("rotation_deg")) {
    environment.rotation_rad = static_cast<float>(v->as_double("rotation_deg") * std::numbers::pi / 180.0);
  }
  if (auto v = map.find("background")) {
    environment.background = v->as_bool("background");
    if (environment.background && transparent_background) {
      v->fail("background: true draws the environment behind the scene, which a transparent render background "
              "(render: {background: transparent}) leaves empty; expected false, or a background colour");
    }
  }
  if (auto v = map.find("background_blur")) {
    const double blur = v->as_double("background_blur");
    if (!(blur >= 0.0 && blur <= 1.0)) v->fail(fmt::format("background_blur must be within 0…1 (a roughness), got {}", blur));
    environment.background_blur = static_cast<float>(blur);
  }
  image::RadianceMap radiance;
  if (auto v = map.find("color")) {
    const Eigen::Vector3d c = v->as_vec3("color");
    if (!(c.minCoeff() >= 0.0)) v->fail("color is linear RGB radiance and must not be negative");
    environment.irradiance_sh = image::uniform_irradiance_sh9(c.cast<float>());
    radiance.width = kUniformMapWidth;
    radiance.height = kUniformMapWidth / 2;
    for (int p = 0; p < radiance.width * radiance.height; ++p) {
      radiance.rgb.insert(radiance.rgb.end(), {float(c.x()), float(c.y()), float(c.z())});
    }
  } else {
    const document::Value f = map.get("file");
    const std::filesystem::path file = dir / f.as_string("file");
    try {
      radiance = image::decode_radiance_file(file);
    } catch (const InputError& e) {
      f.fail(e.what());
    }
    environment.irradiance_sh = image::irradiance_sh9(radiance);
  }
  for (Eigen::Vector3f& c : environment.irradiance_sh) c *= intensity;
  for (float& c : radiance.rgb) c *= intensity;
  environment.specular = std::make_shared<const std::vector<image::RadianceMap>>(image::prefilter_specular(radiance));
  return environment;
}

}  // namespace quatcam::scene::detail
