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

/// The files of one frame: for each of ground_truth_kinds, the path `path_of(kind)` and an encoder
/// of `image` and `depth` (depth_of's values of the image; needed with `depth` among the outputs,
/// may be null without), which the encoders share and only read.
std::vector<EncodedFile> ground_truth_files(const scene::GroundTruthSettings& settings,
                                            std::shared_ptr<const render::GroundTruthImage> image,
                                            std::shared_ptr<const std::vector<float>> depth,
                                            const std::function<std::filesystem::path(std::string_view kind)>& path_of);

/// The depth of every pixel in metres (z, or the ray distance with settings.depth_ray); 0 where
/// no surface is.
std::vector<float> depth_of(const scene::GroundTruthSettings& settings, const render::GroundTruthImage& image);
/// The same into `out`, reusing its memory (a frame of the same size: no allocation).
void depth_of(const scene::GroundTruthSettings& settings, const render::GroundTruthImage& image, std::vector<float>& out);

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
/// quatcam's OpenGL camera frame; image with coverage; `depth` its depth_of.
std::string frame_ground_truth_json(const scene::Scene& scene, const math::Pose& world_from_camera,
                                    const std::vector<math::Pose>& world_from_instance,
                                    const render::GroundTruthImage& image, const std::vector<float>& depth);

}  // namespace quatcam::pipeline
