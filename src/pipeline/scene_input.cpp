#include "pipeline/scene_input.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <sstream>
#include <vector>

#include "anim/timeline.h"
#include "base/error.h"
#include "image/color.h"
#include "pipeline/frame_range.h"
#include "scene/model_scene.h"
#include "scene/pose_sequence.h"

namespace quatcam::pipeline {
namespace {

/// Most frames per second --fps takes.
constexpr double kMaxFps = 1000.0;

/// The first model-only option given, by its name, or nullptr.
const char* model_only_option(const InputOptions& options) {
  if (options.turntable) return "--turntable";
  if (options.animation) return "--animation";
  if (options.camera) return "--camera";
  if (options.camera_position) return "--camera-position";
  if (options.camera_target) return "--camera-target";
  if (options.camera_up) return "--up";
  if (options.fov_y_deg) return "--fov";
  return nullptr;
}

scene::Scene load_input(const InputOptions& options) {
  if (options.fps && !(std::isfinite(*options.fps) && *options.fps > 0.0 && *options.fps <= kMaxFps)) {
    throw InputError(fmt::format("--fps {} is outside (0, {}]", *options.fps, kMaxFps));
  }
  const std::filesystem::path input = options.input;
  if (scene::is_scene_file(input)) {
    if (const char* model_only = model_only_option(options)) {
      throw InputError(fmt::format("{} applies to a model file; '{}' is a scene file (.yaml, .yml, "
                                   ".json), whose camera and motion are its own",
                                   model_only, options.input));
    }
    scene::Scene scene = scene::load_scene(input);
    if (options.fps) scene.render.fps = *options.fps;
    return scene;
  }
  scene::ModelSceneOptions model;
  // The auto-framing needs the aspect; the sizes are checked as effective_size checks them.
  check_overrides({options.width, options.height, std::nullopt, std::nullopt});
  if (options.width) model.width = *options.width;
  if (options.height) model.height = *options.height;
  if (options.fps) model.fps = *options.fps;
  model.turntable_frames = options.turntable;
  model.animation = options.animation;
  model.camera = options.camera;
  model.camera_position = options.camera_position;
  model.camera_target = options.camera_target;
  model.camera_up = options.camera_up;
  model.fov_y_deg = options.fov_y_deg;
  return scene::scene_from_model(input, model);
}

}  // namespace

std::optional<Eigen::Vector3f> parse_background_option(const std::string& text) {
  if (text == "transparent") return std::nullopt;
  if (const std::optional<Eigen::Vector3f> hex = image::parse_hex_srgb(text)) return image::srgb_to_linear(*hex);
  // r,g,b in 0…1, as F3D's --background-color takes it.
  std::vector<double> parts;
  std::istringstream in(text);
  std::string part;
  bool ok = true;
  while (ok && std::getline(in, part, ',')) {
    std::size_t used = 0;
    try {
      parts.push_back(std::stod(part, &used));
    } catch (const std::exception&) {
      ok = false;
    }
    ok = ok && used == part.size() && std::isfinite(parts.back()) && parts.back() >= 0.0 && parts.back() <= 1.0;
  }
  if (!ok || parts.size() != 3 || text.empty() || text.back() == ',') {
    throw InputError(fmt::format("--background '{}': expected '#rrggbb', 'r,g,b' (sRGB, each 0…1) "
                                 "or 'transparent'",
                                 text));
  }
  return image::srgb_to_linear(Eigen::Vector3d(parts[0], parts[1], parts[2]).cast<float>());
}

PreparedScene prepare_scene(const InputOptions& options) {
  // Option errors first, before the file is read.
  std::optional<Eigen::Vector3f> background;
  if (options.background) background = parse_background_option(*options.background);
  PreparedScene prepared{load_input(options), {}};
  scene::Scene& scene = prepared.scene;
  if (options.background) {
    scene.render.transparent = !background.has_value();
    if (background) scene.render.background = *background;
    if (scene.render.transparent && scene.environment.background) {
      throw InputError("--background transparent: the scene draws its environment behind it (environment: "
                       "{background: true}); give a colour, or set the environment's background to false");
    }
  }
  prepared.out = effective_size(scene.render, {options.width, options.height, options.samples, options.scale});
  scene.render.scale = prepared.out.scale;
  scene.render.dpi = prepared.out.dpi;
  return prepared;
}

poses::PoseSequence pose_sequence_of(const PreparedScene& prepared, const FrameSelection& frames,
                                     scene::Derivatives derivatives) {
  const anim::Timeline timeline = scene::timeline(prepared.scene);
  const anim::FrameRange range = selected_frames(frames, timeline.frame_count);
  return scene::pose_sequence(prepared.scene, timeline, range, prepared.out.size.width, prepared.out.size.height,
                              derivatives);
}

}  // namespace quatcam::pipeline
