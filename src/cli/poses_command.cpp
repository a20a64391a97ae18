// `quatcam poses SCENE`: every frame's camera and object poses, without rendering.

#include <fmt/format.h>

#include <filesystem>
#include <optional>
#include <vector>

#include "base/atomic_file.h"
#include "base/error.h"
#include "cli/commands.h"
#include "cli/input_options.h"
#include "math/quaternion.h"
#include "pipeline/poses_merge.h"
#include "pipeline/rig_render.h"
#include "pipeline/scene_input.h"
#include "poses/pose_formats.h"

namespace quatcam::cli {
namespace {

struct PosesOptions : pipeline::InputOptions {
  std::string format = "json";
  std::optional<std::string> output;
  std::optional<std::string> times;  // kitti: the times file
  pipeline::FrameSelection frames;
  std::vector<std::string> merge;  // --merge: poses files to join instead of a scene
  bool derivatives = false;  // json: each pose's velocity, acceleration and angular rates
  std::optional<std::string> rig_camera;  // --rig-camera: one camera of a rig
};

void emit(const std::optional<std::string>& output, const std::string& text) {
  if (output) {
    base::write_file_atomic(*output, text);
    fmt::print("{}\n", *output);
  } else {
    fmt::print("{}", text);
  }
}

/// --merge A B ... -o OUT: the shards' poses files joined into OUT (quatcam's json).
int run_merge(const PosesOptions& options) {
  if (!options.input.empty()) {
    throw InputError(fmt::format("--merge joins poses files; give them after --merge, not the scene '{}'", options.input));
  }
  if (!options.output) throw InputError("--merge writes a poses file: give it with -o FILE (e.g. -o out/poses.json)");
  if (options.format != "json") throw InputError(fmt::format("--merge writes quatcam's json, not --format {}", options.format));
  std::vector<std::filesystem::path> inputs(options.merge.begin(), options.merge.end());
  emit(options.output, poses::to_quatcam_json(pipeline::merge_pose_files(inputs, *options.output)));
  return 0;
}

int run_poses(const PosesOptions& options, bool verbose) {
  if (!options.merge.empty()) return run_merge(options);
  if (options.input.empty()) throw InputError("poses needs a scene or model file (or --merge FILES -o FILE)");
  if (options.times && options.format != "kitti") {
    throw InputError(fmt::format("--times writes KITTI's times file; it goes with --format kitti, not {}", options.format));
  }
  pipeline::PreparedScene prepared = pipeline::prepare_scene(options);
  if (options.rig_camera) {
    const std::size_t index = pipeline::rig_camera_named(prepared.scene, *options.rig_camera, "--rig-camera");
    prepared = pipeline::rig_camera_prepared(prepared, index, options);
  } else if (!prepared.scene.rig.empty()) {
    // The rig's record: the body and every camera (docs/rigs.md).
    if (options.format != "json" || options.derivatives) {
      throw InputError(fmt::format("{} describes one camera, and the scene has a rig of {}; give --rig-camera NAME for "
                                   "one of them, or --format json (without --derivatives) for the rig",
                                   options.derivatives ? "--derivatives" : "--format " + options.format,
                                   prepared.scene.rig.size()));
    }
    emit(options.output, pipeline::rig_poses_json(prepared.scene, "",
                                                  pipeline::rig_pose_records(prepared, options, options.frames)));
    return 0;
  }
  if (verbose && !prepared.scene.normalisations.empty()) fmt::print(stderr, "quatcam: {}\n", math::to_string(prepared.scene.normalisations));
  if (options.derivatives && options.format != "json") {
    throw InputError(fmt::format("--derivatives adds velocities to quatcam's json; it goes with --format json, not {}",
                                 options.format));
  }
  const poses::PoseSequence poses = pipeline::pose_sequence_of(
      prepared, options.frames, options.derivatives ? scene::Derivatives::yes : scene::Derivatives::no);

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
  cmd->add_option("scene", options->input,
                  "Scene file (.yaml, .yml, .json), or a model file posed as `render MODEL` poses it");
  cmd->add_option("--merge", options->merge,
                  "Instead of a scene: join these poses files of `render --shard K/N` (poses.shard-K-of-N.json) "
                  "or of --frames chunks into the poses.json of the whole run, written to -o FILE; the "
                  "files must be of one scene and settings")
      ->expected(1, -1);
  cmd->add_option("--format", options->format,
                  "json: quatcam's (camera-to-world, OpenGL camera axes, wxyz); tum: TUM RGB-D "
                  "(camera-to-world of the OpenCV optical frame, qx qy qz qw); kitti: KITTI odometry "
                  "(camera-to-world 3x4 rows of the OpenCV camera frame, 12 numbers a line); nerf: instant-ngp / "
                  "nerfstudio transforms.json (OpenGL axes); colmap: text model (world-to-camera, "
                  "OpenCV axes, QW QX QY QZ)")
      ->check(CLI::IsMember({"json", "tum", "kitti", "nerf", "colmap"}))
      ->default_str("json");
  cmd->add_option("-o,--output", options->output, "Output file (json, tum, kitti) or folder (nerf, colmap)");
  cmd->add_flag("--derivatives", options->derivatives,
                "json: add each camera's and object's velocity and acceleration (world, m/s, m/s^2) and angular "
                "velocity and acceleration (world and body axes, rad/s, rad/s^2), null where the path has no "
                "derivative at that time (docs/formats.md)");
  cmd->add_option("--rig-camera", options->rig_camera,
                  "A scene with a camera rig (cameras: or camera.stereo): the poses of this camera of it, by name, in "
                  "any --format; without it --format json gives the rig's record (the body and every camera, docs/rigs.md)");
  cmd->add_option("--times", options->times, "kitti: also write KITTI's times file (one time in seconds per frame) here");
  add_frame_options(*cmd, options->frames, "pose");
  // The size and model options of `render`, so that `poses` describes exactly its frames.
  add_size_options(*cmd, *options);
  add_model_options(*cmd, *options);
  cmd->callback([options, &flags, &exit_code] { exit_code = run_poses(*options, flags.verbose); });
}

}  // namespace quatcam::cli
