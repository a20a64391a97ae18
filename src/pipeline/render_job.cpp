#include "pipeline/render_job.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <functional>
#include <set>

#include "anim/timeline.h"
#include "base/atomic_file.h"
#include "base/error.h"
#include "base/interrupt.h"
#include "image/png_io.h"
#include "image/video_writer.h"
#include "math/quaternion.h"
#include "pipeline/frame_range.h"
#include "pipeline/bop_layout.h"
#include "pipeline/frame_writer.h"
#include "pipeline/ground_truth_output.h"
#include "pipeline/imu_record.h"
#include "pipeline/output_names.h"
#include "pipeline/poses_merge.h"
#include "pipeline/rig_render.h"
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
  video.emplace(video_file, plan.format, plan.settings, plan.ffmpeg);
  if (verbose) {
    std::string command = plan.ffmpeg.string();
    for (const std::string& arg : image::ffmpeg_arguments(plan.format, plan.settings, "TEMPORARY")) command += " " + arg;
    fmt::print(stderr, "quatcam: {}\n", command);
  }
}

/// Progress on stderr: Progress::terminal rewrites one line in place and clears it before a
/// file's path goes to stdout (the two share the terminal); Progress::log prints a plain line
/// every interval_s seconds and one at the end.
class ProgressReport {
 public:
  ProgressReport(Progress mode, double interval_s, int total)
      : mode_(mode), interval_s_(interval_s), total_(total), started_(Clock::now()), last_(started_) {}
  ProgressReport(const ProgressReport&) = delete;
  ProgressReport& operator=(const ProgressReport&) = delete;
  /// A run that fails leaves no half line: main's error line starts on a clean one.
  ~ProgressReport() {
    try {
      clear();
    } catch (...) {  // stderr gone: nothing left to tidy
    }
  }

  /// Before a line goes to stdout: the terminal's progress line is cleared.
  void clear() {
    if (mode_ == Progress::terminal && showing_) fmt::print(stderr, "\r\033[K");
    showing_ = false;
  }

  /// After frame `frame` (global number), the done-th of total.
  void frame_done(int frame, int done) {
    const auto now = Clock::now();
    const std::string line = progress_line(frame, done, total_, std::chrono::duration<double>(now - started_).count());
    if (mode_ == Progress::terminal) {
      fmt::print(stderr, "\r\033[K{}", line);
      showing_ = true;
      last_line_ = line;
    } else if (mode_ == Progress::log &&
               (done == total_ || std::chrono::duration<double>(now - last_).count() >= interval_s_)) {
      fmt::print(stderr, "{}\n", line);
      last_ = now;
    }
  }

  /// At the end: the terminal's last line is shown again (files may have cleared it) and ended.
  void finish() {
    if (mode_ == Progress::terminal && !last_line_.empty()) fmt::print(stderr, "\r\033[K{}\n", last_line_);
    showing_ = false;
  }

 private:
  Progress mode_;
  double interval_s_;
  int total_;
  Clock::time_point started_;
  Clock::time_point last_;
  bool showing_ = false;
  std::string last_line_;
};

/// The ground-truth images of a run: a frame takes one that no encoder holds any more, so at
/// 1080p the 40 MB of each frame's pass (depth, normals, instance ids) are neither allocated
/// (page faults) nor zero-filled again. At most `capacity` are made: past that, take() has the
/// frame writer write its oldest frame (whose encoders then let go of theirs) until one is free.
class GroundTruthPool {
 public:
  explicit GroundTruthPool(std::size_t capacity) : capacity_(capacity) {}
  std::shared_ptr<render::GroundTruthImage> take(FrameWriter& frames) {
    for (;;) {
      for (const std::shared_ptr<render::GroundTruthImage>& image : pool_) {
        if (image.use_count() == 1) {
          // The encoders' last reads happen before their release of the count seen as 1.
          std::atomic_thread_fence(std::memory_order_acquire);
          return image;
        }
      }
      if (pool_.size() < capacity_ || !frames.write_oldest()) break;
    }
    return pool_.emplace_back(std::make_shared<render::GroundTruthImage>());
  }

