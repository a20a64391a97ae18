#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "base/error.h"
#include "document/values.h"
#include "image/environment_map.h"
#include "scene/detail/lights.h"

namespace quatcam::scene::detail {

render::Environment parse_environment(const document::Value& value, const std::filesystem::path& dir) {
  const document::Map map(value, "environment", {"file", "color", "intensity", "rotation_deg", "background"});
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
    if (v->as_bool("background")) v->fail("background: true (the environment behind the scene) is not supported yet; expected false");
  }
  if (auto v = map.find("color")) {
    const Eigen::Vector3d c = v->as_vec3("color");
    if (!(c.minCoeff() >= 0.0)) v->fail("color is linear RGB radiance and must not be negative");
    environment.irradiance_sh = image::uniform_irradiance_sh9(c.cast<float>());
  } else {
    const document::Value f = map.get("file");
    const std::filesystem::path file = dir / f.as_string("file");
    try {
      environment.irradiance_sh = image::irradiance_sh9(image::decode_radiance_file(file));
    } catch (const InputError& e) {
      f.fail(e.what());
    }
  }
  for (Eigen::Vector3f& c : environment.irradiance_sh) c *= intensity;
  return environment;
}

}  // namespace quatcam::scene::detail
