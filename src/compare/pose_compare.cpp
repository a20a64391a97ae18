#include "compare/pose_compare.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "base/error.h"
#include "math/quaternion.h"
#include "math/rotation.h"
#include "poses/trajectory.h"

namespace quatcam::compare {
namespace {

double rad_to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

std::string number(double value) { return fmt::format("{:.6g}", value); }

}  // namespace

void validate(const PoseCompareOptions& options) {
  // Written as !(in range) so that NaN is refused too.
  if (!(std::isfinite(options.max_position_error) && options.max_position_error >= 0.0))
    throw InputError(fmt::format("max position error {} must be finite and >= 0",
                                 options.max_position_error));
  if (!(options.max_angle_rad >= 0.0 && options.max_angle_rad <= std::numbers::pi))
    throw InputError(fmt::format("max angle {} deg must be in [0, 180]",
                                 rad_to_deg(options.max_angle_rad)));
}

PoseComparison compare_camera_paths(const poses::CameraPath& actual, const poses::CameraPath& expected,
                                    const PoseCompareOptions& options) {
  try {
    validate(options);
  } catch (const InputError& e) {
    throw PreconditionError("compare_camera_paths", e.message());
  }
  PoseComparison out;
  out.actual_count = actual.samples.size();
  out.expected_count = expected.samples.size();
  out.count_mismatch = out.actual_count != out.expected_count;
  bool all = !out.count_mismatch;
  const std::size_t n = std::min(out.actual_count, out.expected_count);
  for (std::size_t i = 0; i < n; ++i) {
    const poses::CameraSample& a = actual.samples[i];
    const poses::CameraSample& b = expected.samples[i];
    FramePoseError f;
    f.frame = a.frame;
    f.time_s = a.time_s;
    f.expected_time_s = b.time_s;
    f.time_mismatch = std::abs(a.time_s - b.time_s) > kPoseTimeTolerance;
    f.position_error =
        (a.world_from_camera.translation - b.world_from_camera.translation).norm();
    f.angle_rad = math::angular_distance(a.world_from_camera.rotation, b.world_from_camera.rotation);
    f.passed = !f.time_mismatch && f.position_error <= options.max_position_error &&
               f.angle_rad <= options.max_angle_rad;
    out.max_position_error = std::max(out.max_position_error, f.position_error);
    out.max_angle_rad = std::max(out.max_angle_rad, f.angle_rad);
    all = all && f.passed;
    out.frames.push_back(f);
  }
  out.passed = all;
  return out;
}

std::string to_string(const FramePoseError& f) {
  const std::string time = f.time_mismatch ? fmt::format("t {} s vs {} s", number(f.time_s),
                                                         number(f.expected_time_s))
                                           : fmt::format("t {} s", number(f.time_s));
  return fmt::format("frame {} ({}): position error {} m, angle {} deg: {}", f.frame, time,
                     number(f.position_error), number(rad_to_deg(f.angle_rad)),
                     f.passed ? "passed" : "failed");
}

std::string to_string(const PoseComparison& c) {
  const std::string count =
      c.count_mismatch ? fmt::format("{} frames in actual, {} in expected", c.actual_count,
                                     c.expected_count)
                       : fmt::format("{} frames", c.actual_count);
  return fmt::format("poses: {}, max position error {} m, max angle {} deg: {}", count,
                     number(c.max_position_error), number(rad_to_deg(c.max_angle_rad)),
                     c.passed ? "passed" : "failed");
}

}  // namespace quatcam::compare