 private:
  std::size_t capacity_;
  std::vector<std::shared_ptr<render::GroundTruthImage>> pool_;
};

/// A frame's file name relative to the output folder, by its global number.
using FrameName = std::function<std::string(int frame)>;

/// What poses.json says of where a run's frames come from and go: the scene relative to the
/// folder of poses.json (path_from_folder) and each frame's file name.
void name_frames(poses::PoseSequence& poses, const std::filesystem::path& scene_file, const OutputNames& names,
                 const FrameName& frame_name) {
  poses.scene = path_from_folder(scene_file, names.folder);
  for (poses::FrameRecord& frame : poses.frames) frame.file = frame_name(frame.frame);
}

/// --layout bop: a depth picture that can hold a depth at all (the near plane within 65535 units).
void check_bop_layout(const scene::Scene& scene) {
  const scene::GroundTruthSettings& gt = scene.render.ground_truth;
  if (scene.camera.near_m * gt.depth_scale > 65535.0) {
    throw InputError(gt.outputs_loc, fmt::format("--layout bop: render.depth_scale {} per metre puts the near plane ({} m) "
                                                 "beyond 65535, the largest 16-bit depth; expected at most {} per metre",
                                                 gt.depth_scale, scene.camera.near_m, 65535.0 / scene.camera.near_m));
  }
}

/// --layout's checks, before anything is rendered: -o is a folder, the frames are written and
/// named by the layout, the camera is a pinhole.
void check_layout(const RenderJobOptions& options, const OutputNames& names, const scene::Scene& scene) {
  if (options.bop_scene_id != 0 && options.layout != Layout::bop) {
    throw InputError("--bop-scene-id names the scene folder of --layout bop; expected --layout bop with it");
  }
  if (!options.layout) return;
  const std::string_view layout = to_string(*options.layout);
  if (names.pattern) {
    throw InputError(fmt::format("--layout {} writes a dataset folder: give -o DIR, not the file name '{}'", layout,
                                 options.output));
  }
  if (options.no_frames) throw InputError(fmt::format("--layout {} lists the frames; it does not go with --no-frames", layout));
  if (!scene.render.ground_truth.has(scene::Output::color)) {
    throw InputError(scene.render.ground_truth.outputs_loc,
                     fmt::format("--layout {} lists the colour frames; expected color among the outputs", layout));
  }
  if (options.start_number != 0) {
    throw InputError(fmt::format("--layout {} names the frames itself; it does not go with --start-number", layout));
  }
  // Each shard keeps its own poses file, so its index files would list its frames only.
  if (options.frames.shard) {
    throw InputError(fmt::format("--layout {} writes index files of every frame in the folder; it does not go with "
                                 "--shard (render the dataset in --frames ranges into one folder instead)", layout));
  }
  if (scene.camera.projection != camera::Projection::perspective) {
    throw InputError(fmt::format("--layout {} describes pinhole cameras; the scene's camera is orthographic", layout));
  }
  const scene::GroundTruthSettings& gt = scene.render.ground_truth;
  if (options.layout == Layout::bop) check_bop_layout(scene);
  if (options.layout == Layout::tum_rgbd && gt.has(scene::Output::depth) && gt.depth_scale != kTumDepthScale) {
    throw InputError(gt.outputs_loc, fmt::format("--layout tum-rgbd writes depth at {} per metre, TUM RGB-D's scale; "
                                                 "render.depth_scale is {}: leave it out or give {}",
                                                 kTumDepthScale, gt.depth_scale, kTumDepthScale));
  }
}

