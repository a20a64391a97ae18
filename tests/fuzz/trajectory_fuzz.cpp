// Fuzz target: every trajectory reader of poses/ (TUM, KITTI, COLMAP, nerfstudio, CSV through
// parse_trajectory, for a camera and an object), the camera-path reader (poses.json or TUM) and
// the poses.json reader. The first byte picks the reader and the options, the rest is the text.
#include <string>

#include "fuzz_support.h"
#include "poses/camera_path.h"
#include "poses/pose_formats.h"
#include "poses/trajectory.h"

namespace {

using namespace quatcam;

/// Options the format leaves open, set (those it fixes stay empty, as the scene requires).
poses::TrajectoryOptions options_for(poses::TrajectoryFormat format, poses::TrajectoryRole role, std::uint8_t bits) {
  poses::TrajectoryOptions options;
  options.format = format;
  options.role = role;
  const auto open = [&](std::string_view key) { return poses::fixed_by_format(format, key, role).empty(); };
  if (open("camera_axes")) options.camera_axes = bits & 1 ? poses::CameraAxes::opencv : poses::CameraAxes::opengl;
  if (open("direction"))
    options.direction = bits & 2 ? poses::PoseDirection::world_to_camera : poses::PoseDirection::camera_to_world;
  if (open("time_unit") && (bits & 4)) options.time_unit = poses::TimeUnit::ns;
  if (open("rate")) options.rate_hz = 20.0;
  return options;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::uint8_t pick = data[0];
  const std::string_view text = fuzz::as_text(data + 1, size - 1);
  const std::string file = "fuzz.txt";
  switch (pick % 7) {
    case 5: fuzz::expect_answer([&] { poses::parse_camera_path(text, file); }); break;
    case 6: fuzz::expect_answer([&] { poses::parse_quatcam_json(text, file); }); break;
    default: {
      const auto format = static_cast<poses::TrajectoryFormat>(pick % 7);
      const auto role = (pick >> 3) & 1 ? poses::TrajectoryRole::object : poses::TrajectoryRole::camera;
      const poses::TrajectoryOptions options = options_for(format, role, static_cast<std::uint8_t>(pick >> 4));
      fuzz::expect_answer([&] { poses::parse_trajectory(text, file, options); });
    }
  }
  return 0;
}
