#include "poses/camera_path.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <cmath>
#include <fstream>
#include <sstream>

#include "base/error.h"
#include "math/quaternion.h"
#include "poses/trajectory.h"

namespace quatcam::poses {
namespace {

using Json = nlohmann::json;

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
  CameraPath path;
  path.format = "json";
  Json doc;
  try {
    doc = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw InputError(SourceLoc{file}, fmt::format("not valid JSON: {}", e.what()));
  }
  const Json& frames = member(doc, "frames", "the pose file", file);
  if (!frames.is_array()) throw InputError(SourceLoc{file}, "\"frames\" must be an array");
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
        math::normalized_within(math::from_wxyz(w, x, y, z), math::kInputUnitTolerance,
                                SourceLoc{file}, &path.normalisations);
    path.samples.push_back(sample);
  }
  return path;
}

// TUM and COLMAP are read by the trajectory reader (one reader per format), which turns their
// OpenCV camera frame (COLMAP: world-to-camera) into world_from_camera of the OpenGL frame.
CameraPath parse_lines(std::string_view text, const std::string& file, TrajectoryFormat format) {
  CameraPath path;
  path.format = std::string(to_string(format));
  TrajectoryOptions options;
  options.format = format;
  options.role = TrajectoryRole::camera;
  if (format == TrajectoryFormat::colmap) {
    // images.txt holds no times and a camera path needs only the order of its images: any
    // rate orders them by IMAGE_ID; the times it gives are dropped.
    options.rate_hz = 1.0;
    path.has_times = false;
  }
  const Trajectory trajectory = parse_trajectory(text, file, options);
  for (const TrajectorySample& s : trajectory.samples) {
    CameraSample sample;
    sample.frame = static_cast<int>(path.samples.size());
    sample.line = s.loc.line;
    sample.time_s = path.has_times ? s.t_s : 0.0;
    sample.world_from_camera = s.pose;
    path.samples.push_back(sample);
  }
  path.normalisations = trajectory.normalisations;
  return path;
}

}  // namespace

CameraPath parse_camera_path(std::string_view text, const std::string& file) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first != std::string_view::npos && text[first] == '{') return parse_json(text, file);
  if (looks_like_colmap_images(text)) return parse_lines(text, file, TrajectoryFormat::colmap);
  return parse_lines(text, file, TrajectoryFormat::tum);
}

CameraPath read_camera_path(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(SourceLoc{path.string()}, "cannot read pose file");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(SourceLoc{path.string()}, "cannot read pose file");
  return parse_camera_path(text.str(), path.string());
}

}  // namespace quatcam::poses
