#pragma once
// Camera rigs: `cameras:` beside `rig:` (the body), and the `stereo:` preset of `camera:`
// (scene/scene.h RigCamera, docs/rigs.md).

#include <optional>
#include <string_view>
#include <vector>

#include "camera/camera.h"
#include "document/yaml_reader.h"
#include "math/pose.h"
#include "scene/scene.h"

namespace quatcam::scene::detail {

/// A rigid transform `{position: [x, y, z], orientation: …}` (any notation of CONVENTIONS;
/// both keys optional, identity by default), named `what` in messages (`T_body_camera`).
math::Pose parse_rigid_pose(const document::Value& value, std::string_view what);

/// `fov_y_deg` or `intrinsics: {fx, fy, cx, cy}` of a camera's mapping into `fov_y_deg` /
/// `intrinsics` (left as they are when neither is given). Throws InputError for both given, a
/// field of view outside (0, 180) or a focal length that is not positive.
void parse_lens(const document::Map& map, std::optional<double>& fov_y_deg,
                std::optional<camera::Intrinsics>& intrinsics);

/// An image side in pixels: 1…render::kMaxImageSide, named `what` in messages.
int parse_image_side(const document::Value& value, std::string_view what);

/// `near` and `far` of a camera's mapping; far must be greater than near.
void parse_clip(const document::Map& map, double& near_m, double& far_m);

/// `cameras:` — a non-empty list of {name, T_body_camera, fov_y_deg | intrinsics, width,
/// height, near, far}; sizes default to render's, the lens to fov_y_deg 45. Throws InputError
/// for an empty list, a duplicate name, a bad transform or size.
std::vector<RigCamera> parse_rig_cameras(const document::Value& value, const RenderSettings& render);

/// `camera.stereo: {baseline_m: B}` — two rectified cameras with the camera's lens and
/// render's size: cam0 at the body (the camera's pose), cam1 translated by B along cam0's +x.
/// Throws InputError for a baseline that is not positive or an unknown key.
std::vector<RigCamera> parse_stereo(const document::Value& value, const CameraSpec& camera,
                                    const RenderSettings& render);

}  // namespace quatcam::scene::detail
