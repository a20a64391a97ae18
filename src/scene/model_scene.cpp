#include "scene/model_scene.h"

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "anim/track.h"
#include "image/color.h"
#include "math/rotation.h"
#include "model/node_animation.h"

namespace quatcam::scene {
namespace {

namespace fs = std::filesystem;

constexpr double kDegToRad = std::numbers::pi / 180.0;
std::string lower_extension(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return ext;
}

/// "'a', 'b'" or "none".
template <typename Items, typename Name>
std::string name_list(const Items& items, Name name) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += ", ";
    out += fmt::format("'{}'", name(item));
  }
  return out.empty() ? std::string("none") : out;
}

/// The box holding `box` mapped by `transform`: its eight corners mapped and boxed.
void extend_by_corners(Eigen::AlignedBox3d& out, const Eigen::AlignedBox3d& box, const Eigen::Affine3d& transform) {
  for (int c = 0; c < 8; ++c) out.extend(transform * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
}

/// Sample times of an animation: evenly spaced 0 … duration, plus every key time.
std::vector<double> sample_times(const model::ModelAnimation& animation, int samples) {
  std::vector<double> times;
  for (int i = 0; i <= samples; ++i) times.push_back(animation.duration_s * i / samples);
  for (const model::NodeChannel& channel : animation.channels) {
    if (channel.translation) times.insert(times.end(), channel.translation->times_s.begin(), channel.translation->times_s.end());
    if (channel.rotation) times.insert(times.end(), channel.rotation->times_s.begin(), channel.rotation->times_s.end());
    if (channel.scale) times.insert(times.end(), channel.scale->times_s.begin(), channel.scale->times_s.end());
  }
  std::sort(times.begin(), times.end());
  times.erase(std::unique(times.begin(), times.end()), times.end());
  return times;
}

/// The animation to play: by name, else the first with node channels (nullopt: none plays).
std::optional<std::size_t> choose_animation(const model::Model& model, const ModelSceneOptions& options,
                                            const SourceLoc& loc) {
  if (options.animation) {
    const std::optional<std::size_t> index = model::find_animation(model, *options.animation);
    if (!index) {
      throw InputError(loc, fmt::format("--animation '{}': the model has no animation of that name; "
                                        "its animations: {}",
                                        *options.animation,
                                        name_list(model.animations, [](const model::ModelAnimation& a) { return a.name; })));
    }
    const model::ModelAnimation& animation = model.animations[*index];
    if (animation.channels.empty()) {
      throw InputError(loc, fmt::format("--animation '{}' moves no node ({} vertex and {} morph "
                                        "channels, which quatcam does not play); expected an "
                                        "animation with node channels",
                                        *options.animation, animation.mesh_channels, animation.morph_channels));
    }
    return index;
  }
  if (options.turntable_frames) return std::nullopt;  // a turntable shows the rest pose
  for (std::size_t i = 0; i < model.animations.size(); ++i) {
    if (!model.animations[i].channels.empty()) return i;
  }
  return std::nullopt;
}

/// The model camera to look through: by name, else the first perspective one (nullopt: none).
std::optional<std::size_t> choose_camera(const model::Model& model, const ModelSceneOptions& options,
                                         const SourceLoc& loc) {
  if (options.camera) {
    if (options.turntable_frames)
      throw InputError(loc, "--camera and --turntable both place the camera; give one");
    const std::optional<std::size_t> index = model::find_camera(model, *options.camera);
    if (!index) {
      throw InputError(loc, fmt::format("--camera '{}': the model has no camera of that name; its "
                                        "cameras: {}",
                                        *options.camera,
                                        name_list(model.cameras, [](const model::ModelCamera& c) { return c.name; })));
    }
    if (model.cameras[*index].orthographic) {
      throw InputError(loc, fmt::format("--camera '{}' is orthographic; quatcam renders perspective "
                                        "cameras only",
                                        *options.camera));
    }
    return index;
  }
  if (options.turntable_frames) return std::nullopt;
  for (std::size_t i = 0; i < model.cameras.size(); ++i) {
    if (!model.cameras[i].orthographic) return i;
  }
  return std::nullopt;
}

/// The rigid part of an affine transform (scale removed): rotation and translation.
math::Pose rigid_pose(const Eigen::Affine3d& transform) {
  math::Pose pose;
  pose.translation = transform.translation();
  pose.rotation = Eigen::Quaterniond(transform.rotation()).normalized();
  return pose;
}

/// The turntable's camera motion: the start pose turned about the vertical axis through
/// `centre` by 360 t / T degrees, as a screw track with a key every quarter turn. ScLERP
/// between two poses that differ by a turn about one axis is that turn at a constant rate
/// (a screw of zero pitch), so every time gives the exact orbit, not a chord.
anim::ScrewTrack turntable_track(const math::Pose& start, const Eigen::Vector3d& centre, double period_s) {
  std::vector<anim::PoseKey> keys;
  for (int k = 0; k <= 4; ++k) {
    const double angle_rad = k * std::numbers::pi / 2.0;
    math::Pose world_from_turned;  // turns about the vertical axis through the centre
    world_from_turned.rotation = math::from_axis_angle(Eigen::Vector3d::UnitY(), angle_rad);
    world_from_turned.translation = centre - world_from_turned.rotation * centre;
    keys.push_back({period_s * k / 4.0, world_from_turned * start, anim::Easing::none});
  }
  return anim::ScrewTrack(std::move(keys));
}

/// The camera of the F3D-style options: at `position` (or the framing's, moved with the
/// target), looking at `target` (or the box's centre) with `up` (or +Y); near and far from
/// the box's corners as seen from there.
void place_camera(CameraSpec& camera, const ModelSceneOptions& options, const Framing& framing,
                  const Eigen::AlignedBox3d& bounds, const SourceLoc& loc) {
  const Eigen::Vector3d target = options.camera_target.value_or(framing.centre);
  const Eigen::Vector3d eye = options.camera_position.value_or(
      framing.world_from_camera.translation + (target - framing.centre));
  const Eigen::Vector3d up = options.camera_up.value_or(Eigen::Vector3d::UnitY());
  if (!math::look_at_defined(eye, target, up)) {
    throw InputError(loc, fmt::format("--camera-position [{}, {}, {}], --camera-target [{}, {}, {}] "
                                      "and --up [{}, {}, {}] place no camera: the target must "
                                      "differ from the position and up must not point along "
                                      "the view",
                                      eye.x(), eye.y(), eye.z(), target.x(), target.y(), target.z(),
                                      up.x(), up.y(), up.z()));
  }
  camera.world_from_camera.translation = eye;
  camera.world_from_camera.rotation = math::look_at(eye, target, up);
  const Eigen::Vector3d forward = (target - eye).normalized();
  double nearest = std::numeric_limits<double>::infinity();
  double farthest = 0.0;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner = bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c));
    const double depth = (corner - eye).dot(forward);
    if (depth > 0.0) nearest = std::min(nearest, depth);
    farthest = std::max(farthest, (corner - eye).norm());
  }
  // A camera inside the box (or with the box behind it) gets a near plane of a thousandth of
  // the box's size: close things show, and the depth range stays usable.
  const double min_near = 1e-3 * framing.radius_m;
  camera.near_m = std::isfinite(nearest) ? std::max(0.5 * nearest, min_near) : min_near;
  camera.far_m = std::max(2.0 * farthest, 2.0 * camera.near_m);
}

}  // namespace

