#pragma once
// Parsing of the motion keys that cameras and objects share: keyframes, interpolation,
// euler_order, constant_speed, target, up, orbit.

#include <optional>
#include <string>

#include "scene/detail/yaml_reader.h"
#include "scene/scene.h"

namespace quatcam::scene::detail {

/// A target given by an object's name, resolved once every object is known.
struct TargetName {
  std::string name;
  Value where;
};

/// Reads the motion keys of `map` (a camera's or an object's mapping). `rest` is the pose
/// given by `position` / `orientation` (for look_at on keys without a position); `duration_s`
/// is render.duration (an orbit's default end). Sets `target_name` when `target:` names an
/// object. Throws InputError for keys out of order, duplicate times, a key without channels,
/// an unknown interpolation or easing, conflicts between keys and rest values, and so on.
Motion parse_motion(const Map& map, const math::Pose& rest, std::optional<double> duration_s,
                    std::optional<TargetName>& target_name);

}  // namespace quatcam::scene::detail
