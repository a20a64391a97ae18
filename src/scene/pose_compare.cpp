#include "scene/pose_compare.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "math/error.h"
#include "math/quaternion.h"
#include "math/rotation.h"
#include "scene/trajectory.h"

namespace quatcam::scene {
namespace {

using Json = nlohmann::json;

double rad_to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

std::string number(double value) { return fmt::format("{:.6g}", value); }

const Json& member(const Json& object, const char* key, const std::string& at,
                   const std::string& file) {
  if (!object.is_object() || !object.contains(key))
    throw InputError(SourceLoc{file}, fmt::format("{} lacks \"{}\"", at, key));
  return object[key];
}

double number_at(const Json& value, const std::string& at, const std::string& file) {
  if (!value.is_number())
    throw InputError(SourceLoc{file}, fmt::format("{} must be a number, not {}", at, value.dump()));
  const double out = value.get<double>();
  if (!std::isfinite(out))
    throw InputError(SourceLoc{file}, fmt::format("{} = {} is not finite", at, out));
  return out;
}

CameraPath parse_json(std::string_view text, const std::string& file) {
  Json doc;
  try {
    doc = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw InputError(SourceLoc{file}, fmt::format("not valid JSON: {}", e.what()));
  }
  const Json& frames = member(doc, "frames", "the pose file", file);
  if (!frames.is_array()) throw InputError(SourceLoc{file}, "\"frames\" must be an array");
  CameraPath path{"json", {}};
  for (std::size_t i = 0; i < frames.size(); ++i) {
    const std::string at = fmt::format("frames[{}]", i);
    const Json& frame = frames[i];
    CameraSample sample;
    const Json& index = member(frame, "frame", at, file);
    if (!index.is_number_integer())
      throw InputError(SourceLoc{file}, fmt::format("{}.frame must be an integer", at));
    sample.frame = index.get<int>();
    sample.time_s = number_at(member(frame, "time", at, file), at + ".time", file);
    const Json& camera = member(frame, "camera", at, file);
    const Json& position = member(camera, "position", at + ".camera", file);
    if (!position.is_array() || position.size() != 3)
      throw InputError(SourceLoc{file}, fmt::format("{}.camera.position must be [x, y, z]", at));
    for (int k = 0; k < 3; ++k)
      sample.world_from_camera.translation[k] =
          number_at(position[static_cast<std::size_t>(k)],
                    fmt::format("{}.camera.position[{}]", at, k), file);
    const Json& q = member(camera, "orientation", at + ".camera", file);
    const std::string q_at = at + ".camera.orientation";
    const double w = number_at(member(q, "w", q_at, file), q_at + ".w", file);
    const double x = number_at(member(q, "x", q_at, file), q_at + ".x", file);
    const double y = number_at(member(q, "y", q_at, file), q_at + ".y", file);
    const double z = number_at(member(q, "z", q_at, file), q_at + ".z", file);
    sample.world_from_camera.rotation =
        math::normalized_within(math::from_wxyz(w, x, y, z), math::kUnitTolerance,
                                SourceLoc{file});
    path.samples.push_back(sample);
  }
  return path;
}

// TUM is read by the trajectory reader (one reader per format): camera-to-world of the OpenCV
// optical frame, xyzw, turned into the OpenGL camera frame there.
CameraPath parse_tum(std::string_view text, const std::string& file) {
  CameraPath path{"tum", {}};
  TrajectoryOptions options;
  options.format = TrajectoryFormat::tum;
  options.role = TrajectoryRole::camera;
  for (const TrajectorySample& s : parse_trajectory(text, file, options).samples) {
    CameraSample sample;
    sample.frame = static_cast<int>(path.samples.size());
    sample.line = s.loc.line;
    sample.time_s = s.t_s;
    sample.world_from_camera = s.pose;
    path.samples.push_back(sample);
  }
  return path;
}

}  // namespace

CameraPath parse_camera_path(std::string_view text, const std::string& file) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && text[first] == '{') return parse_json(text, file);
  return parse_tum(text, file);
}

CameraPath read_camera_path(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path.string()}, "cannot read pose file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(SourceLoc{path.string()}, "cannot read pose file");
  return parse_camera_path(text.str(), path.string());
}

void validate(const PoseCompareOptions& options) {
  // Written as !(in range) so that NaN is refused too.
  if (!(std::isfinite(options.max_position_error) && options.max_position_error >= 0.0))
    throw InputError(fmt::format("max position error {} must be finite and >= 0",
                                 options.max_position_error));
  if (!(options.max_angle_rad >= 0.0 && options.max_angle_rad <= std::numbers::pi))
    throw InputError(fmt::format("max angle {} deg must be in [0, 180]",
                                 rad_to_deg(options.max_angle_rad)));
}

PoseComparison compare_camera_paths(const CameraPath& actual, const CameraPath& expected,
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
    const CameraSample& a = actual.samples[i];
    const CameraSample& b = expected.samples[i];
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

}  // namespace quatcam::scene
