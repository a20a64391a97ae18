// `quatcam poses SCENE`: every frame's camera and object poses, without rendering.

#include <fmt/format.h>

#include <optional>

#include "anim/timeline.h"
#include "base/atomic_file.h"
#include "base/error.h"
#include "cli/commands.h"
#include "pipeline/frame_range.h"
#include "poses/pose_formats.h"
#include "scene/pose_sequence.h"
#include "scene/scene.h"

namespace quatcam::cli {
namespace {

struct PosesOptions {
  std::string scene_file;
  std::string format = "json";
  std::optional<std::string> output;
  std::optional<std::string> times;  // kitti: the times file
  std::optional<std::string> frames;
  std::optional<int> width;
  std::optional<int> height;
};

void emit(const std::optional<std::string>& output, const std::string& text) {
  if (output) {
    base::write_file_atomic(*output, text);
    fmt::print("{}\n", *output);
  } else {
    fmt::print("{}", text);
  }
}

int run_poses(const PosesOptions& options, bool verbose) {
  if (options.times && options.format != "kitti") {
    throw InputError(fmt::format("--times writes KITTI's times file; it goes with --format kitti, not {}", options.format));
  }
  const scene::Scene scene = scene::load_scene(options.scene_file);
  if (verbose && !scene.normalisations.empty()) fmt::print(stderr, "quatcam: {}\n", math::to_string(scene.normalisations));
  const int width = options.width.value_or(scene.render.width);
  const int height = options.height.value_or(scene.render.height);
  if (width < 1 || height < 1) throw InputError(fmt::format("image size {}x{} must be at least 1x1", width, height));
  const anim::Timeline timeline = scene::timeline(scene);
  const anim::FrameRange range = pipeline::selected_frames(options.frames, timeline.frame_count);
  const poses::PoseSequence poses = scene::pose_sequence(scene, timeline, range, width, height);

  if (options.format == "json") {
    emit(options.output, poses::to_quatcam_json(poses));
  } else if (options.format == "tum") {
    emit(options.output, poses::to_tum(poses));
  } else if (options.format == "kitti") {
    const poses::KittiPoses kitti = poses::to_kitti(poses);
    // The times file's path is printed only beside the poses file's: poses on stdout stay pure.
    if (options.times) {
      base::write_file_atomic(*options.times, kitti.times_txt);
      if (options.output) fmt::print("{}\n", *options.times);
    }
    emit(options.output, kitti.poses_txt);
  } else {
    if (!options.output) {
      throw InputError(fmt::format("--format {} writes a folder: give it with -o DIR", options.format));
    }
    const std::filesystem::path dir = base::prepare_output_folder(*options.output);
    if (options.format == "nerf") {
      emit((dir / "transforms.json").string(), poses::to_nerf_transforms(poses));
    } else {
      const poses::ColmapModel model = poses::to_colmap(poses);
      emit((dir / "cameras.txt").string(), model.cameras_txt);
      emit((dir / "images.txt").string(), model.images_txt);
      emit((dir / "points3D.txt").string(), model.points3d_txt);
    }
  }
  return 0;
}

}  // namespace

void add_poses_command(CLI::App& app, const GlobalFlags& flags, int& exit_code) {
  auto options = std::make_shared<PosesOptions>();
  CLI::App* cmd = app.add_subcommand(
      "poses",
      "Compute every frame's poses without rendering. json, tum and kitti go to stdout (or -o FILE); "
      "nerf (transforms.json) and colmap (cameras.txt, images.txt, points3D.txt) into -o DIR.");
  cmd->add_option("scene", options->scene_file, "Scene file (YAML or JSON)")->required();
  cmd->add_option("--format", options->format,
                  "json: quatcam's (camera-to-world, OpenGL camera axes, wxyz); tum: TUM RGB-D "
                  "(camera-to-world of the OpenCV optical frame, qx qy qz qw); kitti: KITTI odometry "
                  "(camera-to-world 3x4 rows of the OpenCV camera frame, 12 numbers a line); nerf: instant-ngp / "
                  "nerfstudio transforms.json (OpenGL axes); colmap: text model (world-to-camera, "
                  "OpenCV axes, QW QX QY QZ)")
      ->check(CLI::IsMember({"json", "tum", "kitti", "nerf", "colmap"}))
      ->default_str("json");
  cmd->add_option("-o,--output", options->output, "Output file (json, tum, kitti) or folder (nerf, colmap)");
  cmd->add_option("--times", options->times, "kitti: also write KITTI's times file (one time in seconds per frame) here");
  cmd->add_option("--frames", options->frames, "Frames A:B (end exclusive; A:, :B and A work too)");
  cmd->add_option("--width", options->width, "Image width for the intrinsics (default render.width)");
  cmd->add_option("--height", options->height, "Image height for the intrinsics (default render.height)");
  cmd->callback([options, &flags, &exit_code] { exit_code = run_poses(*options, flags.verbose); });
}

}  // namespace quatcam::cli
