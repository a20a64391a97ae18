#pragma once
// Camera paths read back from the pose files that `quatcam poses` writes (quatcam's json,
// TUM or COLMAP's images.txt, see pose_formats.h), for pose goldens and convention cards.
//
// Both formats are read into one frame: world_from_camera of the OpenGL camera frame
// (looks along −Z, +Y up; camera-to-world). TUM holds the OpenCV optical frame, so its
// q_cv is turned back: q_gl = q_cv ⊗ conj(gl_from_cv) = q_cv ⊗ wxyz(0, −1, 0, 0) (exact, a
// permutation with signs); a json file and a TUM file of the same path therefore read equal.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "math/pose.h"
#include "math/quaternion.h"

namespace quatcam::poses {

/// One camera pose read back: frame index (json "frame"; TUM: the line's position among the
/// pose lines, from 0; COLMAP: the image's position in IMAGE_ID order, from 0), time in seconds
/// (0 where the file holds none: see CameraPath::has_times), world_from_camera (OpenGL camera
/// frame) and the line of the file it came from (TUM, COLMAP; 0 for json, which nlohmann reads
/// without lines).
struct CameraSample {
  int frame = 0;
  double time_s = 0.0;
  math::Pose world_from_camera;
  int line = 0;
};

/// A camera path and the format it was read from ("json", "tum" or "colmap").
struct CameraPath {
  std::string format;
  std::vector<CameraSample> samples;
  bool has_times = true;  ///< false for COLMAP's images.txt, which holds none (time_s is 0)
  math::NormalisationReport normalisations;  ///< what the input rule corrected, for --verbose
};

/// Reads a pose file, its format told by its content: quatcam's json when its first non-blank
/// character is '{'; COLMAP's images.txt when its first data line has the 10 fields of an image
/// line (poses::looks_like_colmap_images; world-to-camera of the OpenCV frame, read by the
/// trajectory reader; no times, so none are asked for); else TUM ("timestamp tx ty tz qx qy
/// qz qw" per line, '#' comment lines and blank lines skipped).
/// Quaternions within 1e-3 of unit length are normalised (math::normalized_within, CONVENTIONS'
/// input rule), farther off is an error. `file` names the source in errors.
/// Throws InputError(file[:line], ...) for text that is not JSON, a json file without
/// "frames" or a frame lacking "frame", "time", "camera.position" or "camera.orientation"
/// {w, x, y, z} (naming the missing key as frames[i].camera.position), and for TUM as the
/// trajectory reader (trajectory.h, which reads it): a line without exactly 8 numbers, a
/// non-finite number, a non-unit quaternion, a time not after the one before, no pose at all;
/// each at file:line:column of the offending field.
CameraPath parse_camera_path(std::string_view text, const std::string& file);

/// parse_camera_path of a file's contents. Throws InputError naming the file when it cannot
/// be read, and as parse_camera_path.
CameraPath read_camera_path(const std::filesystem::path& path);

}  // namespace quatcam::poses
