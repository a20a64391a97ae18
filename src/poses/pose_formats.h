#pragma once
// Every frame's exact poses as text, in quatcam's own json and in the formats other tools read:
// TUM RGB-D trajectories, KITTI odometry poses, instant-ngp / nerfstudio transforms.json and
// COLMAP text models.
// Pure functions from a PoseSequence to strings; the caller writes them (atomically).
//
// The frames these formats use, all built from world_from_camera in the OpenGL camera frame
// (CONVENTIONS: looks along −Z, +Y up, +X right; the orientation is camera-to-world):
//   OpenCV optical frame (x right, y down, z forward) = the OpenGL frame turned 180° about X:
//     world_from_cv = world_from_gl * gl_from_cv, gl_from_cv = 180° about X = wxyz(0, 1, 0, 0);
//     as matrices, R_cv = R_gl diag(1, −1, −1) (columns 2 and 3 negated), same position c;
//     as quaternions, q_cv = q_gl ⊗ (0, 1, 0, 0) = (−x, w, z, −y) for q_gl = (w, x, y, z) —
//     exact, a permutation with signs.
//   COLMAP's world-to-camera pose = inverse(world_from_cv): q = conj(q_cv), t = −R_cvᵀ c.
//
// Numbers: every double is written as the shortest decimal that reads back as the same double
// (at most 17 significant digits, e.g. 0.1 as "0.1", 1/3 as "0.3333333333333333"), so a file
// round-trips the poses exactly; −0 is written as 0. Quaternion signs are kept as computed (q and −q are the same
// rotation); nothing is normalised or canonicalised.
//
// Pixel centres. quatcam's intrinsics follow OpenCV: the centre of the top-left pixel is (0, 0).
// COLMAP and instant-ngp / nerfstudio put the top-left pixel's centre at (0.5, 0.5), so their
// principal point is cx + 0.5, cy + 0.5 (focal lengths are unchanged). Sources:
//   COLMAP src/colmap/sensor/models.h: "the upper left image corner has the coordinate (0, 0),
//     the lower right corner (width, height), i.e. that the upper left pixel center has
//     coordinate (0.5, 0.5)";
//   nerfstudio nerfstudio/cameras/cameras.py, Cameras.get_image_coords(pixel_offset=0.5): the
//     ray of pixel (i, j) goes through (j + 0.5, i + 0.5) before cx, cy are subtracted;
//   instant-ngp scripts/colmap2nerf.py copies COLMAP's cx, cy into transforms.json unchanged,
//     so it shares COLMAP's convention.

#include <Eigen/Core>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "camera/camera.h"
#include "math/jet.h"
#include "math/pose.h"

