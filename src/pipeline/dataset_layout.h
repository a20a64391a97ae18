#pragma once
// `render --layout L`: the folders and index files that dataset tools read, written from the
// frames' poses (poses::PoseSequence, what poses.json holds), the files written per frame and
// output kind, and the camera's IMU (docs/datasets.md has the exact conventions):
//   euroc       mav0/cam0/data/<ns>.png, mav0/cam0/data.csv, mav0/cam0/sensor.yaml,
//               mav0/state_groundtruth_estimate0/data.csv, and with a camera imu
//               mav0/imu0/data.csv, mav0/imu0/sensor.yaml (EuRoC MAV / ASL dataset format);
//   tum-rgbd    rgb/<t>.png, rgb.txt, groundtruth.txt (poses::to_tum), and depth/<t>.png,
//               depth.txt where depth files are written (TUM RGB-D's file formats);
//   nerfstudio  images/frame_NNNN.png, transforms.json (poses::to_nerf_transforms with
//               camera_model OPENCV, and depth_file_path / mask_path where written);
//   bop         <scene>/rgb/<im>.png, depth/, mask/, mask_visib/, scene_camera.json,
//               scene_gt.json, scene_gt_info.json (pipeline/bop_layout.h: the BOP toolkit's format).
// Pure functions from data to (path, text) pairs; the render job writes them atomically.

#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/imu_record.h"
#include "poses/pose_formats.h"
#include "scene/scene.h"

namespace quatcam::pipeline {

enum class Layout { euroc, tum_rgbd, nerfstudio, bop };

/// "euroc", "tum-rgbd", "nerfstudio", "bop" and back (nullopt for another name).
std::string_view to_string(Layout layout);
std::optional<Layout> layout_named(std::string_view name);
/// The names, for --layout's check and messages.
const std::vector<std::string>& layout_names();

/// A frame's files, relative to the dataset folder, per output kind ("color", and the
/// ground-truth kinds of render.outputs: "depth", "instance", …), as written.
using FrameFiles = std::map<std::string, std::string>;

/// Where `kind` of frame `frame` (shown at t_s, of a timeline of frame_count frames) goes,
/// relative to the dataset folder, with `extension` (".png"):
///   euroc       color  mav0/cam0/data/<ns>.png     depth  mav0/depth0/data/<ns>.png
///               (<ns> = round(t_s · 1e9), EuRoC's names; depth0 is quatcam's, not EuRoC's)
///   tum-rgbd    color  rgb/<t>.png                 depth  depth/<t>.png
///               (<t> = t_s in seconds with 6 decimals, TUM's names)
///   nerfstudio  color  images/frame_NNNN.png       depth  depth/frame_NNNN.png
///               mask   masks/frame_NNNN.png     (NNNN = scene::frame_file_name's number)
///   bop         color  <scene>/rgb/<im>.png        depth  <scene>/depth/<im>.png
///               (<scene> = bop_scene with 6 digits, <im> = frame with 6 digits: BOP's names)
/// Throws InputError naming the layout and the kinds it holds for another kind.
/// `camera` k > 0 (the k-th camera of a rig, euroc only): mav0/cam<k>/, mav0/depth<k>/.
std::string layout_file(Layout layout, std::string_view kind, int frame, double t_s, int frame_count,
                        std::string_view extension = ".png", int camera = 0, int bop_scene = 0);

/// Where ground-truth file `kind` of a frame goes (pipeline::ground_truth_kinds: "depth.png",
/// "normal.exr", …): the layout's depth picture for "depth.png" (layout_file's "depth"), and
/// beside the frame's colour file for the others, named as it is with `.png` → `.<kind>`
/// (mav0/cam0/data/<ns>.normal.png).
std::filesystem::path layout_ground_truth_file(Layout layout, std::string_view kind, int frame, double t_s,
                                               int frame_count, int camera = 0, int bop_scene = 0);

/// The depth scale of the tum-rgbd layout's depth pictures: TUM RGB-D's 5000 per metre.
inline constexpr double kTumDepthScale = 5000.0;

/// One file of a dataset: its path relative to the dataset folder and its whole text.
struct LayoutFile {
  std::filesystem::path path;
  std::string text;
};

/// What the index files are made of. `poses` is the folder's record (every frame in it, in
/// frame order, FrameRecord::file the colour file), `files[k]` the files of poses.frames[k]
/// (at least "color"); `imu` the camera's IMU over the timeline, when the camera has one.
/// The EuRoC ground truth needs the camera's rates: `scene` gives them (scene::poses_at).
struct LayoutInput {
  const scene::Scene* scene = nullptr;
  const poses::PoseSequence* poses = nullptr;
  std::vector<FrameFiles> files;
  const ImuRecord* imu = nullptr;
  /// One camera of a rig (euroc only; pipeline/rig_render.h): the files of mav0/cam<index>/
  /// (and mav0/depth<index>/) alone, T_BS from body_from_camera; the rig's run writes the body's
  /// files (euroc_body_files).
  struct RigCamera {
    int index = 0;
    std::string name;
    math::Pose body_from_camera;  ///< quatcam's (OpenGL) camera axes
  };
  std::optional<RigCamera> rig_camera;
  int bop_scene_id = 0;  ///< bop: the scene's folder (--bop-scene-id)
};

/// The body's files of the euroc layout: mav0/imu0/ (with `imu`) and
/// mav0/state_groundtruth_estimate0/data.csv, the body's pose at the IMU's samples, or at the
/// frames of `poses` (the body's own poses, `scene` the body's scene) without an IMU.
std::vector<LayoutFile> euroc_body_files(const LayoutInput& input);

/// The index files of `layout` (not the frames themselves), in a fixed order.
/// Throws PreconditionError when files.size() differs from poses->frames.size() or a frame has
/// no "color"; InputError for a camera that the layout cannot describe (orthographic).
std::vector<LayoutFile> layout_index_files(Layout layout, const LayoutInput& input);

}  // namespace quatcam::pipeline
