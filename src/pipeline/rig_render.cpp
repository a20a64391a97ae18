#include "pipeline/rig_render.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include <fstream>

#include "anim/timeline.h"
#include "base/atomic_file.h"
#include "base/error.h"
#include "pipeline/dataset_layout.h"
#include "pipeline/frame_range.h"
#include "pipeline/imu_record.h"
#include "pipeline/output_names.h"
#include "pipeline/poses_merge.h"
#include "scene/pose_sequence.h"

namespace quatcam::pipeline {
namespace {

using Json = nlohmann::ordered_json;

Json pose_json(const math::Pose& pose) {
  const Eigen::Vector3d& p = pose.translation;
  const Eigen::Quaterniond& q = pose.rotation;  // named parts, as quatcam's poses.json and scene files
  return Json{{"position", {p.x(), p.y(), p.z()}},
              {"orientation", {{"w", q.w()}, {"x", q.x()}, {"y", q.y()}, {"z", q.z()}}}};
}

/// The -o folder of a rig: a folder, never a file pattern.
std::filesystem::path rig_folder(const RenderJobOptions& options) {
  const OutputNames names = parse_output_names(options.output, options.start_number);
  if (names.pattern) {
    throw InputError(fmt::format("a camera rig renders into a folder per camera: give -o DIR, not the file name '{}'",
                                 options.output));
  }
  return names.folder;
}

/// A file at the rig record's place that is not this scene's rig record is refused (as a
/// camera's run refuses the poses.json of another render), unless --overwrite.
void check_rig_record(const std::filesystem::path& file, const std::string& scene_path, Overwrite overwrite) {
  std::error_code ec;
  if (!std::filesystem::exists(file, ec) || overwrite == Overwrite::everything) return;
  std::string mismatch;
  try {
    std::ifstream in(file, std::ios::binary);
    const Json doc = Json::parse(in);
    if (!doc.is_object() || doc.value("format", "") != "quatcam-rig") {
      mismatch = "it is not a camera rig's record";
    } else if (doc.value("scene", "") != scene_path) {
      mismatch = fmt::format("it is the rig of '{}'", doc.value("scene", ""));
    }
  } catch (const std::exception&) {
    mismatch = "it is not a camera rig's record";
  }
  if (mismatch.empty()) return;
  throw InputError(SourceLoc{file.string()},
                   fmt::format("is where this camera rig's poses.json goes, but {}; render into another folder, or "
                               "give --overwrite to replace it",
                               mismatch));
}

}  // namespace

PreparedScene rig_camera_prepared(const PreparedScene& prepared, std::size_t index, const InputOptions& options) {
  if (options.width || options.height) {
    throw InputError(fmt::format("{} sizes every camera alike, and the cameras of a rig have their own sizes; give "
                                 "width and height in cameras: instead",
                                 options.width ? "--width" : "--height"));
  }
  PreparedScene out{scene::rig_camera_scene(prepared.scene, index), {}};
  out.out = effective_size(out.scene.render, {std::nullopt, std::nullopt, options.samples, options.scale});
  out.scene.render.scale = out.out.scale;
  out.scene.render.dpi = out.out.dpi;
  return out;
}

std::size_t rig_camera_named(const scene::Scene& scene, std::string_view name, std::string_view option) {
  std::string names;
  for (std::size_t i = 0; i < scene.rig.size(); ++i) {
    if (scene.rig[i].name == name) return i;
    names += (i ? ", " : "") + scene.rig[i].name;
  }
  if (scene.rig.empty()) throw InputError(fmt::format("{} picks a camera of a rig; the scene has one camera", option));
  throw InputError(fmt::format("{} {}: the rig has no such camera; expected one of {}", option, name, names));
}

std::string rig_poses_json(const scene::Scene& scene, const std::string& scene_path,
                           const std::vector<RigCameraRecord>& cameras) {
  if (cameras.empty() || cameras.size() != scene.rig.size()) {
    throw PreconditionError("rig_poses_json", fmt::format("{} records for a rig of {}", cameras.size(), scene.rig.size()));
  }
  Json doc;
  doc["format"] = "quatcam-rig";
  if (!scene_path.empty()) doc["scene"] = scene_path;
  doc["fps"] = cameras[0].poses.fps;
  doc["conventions"] = {
      {"poses", "camera-to-world (and body-to-world); quatcam's camera axes: x right, y up, looks along -Z"},
      {"T_body_camera", "the camera's pose in the rig body, quatcam's camera axes"},
      {"T_body_camera_opencv", "the same with the camera's OpenCV axes (x right, y down, z forward)"},
      {"units", "metres, seconds, pixels"}};
  Json cams = Json::array();
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const scene::RigCamera& cam = scene.rig[i];
    const poses::PoseSequence& p = cameras[i].poses;
    Json c{{"name", cam.name}};
    if (!cameras[i].poses_file.empty()) c["poses"] = cameras[i].poses_file;
    c["width"] = p.width;
    c["height"] = p.height;
    c["intrinsics"] = {{"fx", p.intrinsics.fx}, {"fy", p.intrinsics.fy}, {"cx", p.intrinsics.cx}, {"cy", p.intrinsics.cy}};
    c["T_body_camera"] = pose_json(cam.body_from_camera);
    c["T_body_camera_opencv"] = pose_json(cam.body_from_camera * math::Pose{math::gl_from_cv(), Eigen::Vector3d::Zero()});
    cams.push_back(std::move(c));
  }
  doc["cameras"] = std::move(cams);
  Json frames = Json::array();
  for (const poses::FrameRecord& frame : cameras[0].poses.frames) {
    Json f{{"frame", frame.frame}, {"time", frame.t_s}};
    f["body"] = pose_json(scene::poses_at(scene, frame.t_s).world_from_camera);
    Json per = Json::object();
    for (std::size_t i = 0; i < cameras.size(); ++i) {
      const poses::FrameRecord* found = nullptr;
      for (const poses::FrameRecord& other : cameras[i].poses.frames) {
        if (other.frame == frame.frame) found = &other;
      }
      if (!found) {
        throw Error(fmt::format("camera {} of the rig has no frame {} (cameras rendered apart?); render the rig again",
                                scene.rig[i].name, frame.frame));
      }
      Json c = pose_json(found->world_from_camera);
      if (!found->file.empty()) c["file"] = found->file;
      per[scene.rig[i].name] = std::move(c);
    }
    f["cameras"] = std::move(per);
    frames.push_back(std::move(f));
  }
  doc["frames"] = std::move(frames);
  return doc.dump(2) + "\n";
}