namespace quatcam::poses {

/// Pose of one object in one frame (world frame): world_from_object maps object coordinates to
/// world (an object's orientation is object-to-world), scale is applied first, in the object's
/// own axes.
struct ObjectPose {
  std::string name;
  math::Pose world_from_object;
  Eigen::Vector3d scale{1, 1, 1};
  std::optional<math::PoseRates> rates = std::nullopt;  ///< `poses --derivatives`: the pose's time derivatives
};

/// One frame: index, time, the PNG file name beside the poses file ("frame_0000.png"), the
/// camera's camera-to-world pose in the OpenGL camera frame (looks along -Z, +Y up), and every
/// object's pose.
struct FrameRecord {
  int frame = 0;
  double t_s = 0.0;
  std::string file;
  math::Pose world_from_camera;
  std::vector<ObjectPose> objects;
  std::optional<math::PoseRates> camera_rates = std::nullopt;  ///< `poses --derivatives`: the camera's rates
  /// render's ground truth of this frame (docs/ground-truth.md): a JSON object as compact text,
  /// written as the frame's "ground_truth" and read back as it was; empty: none.
  std::string ground_truth = {};
};

/// A whole sequence: the scene it came from, image size in pixels, frames per second,
/// intrinsics (pixels, OpenCV pixel convention) and the frames in output order.
struct PoseSequence {
  /// The scene (or model) file, as a path relative to the folder of the poses file (render's
  /// poses.json, so that a later run into that folder can tell whether it renders the same
  /// scene); empty: not recorded (quatcam's json then has no "scene" key).
  std::string scene;
  int width = 0;
  int height = 0;
  double fps = 0.0;
  camera::Intrinsics intrinsics;  ///< perspective cameras (fx, fy unused when orthographic)
  /// An orthographic camera (camera::Camera) has no pinhole intrinsics: quatcam's json then
  /// writes "projection": "orthographic" with ortho_height_m and cx, cy; nerf and colmap, which
  /// only describe pinhole cameras, refuse it (InputError).
  camera::Projection projection = camera::Projection::perspective;
  double ortho_height_m = 0.0;  ///< orthographic only: metres of world shown vertically
  std::vector<FrameRecord> frames;
  /// render's ground-truth legend (docs/ground-truth.md): a JSON object as compact text, the
  /// top-level "ground_truth"; empty: none.
  std::string ground_truth = {};
};

// Preconditions of every function below (PreconditionError naming the function and the value,
// e.g. "frames[3].world_from_camera.rotation = wxyz(...) has norm 1.1, not within 1e-6 of 1"):
// width, height > 0; fps > 0 and finite; fx, fy > 0 (perspective only) and cx, cy finite; every time, position
// and scale finite; every rotation unit to 1e-6 (math::kUnitTolerance); object names unique
// within a frame. Formats that name files (nerf, colmap) also need a non-empty file name per
// frame; COLMAP reads the name up to the first space, so colmap refuses a name with white space.

/// quatcam's json:
///   {["scene",] "width", "height", "fps", "intrinsics": {"fx", "fy", "cx", "cy"}, "conventions": {...},
///    "frames": [{"frame", "time", "file" (left out where FrameRecord::file is empty: a render
///                without colour frames),
///                "camera": {"position": [x, y, z], "orientation": {"w", "x", "y", "z"},
///                           "camera_to_world": [[4], [4], [4], [4]] (rows)},
///                "objects": {NAME: {"position", "orientation": {"w", "x", "y", "z"},
///                                   "scale": [sx, sy, sz]}}}]}
/// With rates (camera_rates, ObjectPose::rates) the camera and each object also hold, after their
/// pose, "velocity", "acceleration" (world, m/s, m/s²), "angular_velocity_world",
/// "angular_velocity_body", "angular_acceleration_world", "angular_acceleration_body" (rad/s,
/// rad/s²; body = q̄ ω q): each [x, y, z], or null where math::PoseRates' order says the
/// derivative does not exist at that time.
/// Orientations are camera-to-world (object-to-world) in the OpenGL camera frame; intrinsics are
/// quatcam's own (OpenCV pixel convention, not shifted). "conventions" states all this in words.
/// Keys in this order; two-space indentation, arrays of numbers on one line (a matrix row by
/// row); ends with a newline.
std::string to_quatcam_json(const PoseSequence& sequence);

/// Reads quatcam's json back whole, exactly: to_quatcam_json(parse_quatcam_json(text)) == text
/// for every text to_quatcam_json wrote (numbers read as the doubles they were written from;
/// quaternions are checked, never normalised). "camera_to_world" and "conventions" are
/// required but not read (they follow from the rest). `file` names the source in errors.
/// Throws InputError at file:line:column of the offending value: text that is not JSON, a
/// missing or unknown key (with a suggestion), a value of the wrong type, a size, fps or focal
/// length that is not positive, a negative frame index, a frame index given twice, a rotation
/// not unit to 1e-6 (math::kUnitTolerance), an object named twice in a frame.
PoseSequence parse_quatcam_json(std::string_view text, const std::string& file);

/// Why `existing` (a poses file read back) and `run` (a render's new frames) cannot be one
/// sequence, or "" when they can: the first of scene, width, height, fps, projection,
/// ortho_height_m (orthographic only), intrinsics (fx, fy: perspective only; cx, cy), the top-level ground_truth section
/// (render.outputs, …; "ground-truth outputs [\"color\"] there, … now") that differs, or object names (in order) that
/// differ between a frame of `existing` and run's first frame; e.g. "scene 'a.yaml' there,
/// 'b.yaml' now". Values compare exactly (they round-trip exactly).
std::string sequence_mismatch(const PoseSequence& existing, const PoseSequence& run);

/// `run` with the frames of `existing` that run does not hold added, all in increasing frame
/// order: the record of a folder that held `existing` and received `run`. Frames are taken as
/// they are; check sequence_mismatch first.
PoseSequence merged_sequence(const PoseSequence& existing, const PoseSequence& run);

/// parse_quatcam_json of a file's contents. Throws InputError naming the file when it cannot be
/// read, and as parse_quatcam_json.
PoseSequence read_quatcam_json(const std::filesystem::path& path);

/// TUM RGB-D trajectory (https://cvg.cit.tum.de/data/datasets/rgbd-dataset/file_formats): header
/// comment lines ("# ...", stating the frame and the line format), then one line per frame
///   timestamp tx ty tz qx qy qz qw
/// time in seconds, position of the optical centre and orientation of the OpenCV optical frame
/// (x right, y down, z forward) camera-to-world, quaternion in xyzw order (q_cv, see above).
std::string to_tum(const PoseSequence& sequence);

/// KITTI odometry poses (devkit readme, "poses/XX.txt"), and a times file as KITTI's
/// sequences/XX/times.txt:
///   poses_txt: one line per frame, 12 numbers r00 r01 r02 t0 r10 r11 r12 t1 r20 r21 r22 t2: the
///     first three rows of the 4×4 matrix [[R, t], [0, 0, 0, 1]] row-major, camera-to-world of
///     the OpenCV camera frame (x right, y down, z forward, KITTI's camera axes): R = R(q_cv)
///     (see above), t the optical centre. KITTI's world is its first camera's frame; quatcam
///     writes the scene's world instead (no re-basing on the first pose). No comments, no
///     times: KITTI's readers take exactly 12 numbers a line.
///   times_txt: one line per frame, its time in seconds.
struct KittiPoses {
  std::string poses_txt;
  std::string times_txt;
};
KittiPoses to_kitti(const PoseSequence& sequence);

/// transforms.json as instant-ngp and nerfstudio read it:
///   {"camera_angle_x", "camera_angle_y", "fl_x", "fl_y", "cx", "cy", "w", "h",
///    "frames": [{"file_path", "transform_matrix", "frame", "time"}]}
/// camera_angle_x = 2 atan(w / (2 fl_x)), camera_angle_y = 2 atan(h / (2 fl_y)) (radians, full
/// field of view, as instant-ngp's colmap2nerf.py computes them); fl_x = fx, fl_y = fy;
/// cx, cy = quatcam's cx + 0.5, cy + 0.5 (pixel centres at +0.5, see above);
/// transform_matrix = camera-to-world 4×4 rows in the OpenGL camera frame (nerfstudio's
/// documented camera convention, docs.nerf.studio quickstart/data_conventions; the original
/// NeRF's); file_path = FrameRecord::file as given (relative to the transforms.json folder).
/// "frame" and "time" (quatcam's index and seconds) are extra keys both readers ignore.
std::string to_nerf_transforms(const PoseSequence& sequence);

/// What a nerfstudio dataset's transforms.json adds to the above (render --layout nerfstudio):
/// with camera_model, "camera_model" and the distortion "k1", "k2", "p1", "p2" (all 0: quatcam's
/// pinhole has none) follow "h" (nerfstudio reads camera_model OPENCV as a pinhole with those
/// coefficients); frame_keys[k] (when not empty) holds string keys written after frame k's
/// "file_path", e.g. {"depth_file_path", "depth/frame_0000.png"}, in the order given.
struct NerfExtras {
  std::optional<std::string> camera_model;
  std::vector<std::vector<std::pair<std::string, std::string>>> frame_keys;
};
/// to_nerf_transforms with `extras`. Throws PreconditionError as above, and when frame_keys is
/// neither empty nor one entry per frame.
std::string to_nerf_transforms(const PoseSequence& sequence, const NerfExtras& extras);

/// COLMAP text model (https://colmap.github.io/format.html), the three files of a sparse model
/// folder, each with COLMAP's own header comments:
///   cameras.txt: one PINHOLE camera "1 PINHOLE WIDTH HEIGHT fx fy cx+0.5 cy+0.5";
///   images.txt: per frame "IMAGE_ID QW QX QY QZ TX TY TZ 1 NAME" then an empty POINTS2D line;
///     IMAGE_ID = quatcam's frame index + 1 (COLMAP ids need not be contiguous, and start at
///     1); NAME = FrameRecord::file; the pose is world-to-camera of the OpenCV frame
///     (q = conj(q_cv), t = −R_cvᵀ c), quaternion w first, Hamilton. Header comment lines,
///     all before the first image, state the frame and pose conventions and each image's
///     frame index and time (comments between an image line and its points line would break
///     COLMAP's reader);
///   points3D.txt: the header only, no points.
struct ColmapModel {
  std::string cameras_txt;
  std::string images_txt;
  std::string points3d_txt;
};
ColmapModel to_colmap(const PoseSequence& sequence);

}  // namespace quatcam::poses
