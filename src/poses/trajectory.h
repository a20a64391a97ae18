#pragma once
// Recorded trajectories: the poses of a camera or an object read from a file that another tool
// wrote (TUM RGB-D, KITTI odometry, a COLMAP text model's images.txt, a nerfstudio
// camera_path.json, a CSV with a header such as EuRoC's ground truth), as samples in time that
// a scene interpolates (linear position, slerp rotation; see motion_parse.cpp).
//
// Every reader returns the same thing: times in seconds on the scene's clock and poses in
// quatcam's frame. For a camera that is world_from_camera of the OpenGL camera frame (looks
// along −Z, +Y up, +X right; camera-to-world, CONVENTIONS); for an object it is
// world_from_object, and the file's body frame is the object's own frame (no axes are turned:
// camera axes are a camera's business).
//
// The conversions, in the order they are applied to a pose P of the file:
//   1. direction: camera_to_world keeps P; world_to_camera inverts it, world_from_file_camera =
//      P⁻¹ (rotation q̄, translation −(q̄ t q));
//   2. camera axes (cameras only): opengl keeps the pose; opencv (x right, y down, z forward,
//      the OpenGL frame turned 180° about X) turns it back into the OpenGL frame,
//      world_from_gl = world_from_cv ⊗ cv_from_gl with cv_from_gl = wxyz(0, −1, 0, 0), i.e.
//      q_gl = (x, −w, −z, y) for q_cv = (w, x, y, z): exact, a permutation with signs
//      (the inverse of pose_formats.h's q_cv = q_gl ⊗ (0, 1, 0, 0));
//   3. time: t_scene = time_scale · t_file + time_offset, t_file in seconds (after time_unit).
//
// What each format fixes (a scene key that would restate or contradict it is an error):
//   tum         "timestamp tx ty tz qx qy qz qw" a line, '#' comment lines and blank lines
//               skipped; seconds; camera-to-world of the camera's optical frame = OpenCV axes
//               (the TUM RGB-D benchmark's definition, and what `quatcam poses --format tum`
//               writes); quaternion xyzw.
//   kitti       12 numbers a line, the rows of the 3×4 matrix [R | t] row-major: the pose of the
//               camera in the world (KITTI odometry: camera i in the frame of camera 0), i.e.
//               camera-to-world, OpenCV camera axes (KITTI's cameras: x right, y down, z
//               forward). R must be a rotation (orthonormal to 1e-3, det +1); blank and '#'
//               lines are skipped (KITTI has none; numpy-based tools allow them). No times in the
//               file: exactly one of `times` (a file of one time in seconds a line, KITTI's
//               times.txt, as many as poses) and `rate` (Hz: sample i at i / rate).
//   colmap      images.txt of a text model: "IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME", then
//               one POINTS2D line (x y point3d_id triples, may be empty) per image, '#' comment
//               lines before an image line; world-to-camera of the OpenCV camera frame,
//               quaternion wxyz (Hamilton). No times: `rate` is required and image IMAGE_ID is at
//               (IMAGE_ID − 1) / rate (what `quatcam poses --format colmap` writes: IMAGE_ID =
//               frame + 1); samples are ordered by IMAGE_ID. cameras.txt is not read.
//   nerfstudio  camera_path.json as nerfstudio's viewer writes and `ns-render camera-path` reads
//               it (nerfstudio/cameras/camera_paths.py get_path_from_json, scripts/render.py):
//               "camera_path": [{"camera_to_world": 16 numbers, the 4×4 matrix row-major, ...}],
//               "seconds": the video length; camera-to-world, OpenGL camera axes (nerfstudio's
//               convention); frame i of N at i / (N / seconds) (render.py's fps = N / seconds).
//               "render_width", "render_height" must be positive integers and each "fov" (the
//               vertical field of view in degrees) in (0, 180) where present; they are
//               checked, not applied: the scene's camera keeps its own intrinsics. "render_time"
//               (a dynamic scene's normalised time) is not read. The last row of each matrix
//               must be (0, 0, 0, 1) to 1e-6 and R a rotation to 1e-3.
//   csv         comma-separated; the first line that is not blank is a header naming the
//               columns (a leading '#' and a unit in brackets, "#timestamp [ns]", are not part
//               of the name); every data line has as many fields as the header (blank and '#'
//               lines after the header are skipped). The scene gives
//               `columns` (role → header name) or the header implies them by name (case-blind):
//               t: timestamp | time | t; x: x | tx | px | p_x | pos_x | position_x | p_RS_R_x
//               (y, z alike); qw: qw | q_w | quat_w | orientation_w | q_RS_w (qx, qy, qz alike).
//               A role that no name or two names fit is an error (give `columns`). EuRoC's
//               state_groundtruth_estimate0/data.csv is implied whole. The quaternion order is
//               never an issue: each part has a named column. `direction` is required, and for
//               cameras `camera_axes`; `time_unit` is required unless the time column's header
//               gives one ([s], [ms], [us], [ns]), and must agree with it when both are given.
//
// Numbers: every field must be a whole finite number (std::from_chars, so the shortest
// round-trip decimals that quatcam writes read back as the same doubles). A quaternion whose
// norm is within 1e-3 of 1 (math::kInputUnitTolerance: TUM RGB-D prints 4 decimals) is
// normalised (math::normalized_within), a rotation matrix within 1e-3 of orthonormal is
// projected to the nearest rotation (math::rotation_within), each noted in
// Trajectory::normalisations; farther off, zero or non-finite is an error naming the value, its
// norm and where it is. Times must increase
// strictly after the mapping (time_scale > 0 keeps the order of the file).
//
// Errors: InputError with file:line:column of the trajectory file (the field's column) for a
// malformed line, a bad number, a non-unit quaternion, a matrix that is no rotation, a time out
// of order; the nerfstudio reader's locations come from the JSON text itself (parsed with
// yaml-cpp, whose marks carry line and column). A file that cannot be read is reported at the
// place of the scene that names it (`given_at`), or as the path alone.

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "base/error.h"
#include "math/pose.h"
#include "math/quaternion.h"

