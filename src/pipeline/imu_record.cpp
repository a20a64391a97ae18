#include "pipeline/imu_record.h"

#include <fmt/format.h>

#include <cmath>

#include "base/error.h"

namespace quatcam::pipeline {

bool has_imu(const scene::Scene& scene) {
  if (scene.camera.imu) return true;
  for (const scene::ObjectSpec& object : scene.objects) {
    if (object.imu) return true;
  }
  return false;
}

ImuRecord imu_record(const scene::Scene& scene, const anim::Timeline& timeline,
                     const std::optional<std::string>& object) {
  std::optional<std::size_t> index;
  ImuRecord record;
  if (object) {
    for (std::size_t i = 0; i < scene.objects.size() && !index; ++i) {
      if (scene.objects[i].name == *object) index = i;
    }
    if (!index) throw InputError(fmt::format("the scene has no object named '{}'", *object));
    if (!scene.objects[*index].imu) {
      throw InputError(scene.objects[*index].loc, fmt::format("object '{}' has no imu; expected an imu: {{rate_hz, "
                                                              "...}} on it (docs/datasets.md)", *object));
    }
    record.spec = *scene.objects[*index].imu;
    record.carrier = *object;
  } else {
    if (!scene.camera.imu) {
      throw InputError(SourceLoc{scene.file.string()},
                       "the camera has no imu; expected camera: {imu: {rate_hz: 200, ...}} (docs/datasets.md)");
    }
    record.spec = *scene.camera.imu;
    record.carrier = "camera";
  }
  const sensor::ImuSpec& spec = record.spec;
  const double end_s = anim::frame_time(timeline, timeline.frame_count - 1);
  const std::vector<double> times = sensor::sample_times(spec.rate_hz, timeline.start_s, end_s);
  const math::Pose camera_from_body = spec.body_from_camera.inverse();
  sensor::ImuNoise noise(spec);
  record.samples.reserve(times.size());
  for (const double t_s : times) {
    const scene::ScenePoses poses = scene::poses_at(scene, t_s, scene::Derivatives::yes);
    math::Pose world_from_carrier = index ? poses.world_from_object[*index] : poses.world_from_camera;
    math::PoseRates rates = index ? poses.object_rates[*index] : *poses.camera_rates;
    sensor::ImuSample sample;
    sample.t_s = t_s;
    sample.timestamp_ns = std::llround(t_s * 1e9);
    if (spec.frame == sensor::ImuFrame::body) {
      rates = math::composed_rates(world_from_carrier, rates, camera_from_body, math::PoseRates{});
      world_from_carrier = world_from_carrier * camera_from_body;
    }
    if (rates.angular_order < 1 || rates.linear_order < 2) {
      throw InputError(spec.loc, fmt::format("the {} has no {} at t = {} s (a key of a path that is not C², its first "
                                             "or last key, an orbit's start or end, or a camera from a model); an "
                                             "imu needs a path that is C² over the frames' span: interpolation: "
                                             "bspline with keys before the first frame and after the last, an orbit "
                                             "from before the first frame to after the last, or a fixed pose",
                                             index ? fmt::format("object '{}'", *object) : std::string("camera"),
                                             rates.angular_order < 1 ? "angular velocity" : "acceleration", t_s));
    }
    sample.world_from_imu = world_from_carrier;
    sample.rates = rates;
    sample.measured = noise.apply(sensor::ideal_reading(world_from_carrier, rates, spec.gravity));
    sample.gyro_bias = noise.gyro_bias();
    sample.accel_bias = noise.accel_bias();
    record.samples.push_back(sample);
  }
  return record;
}

}  // namespace quatcam::pipeline
