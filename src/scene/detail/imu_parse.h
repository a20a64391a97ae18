#pragma once
// The `imu:` key of the camera and of objects (sensor/imu.h, docs/datasets.md).

#include <optional>

#include "document/yaml_reader.h"
#include "sensor/imu.h"

namespace quatcam::scene::detail {

/// What carries the IMU: the camera may give `frame: body` with `T_body_camera`; an object's
/// IMU has the object's own axes and origin.
enum class ImuCarrier { camera, object };

/// Reads `imu: {rate_hz, frame, T_body_camera, gravity, gyro: {noise_density, random_walk,
/// bias}, accel: {…}, seed, saturation: {gyro, accel}}` from `map` (the camera's or an object's
/// mapping), if present. rate_hz is required; `frame` defaults to body with T_body_camera, to
/// camera without. Throws InputError at the value: an unknown key (with a suggestion), a rate,
/// density or saturation that is not positive (densities may be 0), a seed below 0, `frame:
/// body` without T_body_camera or `frame: camera` with it, T_body_camera on an object.
std::optional<sensor::ImuSpec> parse_imu_key(const document::Map& map, ImuCarrier carrier);

}  // namespace quatcam::scene::detail
