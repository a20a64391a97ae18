// `quatcam render SCENE|MODEL -o DIR`: renders every frame of a scene (or of a model file made
// into a scene by scene::scene_from_model) to DIR/frame_NNNN.png and, with --video, into a video.

#include <fmt/format.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>

#include "anim/timeline.h"
#include "cli/commands.h"
#include "image/atomic_file.h"
#include "image/png_io.h"
#include "image/video_writer.h"
#include "math/error.h"
#include "math/quaternion.h"
#include "quatcam_version.h"
#include "render/context.h"
#include "render/renderer.h"
#include "scene/frames.h"
#include "scene/model_scene.h"
#include "scene/pose_formats.h"
#include "scene/scene.h"

namespace quatcam::cli {
namespace {

struct RenderOptions {
  std::string scene_file;
  std::string output_dir;
  std::optional<int> width;
  std::optional<int> height;
  std::optional<int> samples;
  std::optional<std::string> frames;
  std::optional<std::string> video;      // --video FILE (.mp4, .webm, .gif)
  bool no_frames = false;                // --no-frames: the video (and poses.json) only
  std::optional<double> fps;             // --fps F
  std::optional<int> turntable;          // model files: --turntable N
  std::optional<std::string> animation;  // model files: --animation NAME
  std::optional<std::string> camera;     // model files: --camera NAME
  std::optional<int> scale;
};

/// A command-line override of a size; errors name the option.
int checked_override(int value, const char* option, int minimum, int maximum) {
  if (value < minimum || value > maximum) {
    throw InputError(fmt::format("{} {} is outside {}…{}", option, value, minimum, maximum));
  }
  return value;
}

/// Most frames per second --fps takes.
constexpr double kMaxFps = 1000.0;

/// The scene to render: the scene file, or a model file made into a scene (scene_from_model);
/// scene::is_scene_file tells them apart by extension. --fps replaces render.fps.
scene::Scene load_render_input(const RenderOptions& options) {
  if (options.fps && !(std::isfinite(*options.fps) && *options.fps > 0.0 && *options.fps <= kMaxFps)) {
    throw InputError(fmt::format("--fps {} is outside (0, {}]", *options.fps, kMaxFps));
  }
  const std::filesystem::path input = options.scene_file;
  if (scene::is_scene_file(input)) {
    const char* model_only = options.turntable ? "--turntable" : options.animation ? "--animation" : options.camera ? "--camera" : nullptr;
    if (model_only) {
      throw InputError(fmt::format("{} applies to a model file; '{}' is a scene file (.yaml, .yml, "
                                   ".json), whose camera and motion are its own",
                                   model_only, options.scene_file));
    }
    scene::Scene scene = scene::load_scene(input);
    if (options.fps) scene.render.fps = *options.fps;
    return scene;
  }
  scene::ModelSceneOptions model;
  if (options.width) model.width = checked_override(*options.width, "--width", 1, render::kMaxImageSide);
  if (options.height) model.height = checked_override(*options.height, "--height", 1, render::kMaxImageSide);
  if (options.fps) model.fps = *options.fps;
  model.turntable_frames = options.turntable;
  model.animation = options.animation;
  model.camera = options.camera;
  return scene::scene_from_model(input, model);
}

std::string format_g17(double v) { return fmt::format("{:.17g}", v); }

std::vector<image::PngText> frame_text(const scene::Scene& scene, const render::ContextInfo& gl,
                                       int frame, double t_s, const math::Pose& world_from_camera) {
  const Eigen::Vector3d& p = world_from_camera.translation;
  const Eigen::Quaterniond& q = world_from_camera.rotation;
  // Only what is the same on every run of the same scene: no dates, no absolute paths.
  return {
      {"Software", "quatcam " QUATCAM_VERSION},
      {"Source", gl.gl_renderer},
      {"quatcam:scene", scene.file.string()},
      {"quatcam:frame", std::to_string(frame)},
      {"quatcam:time_s", format_g17(t_s)},
      {"quatcam:camera_position", fmt::format("[{}, {}, {}]", format_g17(p.x()), format_g17(p.y()),
                                              format_g17(p.z()))},
      {"quatcam:camera_orientation_wxyz",
       fmt::format("[{}, {}, {}, {}]", format_g17(q.w()), format_g17(q.x()), format_g17(q.y()),
                   format_g17(q.z()))},
      {"quatcam:camera_frame", "camera-to-world, OpenGL camera axes (looks along -Z, +Y up)"},
  };
}

int run_render(const RenderOptions& options, const GlobalFlags& flags) {
  using Clock = std::chrono::steady_clock;
  const auto started = Clock::now();
  scene::Scene scene = load_render_input(options);
  if (options.scale) {
    scene.render.scale = checked_override(*options.scale, "--scale", 1, scene::kMaxScale);
    scene.render.dpi = scene::kNominalDpi * *options.scale;
  }

  render::RenderSize size{scene.render.width, scene.render.height, scene.render.samples};
  if (options.width) size.width = checked_override(*options.width, "--width", 1, render::kMaxImageSide);
  if (options.height) size.height = checked_override(*options.height, "--height", 1, render::kMaxImageSide);
  // render.scale / render.dpi / --scale: the same framing at scale times the pixels.
  size.width = checked_override(scene::scaled_side(size.width, scene.render.scale), "scaled width", 1, render::kMaxImageSide);
  size.height = checked_override(scene::scaled_side(size.height, scene.render.scale), "scaled height", 1, render::kMaxImageSide);
  if (options.samples) size.samples = checked_override(*options.samples, "--samples", 1, 1 << 16);
  const anim::Timeline timeline = scene::timeline(scene);
  const anim::FrameRange range = options.frames
                                     ? anim::parse_frame_range(*options.frames, timeline.frame_count)
                                     : anim::FrameRange{0, timeline.frame_count};
  // Every pose first: a path that runs into its look-at target fails before any file exists.
  const scene::PoseSequence poses = scene::pose_sequence(scene, timeline, range, size.width, size.height);
  // --video: the format, the frame size it needs and ffmpeg are checked before anything is
  // rendered or written.
  std::optional<image::VideoFormat> video_format;
  std::filesystem::path ffmpeg;
  const image::VideoSettings video_settings{size.width, size.height, scene.render.transparent ? 4 : 3, timeline.fps};
  if (options.video) {
    video_format = image::video_format_of(*options.video);
    image::check_video_settings(*options.video, *video_format, video_settings);
    ffmpeg = image::find_ffmpeg();
  }

  render::Context context;
  const render::ContextInfo& gl = context.info();
  if (flags.verbose) {
    fmt::print(stderr, "quatcam: GL_VERSION {}\nquatcam: GL_RENDERER {}\nquatcam: GL_MAX_SAMPLES {}\n",
               gl.gl_version, gl.gl_renderer, gl.max_samples);
  }
  if (size.samples > gl.max_samples) {
    // Name where the request came from: the option, or the scene file's value.
    const SourceLoc where = options.samples ? SourceLoc{} : scene.render.samples_loc;
    throw InputError(where, fmt::format("{}samples {} exceeds GL_MAX_SAMPLES {} of this OpenGL "
                                        "context ({}); expected 1…{}",
                                        options.samples ? "--" : "", size.samples, gl.max_samples,
                                        gl.gl_renderer, gl.max_samples));
  }
  render::check_render_size(size, gl);

  const std::filesystem::path out_dir = image::prepare_output_folder(options.output_dir);
  std::optional<image::VideoWriter> video;  // frames are piped to ffmpeg as they are rendered
  if (video_format) {
    const std::filesystem::path video_file = *options.video;
    image::prepare_output_folder(video_file.has_parent_path() ? video_file.parent_path().string() : ".");
    video.emplace(video_file, *video_format, video_settings, ffmpeg);
    if (flags.verbose) {
      std::string command = ffmpeg.string();
      for (const std::string& arg : image::ffmpeg_arguments(*video_format, video_settings, "TEMPORARY")) command += " " + arg;
      fmt::print(stderr, "quatcam: {}\n", command);
    }
  }
  render::Renderer renderer(context);
  const bool progress = !flags.quiet && isatty(STDERR_FILENO);
  const int total = static_cast<int>(poses.frames.size());

  for (int i = 0; i < total; ++i) {
    const scene::FramePose& frame = poses.frames[static_cast<std::size_t>(i)];
    const render::DrawList draw_list = scene::build_draw_list(scene, frame.time_s, size.width, size.height);
    const image::Image pixels = renderer.render(draw_list, size);
    if (!options.no_frames) {
      const std::filesystem::path file = out_dir / frame.file;
      image::write_png(file, pixels, frame_text(scene, gl, frame.frame, frame.time_s, frame.world_from_camera),
                       scene.render.dpi);
      fmt::print("{}\n", file.string());
    }
    if (video) video->write_frame(pixels);
    if (progress) {
      const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
      const double fps = (i + 1) / elapsed;
      fmt::print(stderr, "\rquatcam: frame {}/{}, {:.1f} frames/s, {:.0f} s left   ", i + 1, total,
                 fps, (total - i - 1) / fps);
    }
  }
  if (video) {
    video->finish();
    fmt::print("{}\n", video->target().string());
  }
  const std::filesystem::path poses_file = out_dir / "poses.json";
  image::write_file_atomic(poses_file, scene::to_quatcam_json(poses));
  fmt::print("{}\n", poses_file.string());
  if (progress) fmt::print(stderr, "\n");
  if (flags.verbose) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
    fmt::print(stderr, "quatcam: rendered {} frame(s) of {}x{} ({} samples) in {:.3f} s\n",
               total, size.width, size.height, size.samples, elapsed);
  }
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, const GlobalFlags& flags, int& exit_code) {
  auto options = std::make_shared<RenderOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render a scene file, or a model file on its own (its camera and animation, or "
      "auto-framed), to PNG frames DIR/frame_0000.png, ... (one frame for a static scene), "
      "optionally a video (--video, with ffmpeg), and DIR/poses.json with every frame's exact "
      "camera and object poses. Prints each written file's path on stdout.");
  cmd->add_option("scene", options->scene_file,
                  "Scene file (.yaml, .yml, .json), or a model file (anything assimp reads: .glb, "
                  ".gltf, .obj, .fbx, ...) rendered on its own")
      ->required();
  cmd->add_option("-o,--output", options->output_dir, "Folder for the frames (created if missing)")
      ->required();
  cmd->add_option("--width", options->width, "Image width in pixels (overrides render.width)");
  cmd->add_option("--height", options->height, "Image height in pixels (overrides render.height)");
  cmd->add_option("--samples", options->samples,
                  "Multisamples per pixel, 1 = no anti-aliasing (overrides render.samples; at "
                  "most GL_MAX_SAMPLES, 4 on llvmpipe)");
  cmd->add_option("--scale", options->scale,
                  "Integer 1…8: the same picture at N times the width and height, labels and "
                  "other pixel sizes N times larger, PNG resolution 96 N dpi (overrides "
                  "render.scale and render.dpi)");
  cmd->add_option("--frames", options->frames,
                  "Frames A:B to render (end exclusive; A:, :B and a single A work too); frame i "
                  "is at t = i / fps");
  CLI::Option* video = cmd->add_option(
      "--video", options->video,
      "Also encode the frames into a video FILE with ffmpeg: .mp4 (H.264, even width and height), "
      ".webm (VP9) or .gif; written whole or not at all");
  cmd->add_flag("--no-frames", options->no_frames,
                "Write no PNG frames, only the --video (and DIR/poses.json)")
      ->needs(video);
  cmd->add_option("--fps", options->fps,
                  "Frames per second, overriding render.fps (a model: its animation or turntable)");
  cmd->add_option("--turntable", options->turntable,
                  "Model file only: N frames of one orbit around the auto-framed model");
  cmd->add_option("--animation", options->animation,
                  "Model file only: the animation to play, by name (default: the first)");
  cmd->add_option("--camera", options->camera,
                  "Model file only: the model's camera to look through, by name (default: the "
                  "first; none: auto-framed)");
  cmd->callback([options, &flags, &exit_code] { exit_code = run_render(*options, flags); });
}

}  // namespace quatcam::cli
