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

#include "anim/orbit.h"
#include "anim/timeline.h"
#include "anim/track.h"
#include "base/error.h"
#include "diagram/shapes.h"
#include "image/color.h"
#include "image/png_compression.h"
#include "math/jet.h"
#include "math/pose.h"
#include "math/quaternion.h"
#include "model/model.h"
#include "render/draw_list.h"
#include "sensor/imu.h"

namespace quatcam::document {
class Value;
}  // namespace quatcam::document

namespace quatcam::scene {

/// Default values of a scene file, documented in docs/scene-files.md.
inline constexpr int kDefaultWidth = 640;
inline constexpr int kDefaultHeight = 480;
inline constexpr int kDefaultSamples = 4;
inline constexpr double kDefaultFps = 24.0;
inline constexpr double kDefaultFovYDeg = 45.0;

/// An optional override of a model's materials: only the given fields replace the model's.
struct MaterialOverride {
  std::optional<Eigen::Vector3f> base_color;  ///< linear RGB
  std::optional<float> roughness;
  std::optional<float> metallic;
  std::optional<bool> unlit;
  std::optional<float> opacity;  ///< `opacity` in [0, 1] (render::Material::opacity)
  std::optional<render::Brdf> brdf;              ///< `brdf: classic | gltf`
  std::optional<Eigen::Vector3f> emissive;       ///< `emissive`, linear RGB
  std::optional<render::AlphaMode> alpha_mode;   ///< `alpha_mode: opaque | mask | blend`
  std::optional<float> alpha_cutoff;             ///< `alpha_cutoff` in [0, 1]
  std::optional<bool> double_sided;              ///< `double_sided`
  // Object keys (and scene-wide under render:), not material: ones; docs/materials.md.
  std::optional<render::Shading> shading;  ///< `shading: flat | smooth | unlit | normals | wireframe | edges`
  std::optional<float> point_size_px;      ///< `point_size` (pixels), > 0; clears point_size_m
  std::optional<float> point_size_m;       ///< `point_size_m` (metres, perspective-correct), > 0
  std::optional<float> line_width_px;      ///< `line_width` (pixels), > 0
};

/// What `render.outputs` asks for beside (or instead of) the colour frame, and how the ground
/// truth is written (docs/ground-truth.md).
enum class Output { color, depth, normal, instance, klass, flow };
/// The key's names, in the order of Output: "color", "depth", "normal", "instance", "class", "flow".
std::string_view output_name(Output output);
/// A comma-separated list of output names (`--outputs depth,normal`), in the order of Output.
/// Throws InputError at `loc` for an unknown, repeated or missing name.
std::vector<Output> parse_outputs(std::string_view list, const SourceLoc& loc);

struct GroundTruthSettings {
  std::vector<Output> outputs{Output::color};  ///< in the order of Output, each once
  double depth_scale = 1000.0;                 ///< `render.depth_scale`: 16-bit PNG units per metre, > 0
  bool depth_scale_given = false;              ///< whether the scene gives depth_scale (a layout may set its own)
  bool depth_ray = false;      ///< `ground_truth.depth: ray`: distance along the ray, not z
  bool world_normals = false;  ///< `ground_truth.normals: world`
  bool exr = true;             ///< `ground_truth.float_files` holds exr
  bool npy = false;            ///< … holds npy
  bool exr_uncompressed = false;  ///< `ground_truth.exr_compression: none` (default zip)
  /// `ground_truth.flow: forward | backward | both` (default forward): which flow `flow` writes.
  bool flow_forward = true;
  bool flow_backward = false;
  /// `ground_truth.objects`: the per-object section of poses.json (an extra pass per instance);
  /// by default on when instance is an output.
  bool objects = false;
  SourceLoc outputs_loc;  ///< where `outputs` is given (errors found later name it)
  bool has(Output output) const;
  /// Whether any ground-truth pass is needed (an output besides colour, or objects).
  bool any() const;
};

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
  /// Output scale for print (`render.scale: N`, an integer 1…8, or `render.dpi: D`, which gives
  /// scale D / kNominalDpi): the image is scaled_side(width, scale) x scaled_side(height, scale)
  /// pixels showing the same framing, every pixel size (labels) times scale. 1 by default.
  double scale = 1.0;
  /// The resolution recorded in the PNG (pHYs): `render.dpi`, or kNominalDpi x `render.scale`;
  /// absent when neither is given (no pHYs chunk).
  std::optional<double> dpi;
  SourceLoc scale_loc;  ///< where scale or dpi is given
  /// `render.png: {compression: fast | default | small}` (image/png_compression.h).
  image::PngCompression png_compression = image::PngCompression::standard;
  /// `render: {shading, point_size, point_size_m, line_width}`: defaults for every object, which
  /// the object's own keys override (only these four fields are used).
  MaterialOverride draw_defaults;
  float exposure_ev = 0.0f;  ///< `render.exposure` in stops (render::DrawList::exposure_ev)
  render::ToneMapping tone_mapping = render::ToneMapping::none;  ///< `render.tone_mapping`
  GroundTruthSettings ground_truth;  ///< `outputs`, `depth_scale`, `ground_truth`
  /// `render.shadows` (default true) and `render.shadow_map_size` (render::DrawList::shadows).
  render::Shadows shadows{true, 2048};
};

