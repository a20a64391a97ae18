#include "scene/detail/imu_parse.h"
#include "scene/detail/rig_parse.h"

#include <fmt/format.h>

#include "document/values.h"

namespace quatcam::scene::detail {
namespace {

using document::Map;
using document::Value;

double non_negative(const Value& v, std::string_view what) {
  const double x = v.as_double(what);
  if (x < 0.0) v.fail(fmt::format("{} must be 0 or more, got {}", what, x));
  return x;
}

sensor::TriadNoise parse_triad(const Value& value, std::string_view what) {
  const Map map(value, what, {"noise_density", "random_walk", "bias"});
  sensor::TriadNoise noise;
  if (auto v = map.find("noise_density")) noise.noise_density = non_negative(*v, "noise_density");
  if (auto v = map.find("random_walk")) noise.random_walk = non_negative(*v, "random_walk");
  if (auto v = map.find("bias")) noise.bias = v->as_vec3("bias");
  return noise;
}

}  // namespace

std::optional<sensor::ImuSpec> parse_imu_key(const Map& carrier_map, ImuCarrier carrier) {
  const std::optional<Value> value = carrier_map.find("imu");
  if (!value) return std::nullopt;
  const Map map(*value, "imu",
                {"rate_hz", "frame", "T_body_camera", "gravity", "gyro", "accel", "seed", "saturation"});
  sensor::ImuSpec spec;
  spec.loc = value->loc();
  spec.rate_hz = document::positive(map.require("rate_hz"), "rate_hz");
  if (spec.rate_hz > 1e6) map.get("rate_hz").fail(fmt::format("rate_hz must be at most 1e6 (1 MHz), got {}", spec.rate_hz));
  if (auto v = map.find("T_body_camera")) {
    if (carrier == ImuCarrier::object) {
      v->fail("T_body_camera places a camera in its IMU's body; an object's imu has the object's own axes");
    }
    spec.body_from_camera = parse_rigid_pose(*v, "T_body_camera");
    spec.frame = sensor::ImuFrame::body;
  }
  if (auto v = map.find("frame")) {
    const std::string name = v->as_string("frame");
    const std::string own = carrier == ImuCarrier::camera ? "camera" : "object";
    if (name == own) {
      if (map.has("T_body_camera")) {
        v->fail("frame: camera puts the IMU on the camera itself, T_body_camera puts it on a body; expected one of them");
      }
      spec.frame = sensor::ImuFrame::carrier;
    } else if (name == "body" && carrier == ImuCarrier::camera) {
      if (!map.has("T_body_camera")) v->fail("frame: body needs T_body_camera (the camera's pose in the body)");
      spec.frame = sensor::ImuFrame::body;
    } else {
      v->fail(fmt::format("frame must be {}, got '{}'", carrier == ImuCarrier::camera ? "camera or body" : "object",
                          document::quote_excerpt(name)));
    }
  }
  if (auto v = map.find("gravity")) spec.gravity = v->as_vec3("gravity");
  if (auto v = map.find("gyro")) spec.gyro = parse_triad(*v, "gyro");
  if (auto v = map.find("accel")) spec.accel = parse_triad(*v, "accel");
  if (auto v = map.find("seed")) {
    const int seed = v->as_int("seed");
    if (seed < 0) v->fail(fmt::format("seed must be 0 or more, got {}", seed));
    spec.seed = static_cast<std::uint64_t>(seed);
  }
  if (auto v = map.find("saturation")) {
    const Map s(*v, "saturation", {"gyro", "accel"});
    if (auto g = s.find("gyro")) spec.gyro.saturation = document::positive(*g, "gyro");
    if (auto a = s.find("accel")) spec.accel.saturation = document::positive(*a, "accel");
  }
  return spec;
}

}  // namespace quatcam::scene::detail