/// The index files of the layout for the folder's record, written whole, each reported.
void write_layout(const RenderJobOptions& options, const scene::Scene& scene, const poses::PoseSequence& record,
                  const std::optional<ImuRecord>& imu, const OutputNames& names, int frame_count,
                  const std::function<void(const std::filesystem::path&)>& wrote) {
  LayoutInput input;
  input.scene = &scene;
  input.poses = &record;
  input.imu = imu ? &*imu : nullptr;
  if (options.rig_camera) input.rig_camera = options.rig_camera->camera;
  input.bop_scene_id = options.bop_scene_id;
  const bool depth = scene.render.ground_truth.has(scene::Output::depth);
  const bool mask = options.layout == Layout::nerfstudio && scene.render.ground_truth.has(scene::Output::instance);
  for (const poses::FrameRecord& frame : record.frames) {
    FrameFiles files{{"color", frame.file}};
    if (mask) files["mask"] = layout_file(Layout::nerfstudio, "mask", frame.frame, frame.t_s, frame_count);
    if (depth) {
      files["depth"] = layout_ground_truth_file(*options.layout, "depth.png", frame.frame, frame.t_s, frame_count,
                                                options.rig_camera ? options.rig_camera->camera.index : 0,
                                                options.bop_scene_id)
                           .generic_string();
    }
    input.files.push_back(std::move(files));
  }
  for (const LayoutFile& file : layout_index_files(*options.layout, input)) {
    const std::filesystem::path path = names.folder / file.path;
    base::prepare_output_folder(path.parent_path().string());
    base::write_file_atomic(path, file.text);
    wrote(path);
  }
}

/// The poses.json already beside the frames whose frames the run's record keeps (see
/// run_render_job's checks); none when there is none, or when --overwrite replaces it.
std::optional<poses::PoseSequence> kept_record(const std::filesystem::path& poses_file, const poses::PoseSequence& run,
                                               const FrameName& frame_name, Overwrite overwrite) {
  std::error_code ec;
  if (!std::filesystem::exists(poses_file, ec)) return std::nullopt;
  // Not even --overwrite could replace a folder: refused before anything is rendered.
  if (!std::filesystem::is_regular_file(poses_file, ec)) {
    throw InputError(SourceLoc{poses_file.string()}, "is in the way of the frames' poses.json and is not a file; "
                                                     "expected a file or nothing there");
  }
  const std::string remedy = fmt::format("render into another folder, or give --overwrite to replace {}",
                                         poses_file.string());
  poses::PoseSequence existing;
  try {
    existing = poses::read_quatcam_json(poses_file);
  } catch (const InputError& e) {
    if (overwrite == Overwrite::everything) return std::nullopt;
    throw InputError(e.loc(), fmt::format("{} (the poses.json of the output folder, which this render would "
                                          "update); {}", e.message(), remedy));
  }
  std::string mismatch = poses::sequence_mismatch(existing, run);
  for (const poses::FrameRecord& frame : existing.frames) {
    if (!mismatch.empty()) break;
    const std::string name = frame_name(frame.frame);
    if (frame.file != name) {
      mismatch = fmt::format("frame {} is '{}' there, '{}' now: another -o pattern or --start-number", frame.frame,
                             frame.file, name);
    }
  }
  if (mismatch.empty()) return existing;
  if (overwrite == Overwrite::everything) return std::nullopt;
  throw InputError(SourceLoc{poses_file.string()},
                   fmt::format("holds the poses of another render, which this one would mix with its own ({}); {}",
                               mismatch, remedy));
}

/// The poses.json of the folder after `run`: its frames merged into those kept.
poses::PoseSequence folder_record(const std::optional<poses::PoseSequence>& kept, const poses::PoseSequence& run) {
  return kept ? poses::merged_sequence(*kept, run) : run;
}

