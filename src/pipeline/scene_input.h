#pragma once
// What `render` and `poses` read: a scene file, or a model file made into a scene, with the
// command line's overrides applied. One function decides the scene, its effective image size
// and so its intrinsics for both commands, so the poses written beside frames and by `poses`
// describe the same camera.

#include <Eigen/Core>
#include <optional>
#include <string>

#include "pipeline/frame_range.h"
#include "pipeline/output_size.h"
#include "poses/pose_formats.h"
#include "scene/scene.h"

namespace quatcam::pipeline {

/// The options of `render` and `poses` that say what is drawn and at what size; absent values
/// come from the scene file (or the model-scene defaults).
struct InputOptions {
  std::string input;           ///< scene file (.yaml, .yml, .json) or model file (anything assimp reads)
  std::optional<int> width;    ///< --width (model files: also the auto-framing's aspect)
  std::optional<int> height;   ///< --height
  std::optional<int> samples;  ///< --samples
  std::optional<int> scale;    ///< --scale
  std::optional<double> fps;   ///< replaces render.fps, (0, 1000]
  /// --background: '#rrggbb', 'r,g,b' (sRGB, 0…1) or 'transparent'; replaces render.background.
  std::optional<std::string> background;
  std::optional<int> turntable;          ///< model files only: frames of one orbit
  std::optional<std::string> animation;  ///< model files only: animation by name
  std::optional<std::string> camera;     ///< model files only: camera by name
  /// Model files only, F3D's camera options: where the camera is, what it looks at and its up
  /// direction (world, metres), and its vertical field of view in degrees.
  std::optional<Eigen::Vector3d> camera_position;
  std::optional<Eigen::Vector3d> camera_target;
  std::optional<Eigen::Vector3d> camera_up;
  std::optional<double> fov_y_deg;
};

/// The scene as it is rendered: render.scale and render.dpi are the effective ones.
struct PreparedScene {
  scene::Scene scene;
  OutputSize out;  ///< the effective size (effective_size)
  double load_s = 0.0;  ///< seconds prepare_scene took (scene file, model import): --verbose's `load`
};

/// Loads options.input: a scene file (scene::is_scene_file), or a model file made into a scene
/// by scene::scene_from_model with the model-only options; applies --fps and --background;
/// computes the effective size. Throws InputError for options out of range (naming them), for
/// model-only options given with a scene file, and for errors of the file.
PreparedScene prepare_scene(const InputOptions& options);

/// `poses`: every selected frame's poses of the prepared scene, with the intrinsics of its
/// effective size: exactly what `render` writes in poses.json (with every pose's time
/// derivatives for `poses --derivatives`).
poses::PoseSequence pose_sequence_of(const PreparedScene& prepared, const FrameSelection& frames,
                                     scene::Derivatives derivatives = scene::Derivatives::no);

/// `--background` text: '#rrggbb', 'r,g,b' with components in 0…1 (sRGB), or 'transparent'
/// (nullopt). Returns LINEAR RGB. Throws InputError naming --background and what it takes.
std::optional<Eigen::Vector3f> parse_background_option(const std::string& text);

}  // namespace quatcam::pipeline
