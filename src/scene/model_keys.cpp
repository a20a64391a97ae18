#include "scene/detail/model_keys.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "math/rotation.h"
#include "model/node_animation.h"

namespace quatcam::scene::detail {
namespace {

bool all_digits(const std::string& s) {
  return !s.empty() && std::all_of(s.begin(), s.end(), [](char c) { return c >= '0' && c <= '9'; });
}

std::size_t parse_index(const document::Value& v) {
  const int i = v.as_int("animation index");
  if (i < 0) v.fail(fmt::format("animation index must not be negative, got {}", i));
  return static_cast<std::size_t>(i);
}

std::string animation_list(const model::Model& model) {
  if (model.animations.empty()) return "none";
  std::string out;
  for (std::size_t i = 0; i < model.animations.size(); ++i) {
    const std::string& name = model.animations[i].name;
    out += fmt::format("{}{} {}", i ? ", " : "", i, name.empty() ? "(unnamed)" : "'" + name + "'");
  }
  return out;
}

std::string camera_list(const model::Model& model) {
  if (model.cameras.empty()) return "none";
  std::string out;
  for (std::size_t i = 0; i < model.cameras.size(); ++i) out += fmt::format("{}'{}'", i ? ", " : "", model.cameras[i].name);
  return out;
}

const model::Model* model_of(const Scene& scene, const ObjectSpec& object) {
  const auto* path = std::get_if<std::filesystem::path>(&object.source);
  return path ? scene.models.at(*path).get() : nullptr;
}

}  // namespace

std::optional<PendingAnimation> parse_animation_key(const document::Map& object_map) {
  const std::optional<document::Value> v = object_map.find("animation");
  if (!v) return std::nullopt;
  PendingAnimation out{*v, std::nullopt, std::nullopt, 1.0, false};
  if (v->is_scalar()) {
    const std::string text = v->as_string("animation");
    if (all_digits(text)) {
      out.index = parse_index(*v);
    } else {
      if (text.empty()) v->fail("animation name is empty");
      out.name = text;
    }
    return out;
  }
  if (!v->is_map()) v->fail(fmt::format("animation must be a name, an index or a mapping {{name | index, speed, loop}}, got {}", v->describe()));
  const document::Map map(*v, "animation", {"name", "index", "speed", "loop"});
  if (map.has("name") == map.has("index")) {
    v->fail(map.has("name") ? "animation has both name and index; expected one of them"
                            : "animation needs a name or an index");
  }
  if (auto n = map.find("name")) out.name = n->as_string("name");
  if (auto i = map.find("index")) out.index = parse_index(*i);
  if (auto s = map.find("speed")) {
    out.speed = s->as_double("speed");
    if (!(out.speed > 0.0)) s->fail(fmt::format("speed must be positive, got {}", out.speed));
  }
  if (auto l = map.find("loop")) out.loop = l->as_bool("loop");
  return out;
}

std::optional<PendingModelCamera> parse_model_camera_key(const document::Map& camera_map) {
  const std::optional<document::Value> v = camera_map.find("from_model");
  if (!v) {
    if (auto n = camera_map.find("name")) n->fail("camera name selects a camera of a model; it needs from_model: OBJECT");
    return std::nullopt;
  }
  for (const std::string& key : camera_map.keys()) {
    if (key == "from_model" || key == "name" || key == "near" || key == "far") continue;
    camera_map.get(key).fail(fmt::format("a camera from_model takes its pose and field of view from the model; "
                                         "'{}' cannot be combined with it (near and far may be)", key));
  }
  PendingModelCamera out{*v, v->as_string("from_model"), std::nullopt, std::nullopt, camera_map.has("near"), camera_map.has("far")};
  if (auto n = camera_map.find("name")) {
    out.name = n->as_string("name");
    out.name_where = *n;
  }
  return out;
}

void resolve_model_keys(Scene& scene, const std::vector<std::optional<PendingAnimation>>& animations,
                        const std::optional<PendingModelCamera>& camera) {
  for (std::size_t i = 0; i < scene.objects.size() && i < animations.size(); ++i) {
    if (!animations[i]) continue;
    const PendingAnimation& pending = *animations[i];
    ObjectSpec& object = scene.objects[i];
    const model::Model* model = model_of(scene, object);
    if (!model) pending.where.fail(fmt::format("object '{}' has no model; only a model's own animations can play", object.name));
    const std::string file = model->file.string();
    std::size_t index = 0;
    if (pending.name) {
      const auto found = model::find_animation(*model, *pending.name);
      if (!found) {
        pending.where.fail(fmt::format("model '{}' has no animation '{}' (animations: {})", file, *pending.name, animation_list(*model)));
      }
      index = *found;
    } else {
      index = *pending.index;
      if (index >= model->animations.size()) {
        pending.where.fail(fmt::format("model '{}' has no animation {} (animations: {})", file, index, animation_list(*model)));
      }
    }
    const model::ModelAnimation& animation = model->animations[index];
    if (animation.channels.empty()) {
      pending.where.fail(fmt::format("animation {} of '{}' moves no node ({} vertex and {} morph-target channels): "
                                     "quatcam plays node animation only, not skinning or morph targets",
                                     index, file, animation.mesh_channels, animation.morph_channels));
    }
    object.animation = ObjectAnimation{index, pending.speed, pending.loop, pending.where.loc()};
  }
  if (!camera) return;
  std::optional<std::size_t> object_index;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].name == camera->object) object_index = i;
  }
  if (!object_index) {
    std::string names;
    for (const ObjectSpec& o : scene.objects) {
      if (model_of(scene, o)) names += (names.empty() ? "" : ", ") + o.name;
    }
    camera->where.fail(fmt::format("from_model '{}' names no object (objects with a model: {})", camera->object,
                                   names.empty() ? "none" : names));
  }
  const model::Model* model = model_of(scene, scene.objects[*object_index]);
  if (!model) camera->where.fail(fmt::format("object '{}' has no model to take a camera from", camera->object));
  if (model->cameras.empty()) camera->where.fail(fmt::format("model '{}' of object '{}' has no camera", model->file.string(), camera->object));
  std::size_t index = 0;
  if (camera->name) {
    const auto found = model::find_camera(*model, *camera->name);
    if (!found) {
      camera->name_where->fail(fmt::format("model '{}' has no camera '{}' (cameras: {})", model->file.string(), *camera->name, camera_list(*model)));
    }
    index = *found;
  }
  const model::ModelCamera& mc = model->cameras[index];
  const document::Value& where = camera->name_where ? *camera->name_where : camera->where;
  if (mc.orthographic) where.fail(fmt::format("camera '{}' of '{}' is orthographic; quatcam renders perspective cameras only", mc.name, model->file.string()));
  if (!(mc.fov_y_rad > 0.0 && mc.fov_y_rad < std::numbers::pi)) {
    where.fail(fmt::format("camera '{}' of '{}' has a vertical field of view of {} rad; expected 0 < fov < pi", mc.name, model->file.string(), mc.fov_y_rad));
  }
  CameraSpec& spec = scene.camera;
  spec.from_model = CameraFromModel{*object_index, index, camera->where.loc()};
  spec.fov_y_deg = mc.fov_y_rad * 180.0 / std::numbers::pi;
  spec.intrinsics.reset();
  if (!camera->near_given && mc.near_m > 0.0) spec.near_m = mc.near_m;
  if (!camera->far_given && mc.far_m && *mc.far_m > 0.0) spec.far_m = *mc.far_m;
  if (!(spec.far_m > spec.near_m)) {
    where.fail(fmt::format("camera '{}' of '{}': far ({}) must be greater than near ({}); give near or far in the scene",
                           mc.name, model->file.string(), spec.far_m, spec.near_m));
  }
}