/// --verbose: where the time went, the start-up once and the frames per frame (milliseconds).
std::string timing_line(double load_s, double context_s, double draw_list_s, const render::RenderTimes& render,
                        const FrameWriterTimes& png) {
  const double n = std::max(1, render.frames);
  const auto ms = [n](double seconds) { return fmt::format("{:.2f}", 1e3 * seconds / n); };
  return fmt::format("timings: load {:.3f} s, GL context and shaders {:.3f} s; per frame ({} frames), ms: draw list {}, "
                     "upload {}, draw {}, readback {}, sRGB {}, {}PNG encode {} (on the encoder threads), write {}, "
                     "waiting for the encoders {}",
                     load_s, context_s, render.frames, ms(draw_list_s), ms(render.upload_s), ms(render.draw_s),
                     ms(render.readback_s), ms(render.encode_s),
                     render.ground_truth_s > 0.0 ? fmt::format("ground-truth passes {}, ", ms(render.ground_truth_s)) : "",
                     ms(png.encode_s), ms(png.write_s), ms(png.wait_s));
}

}  // namespace

std::string interruption_line(const InterruptedRender& run) {
  const std::string head = fmt::format("interrupted by {}", base::signal_name(run.signal_number));
  const std::string video = run.video ? fmt::format("; {} not written", *run.video) : "";
  if (run.frames_done == 0) return fmt::format("{} before a frame was done: nothing written{}", head, video);
  const int earlier = run.frames_listed - run.frames_done;
  return fmt::format("{} after frame {}: {} of {} frames done, {} lists them{}{}{}", head, run.last_frame,
                     run.frames_done, run.frames_total, run.poses_file,
                     earlier > 0 ? fmt::format(" and {} frame{} of earlier runs", earlier, earlier == 1 ? "" : "s") : "",
                     video,
                     run.frames_done < run.frames_total ? "; the same command with --no-overwrite renders the rest"
                                                        : "");
}

std::string progress_line(int frame, int done, int total, double elapsed_s) {
  if (done < 1 || done > total) {
    throw PreconditionError("progress_line", fmt::format("{} frames done of {}", done, total));
  }
  const double fps = elapsed_s > 0.0 ? done / elapsed_s : 0.0;
  const std::string head = fmt::format("quatcam: frame {} ({}/{}), {:.1f} frames/s", frame, done, total, fps);
  if (done == total) return fmt::format("{}, done in {:.1f} s", head, elapsed_s);
  return fmt::format("{}, {:.1f} s left", head, (total - done) * elapsed_s / done);
}

std::vector<std::filesystem::path> run_render_job(const RenderJobOptions& options,
                                                  const FileWritten& on_file_written) {
  if (!(std::isfinite(options.progress_interval_s) && options.progress_interval_s >= 0.0)) {
    throw PreconditionError("run_render_job",
                            fmt::format("progress_interval_s = {} is not finite and >= 0", options.progress_interval_s));
  }
  const auto loading = Clock::now();
  PreparedScene prepared = prepare_scene(options);
  prepared.load_s = std::chrono::duration<double>(Clock::now() - loading).count();
  if (!prepared.scene.rig.empty()) return run_rig_render_job(options, std::move(prepared), on_file_written);
  return run_prepared_render_job(options, std::move(prepared), on_file_written);
}