std::vector<RigCameraRecord> rig_pose_records(const PreparedScene& prepared, const InputOptions& options,
                                              const FrameSelection& frames) {
  std::vector<RigCameraRecord> out;
  for (std::size_t i = 0; i < prepared.scene.rig.size(); ++i) {
    out.push_back({"", pose_sequence_of(rig_camera_prepared(prepared, i, options), frames)});
  }
  return out;
}

std::vector<std::filesystem::path> run_rig_render_job(const RenderJobOptions& options, PreparedScene prepared,
                                                      const FileWritten& on_file_written) {
  const scene::Scene& scene = prepared.scene;
  // Everything a camera's run would refuse for the rig as a whole, before any camera renders.
  if (options.video) throw InputError("--video makes one video of one camera; a camera rig has several (render the frames, then a video of each camera's folder)");
  if (options.layout && options.layout != Layout::euroc) {
    throw InputError(fmt::format("--layout {} describes one camera, and the scene has a rig of {}; expected --layout "
                                 "euroc (mav0/cam0/, mav0/cam1/, …) or no layout",
                                 to_string(*options.layout), scene.rig.size()));
  }
  const std::filesystem::path folder = rig_folder(options);
  const std::filesystem::path rig_file = folder / poses_file_name(options.frames);
  const std::string scene_path = path_from_folder(scene.file, folder);
  check_rig_record(rig_file, scene_path, options.overwrite);
  std::vector<PreparedScene> cameras;
  for (std::size_t i = 0; i < scene.rig.size(); ++i) cameras.push_back(rig_camera_prepared(prepared, i, options));
  const anim::Timeline timeline = scene::timeline(scene);
  std::optional<ImuRecord> imu;  // the body's, for EuRoC: a path it cannot follow fails before a frame
  if (options.layout == Layout::euroc && scene.camera.imu) imu = imu_record(scene, timeline);

  std::vector<std::filesystem::path> written;
  const FileWritten wrote = [&](const std::filesystem::path& file) {
    written.push_back(file);
    if (on_file_written) on_file_written(file);
  };
  std::vector<RigCameraRecord> records;
  for (std::size_t i = 0; i < cameras.size(); ++i) {
    const std::string& name = scene.rig[i].name;
    RenderJobOptions camera_options = options;
    std::filesystem::path poses_file;
    std::string prefix;  // the camera's files relative to the rig record
    if (options.layout) {
      camera_options.output = folder.string();
      camera_options.rig_camera = RenderJobOptions::RigCameraRun{
          {static_cast<int>(i), name, scene.rig[i].body_from_camera}, fmt::format("poses.{}.json", name)};
      poses_file = folder / camera_options.rig_camera->poses_file;
    } else {
      camera_options.output = (folder / name).string();
      poses_file = folder / name / poses_file_name(options.frames);
      prefix = name + "/";
    }
    run_prepared_render_job(camera_options, std::move(cameras[i]), wrote);
    RigCameraRecord record{path_from_folder(poses_file, folder), poses::read_quatcam_json(poses_file)};
    for (poses::FrameRecord& frame : record.poses.frames)
      if (!frame.file.empty()) frame.file = prefix + frame.file;  // empty: no colour frames
    records.push_back(std::move(record));
  }
  base::write_file_atomic(rig_file, rig_poses_json(scene, scene_path, records));
  wrote(rig_file);
  if (options.layout == Layout::euroc) {
    // The body's files: its IMU and its ground truth (at the IMU's samples, or at the frames).
    poses::PoseSequence body = records[0].poses;
    for (poses::FrameRecord& frame : body.frames) frame.world_from_camera = scene::poses_at(scene, frame.t_s).world_from_camera;
    LayoutInput input;
    input.scene = &scene;
    input.poses = &body;
    input.imu = imu ? &*imu : nullptr;
    for (const LayoutFile& file : euroc_body_files(input)) {
      const std::filesystem::path path = folder / file.path;
      base::prepare_output_folder(path.parent_path().string());
      base::write_file_atomic(path, file.text);
      wrote(path);
    }
  }
  return written;
}

}  // namespace quatcam::pipeline
