#pragma once
// Camera rigs (scene::Scene::rig, docs/rigs.md): each camera of the rig rendered as a camera of
// its own (scene::rig_camera_scene), into <out>/<name>/ with its own poses.json — or, with
// --layout euroc, into mav0/cam<k>/ with poses.<name>.json — then the rig's record
// <out>/poses.json: the body's pose and every camera's pose and extrinsics per frame.

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/render_job.h"
#include "pipeline/scene_input.h"
#include "poses/pose_formats.h"
#include "scene/scene.h"

namespace quatcam::pipeline {

/// Camera `index` of prepared's rig as a prepared scene of one camera: rig_camera_scene at the
/// camera's own size (--scale and --samples of `options` apply).
/// Throws InputError for --width or --height (each camera of a rig has its own size).
PreparedScene rig_camera_prepared(const PreparedScene& prepared, std::size_t index, const InputOptions& options);

/// The index of the rig's camera named `name`; InputError naming `option` and the names otherwise.
std::size_t rig_camera_named(const scene::Scene& scene, std::string_view name, std::string_view option);

/// One camera's part of the rig record.
struct RigCameraRecord {
  std::string poses_file;       ///< its own poses file, relative to the rig record; empty: none
  poses::PoseSequence poses;    ///< its frames (FrameRecord::file relative to the rig record)
};

/// The rig record (quatcam-rig json, docs/rigs.md) of the frames of cameras[0] (each other camera
/// must list them too): per frame the body's pose (scene::poses_at of `scene`, the rig's) and each
/// camera's; per camera its name, T_body_camera (quatcam's and OpenCV's axes), size and intrinsics.
/// `scene_path` is the scene file relative to the record. Throws Error when a camera lacks a frame.
std::string rig_poses_json(const scene::Scene& scene, const std::string& scene_path,
                           const std::vector<RigCameraRecord>& cameras);

/// `poses` of a rig with --format json: every camera's poses of the selected frames, in the rig's order.
std::vector<RigCameraRecord> rig_pose_records(const PreparedScene& prepared, const InputOptions& options,
                                              const FrameSelection& frames);

/// run_render_job of a scene with a rig. Refuses (InputError, nothing written) --video, -o a
/// file pattern, --width/--height and the layouts with one camera (tum-rgbd, nerfstudio).
std::vector<std::filesystem::path> run_rig_render_job(const RenderJobOptions& options, PreparedScene prepared,
                                                      const FileWritten& on_file_written);

}  // namespace quatcam::pipeline
