// Camera rigs: `rig:` + `cameras:` and the `stereo:` preset (scene/detail/rig_parse.h).

#include <fmt/format.h>

#include <set>

#include "base/error.h"
#include "document/values.h"
#include "scene/detail/rig_parse.h"
#include "scene/scene.h"

namespace quatcam::scene {

using document::Map;
using document::Value;

math::Pose detail::parse_rigid_pose(const Value& value, std::string_view what) {
  const Map t(value, what, {"position", "orientation"});
  math::Pose pose;
  if (auto p = t.find("position")) pose.translation = p->as_vec3("position");
  if (auto q = t.find("orientation")) pose.rotation = document::parse_orientation(*q, pose.translation);
  return pose;
}

int detail::parse_image_side(const Value& v, std::string_view what) {
  const int n = v.as_int(what);
  if (n < 1) v.fail(fmt::format("{} must be a positive number of pixels, got {}", what, n));
  if (n > render::kMaxImageSide) v.fail(fmt::format("{} {} exceeds the limit of {} pixels per side", what, n, render::kMaxImageSide));
  return n;
}

void detail::parse_lens(const Map& map, std::optional<double>& fov_y_deg, std::optional<camera::Intrinsics>& intrinsics) {
  if (map.has("fov_y_deg") && map.has("intrinsics")) {
    map.get("intrinsics").fail("camera has both fov_y_deg and intrinsics; expected one of them");
  }
  if (auto v = map.find("fov_y_deg")) {
    const double fov = v->as_double("fov_y_deg");
    if (!(fov > 0.0 && fov < 180.0)) v->fail(fmt::format("fov_y_deg must be between 0 and 180 (exclusive), got {}", fov));
    fov_y_deg = fov;
  }
  if (auto v = map.find("intrinsics")) {
    const Map k(*v, "intrinsics", {"fx", "fy", "cx", "cy"});
    camera::Intrinsics out;
    out.fx = document::positive(k.require("fx"), "fx");
    out.fy = document::positive(k.require("fy"), "fy");
    out.cx = k.require("cx").as_double("cx");
    out.cy = k.require("cy").as_double("cy");
    intrinsics = out;
  }
}

void detail::parse_clip(const Map& map, double& near_m, double& far_m) {
  if (auto v = map.find("near")) near_m = document::positive(*v, "near");
  if (auto v = map.find("far")) far_m = document::positive(*v, "far");
  if (far_m <= near_m) {
    // Point at far when given, else at near (which then passed the default far of 100 m).
    const Value where = map.has("far") ? map.get("far") : map.get("near");
    where.fail(fmt::format("far ({}) must be greater than near ({})", far_m, near_m));
  }
}

std::vector<RigCamera> detail::parse_rig_cameras(const Value& value, const RenderSettings& render) {
  const std::vector<Value> items = value.as_sequence("cameras");
  if (items.empty()) value.fail("cameras is empty; expected a list of one or more cameras (or camera: for one)");
  std::vector<RigCamera> rig;
  std::set<std::string> names;
  for (const Value& item : items) {
    const Map map(item, "a camera of cameras",
                  {"name", "T_body_camera", "fov_y_deg", "intrinsics", "width", "height", "near", "far"});
    RigCamera cam;
    cam.loc = item.loc();
    cam.name = fmt::format("cam{}", rig.size());
    if (auto v = map.find("name")) {
      cam.name = v->as_string("name");
      // The name becomes a folder (<out>/<name>/): one plain path component.
      if (cam.name.empty() || cam.name == "." || cam.name == ".." ||
          cam.name.find_first_of("/\\") != std::string::npos) {
        v->fail(fmt::format("camera name '{}' is not a folder name; expected letters, digits, '_' or '-'",
                            document::quote_excerpt(cam.name)));
      }
    }
    if (!names.insert(cam.name).second) {
      (map.has("name") ? map.get("name") : item).fail(fmt::format("duplicate camera name '{}'; names must be unique", cam.name));
    }
    if (auto v = map.find("T_body_camera")) cam.body_from_camera = parse_rigid_pose(*v, "T_body_camera");
    parse_lens(map, cam.fov_y_deg, cam.intrinsics);
    if (!cam.fov_y_deg && !cam.intrinsics) cam.fov_y_deg = kDefaultFovYDeg;
    cam.width = map.has("width") ? parse_image_side(map.get("width"), "width") : render.width;
    cam.height = map.has("height") ? parse_image_side(map.get("height"), "height") : render.height;
    parse_clip(map, cam.near_m, cam.far_m);
    rig.push_back(std::move(cam));
  }
  return rig;
}

std::vector<RigCamera> detail::parse_stereo(const Value& value, const CameraSpec& camera, const RenderSettings& render) {
  const Map map(value, "stereo", {"baseline_m"});
  const double baseline = document::positive(map.require("baseline_m"), "baseline_m");
  if (camera.projection != camera::Projection::perspective) {
    value.fail("stereo builds two pinhole cameras; the camera is orthographic");
  }
  RigCamera left;
  left.name = "cam0";
  left.fov_y_deg = camera.fov_y_deg;
  left.intrinsics = camera.intrinsics;
  left.width = render.width;
  left.height = render.height;
  left.near_m = camera.near_m;
  left.far_m = camera.far_m;
  left.loc = value.loc();
  RigCamera right = left;
  right.name = "cam1";
  right.body_from_camera.translation = Eigen::Vector3d(baseline, 0.0, 0.0);  // along cam0's +x (right)
  return {left, right};
}

Scene rig_camera_scene(const Scene& scene, std::size_t index) {
  if (index >= scene.rig.size()) {
    throw PreconditionError("rig_camera_scene", fmt::format("camera {} of a rig of {}", index, scene.rig.size()));
  }
  Scene out = scene;
  const RigCamera& cam = scene.rig[index];
  out.rig.clear();
  out.camera.imu.reset();
  out.camera.body_from_camera = cam.body_from_camera;
  out.camera.fov_y_deg = cam.fov_y_deg;
  out.camera.intrinsics = cam.intrinsics;
  out.camera.near_m = cam.near_m;
  out.camera.far_m = cam.far_m;
  out.render.width = cam.width;
  out.render.height = cam.height;
  out.render.width_loc = out.render.height_loc = cam.loc;
  return out;
}

}  // namespace quatcam::scene
