#pragma once
// The scene keys that reach into a model: an object's `animation:` and the camera's
// `from_model:` / `name:`, read while parsing and resolved once the models are loaded; and what
// they contribute to poses_at, timeline and build_draw_list.

#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <vector>

#include "document/yaml_reader.h"
#include "scene/scene.h"

namespace quatcam::scene::detail {

/// `animation: NAME | INDEX | {name: NAME | index: INDEX, speed: S, loop: BOOL}` as written.
struct PendingAnimation {
  document::Value where;
  std::optional<std::string> name;
  std::optional<std::size_t> index;
  double speed = 1.0;
  bool loop = false;
};
/// Reads the object's `animation` key, if present (syntax only). A scalar of decimal digits is
/// an index, any other scalar a name. Throws InputError for a malformed value.
std::optional<PendingAnimation> parse_animation_key(const document::Map& object_map);

/// `camera: {from_model: OBJECT, name: CAMERA}` as written.
struct PendingModelCamera {
  document::Value where;  ///< the from_model value
  std::string object;
  std::optional<std::string> name;
  std::optional<document::Value> name_where;
  bool near_given = false;
  bool far_given = false;
};
/// Reads the camera's `from_model` and `name` keys, if present. Throws InputError for `name`
/// without `from_model`, and for keys that a model camera gives itself (fov_y_deg, intrinsics)
/// or that would place it otherwise (position, orientation, keyframes, orbit, target,
/// trajectory, interpolation, ...).
std::optional<PendingModelCamera> parse_model_camera_key(const document::Map& camera_map);

/// Resolves the pending keys against the loaded models: sets ObjectSpec::animation and
/// CameraSpec::from_model (and the camera's fov_y_deg, near_m, far_m from the model camera,
/// near/far only where the scene gives none). Throws InputError at the key's location for an
/// animation on an object without a model, an unknown animation name or index (listing those
/// that exist), an animation without node channels (morph targets and skinning are not played),
/// an unknown object or camera (listing those that exist), an orthographic model camera, or a
/// model far plane not beyond near.
void resolve_model_keys(Scene& scene, const std::vector<std::optional<PendingAnimation>>& animations,
                        const std::optional<PendingModelCamera>& camera);

/// The animation time of object `i` at scene time t_s (see ObjectAnimation), or nullopt.
std::optional<double> object_animation_time(const Scene& scene, std::size_t i, double t_s);

/// model_from_mesh of every part of object `i`'s model at the animation time in `poses`
/// (ModelPart::model_from_mesh when it has no animation).
std::vector<Eigen::Affine3d> object_part_transforms(const Scene& scene, std::size_t i, const ScenePoses& poses);

/// world_from_camera of a from_model camera: the object's world transform (pose and scale)
/// times model_from_camera at the object's animation time, with the scale removed (the
/// rotation of the polar decomposition). Throws InputError at from_model's location when that
/// transform mirrors or collapses the camera.
math::Pose model_camera_pose(const Scene& scene, const ScenePoses& poses);

/// The longest model animation played, in scene seconds (duration / speed), or nullopt.
std::optional<double> last_animation_s(const Scene& scene);

}  // namespace quatcam::scene::detail