std::vector<std::filesystem::path> run_prepared_render_job(const RenderJobOptions& options, PreparedScene prepared,
                                                           const FileWritten& on_file_written) {
  const auto started = Clock::now();
  const int camera_index = options.rig_camera ? options.rig_camera->camera.index : 0;
  scene::Scene& scene = prepared.scene;
  scene::GroundTruthSettings& gt = scene.render.ground_truth;
  // TUM RGB-D's depth pictures are 5000 per metre: the layout's default scale.
  if (options.layout == Layout::tum_rgbd && !gt.depth_scale_given) gt.depth_scale = kTumDepthScale;
  if (options.outputs) {
    gt.outputs = *options.outputs;
    gt.objects = gt.has(scene::Output::instance);
    gt.outputs_loc = SourceLoc{"--outputs"};
  }
  // A BOP scene always has depth pictures, masks and the per-object records.
  if (options.layout == Layout::bop) {
    if (!gt.has(scene::Output::depth)) {
      gt.outputs.push_back(scene::Output::depth);
      std::sort(gt.outputs.begin(), gt.outputs.end());
    }
    gt.objects = true;
  }
  for (const std::string& warning : scene::model_warnings(scene)) {
    if (options.strict) throw InputError(fmt::format("{} (--strict refuses a material it cannot draw)", warning));
    fmt::print(stderr, "quatcam: warning: {}; the material is drawn as a magenta and black checker\n", warning);
  }
  if (options.verbose && !scene.normalisations.empty()) fmt::print(stderr, "quatcam: {}\n", math::to_string(scene.normalisations));
  const OutputNames names = parse_output_names(options.output, options.start_number);
  const render::RenderSize& size = prepared.out.size;
  const anim::Timeline timeline = scene::timeline(scene);
  const anim::FrameRange range = selected_frames(options.frames, timeline.frame_count);
  if (gt.has(scene::Output::flow) && timeline.frame_count < 2) {
    throw InputError(gt.outputs_loc, "flow is the motion to the next frame, and this scene has one frame; expected a "
                                     "scene with keyframes or render.duration, or outputs without flow");
  }
  check_frame_count(names, options.output, range.end - range.begin);
  // The one pose pass, before any file exists: a path that runs into its look-at target fails
  // here. Its poses are drawn below and recorded in poses.json.
  const std::vector<scene::ScenePoses> frame_poses = scene::frame_poses(scene, timeline, range);
  poses::PoseSequence poses = scene::pose_sequence(scene, timeline, range, frame_poses, size.width, size.height);
  check_layout(options, names, scene);
  // Without colour among the outputs, or with --no-frames, a frame names no colour file
  // (poses.json lists only the files written; the ground-truth files follow from the frame number).
  const FrameName frame_name = [&](int frame) {
    if (!gt.has(scene::Output::color) || options.no_frames) return std::string();
    if (options.layout) {
      return layout_file(*options.layout, "color", frame, anim::frame_time(timeline, frame), timeline.frame_count,
                         ".png", camera_index, options.bop_scene_id);
    }
    return output_file_name(names, frame, timeline.frame_count);
  };
  name_frames(poses, scene.file, names, frame_name);
  if (gt.any()) poses.ground_truth = sequence_ground_truth_json(scene);
  const bool write_color = !options.no_frames && gt.has(scene::Output::color);
  const std::vector<std::string> gt_kinds = options.no_frames ? std::vector<std::string>{} : ground_truth_kinds(gt);
  // Where a frame's ground-truth file of `kind` goes: where the caller says, where the layout
  // puts it (layout_ground_truth_file), or beside the colour frame.
  const auto gt_path = [&](const poses::FrameRecord& frame, std::string_view kind) {
    if (options.ground_truth_path) return options.ground_truth_path(frame, kind);
    if (options.layout) {
      return names.folder / layout_ground_truth_file(*options.layout, kind, frame.frame, frame.t_s, timeline.frame_count,
                                                     camera_index, options.bop_scene_id);
    }
    return names.folder / output_file_name(names, frame.frame, timeline.frame_count, kind);
  };
  // nerfstudio's mask_path, with instance among the outputs: 255 on the ground-truth objects, 0
  // (which nerfstudio leaves out of training) on the background.
  const bool nerf_mask = options.layout == Layout::nerfstudio && gt.has(scene::Output::instance) && !options.no_frames;
  const auto nerf_mask_path = [&](const poses::FrameRecord& frame) {
    return names.folder / layout_file(Layout::nerfstudio, "mask", frame.frame, frame.t_s, timeline.frame_count);
  };
  const std::filesystem::path poses_file =
      names.folder / (options.rig_camera ? options.rig_camera->poses_file : poses_file_name(options.frames));
  const std::optional<poses::PoseSequence> kept_poses = kept_record(poses_file, poses, frame_name, options.overwrite);
  // The camera's IMU of a EuRoC dataset, over the whole timeline: a path it cannot follow fails here.
  std::optional<ImuRecord> imu;
  if (options.layout == Layout::euroc && scene.camera.imu && !options.rig_camera) imu = imu_record(scene, timeline);
  const std::optional<VideoPlan> video_plan = plan_video(options, scene, size, timeline.fps);
  const int total = static_cast<int>(poses.frames.size());
  // Ctrl-C or SIGTERM from here on stops after the current frame (base/interrupt.h); what the run
  // then leaves is said by interruption_line.
  const double load_s = prepared.load_s + std::chrono::duration<double>(Clock::now() - started).count();
  const base::DeferredInterrupts deferred(
      "the frames on disk are whole, " + poses_file.string() +
      " is not updated (the same command with --no-overwrite renders the rest and lists them all)");
  InterruptedRender stop{0, 0, total, 0, poses_file.string(), 0, options.video};
  if ((stop.signal_number = base::interrupt_signal()) != 0) throw base::Interrupted(stop.signal_number, interruption_line(stop));

  const auto context_started = Clock::now();
  render::Context context(options.context);
  const render::ContextInfo& gl = context.info();
  if (options.verbose) {
    fmt::print(stderr, "quatcam: GL backend {}\nquatcam: GL_VERSION {}\nquatcam: GL_RENDERER {}\nquatcam: GL_MAX_SAMPLES {}\n",
               gl.backend, gl.gl_version, gl.gl_renderer, gl.max_samples);
  }
  check_samples(size.samples, options.samples.has_value(), scene.render, gl.max_samples, gl.gl_renderer);
  render::check_render_size(size, gl);

  // The video's folder first: a file in its way is reported before the frames' folder exists.
  if (options.video) {
    const std::filesystem::path video_file(*options.video);
    base::prepare_output_folder(video_file.has_parent_path() ? video_file.parent_path().string() : ".",
                                "--video's folder");
  }
  base::prepare_output_folder(names.folder.string());
  if (options.layout) {
    // The layout's frame folders (mav0/cam0/data, rgb, images) and ground-truth folders (depth).
    std::set<std::filesystem::path> folders;
    for (const poses::FrameRecord& frame : poses.frames) {
      folders.insert((names.folder / frame.file).parent_path());
      for (const std::string& kind : gt_kinds) folders.insert(gt_path(frame, kind).parent_path());
      if (nerf_mask) folders.insert(nerf_mask_path(frame).parent_path());
    }
    if (options.layout == Layout::bop) {
      for (const std::string& folder : bop_mask_folders(options.bop_scene_id)) folders.insert(names.folder / folder);
    }
    for (const std::filesystem::path& folder : folders) base::prepare_output_folder(folder.string());
  }
  std::optional<image::VideoWriter> video;
  if (video_plan) open_video(*options.video, *video_plan, options.verbose, video);
  render::Renderer renderer(context);
  const double context_s = std::chrono::duration<double>(Clock::now() - context_started).count();
  double draw_list_s = 0.0;
  ProgressReport progress(options.progress, options.progress_interval_s, total);
  std::vector<std::filesystem::path> written;
  const auto wrote = [&](const std::filesystem::path& file) {
    progress.clear();
    written.push_back(file);
    if (on_file_written) on_file_written(file);
  };
  int kept = 0;
  EmptyViewLog empty_views;
  const image::PngCompression compression = options.png_compression.value_or(scene.render.png_compression);
  // Frames are encoded and written on worker threads while the next one renders, and put in
  // place here, in order: a frame on disk means every earlier one of this run is done too.
  const int encoder_threads = options.threads.value_or(default_encoder_threads());
  FrameWriter frames(
      encoder_threads,
      [&](int i, const std::filesystem::path* file) {
        if (file) wrote(*file);
        if (!options.no_frames) {  // this frame is on disk, whole: an interrupted run lists it
          stop.frames_done = i + 1;
          stop.last_frame = poses.frames[static_cast<std::size_t>(i)].frame;
        }
      },
      wrote);
  // One image a frame being rendered and one a thread encoding: more in flight only queue.
  GroundTruthPool ground_truth_pool(static_cast<std::size_t>(std::max(1, encoder_threads)) + 1);
  const render::GroundTruthRequest gt_request = ground_truth_request(gt);
  try {
    // A stop asked (Ctrl-C) ends the loop before the next frame.
    for (int i = 0; i < total && base::interrupt_signal() == 0; ++i) {
      const auto k = static_cast<std::size_t>(i);
      poses::FrameRecord& frame = poses.frames[k];
      const std::filesystem::path file = names.folder / frame.file;
      // --no-overwrite: a frame on disk is this frame already (poses.json was checked above);
      // --skip-existing: a whole PNG is, a partial one (image::is_complete_png) is rendered again.
      // So with each ground-truth file of the frame (a PNG whole, another file there).
      const auto on_disk = [&](const std::filesystem::path& f) {
        std::error_code ec;
        if (options.overwrite == Overwrite::nothing) return std::filesystem::exists(f, ec);
        return f.extension() == ".png" ? image::is_complete_png(f) : std::filesystem::is_regular_file(f, ec);
      };
      bool keep = !options.no_frames && (options.overwrite == Overwrite::nothing || options.overwrite == Overwrite::partial);
      if (keep && write_color) keep = on_disk(file);
      for (const std::string& kind : gt_kinds) keep = keep && on_disk(gt_path(frame, kind));
      if (nerf_mask) keep = keep && on_disk(nerf_mask_path(frame));
      if (options.layout == Layout::bop) {
        for (int g = 0; keep && g < static_cast<int>(scene.instances.size()); ++g) {
          keep = on_disk(names.folder / bop_mask_file(options.bop_scene_id, false, frame.frame, g)) &&
                 on_disk(names.folder / bop_mask_file(options.bop_scene_id, true, frame.frame, g));
        }
      }
      // A kept frame keeps its ground-truth record too.
      if (keep && gt.any() && kept_poses) {
        for (const poses::FrameRecord& old : kept_poses->frames)
          if (old.frame == frame.frame) frame.ground_truth = old.ground_truth;
      }
      kept += keep ? 1 : 0;
      std::optional<FramePng> png;
      std::optional<image::Image> pixels;
      if (!keep || video) {
        const auto list_started = Clock::now();
        const render::DrawList list = scene::build_draw_list(scene, frame_poses[k], size.width, size.height);
        empty_views.check(frame.frame, list, size.width, size.height);
        draw_list_s += std::chrono::duration<double>(Clock::now() - list_started).count();
        pixels = renderer.render(list, size);
        if (!options.no_frames && !keep) {
          // The video needs the pixels too: the encoder gets a copy then, else the frame itself.
          png = FramePng{file, !write_color ? image::Image() : video ? *pixels : std::move(*pixels),
                         frame_text(scene, gl, frame), scene.render.dpi, compression, {}};
        }
        if (gt.any() && !keep) {
          // The next time's draw list moves every item for the flow (frame + 1 at t + 1 / fps).
          std::optional<render::DrawList> next;
          if (gt_request.flow) {
            const double t_next = timeline.start_s + (frame.frame + 1) / timeline.fps;
            next = scene::build_draw_list(scene, scene::poses_at(scene, t_next), size.width, size.height);
          }
          const std::shared_ptr<render::GroundTruthImage> buffers = ground_truth_pool.take(frames);
          render::GroundTruthImage& pass = *buffers;
          renderer.render_ground_truth(list, size, gt_request, next ? &*next : nullptr, pass);
          if (gt.has(scene::Output::flow) && gt.flow_backward) {
            // The backward flow: a second pass whose "next" is frame - 1 at t - 1 / fps.
            const double t_previous = timeline.start_s + (frame.frame - 1) / timeline.fps;
            const render::DrawList previous =
                scene::build_draw_list(scene, scene::poses_at(scene, t_previous), size.width, size.height);
            render::GroundTruthRequest flow_only;
            flow_only.flow = true;
            flow_only.normals = false;
            flow_only.classes = false;
            pass.flow_backward = std::move(renderer.render_ground_truth(list, size, flow_only, &previous).flow);
          }
          // The encoders' hold on the pooled image keeps it from the next frame until the files
          // are encoded.
          const std::shared_ptr<const render::GroundTruthImage> image = buffers;
          if (gt.objects) {
            frame.ground_truth = frame_ground_truth_json(scene, frame_poses[k].world_from_camera,
                                                         scene::instance_poses(scene, frame_poses[k]), *image);
          }
          if (png) {
            png->extra = ground_truth_files(gt, image, [&](std::string_view kind) { return gt_path(frame, kind); });
          }
          if (png && nerf_mask) {
            png->extra.push_back({nerf_mask_path(frame), [image] {
                                    return binary_mask_png(image->width, image->height,
                                                           [&](std::size_t p) { return image->instance[p] != 0; });
                                  }});
          }
          if (png && options.layout == Layout::bop) {
            for (EncodedFile& f : bop_mask_files(scene, image, options.bop_scene_id, frame.frame, names.folder))
              png->extra.push_back(std::move(f));
          }
        }
      }
      frames.submit(i, std::move(png));
      if (video) video->write_frame(*pixels);
      progress.frame_done(frame.frame, i + 1);
    }
    // Stopped or not, the frames rendered are finished and written.
    frames.finish();
    if (video && base::interrupt_signal() == 0) {
      video->finish();
      wrote(video->target());
      stop.video.reset();
    }
  } catch (const base::Interrupted&) {
    // A wait on ffmpeg ended by a stop: handled below like a stop between frames.
    frames.finish();
  }
  if ((stop.signal_number = base::interrupt_signal()) != 0 && video) {
    video.reset();  // kills ffmpeg and removes its temporary file
  }
  // Interrupted, poses.json lists the frames done (and keeps those of earlier runs), no more.
  poses::PoseSequence done = poses;
  if (stop.signal_number != 0) done.frames.resize(static_cast<std::size_t>(stop.frames_done));
  const poses::PoseSequence record = folder_record(kept_poses, done);
  if (stop.signal_number == 0 || stop.frames_done > 0) {
    base::write_file_atomic(poses_file, poses::to_quatcam_json(record));
    wrote(poses_file);
    if (options.layout) write_layout(options, scene, record, imu, names, timeline.frame_count, wrote);
  }
  if (stop.signal_number != 0) {
    progress.clear();
    stop.frames_listed = static_cast<int>(record.frames.size());
    throw base::Interrupted(stop.signal_number, interruption_line(stop));
  }
  progress.finish();
  if (!empty_views.empty()) fmt::print(stderr, "quatcam: warning: {}\n", empty_views.message(options.input));
  if (options.verbose) {
    const double elapsed = std::chrono::duration<double>(Clock::now() - started).count();
    fmt::print(stderr, "quatcam: rendered {} frame(s) of {}x{} ({} samples) in {:.3f} s{}\n", total - kept, size.width,
               size.height, size.samples, elapsed,
               kept ? fmt::format("; kept {} frame(s) already on disk (--no-overwrite)", kept) : "");
    fmt::print(stderr, "quatcam: {}\n", timing_line(load_s, context_s, draw_list_s, renderer.times(), frames.times()));
  }
  return written;
}

}  // namespace quatcam::pipeline