std::optional<double> object_animation_time(const Scene& scene, std::size_t i, double t_s) {
  const ObjectSpec& object = scene.objects[i];
  if (!object.animation) return std::nullopt;
  const model::Model* model = model_of(scene, object);
  return model::animation_time(model->animations.at(object.animation->index), t_s, object.animation->speed, object.animation->loop);
}

std::vector<Eigen::Affine3d> object_part_transforms(const Scene& scene, std::size_t i, const ScenePoses& poses) {
  const ObjectSpec& object = scene.objects[i];
  const model::Model* model = model_of(scene, object);
  if (!model) throw PreconditionError("object_part_transforms", fmt::format("object {} has no model", i));
  const std::optional<double> a_s = i < poses.animation_t_s.size() ? poses.animation_t_s[i] : std::nullopt;
  if (!object.animation || !a_s) {
    std::vector<Eigen::Affine3d> out;
    for (const model::ModelPart& part : model->parts) out.push_back(part.model_from_mesh);
    return out;
  }
  return model::part_transforms(*model, model::model_from_nodes(*model, &model->animations.at(object.animation->index), *a_s));
}

math::Pose model_camera_pose(const Scene& scene, const ScenePoses& poses) {
  const CameraFromModel& from = *scene.camera.from_model;
  const ObjectSpec& object = scene.objects.at(from.object);
  const model::Model* model = model_of(scene, object);
  const std::optional<double> a_s = from.object < poses.animation_t_s.size() ? poses.animation_t_s[from.object] : std::nullopt;
  const model::ModelAnimation* animation = object.animation && a_s ? &model->animations.at(object.animation->index) : nullptr;
  const Eigen::Affine3d model_from_camera = model::camera_transform(*model, from.camera, model::model_from_nodes(*model, animation, a_s.value_or(0.0)));
  const Eigen::Affine3d world_from_camera =
      poses.world_from_object.at(from.object).isometry() * Eigen::Scaling(poses.scale.at(from.object)) * model_from_camera;
  // Polar decomposition A = R S via the SVD A = U Σ Vᵀ: R = U Vᵀ, the rotation nearest to A.
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(world_from_camera.linear(), Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d rotation = svd.matrixU() * svd.matrixV().transpose();
  // 1e-9 of the largest singular value: below it the camera frame has collapsed to a plane.
  if (rotation.determinant() < 0.0 || svd.singularValues()(2) <= 1e-9 * svd.singularValues()(0)) {
    throw InputError(from.loc, fmt::format("at t = {} s the camera's model transform mirrors or flattens it (scale "
                                           "singular values {}, {}, {}); expected a positive scale",
                                           poses.t_s, svd.singularValues()(0), svd.singularValues()(1), svd.singularValues()(2)));
  }
  math::Pose pose;
  pose.rotation = math::from_rotation_matrix(rotation);
  pose.translation = world_from_camera.translation();
  return pose;
}

std::optional<double> last_animation_s(const Scene& scene) {
  std::optional<double> last;
  for (const ObjectSpec& object : scene.objects) {
    if (!object.animation) continue;
    const model::Model* model = model_of(scene, object);
    const double d = model->animations.at(object.animation->index).duration_s / object.animation->speed;
    last = std::max(last.value_or(0.0), d);
  }
  return last;
}

}  // namespace quatcam::scene::detail
