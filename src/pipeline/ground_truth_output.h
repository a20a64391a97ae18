#pragma once
// A frame's ground truth (render::GroundTruthImage) into files and into poses.json's
// "ground_truth" sections (docs/ground-truth.md): which files the scene's `render.outputs` ask
// for, their bytes (encoded on the frame writer's threads), and the per-object records.

#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "math/pose.h"
#include "pipeline/frame_writer.h"
#include "render/ground_truth.h"
#include "scene/scene.h"

namespace quatcam::pipeline {

/// The file kinds the settings ask for, in this order: "depth.png", "depth.exr", "depth.npy",
/// "normal.png", "normal.exr", "normal.npy", "instance.png", "class.png", "flow.flo", "flow.png"
/// (exr and npy as `ground_truth.float_files` says).
std::vector<std::string> ground_truth_kinds(const scene::GroundTruthSettings& settings);

/// What the ground-truth pass must draw for these settings: the depth as they define it, the
/// normals' frame, normals, class ids and forward flow only when an output needs them, and the
/// per-object coverage with `objects`.
render::GroundTruthRequest ground_truth_request(const scene::GroundTruthSettings& settings);

/// The files of one frame: for each of ground_truth_kinds, the path `path_of(kind)` and an encoder
/// of `image` (drawn with ground_truth_request(settings)), which the encoders share and only read.
std::vector<EncodedFile> ground_truth_files(const scene::GroundTruthSettings& settings,
                                            std::shared_ptr<const render::GroundTruthImage> image,
                                            const std::function<std::filesystem::path(std::string_view kind)>& path_of);

/// An 8-bit grey PNG, 255 at the pixels p (rows top first, p = v * width + u) where on(p), else
/// 0: BOP's masks and nerfstudio's mask_path pictures.
std::string binary_mask_png(int width, int height, const std::function<bool(std::size_t pixel)>& on);

/// poses.json's top-level "ground_truth" section (compact JSON text): outputs, depth_scale and
/// kind, normals frame, file name pattern, the instances' legend and the classes.
std::string sequence_ground_truth_json(const scene::Scene& scene);

/// A frame's "ground_truth" section (compact JSON text): per instance its pose in the OpenCV
/// camera frame (quaternion and translation in metres; BOP's cam_R_m2c row-major and
/// cam_t_m2c in millimetres), the boxes [u, v, width, height] of its visible pixels and of all
/// pixels it covers drawn alone ([-1, -1, -1, -1] when none), those pixel counts and the
/// visible fraction. `world_from_instance` from scene::instance_poses; `world_from_camera` in
/// quatcam's OpenGL camera frame; image with coverage.
std::string frame_ground_truth_json(const scene::Scene& scene, const math::Pose& world_from_camera,
                                    const std::vector<math::Pose>& world_from_instance,
                                    const render::GroundTruthImage& image);

}  // namespace quatcam::pipeline
