#pragma once
// Pose goldens: two camera paths (poses/camera_path.h reads them from json or TUM files)
// compared frame by frame. Pixels drift with Mesa versions; poses do not, so a test can pin
// a camera path exactly.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "math/pose.h"
#include "poses/camera_path.h"

namespace quatcam::compare {

/// Tolerances: a frame passes when its position error <= max_position_error (world units,
/// metres) and its rotation angle <= max_angle_rad. Defaults: exact (0 and 0).
struct PoseCompareOptions {
  double max_position_error = 0.0;
  double max_angle_rad = 0.0;
};

/// Throws InputError naming the value unless max_position_error is finite and >= 0 and
/// max_angle_rad is in [0, π] (NaN refused). `max_angle_rad` is named in degrees in the
/// message, as the command line takes it.
void validate(const PoseCompareOptions& options);

/// One frame of a comparison (the i-th pose of each file, paired in order).
struct FramePoseError {
  int frame = 0;                ///< the actual file's frame index
  double time_s = 0.0;          ///< actual
  double expected_time_s = 0.0;
  bool time_mismatch = false;   ///< |time_s − expected_time_s| > kPoseTimeTolerance
  double position_error = 0.0;  ///< |c_actual − c_expected|, world units
  double angle_rad = 0.0;       ///< math::angular_distance of the two orientations
  bool passed = false;
};

/// Times written by quatcam round-trip exactly; 1e-9 s only forgives a file written by hand
/// or another tool with nine decimals.
inline constexpr double kPoseTimeTolerance = 1e-9;

/// Frame-by-frame comparison. With count_mismatch (different numbers of poses) the first
/// min(count) frames are still compared, and passed is false.
struct PoseComparison {
  std::vector<FramePoseError> frames;
  std::size_t actual_count = 0;
  std::size_t expected_count = 0;
  bool count_mismatch = false;
  double max_position_error = 0.0;  ///< over all compared frames
  double max_angle_rad = 0.0;       ///< over all compared frames
  bool passed = false;
};

/// Pairs the i-th sample of each path and judges each pair against `options`: a frame passes
/// when its times agree (kPoseTimeTolerance) and both errors are within tolerance; the whole
/// passes when every frame passes and the counts agree. Two empty paths pass.
/// Throws PreconditionError for options validate() refuses.
PoseComparison compare_camera_paths(const poses::CameraPath& actual, const poses::CameraPath& expected,
                                    const PoseCompareOptions& options);

/// "frame 2 (t 0.5 s): position error 0.001 m, angle 0.5 deg: failed" (times both given when
/// they differ: "t 0.5 s vs 0.6 s"). Numbers with 6 significant digits.
std::string to_string(const FramePoseError& frame);

/// "poses: 4 frames, max position error 0 m, max angle 0 deg: passed"; with a count mismatch
/// "poses: 4 frames in actual, 3 in expected, ...: failed".
std::string to_string(const PoseComparison& comparison);

}  // namespace quatcam::compare