bool is_scene_file(const fs::path& file) {
  const std::string ext = lower_extension(file);
  return ext == ".yaml" || ext == ".yml" || ext == ".json";
}

Framing frame_bounds(const Eigen::AlignedBox3d& bounds, const camera::Intrinsics& intrinsics,
                     int width, int height, const SourceLoc& loc, int orbit_frames) {
  if (bounds.isEmpty() || !bounds.min().allFinite() || !bounds.max().allFinite()) {
    throw InputError(loc, "the model's bounding box is empty or not finite; nothing to frame");
  }
  Framing framing;
  framing.centre = bounds.center();
  framing.radius_m = 0.5 * bounds.diagonal().norm();
  if (!(framing.radius_m > 0.0)) {
    throw InputError(loc, "the model's bounding box is a single point; nothing to frame");
  }
  // Distance from the principal point to the nearest image edge, per axis, in pixels (pixel
  // centres at integers, so the edges lie at -0.5 and size - 0.5), over the focal length.
  const double tan_x = std::min(intrinsics.cx + 0.5, width - 0.5 - intrinsics.cx) / intrinsics.fx;
  const double tan_y = std::min(intrinsics.cy + 0.5, height - 0.5 - intrinsics.cy) / intrinsics.fy;
  if (!(tan_x > 0.0 && tan_y > 0.0 && std::isfinite(tan_x) && std::isfinite(tan_y)) || orbit_frames < 1) {
    throw PreconditionError("frame_bounds",
                            fmt::format("intrinsics fx {} fy {} cx {} cy {} for {}x{}, {} orbit "
                                        "frames: the principal point must lie inside the image, "
                                        "focal lengths positive, orbit frames >= 1",
                                        intrinsics.fx, intrinsics.fy, intrinsics.cx, intrinsics.cy,
                                        width, height, orbit_frames));
  }
  const double az = kFramingAzimuthDeg * kDegToRad;
  const double el = kFramingElevationDeg * kDegToRad;
  const Eigen::Vector3d direction(std::sin(az) * std::cos(el), std::sin(el), std::cos(az) * std::cos(el));
  // The camera's axes (x right, y up, z towards the camera) at the start view; the i-th orbit
  // view turns them by 360 i / N degrees about +Y, which is the same as turning the box back.
  // From the direction alone: centre + direction rounds to centre for a box far from the origin.
  const Eigen::Quaterniond world_from_view = math::look_at(direction, Eigen::Vector3d::Zero(), Eigen::Vector3d::UnitY());
  std::vector<Eigen::Vector3d> offsets;  // q = R^T (p - c) for every corner and view
  for (int i = 0; i < orbit_frames; ++i) {
    const Eigen::Quaterniond turn = math::from_axis_angle(Eigen::Vector3d::UnitY(), 2.0 * std::numbers::pi * i / orbit_frames);
    const Eigen::Quaterniond view_from_world = (turn * world_from_view).conjugate();
    for (int c = 0; c < 8; ++c)
      offsets.push_back(view_from_world * (bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)) - framing.centre));
  }
  double distance = 0.0;
  for (const Eigen::Vector3d& q : offsets) {
    distance = std::max({distance, q.z() + std::abs(q.x()) / (kFramingFill * tan_x),
                         q.z() + std::abs(q.y()) / (kFramingFill * tan_y),
                         q.z() + kFramingMinDepth * framing.radius_m});
  }
  double depth_min = std::numeric_limits<double>::infinity();
  double depth_max = 0.0;
  for (const Eigen::Vector3d& q : offsets) {
    depth_min = std::min(depth_min, distance - q.z());
    depth_max = std::max(depth_max, distance - q.z());
  }
  framing.distance_m = distance;
  framing.world_from_camera.translation = framing.centre + distance * direction;
  framing.world_from_camera.rotation = world_from_view;
  framing.near_m = 0.5 * depth_min;
  framing.far_m = 2.0 * depth_max;
  return framing;
}