/// The resolution that render.width x render.height stand for: 96 dpi (CSS pixels), so a
/// `dpi: 300` render prints at the same size as the scale-1 image shown at 96 dpi.
inline constexpr double kNominalDpi = 96.0;
/// Largest render.scale / --scale (and dpi / kNominalDpi).
inline constexpr int kMaxScale = 8;

/// A side of the scaled image: round(side x scale) (halves away from zero), at least 1.
int scaled_side(int side, double scale);

/// How something moves, from `keyframes:` (or an `orbit:`) and `target:`. A channel without a
/// track keeps the rest value of the spec (its `position`, `orientation`, `scale`).
struct Motion {
  std::optional<anim::VectorTrack> position;
  std::optional<anim::RotationTrack> orientation;
  std::optional<anim::VectorTrack> scale;
  std::optional<anim::ScrewTrack> screw;  ///< `interpolation: screw`: position and orientation
  /// `orbit:` without a position interpolation given: the position in closed form (anim/orbit.h),
  /// which poses_at uses instead of `position` (then the orbit's keys, for what lists keys).
  std::optional<anim::Orbit> orbit;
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

/// `camera: {from_model: OBJECT, name: CAMERA}` — the scene camera is a camera stored in the
/// model of an object. Its pose at t is the object's world pose (scale included) times the
/// camera node's animated model transform (Model::cameras[camera].node, played with the
/// object's `animation`), with the scale removed (a camera pose is rigid); its vertical field of
/// view, near and far come from the model camera (CameraSpec::fov_y_deg, near_m, far_m are set
/// from it when read). The image size stays render.width x render.height: the model camera's
/// aspect is reported by `quatcam info` but not imposed, and fov_y is kept (so a wider image
/// shows more to the sides, never less vertically).
struct CameraFromModel {
  std::size_t object = 0;  ///< index into Scene::objects (an object with a model)
  std::size_t camera = 0;  ///< index into Model::cameras of that object's model
  SourceLoc loc;           ///< where `from_model` is given
};

/// `camera:` — intrinsics and pose.
struct CameraSpec {
  std::optional<double> fov_y_deg;              ///< exactly one of fov_y_deg and intrinsics
  std::optional<camera::Intrinsics> intrinsics; ///< in pixels of render.width x render.height
  double near_m = 0.1;
  double far_m = 100.0;
  math::Pose world_from_camera;  ///< rest pose: OpenGL camera frame (looks along -Z) to world
  Motion motion;
  /// `projection: perspective` (default) or `orthographic`, which needs `ortho_height` (metres
  /// of world shown vertically; camera::Camera) and takes neither fov_y_deg nor intrinsics.
  camera::Projection projection = camera::Projection::perspective;
  double ortho_height_m = 2.0;
  std::optional<CameraFromModel> from_model;  ///< set: the pose comes from the model, not motion
  /// `imu:` — a synthetic IMU riding on the camera (sensor/imu.h, docs/datasets.md).
  std::optional<sensor::ImuSpec> imu;
  /// The camera's pose in the frame that `motion` moves (identity but for one camera of a rig,
  /// rig_camera_scene): world_from_camera(t) = world_from_body(t) * body_from_camera, both in
  /// quatcam's (OpenGL) camera axes; poses_at composes the rates likewise.
  math::Pose body_from_camera;
};

/// One camera of a rig (`cameras:`, or the two of `camera.stereo`; docs/rigs.md): its name,
/// its pose in the rig body (`T_body_camera`, quatcam's camera axes: x right, y up, z back) and
/// its own lens and image size.
struct RigCamera {
  std::string name;               ///< `name`, default cam0, cam1, …; unique
  math::Pose body_from_camera;    ///< `T_body_camera: {position, orientation}`
  std::optional<double> fov_y_deg;               ///< exactly one of fov_y_deg and intrinsics
  std::optional<camera::Intrinsics> intrinsics;  ///< in pixels of width x height
  int width = kDefaultWidth;      ///< `width`, default render.width
  int height = kDefaultHeight;    ///< `height`, default render.height
  double near_m = 0.1;
  double far_m = 100.0;
  SourceLoc loc;                  ///< where the camera's entry starts
};

enum class Primitive { cube, sphere, cylinder, cone, plane };


/// `animation:` of an object — which of its model's animations plays, and how. The model's
/// animation time at scene time t is a = speed t; with loop, a wraps into [0, duration)
/// (a = a - duration floor(a / duration)); without loop a is clamped to [0, duration] (the
/// first pose holds before, the last after). See model/node_animation.h for the sampling.
struct ObjectAnimation {
  std::size_t index = 0;  ///< into Model::animations of the object's model
  double speed = 1.0;     ///< animation seconds per scene second; positive
  bool loop = false;
  SourceLoc loc;          ///< where `animation` is given
};

/// How a model object is split into instances (`instances:`): one for the object, one per
/// model node that holds meshes, or one per mesh part.
enum class InstanceSplit { per_object, per_node, per_mesh };

/// An object's ground-truth keys: `id:`, `class:`, `ground_truth:`, `instances:`.
struct ObjectGroundTruth {
  std::optional<int> id;                 ///< first instance id, 1…65535
  std::optional<std::string> class_name; ///< absent: the object's name
  std::optional<bool> included;          ///< `ground_truth:`; absent: true but for diagram shapes
  InstanceSplit split = InstanceSplit::per_object;
  SourceLoc id_loc;
};

/// One instance of the ground truth: an object, or a node or mesh of a model object split by
/// `instances:`. Scene::instances lists them by id.
struct Instance {
  int id = 0;            ///< 1…65535, unique
  std::size_t object = 0;  ///< index into Scene::objects
  std::optional<std::size_t> node;  ///< per_node / per_mesh: index into the model's nodes
  std::optional<std::size_t> part;  ///< per_mesh: index into the model's parts
  std::string node_name;  ///< per_node / per_mesh: the node's name
  std::string mesh_name;  ///< per_mesh: the mesh's name
  int class_id = 0;       ///< 1…, index into Scene::classes plus 1
};

/// One entry of `objects:`.
struct ObjectSpec {
  std::string name;
  /// model file (resolved), primitive, or a diagram shape (diagram/shapes.h)
  std::variant<std::filesystem::path, Primitive, diagram::DiagramSource> source;
  math::Pose parent_from_object;  ///< rest pose in the parent's frame (the world's when `parent` is unset)
  Eigen::Vector3d scale{1.0, 1.0, 1.0};  ///< rest scale (not inherited by children)
  Motion motion;
  std::optional<std::size_t> parent;  ///< `parent: NAME`, index into Scene::objects
  MaterialOverride material;
  std::optional<ObjectAnimation> animation;  ///< models only
  /// `lights:` (models only): whether the model's own lights (model::Model::lights) light the
  /// scene (docs/lighting.md); lights_loc is where the key is, else the model path's location.
  bool model_lights = true;
  SourceLoc lights_loc;
  SourceLoc loc;        ///< where the object's entry starts
  SourceLoc model_loc;  ///< where its model path is given (models only)
  std::vector<diagram::LabelSpec> labels;  ///< `label:` (one or a list), attached to the object
  std::optional<diagram::Ghost> ghost;     ///< `ghost:`
  std::vector<diagram::GhostPose> ghost_poses;  ///< the ghost's poses, computed when the scene is loaded
  ObjectGroundTruth ground_truth;
  /// `imu:` — a synthetic IMU with the object's axes and origin (sensor/imu.h).
  std::optional<sensor::ImuSpec> imu;
};

/// A loaded scene: the document plus every model it names, imported once.
struct Scene {
  std::filesystem::path file;  ///< as given
  RenderSettings render;
  CameraSpec camera;
  /// A camera rig (`rig:` + `cameras:`, or `camera.stereo`): the cameras, whose body is
  /// `camera` (its pose, motion and imu); empty: the one camera `camera`.
  std::vector<RigCamera> rig;
  std::vector<ObjectSpec> objects;
  /// The scene file's lights; with the models' lights (ObjectSpec::model_lights) they light the
  /// scene; neither: the default rig (see default_light_rig).
  std::vector<render::Light> lights;
  /// `environment:` (docs/lighting.md): image-based light; not enabled without the key. With it,
  /// a scene without lights gets no default rig.
  render::Environment environment;
  std::map<std::filesystem::path, std::shared_ptr<const model::Model>> models;
  std::vector<diagram::LabelSpec> labels;  ///< top-level `labels:`, anchors in world coordinates
  /// The orientations of the scene file and its trajectory files that reading normalised
  /// (CONVENTIONS' input rule), for `--verbose`.
  math::NormalisationReport normalisations;
  /// The ground truth's instances in id order, and the class names in order of first
  /// appearance (class id = index + 1), from the objects' keys (assign_instances).
  std::vector<Instance> instances;
  std::vector<std::string> classes;
};

/// Reads, checks and loads a scene file and its models. Throws InputError with
/// file:line:column for every problem of the document (unknown key with a suggestion, wrong
/// type, bad size, non-unit quaternion, degenerate look_at, unreadable or rejected model).
Scene load_scene(const std::filesystem::path& file);

/// Parses a scene from text, as if read from `file` (models resolve relative to it).
Scene parse_scene(const std::string& text, const std::filesystem::path& file);

/// Parses an inline scene: the mapping `value` inside another document (a figure file's view)
/// read as a scene file named `file`, after YAML merge keys (`<<: *anchor`) are applied
/// (document::with_merges). Errors keep the enclosing document's line:column. Throws as
/// parse_scene.
Scene parse_scene_value(const document::Value& value, const std::filesystem::path& file);

/// The values of one `camera_card` diagram element (docs/scene-files.md "Figure diagrams"), typed: the
/// camera the card shows, its intrinsics for an image width x height, the frustum's depth and
/// where the world axes stand (absent: at the origin).
struct CameraCardElement {
  math::Pose world_from_camera;   ///< OpenGL camera frame; a unit rotation
  camera::Intrinsics intrinsics;  ///< in pixels of width x height
  int width = 640;
  int height = 480;
  double depth_m = 1.0;  ///< > 0
  std::optional<Eigen::Vector3d> world_axes_at;
};

/// A scene that shows one camera card, built in code (no document is written or parsed): an
/// image width x height on a white background, seen by a perspective camera (fov_y_deg, near_m)
/// at `viewer`, holding the objects and labels that a scene file's
/// `diagrams: [{camera_card: …}]` with the same values gives. `file` names the scene.
/// Throws InputError (naming `file`) when the values make a degenerate shape.
struct CardSceneSpec {
  std::filesystem::path file;
  int width = 1024;
  int height = 768;
  double fov_y_deg = 40.0;
  double near_m = 0.05;
  math::Pose viewer;  ///< world_from_camera of the viewing camera, OpenGL frame
  CameraCardElement card;
};
Scene card_scene(const CardSceneSpec& spec);

/// Whether poses_at also gives the time derivatives of every pose.
enum class Derivatives { no, yes };

/// The poses of everything at time t_s: the one function of time that rendering, pose export
/// and motion ground truth share. Static scenes ignore t_s.
/// With Derivatives::yes it gives, beside the same poses (the same bits), each pose's velocity,
/// acceleration, angular velocity and angular acceleration (math::PoseRates, world frame),
/// from the formulas of the tracks (anim::VectorTrack::motion_at, …) composed through parents
/// (ω = ω_p + R_p ω_l, v = v_p + ω_p × r + R_p v_l, their derivatives likewise, r = R_p p_l) and
/// look-at targets (the derivative of math::look_at's frame as the eye and target move). A
/// camera from a model (`from_model`) has no derivatives (orders 0).
/// Throws InputError (at the target's location) when a look-at target coincides with the
/// position looking at it, or the view becomes parallel to `up`, at t_s.
struct ScenePoses {
  double t_s = 0.0;
  math::Pose world_from_camera;
  std::vector<math::Pose> world_from_object;  ///< one per Scene::objects entry
  std::vector<Eigen::Vector3d> scale;         ///< one per Scene::objects entry
  /// One per Scene::objects entry: the model animation time (seconds, after speed and loop)
  /// of an object with `animation`, else nullopt.
  std::vector<std::optional<double>> animation_t_s;
  /// Derivatives::yes only: the camera's rates, and one per Scene::objects entry.
  std::optional<math::PoseRates> camera_rates;
  std::vector<math::PoseRates> object_rates;
};
ScenePoses poses_at(const Scene& scene, double t_s, Derivatives derivatives = Derivatives::no);

/// The scene as camera `index` of its rig sees it: `camera` placed at the rig camera's
/// body_from_camera, with its lens, near and far, render.width x height its size, no imu (the
/// IMU rides on the body) and no rig. Throws PreconditionError for an index outside the rig.
Scene rig_camera_scene(const Scene& scene, std::size_t index);

/// Whether anything in the scene moves (a keyframe track or a moving look-at target).
bool is_animated(const Scene& scene);

/// The scene's timeline: render.fps, and render.duration or else the time of the last key of
/// any track; a scene without motion and without a duration has one frame at t = 0.
anim::Timeline timeline(const Scene& scene);

/// Intrinsics of the scene's camera for an image of width x height. Explicit intrinsics are
/// given for render.width x render.height; another size scales them so the framing stays:
/// f' = f s, c' = (c + 0.5) s - 0.5 with s = new/old per axis.
camera::Intrinsics camera_intrinsics(const Scene& scene, int width, int height);

/// The warnings of the scene's models (model::Model::warnings: textures that are missing or
/// cannot be decoded, their materials drawn as a checker), in the order of the models' paths,
/// one line each without a prefix.
std::vector<std::string> model_warnings(const Scene& scene);

/// Lights used when a scene gives none: key, fill and rim directional lights fixed to the
/// camera (so any model is lit from where it is seen) plus a little ambient light.
std::vector<render::Light> default_light_rig(const math::Pose& world_from_camera);

/// Each instance's pose in the world at `poses` (one per Scene::instances): the object's pose
/// (per_object), or the object's pose times the node's model transform with its scale removed
/// (the rotation of the polar decomposition). Scale is not part of it.
std::vector<math::Pose> instance_poses(const Scene& scene, const ScenePoses& poses);

/// Everything to draw for an image of width x height, from the poses of one time as poses_at
/// computed them (a frame's poses are computed once, then drawn and recorded).
/// Items carry their instance and class ids and ground_truth flag (render::DrawItem).
render::DrawList build_draw_list(const Scene& scene, const ScenePoses& poses, int width, int height);


}  // namespace quatcam::scene
