#pragma once
// A model file rendered directly (`quatcam render model.glb -o DIR`): an ordinary Scene with
// one object, the model, seen by the model's own camera or by a camera framed automatically,
// optionally on a turntable orbit around it.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <optional>
#include <string>

#include "math/pose.h"
#include "scene/scene.h"

namespace quatcam::scene {

/// Whether `file` is a scene file rather than a model: by its extension, case-insensitively,
/// .yaml, .yml and .json are scenes; anything else is taken for a model (assimp then decides
/// whether it reads it). A glTF 2 model is JSON too, but its extension is .gltf (or .glb).
bool is_scene_file(const std::filesystem::path& file);

/// The three-quarter view of auto-framing: the camera sits at this azimuth about +Y, measured
/// from +Z towards +X (in front of and to the right of a model facing +Z, glTF's "forward"),
/// and this elevation above the horizontal plane through the centre, looking at the centre with
/// +Y up.
inline constexpr double kFramingAzimuthDeg = 40.0;
inline constexpr double kFramingElevationDeg = 25.0;
/// The model's box reaches at most this share of the way from the image centre to each image
/// edge: a small margin around the model.
inline constexpr double kFramingFill = 0.9;
/// No corner of the box comes nearer to the camera than this share of the bounding sphere's
/// radius (keeps the near plane well in front of the camera for boxes seen end-on).
inline constexpr double kFramingMinDepth = 0.25;

/// A camera placed to see a bounding box whole.
struct Framing {
  math::Pose world_from_camera;  ///< OpenGL camera frame (looks along -Z) to world
  double near_m = 0.1;
  double far_m = 100.0;
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();  ///< of the box
  double radius_m = 0.0;                             ///< of its bounding sphere: half the diagonal
  double distance_m = 0.0;                           ///< from the camera to the centre
};

/// Frames `bounds` for the pinhole `intrinsics` of a width x height image, looking at the box's
/// centre c with +Y up from the three-quarter direction u = (sin az cos el, sin el, cos az cos el)
/// (kFramingAzimuthDeg, kFramingElevationDeg) at the smallest distance d that keeps every
/// corner of the box inside the image with the margin: for each corner p with camera-frame
/// offset q = R^T (p - c) (x right, y up, z towards the camera) the depth is d - q_z and
///   d >= q_z + |q_x| / (kFramingFill t_x),  d >= q_z + |q_y| / (kFramingFill t_y),
///   d >= q_z + kFramingMinDepth r,
/// t_x = min(cx + 0.5, width - 0.5 - cx) / fx and t_y = min(cy + 0.5, height - 0.5 - cy) / fy the
/// tangents of the narrower half fields of view (r half the box's diagonal). The box's corners
/// in view means the whole model in view (a perspective image of a convex box is the convex
/// hull of its corners' images). With orbit_frames N > 1 the box must fit at each of the N
/// views turned by 360 i / N degrees about the vertical axis through c (a turntable's frames);
/// the distance is the largest of them. near = (min depth) / 2 and far = 2 (max depth) over all
/// of them.
/// Throws InputError (at `loc`) when the box is empty, not finite or a single point (nothing to
/// frame); PreconditionError for intrinsics whose principal point lies outside the image or
/// orbit_frames < 1.
Framing frame_bounds(const Eigen::AlignedBox3d& bounds, const camera::Intrinsics& intrinsics,
                     int width, int height, const SourceLoc& loc, int orbit_frames = 1);

/// The bounding box of the model over an animation: the union of the parts' boxes (each
/// mesh's own box mapped by its node transform, corner by corner: a box that holds the mesh)
/// at `samples` + 1 evenly spaced animation times 0, d / samples, ..., d (d its duration) and at
/// every key time. `animation` nullptr: the rest pose (Model::bounds, exact). Throws
/// PreconditionError for an animation index out of range or samples < 1.
Eigen::AlignedBox3d animated_bounds(const model::Model& model, const model::ModelAnimation* animation, int samples = 64);

/// How to turn a model file into a scene.
struct ModelSceneOptions {
  int width = kDefaultWidth;    ///< image size the framing is for (render.width)
  int height = kDefaultHeight;  ///< render.height
  double fps = kDefaultFps;     ///< render.fps: frames per second of an animation or turntable
  /// `--turntable N`: the camera orbits the model's centre once in N frames (at fps), starting
  /// at the auto-framing view and turning counter-clockwise seen from above (+Y): frame i is
  /// the start view turned by 360 i / N degrees about the vertical axis through the centre
  /// (frame N would be frame 0 again and is not rendered). Always auto-framed. N >= 1.
  std::optional<int> turntable_frames;
  /// `--animation NAME`: the animation to play (by name); default the first one. Played once
  /// over its duration (the scene's duration), or looping over a turntable's orbit; without
  /// this option a turntable shows the model at rest.
  std::optional<std::string> animation;
  /// `--camera NAME`: the model's camera to look through; default its first perspective camera,
  /// auto-framing when it has none. Not with turntable_frames.
  std::optional<std::string> camera;
  /// F3D's camera options (`--camera-position`, `--camera-target`, `--up`; world, metres): a
  /// camera placed by hand instead of the model's own. Any of them given: the camera sits at
  /// camera_position (default: the auto-framing's position, moved with the target), looks at
  /// camera_target (default: the centre of the model's box) with camera_up (default +Y) up.
  /// Not with `camera` or turntable_frames.
  std::optional<Eigen::Vector3d> camera_position;
  std::optional<Eigen::Vector3d> camera_target;
  std::optional<Eigen::Vector3d> camera_up;
  /// `--fov DEG`: the vertical field of view, 0 < DEG < 180, of the auto-framed, placed or
  /// model camera (default the model camera's, else kDefaultFovYDeg).
  std::optional<double> fov_y_deg;
};

/// Most frames a turntable takes (an hour at 24 fps): a larger N is an input error.
inline constexpr int kMaxTurntableFrames = 24 * 3600;

/// The scene that renders `file`: render settings at their defaults (640 x 480 and 24 fps unless
/// options say otherwise, 4 samples, background '#1a1a20', the default light rig), one object
/// named after the file's stem holding the model at the origin, and a camera:
///  - the model's camera (ModelSceneOptions::camera or its first perspective camera), with its
///    vertical field of view, near and far (a model camera without far gets far = 2 (distance
///    to the farthest corner of the animated bounds)), following its node through the
///    animation; else
///  - auto-framed (frame_bounds) on the model's bounds over the played animation with a 45
///    degree vertical field of view, fixed or on the turntable orbit.
/// The timeline: the turntable's N frames; else the played animation's duration; else one frame.
/// Throws InputError (naming the file, and the option) for a model assimp does not read (as
/// load_model), an unknown animation or camera name (listing those there are), an
/// orthographic camera, --camera with --turntable, a turntable N outside 1 ... 86400, an
/// animation without node channels, --fov outside (0, 180), a placed camera with --camera or
/// --turntable, or one whose look-at is undefined (target at the position, up along the view).
Scene scene_from_model(const std::filesystem::path& file, const ModelSceneOptions& options);

}  // namespace quatcam::scene