Eigen::AlignedBox3d animated_bounds(const model::Model& model, const model::ModelAnimation* animation, int samples) {
  if (!animation) return model.bounds;
  if (samples < 1) throw PreconditionError("animated_bounds", fmt::format("samples {}; expected >= 1", samples));
  std::vector<Eigen::AlignedBox3d> part_boxes;
  for (const model::ModelPart& part : model.parts) part_boxes.push_back(render::mesh_bounds(*part.mesh));
  Eigen::AlignedBox3d box;
  for (const double a_s : sample_times(*animation, samples)) {
    const std::vector<Eigen::Affine3d> parts = model::part_transforms(model, model::model_from_nodes(model, animation, a_s));
    for (std::size_t i = 0; i < model.parts.size(); ++i) extend_by_corners(box, part_boxes[i], parts[i]);
  }
  return box;
}

Scene scene_from_model(const fs::path& file, const ModelSceneOptions& options) {
  const SourceLoc loc{file.string(), 0, 0};
  if (options.turntable_frames && (*options.turntable_frames < 1 || *options.turntable_frames > kMaxTurntableFrames)) {
    throw InputError(fmt::format("--turntable {} is outside 1…{}", *options.turntable_frames, kMaxTurntableFrames));
  }
  if (options.fov_y_deg && !(*options.fov_y_deg > 0.0 && *options.fov_y_deg < 180.0)) {
    throw InputError(fmt::format("--fov {} is outside (0, 180) degrees", *options.fov_y_deg));
  }
  const bool placed = options.camera_position || options.camera_target || options.camera_up;
  if (placed && (options.camera || options.turntable_frames)) {
    throw InputError(fmt::format("{} and --camera-position/--camera-target/--up all place the "
                                 "camera; give one",
                                 options.camera ? "--camera" : "--turntable"));
  }
  Scene scene;
  scene.file = file;
  scene.render.width = options.width;
  scene.render.height = options.height;
  scene.render.fps = options.fps;
  scene.render.background = image::srgb_to_linear(Eigen::Vector3f(0x1a, 0x1a, 0x20) / 255.0f);
  const std::shared_ptr<const model::Model> model = model::load_model(file, loc);
  if (model->parts.empty()) {
    throw InputError(loc, fmt::format("'{}' holds nothing to draw, only {} camera(s); use it "
                                      "in a scene as camera: {{from_model: OBJECT}}",
                                      file.string(), model->cameras.size()));
  }
  scene.models.emplace(file, model);

  ObjectSpec object;
  object.name = file.stem().string();
  object.source = file;
  object.loc = loc;
  object.model_loc = loc;
  const std::optional<std::size_t> animation_index = choose_animation(*model, options, loc);
  const model::ModelAnimation* animation = animation_index ? &model->animations[*animation_index] : nullptr;
  if (animation) object.animation = ObjectAnimation{*animation_index, 1.0, options.turntable_frames.has_value(), loc};
  scene.objects.push_back(std::move(object));

  const Eigen::AlignedBox3d bounds = animated_bounds(*model, animation);
  if (options.turntable_frames) {
    scene.render.duration_s = *options.turntable_frames / options.fps;
  } else if (animation && animation->duration_s > 0.0) {
    scene.render.duration_s = animation->duration_s;
  }

  const std::optional<std::size_t> camera_index = placed ? std::nullopt : choose_camera(*model, options, loc);
  if (camera_index) {
    const model::ModelCamera& camera = model->cameras[*camera_index];
    scene.camera.from_model = CameraFromModel{0, *camera_index, loc};
    scene.camera.fov_y_deg = options.fov_y_deg.value_or(camera.fov_y_rad / kDegToRad);
    scene.camera.near_m = camera.near_m;
    scene.camera.world_from_camera = rigid_pose(model::camera_transform(*model, *camera_index, model::model_from_nodes(*model, nullptr, 0.0)));
    if (camera.far_m) {
      scene.camera.far_m = *camera.far_m;
    } else {
      // glTF's infinite projection: far enough for the whole model from wherever the camera goes.
      double farthest = 0.0;
      const std::vector<double> times = animation ? sample_times(*animation, 64) : std::vector<double>{0.0};
      for (const double a_s : times) {
        const Eigen::Vector3d eye = model::camera_transform(*model, *camera_index, model::model_from_nodes(*model, animation, a_s)).translation();
        for (int c = 0; c < 8; ++c)
          farthest = std::max(farthest, (bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)) - eye).norm());
      }
      scene.camera.far_m = std::max(2.0 * farthest, 2.0 * scene.camera.near_m);
    }
    return scene;
  }

  scene.camera.fov_y_deg = options.fov_y_deg.value_or(kDefaultFovYDeg);
  const Framing framing = frame_bounds(bounds, camera_intrinsics(scene, options.width, options.height),
                                       options.width, options.height, loc, options.turntable_frames.value_or(1));
  if (placed) {
    place_camera(scene.camera, options, framing, bounds, loc);
    return scene;
  }
  scene.camera.world_from_camera = framing.world_from_camera;
  scene.camera.near_m = framing.near_m;
  scene.camera.far_m = framing.far_m;
  if (options.turntable_frames) {
    const double period_s = *scene.render.duration_s;
    scene.camera.motion.screw = turntable_track(framing.world_from_camera, framing.centre, period_s);
    scene.camera.motion.last_key_s = period_s;
  }
  return scene;
}

}  // namespace quatcam::scene
