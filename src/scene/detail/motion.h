#pragma once
// Parsing of the motion keys that cameras and objects share: keyframes, interpolation,
// euler_order, constant_speed, target, up, orbit, trajectory.

#include <optional>
#include <string>

#include "document/yaml_reader.h"
#include "poses/trajectory.h"
#include "scene/scene.h"

namespace quatcam::scene::detail {

/// A target given by an object's name, resolved once every object is known.
struct TargetName {
  std::string name;
  document::Value where;
};

/// Reads the motion keys of `map` (a camera's or an object's mapping). `rest` is the pose
/// given by `position` / `orientation` (for look_at on keys without a position); `duration_s`
/// is render.duration (an orbit's default end). Sets `target_name` when `target:` names an
/// object. `role` says whose motion it is, for `trajectory:` (a camera's poses get the file's
/// camera axes turned into OpenGL's; an object's do not). Throws InputError for keys out of
/// order, duplicate times, a key without channels, an unknown interpolation or easing, conflicts
/// between keys and rest values, a trajectory beside keyframes, a bad trajectory file, and so on.
Motion parse_motion(const document::Map& map, const math::Pose& rest, std::optional<double> duration_s,
                    std::optional<TargetName>& target_name, poses::TrajectoryRole role);

}  // namespace quatcam::scene::detail
