#pragma once
// A scene's synthetic IMU over its frames' span: every sample's time, measured reading, true
// biases and the IMU's true pose and rates, from the one function of time (scene::poses_at with
// derivatives), so the IMU, the frames and the ground truth describe the same motion.

#include <optional>
#include <string>
#include <vector>

#include "anim/timeline.h"
#include "scene/scene.h"
#include "sensor/imu.h"

namespace quatcam::pipeline {

/// An IMU's samples and what they ride on.
struct ImuRecord {
  sensor::ImuSpec spec;
  std::string carrier;  ///< "camera" or the object's name
  std::vector<sensor::ImuSample> samples;
};

/// The IMU of the camera (object empty) or of the object named `object`, sampled at its rate_hz
/// from the timeline's first frame time to its last (sensor::sample_times: t = 0 shared with the
/// frames, timestamps round(t · 1e9) ns). The IMU's pose is the carrier's (frame: camera, or an
/// object's), or world_from_body = world_from_camera ⊗ (T_body_camera)⁻¹ (frame: body), its
/// rates composed rigidly (math::composed_rates); readings from sensor::ideal_reading, then
/// sensor::ImuNoise in time order.
/// Throws InputError: no such object, the carrier has no `imu`, or (at the imu's location) the
/// carrier's path lacks an acceleration or angular velocity at a sample time (a key of a C¹
/// path such as linear or Catmull-Rom, a path's first or last key, where it starts from or
/// stops to a hold, an orbit's start or end, a camera from a model): an IMU needs a path
/// that is C² over the frames' span (interpolation: bspline with keys before the first frame
/// and after the last, or a static pose).
ImuRecord imu_record(const scene::Scene& scene, const anim::Timeline& timeline,
                     const std::optional<std::string>& object = std::nullopt);

/// Whether the camera or any object has an `imu`.
bool has_imu(const scene::Scene& scene);

}  // namespace quatcam::pipeline
