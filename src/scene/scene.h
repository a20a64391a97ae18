#pragma once
// The scene document (YAML, JSON accepted) with the key names of CONVENTIONS.md, loaded and
// checked, its models imported; and the draw list of a frame at time t.

#include <Eigen/Core>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "anim/timeline.h"
#include "anim/track.h"
#include "math/error.h"
#include "math/pose.h"
#include "render/draw_list.h"
#include "scene/model.h"

namespace quatcam::scene {

/// Default values of a scene file, documented in the README's reference.
inline constexpr int kDefaultWidth = 640;
inline constexpr int kDefaultHeight = 480;
inline constexpr int kDefaultSamples = 4;
inline constexpr double kDefaultFps = 24.0;
inline constexpr double kDefaultFovYDeg = 45.0;

/// `render:` — image size, anti-aliasing, background and timing.
struct RenderSettings {
  int width = kDefaultWidth;
  int height = kDefaultHeight;
  int samples = kDefaultSamples;
  Eigen::Vector3f background{0.0f, 0.0f, 0.0f};  ///< linear RGB (sRGB '#1a1a20' by default)
  bool transparent = false;                      ///< `background: transparent`: RGBA output
  double fps = kDefaultFps;
  std::optional<double> duration_s;  ///< absent: a static scene renders one frame
  SourceLoc width_loc, height_loc, samples_loc;  ///< for limits checked later (GL_MAX_SAMPLES)
};

/// How something moves, from `keyframes:` (or an `orbit:`) and `target:`. A channel without a
/// track keeps the rest value of the spec (its `position`, `orientation`, `scale`).
struct Motion {
  std::optional<anim::VectorTrack> position;
  std::optional<anim::RotationTrack> orientation;
  std::optional<anim::VectorTrack> scale;
  std::optional<anim::ScrewTrack> screw;  ///< `interpolation: screw`: position and orientation
  /// `target:` — the orientation looks at a point or at an object's origin at every time.
  struct Target {
    std::optional<Eigen::Vector3d> point;
    std::optional<std::size_t> object;  ///< index into Scene::objects
    Eigen::Vector3d up{0.0, 1.0, 0.0};
    SourceLoc loc;
  };
  std::optional<Target> target;
  std::optional<double> last_key_s;  ///< time of the last key of any channel, if any
};

/// `camera:` — intrinsics and pose.
struct CameraSpec {
  std::optional<double> fov_y_deg;              ///< exactly one of fov_y_deg and intrinsics
  std::optional<render::Intrinsics> intrinsics; ///< in pixels of render.width x render.height
  double near_m = 0.1;
  double far_m = 100.0;
  math::Pose world_from_camera;  ///< rest pose: OpenGL camera frame (looks along -Z) to world
  Motion motion;
};

enum class Primitive { cube, sphere, cylinder, cone, plane };

/// An optional override of a model's materials: only the given fields replace the model's.
struct MaterialOverride {
  std::optional<Eigen::Vector3f> base_color;  ///< linear RGB
  std::optional<float> roughness;
  std::optional<float> metallic;
  std::optional<bool> unlit;
};

/// One entry of `objects:`.
struct ObjectSpec {
  std::string name;
  std::variant<std::filesystem::path, Primitive> source;  ///< model file (resolved) or primitive
  math::Pose world_from_object;  ///< rest pose (relative to the parent's frame when parented)
  Eigen::Vector3d scale{1.0, 1.0, 1.0};  ///< rest scale (not inherited by children)
  Motion motion;
  std::optional<std::size_t> parent;  ///< `parent: NAME`, index into Scene::objects
  MaterialOverride material;
  SourceLoc loc;        ///< where the object's entry starts
  SourceLoc model_loc;  ///< where its model path is given (models only)
};

/// A loaded scene: the document plus every model it names, imported once.
struct Scene {
  std::filesystem::path file;  ///< as given
  RenderSettings render;
  CameraSpec camera;
  std::vector<ObjectSpec> objects;
  std::vector<render::Light> lights;  ///< empty: the default rig (see default_light_rig)
  std::map<std::filesystem::path, std::shared_ptr<const Model>> models;
};

/// Reads, checks and loads a scene file and its models. Throws InputError with
/// file:line:column for every problem of the document (unknown key with a suggestion, wrong
/// type, bad size, non-unit quaternion, degenerate look_at, unreadable or rejected model).
Scene load_scene(const std::filesystem::path& file);

/// Parses a scene from text, as if read from `file` (models resolve relative to it).
Scene parse_scene(const std::string& text, const std::filesystem::path& file);

/// The poses of everything at time t_s: the one function of time that rendering and pose
/// export share. Static scenes ignore t_s.
/// Throws InputError (at the target's location) when a look-at target coincides with the
/// position looking at it, or the view becomes parallel to `up`, at t_s.
struct FramePoses {
  double t_s = 0.0;
  math::Pose world_from_camera;
  std::vector<math::Pose> world_from_object;  ///< one per Scene::objects entry
  std::vector<Eigen::Vector3d> scale;         ///< one per Scene::objects entry
};
FramePoses poses_at(const Scene& scene, double t_s);

/// Whether anything in the scene moves (a keyframe track or a moving look-at target).
bool is_animated(const Scene& scene);

/// The scene's timeline: render.fps, and render.duration or else the time of the last key of
/// any track; a scene without motion and without a duration has one frame at t = 0.
anim::Timeline timeline(const Scene& scene);

/// Intrinsics of the scene's camera for an image of width x height. Explicit intrinsics are
/// given for render.width x render.height; another size scales them so the framing stays:
/// f' = f s, c' = (c + 0.5) s - 0.5 with s = new/old per axis.
render::Intrinsics camera_intrinsics(const Scene& scene, int width, int height);

/// Lights used when a scene gives none: key, fill and rim directional lights fixed to the
/// camera (so any model is lit from where it is seen) plus a little ambient light.
std::vector<render::Light> default_light_rig(const math::Pose& world_from_camera);

/// Everything to draw at time t_s for an image of width x height.
render::DrawList build_draw_list(const Scene& scene, double t_s, int width, int height);
/// The same from poses already computed by poses_at (so one frame's poses are computed once).
render::DrawList build_draw_list(const Scene& scene, const FramePoses& poses, int width, int height);

/// sRGB (0..1) to linear, IEC 61966-2-1.
Eigen::Vector3f srgb_to_linear(const Eigen::Vector3f& srgb);

}  // namespace quatcam::scene
