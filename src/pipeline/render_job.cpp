#include "pipeline/render_job.h"

#include <fmt/format.h>

#include <chrono>
#include <cmath>

#include "anim/timeline.h"
#include "base/atomic_file.h"
#include "base/error.h"
#include "image/png_io.h"
#include "image/video_writer.h"
#include "math/quaternion.h"
#include "pipeline/frame_range.h"
#include "pipeline/output_size.h"
#include "pipeline/view_warning.h"
#include "poses/pose_formats.h"
#include "quatcam_version.h"
#include "render/context.h"
#include "render/renderer.h"
#include "scene/pose_sequence.h"
#include "scene/scene.h"

namespace quatcam::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

std::string format_g17(double v) { return fmt::format("{:.17g}", v); }

/// The PNG text of a frame: its provenance and the exact camera pose.
std::vector<image::PngText> frame_text(const scene::Scene& scene, const render::ContextInfo& gl,
                                       const poses::FrameRecord& frame) {
  const Eigen::Vector3d& p = frame.world_from_camera.translation;
  const Eigen::Quaterniond& q = frame.world_from_camera.rotation;
  // Only what is the same on every run of the same scene: no dates, no absolute paths.
  return {
      {"Software", "quatcam " QUATCAM_VERSION},
      {"Source", gl.gl_renderer},
      {"quatcam:scene", scene.file.string()},
      {"quatcam:frame", std::to_string(frame.frame)},
      {"quatcam:time_s", format_g17(frame.t_s)},
      {"quatcam:camera_position", fmt::format("[{}, {}, {}]", format_g17(p.x()), format_g17(p.y()),
                                              format_g17(p.z()))},
      // Eigen's w(), x(), y(), z() accessors: written in the order w, x, y, z.
      {"quatcam:camera_orientation_wxyz",
       fmt::format("[{}, {}, {}, {}]", format_g17(q.w()), format_g17(q.x()), format_g17(q.y()),
                   format_g17(q.z()))},
      {"quatcam:camera_frame", "camera-to-world, OpenGL camera axes (looks along -Z, +Y up)"},
  };
}

/// --video: the format, the frame size it needs and ffmpeg, checked before anything is
/// rendered or written.
struct VideoPlan {
  image::VideoFormat format;
  image::VideoSettings settings;
  std::filesystem::path ffmpeg;
};

std::optional<VideoPlan> plan_video(const RenderJobOptions& options, const scene::Scene& scene,
                                    const render::RenderSize& size, double fps) {
  if (!options.video) return std::nullopt;
  VideoPlan plan{image::video_format_of(*options.video),
                 {size.width, size.height, scene.render.transparent ? 4 : 3, fps},
                 {}};
  image::check_video_settings(*options.video, plan.format, plan.settings);
  plan.ffmpeg = image::find_ffmpeg();
  return plan;
}

/// Starts ffmpeg for the video into `video`; frames are piped to it as they are rendered.
void open_video(const std::filesystem::path& video_file, const VideoPlan& plan, bool verbose,
                std::optional<image::VideoWriter>& video) {
  base::prepare_output_folder(video_file.has_parent_path() ? video_file.parent_path().string() : ".");
  video.emplace(video_file, plan.format, plan.settings, plan.ffmpeg);
  if (verbose) {
    std::string command = plan.ffmpeg.string();
    for (const std::string& arg : image::ffmpeg_arguments(plan.format, plan.settings, "TEMPORARY")) command += " " + arg;
    fmt::print(stderr, "quatcam: {}\n", command);
  }
}

void print_progress(int done, int total, Clock::time_point started) {
  const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
  const double fps = done / elapsed;
  fmt::print(stderr, "\rquatcam: frame {}/{}, {:.1f} frames/s, {:.0f} s left   ", done, total, fps,
             (total - done) / fps);
}

}  // namespace

std::vector<std::filesystem::path> run_render_job(const RenderJobOptions& options,
                                                  const FileWritten& on_file_written) {
  const auto started = Clock::now();
  std::vector<std::filesystem::path> written;
  const auto wrote = [&](const std::filesystem::path& file) {
    written.push_back(file);
    if (on_file_written) on_file_written(file);
  };
  PreparedScene prepared = prepare_scene(options);
  const scene::Scene& scene = prepared.scene;
  const render::RenderSize& size = prepared.out.size;
  if (options.verbose && !scene.normalisations.empty()) fmt::print(stderr, "quatcam: {}\n", math::to_string(scene.normalisations));
  const anim::Timeline timeline = scene::timeline(scene);
  const anim::FrameRange range = selected_frames(options.frames, timeline.frame_count);
  // The one pose pass, before any file exists: a path that runs into its look-at target fails
  // here. Its poses are drawn below and recorded in poses.json.
  const std::vector<scene::ScenePoses> frame_poses = scene::frame_poses(scene, timeline, range);
  const poses::PoseSequence poses = scene::pose_sequence(scene, timeline, range, frame_poses, size.width, size.height);
  const std::optional<VideoPlan> video_plan = plan_video(options, scene, size, timeline.fps);

  render::Context context;
  const render::ContextInfo& gl = context.info();
  if (options.verbose) {
    fmt::print(stderr, "quatcam: GL_VERSION {}\nquatcam: GL_RENDERER {}\nquatcam: GL_MAX_SAMPLES {}\n",
               gl.gl_version, gl.gl_renderer, gl.max_samples);
  }
  check_samples(size.samples, options.samples.has_value(), scene.render, gl.max_samples, gl.gl_renderer);
  render::check_render_size(size, gl);

  const std::filesystem::path out_dir = base::prepare_output_folder(options.output_dir);
  std::optional<image::VideoWriter> video;
  if (video_plan) open_video(*options.video, *video_plan, options.verbose, video);
  render::Renderer renderer(context);
  const int total = static_cast<int>(poses.frames.size());
  EmptyViewLog empty_views;
  for (int i = 0; i < total; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const poses::FrameRecord& frame = poses.frames[k];
    const render::DrawList list = scene::build_draw_list(scene, frame_poses[k], size.width, size.height);
    empty_views.check(frame.frame, list, size.width, size.height);
    const image::Image pixels = renderer.render(list, size);
    if (!options.no_frames) {
      const std::filesystem::path file = out_dir / frame.file;
      image::write_png(file, pixels, frame_text(scene, gl, frame), scene.render.dpi);
      wrote(file);
    }
    if (video) video->write_frame(pixels);
    if (options.progress) print_progress(i + 1, total, started);
  }
  if (video) {
    video->finish();
    wrote(video->target());
  }
  const std::filesystem::path poses_file = out_dir / "poses.json";
  base::write_file_atomic(poses_file, poses::to_quatcam_json(poses));
  wrote(poses_file);
  if (options.progress) fmt::print(stderr, "\n");
  if (!empty_views.empty()) fmt::print(stderr, "quatcam: warning: {}\n", empty_views.message(options.input, total));
  if (options.verbose) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
    fmt::print(stderr, "quatcam: rendered {} frame(s) of {}x{} ({} samples) in {:.3f} s\n",
               total, size.width, size.height, size.samples, elapsed);
  }
  return written;
}

}  // namespace quatcam::pipeline