namespace quatcam::poses {

enum class TrajectoryFormat { tum, kitti, colmap, nerfstudio, csv };
enum class CameraAxes { opengl, opencv };
enum class PoseDirection { camera_to_world, world_to_camera };
enum class TimeUnit { s, ms, us, ns };
/// Whose poses the file holds: a camera's get the axes conversion, an object's do not.
enum class TrajectoryRole { camera, object };

/// "tum", "kitti", "colmap", "nerfstudio", "csv" and back (nullopt for another name).
std::string_view to_string(TrajectoryFormat format);
std::optional<TrajectoryFormat> trajectory_format_named(std::string_view name);
/// The names of the formats, for suggestions: {"tum", "kitti", "colmap", "nerfstudio", "csv"}.
const std::vector<std::string_view>& trajectory_format_names();

/// The scene's convention keys (`camera_axes`, `direction`, `quaternion_order`, `time_unit`,
/// `rate`, `times`, `columns`): empty when `format` leaves `key` open for `role`, else why the
/// key may not be given, e.g. "tum fixes the camera axes: the optical frame, OpenCV axes (x
/// right, y down, z forward)". An unknown key gives an empty string (the caller's key check
/// reports it).
std::string fixed_by_format(TrajectoryFormat format, std::string_view key, TrajectoryRole role);

/// CSV columns by header name (the name without '#' and unit, or the whole header field);
/// an empty name is implied by the header (see above).
struct CsvColumns {
  std::string t, x, y, z, qw, qx, qy, qz;
};

/// Where a trajectory comes from and what the scene says of its conventions. Keys that the
/// format fixes stay empty (fixed_by_format); read_trajectory throws PreconditionError when one
/// is set, and InputError (at `given_at`) when one the format needs is missing.
struct TrajectoryOptions {
  TrajectoryFormat format = TrajectoryFormat::tum;
  TrajectoryRole role = TrajectoryRole::camera;
  double time_offset_s = 0.0;  ///< seconds added after scaling; finite
  double time_scale = 1.0;     ///< > 0 and finite
  std::optional<CameraAxes> camera_axes;
  std::optional<PoseDirection> direction;
  std::optional<TimeUnit> time_unit;
  std::optional<double> rate_hz;                    ///< > 0 and finite
  std::optional<std::filesystem::path> times_file;  ///< kitti
  CsvColumns columns;
  SourceLoc given_at;        ///< where the scene names the trajectory (errors of the whole)
  SourceLoc times_given_at;  ///< where the scene names the times file
};

/// One pose of the file: time on the scene's clock (seconds), the pose in quatcam's frame (see
/// above: world_from_camera of the OpenGL camera frame, or world_from_object) and the place of
/// the file it came from (the line; column 1).
struct TrajectorySample {
  double t_s = 0.0;
  math::Pose pose;
  SourceLoc loc;
};

/// The samples in increasing time (at least one).
struct Trajectory {
  TrajectoryFormat format = TrajectoryFormat::tum;
  std::string file;
  std::vector<TrajectorySample> samples;
  math::NormalisationReport normalisations;  ///< what the input rule corrected, for --verbose
};

/// Reads `text` as the trajectory `file` (the name for errors) in `options.format`; a KITTI
/// times file is read from options.times_file. Throws InputError as described above (also for a
/// file without any pose), PreconditionError for options that break the struct's contract.
Trajectory parse_trajectory(std::string_view text, const std::string& file,
                            const TrajectoryOptions& options);

/// True when the first line of `text` that is not blank or a '#' comment has the 10 fields of a
/// COLMAP image line ("IMAGE_ID QW QX QY QZ TX TY TZ CAMERA_ID NAME"): a TUM line has 8, a
/// KITTI line 12, and a JSON file starts with '{'. Content, not the file's name, decides.
bool looks_like_colmap_images(std::string_view text);

/// parse_trajectory of a file's contents. Throws InputError at options.given_at (or naming the
/// path) when it cannot be read, and as parse_trajectory.
Trajectory read_trajectory(const std::filesystem::path& path, const TrajectoryOptions& options);

}  // namespace quatcam::poses
