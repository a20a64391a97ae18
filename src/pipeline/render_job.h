#pragma once
// `render`: a scene file, or a model file made into a scene, into PNG frames DIR/frame_NNNN.png
// (or named by a pattern, output_names.h), an optional video and DIR/poses.json. Each frame's
// poses are computed once (before anything is written, so a bad path fails early), then drawn,
// encoded and recorded. poses.json describes every frame this scene rendered into the folder:
// a run into a folder that holds one merges its frames into it (a --frames range, a shard and a
// resumed run give the bytes of the whole run), and refuses a poses.json of another scene or of
// other settings.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "image/png_compression.h"
#include "pipeline/dataset_layout.h"
#include "pipeline/frame_range.h"
#include "pipeline/scene_input.h"
#include "poses/pose_formats.h"
#include "scene/scene.h"
#include "render/context.h"

namespace quatcam::pipeline {

/// What becomes of files already in the output folder.
enum class Overwrite {
  frames,      ///< the default: frames are replaced; a poses.json of another render is refused
  everything,  ///< --overwrite: frames are replaced, and so is a poses.json of another render
  nothing,     ///< --no-overwrite: frames already on disk are kept (not rendered again: resume)
  partial,     ///< --skip-existing: whole PNG frames on disk are kept (not rendered again: resume);
               ///< missing and partial ones (image::is_complete_png) are rendered
};

/// Progress on stderr (never on stdout, where the written files are listed).
enum class Progress {
  none,      ///< --quiet
  terminal,  ///< one line rewritten in place ("\r\033[K"), cleared before each file is reported
  log,       ///< a plain line every progress_interval_s seconds and at the end (CI logs)
};

/// What the command line asks of a render run: what to draw and at what size (InputOptions,
/// shared with `poses`), and where and how to write it; absent values come from the scene file.
struct RenderJobOptions : InputOptions {
  std::string output;  ///< -o: the frames' folder (created if missing) or a pattern (output_names.h)
  int start_number = 0;                  ///< --start-number: added to the number in file names
  Overwrite overwrite = Overwrite::frames;  ///< --overwrite / --no-overwrite / --skip-existing
  FrameSelection frames;                 ///< --frames A:B, or --start A / --end B
  std::optional<std::string> video;      ///< --video FILE (.mp4, .webm, .gif)
  bool no_frames = false;                ///< the video (and poses.json) only
  /// --png-compression: overrides the scene's render.png.compression (default: standard).
  std::optional<image::PngCompression> png_compression;
  /// --threads: PNG encoder threads (0: encode between frames on the rendering thread);
  /// absent: default_encoder_threads() (frame_writer.h). The files do not depend on it.
  std::optional<int> threads;
  /// --layout: the frames and index files of a dataset format in the -o folder
  /// (pipeline/dataset_layout.h), poses.json beside them; needs -o DIR, not a pattern.
  std::optional<Layout> layout;
  int bop_scene_id = 0;   ///< --bop-scene-id: --layout bop's scene folder (0 … 999999)
  bool verbose = false;   ///< GL backend, version, renderer, ffmpeg command and timing on stderr
  render::ContextOptions context;  ///< --backend, --device (render/context.h)
  /// --strict: a model warning (scene::model_warnings: a texture missing or undecodable) is an
  /// InputError before anything is written, instead of a warning line and a checker.
  bool strict = false;
  /// --outputs: replaces the scene's render.outputs (docs/ground-truth.md).
  std::optional<std::vector<scene::Output>> outputs;
  /// Where a frame's ground-truth file of a kind ("depth.png", … ground_truth_kinds) goes, for
  /// dataset layouts; unset: beside the colour frame (output_file_name with the kind).
  std::function<std::filesystem::path(const poses::FrameRecord& frame, std::string_view kind)> ground_truth_path;
  Progress progress = Progress::none;
  double progress_interval_s = 5.0;  ///< Progress::log: seconds between lines (0: every frame)
  /// Set by a rig's run (pipeline/rig_render.h) for one of its cameras: which camera (euroc:
  /// mav0/cam<index>/, and the layout writes that camera's files alone) and the name of its
  /// poses file in the -o folder (instead of poses.json).
  struct RigCameraRun {
    LayoutInput::RigCamera camera;
    std::string poses_file;
  };
  std::optional<RigCameraRun> rig_camera;
};

/// The progress line after `done` of `total` frames, the last one done being `frame` (its global
/// number), `elapsed_s` seconds after the start:
///   "quatcam: frame 11 (2/3), 4.2 frames/s, 0.2 s left"   while frames remain,
///   "quatcam: frame 12 (3/3), 4.2 frames/s, done in 0.7 s"  after the last.
/// Throws PreconditionError unless 1 <= done <= total.
std::string progress_line(int frame, int done, int total, double elapsed_s);

/// What an interrupted render leaves, for interruption_line.
struct InterruptedRender {
  int signal_number = 0;  ///< SIGINT or SIGTERM
  int frames_done = 0;    ///< this run's first frames, on disk whole (written, or kept by --no-overwrite)
  int frames_total = 0;   ///< this run's frames
  int last_frame = 0;     ///< the global number of the last frame done (frames_done > 0)
  std::string poses_file;  ///< the poses.json written (frames_done > 0)
  int frames_listed = 0;   ///< the frames it lists: the frames done and those of earlier runs
  std::optional<std::string> video;  ///< --video, which an interrupted run does not write
};

/// The one line (without "quatcam: ") that an interrupted render prints on stderr, e.g.
///   "interrupted by SIGINT after frame 11: 12 of 120 frames done, out/poses.json lists them;
///    the same command with --no-overwrite renders the rest"
/// with ", and 8 frames of earlier runs" after "them" when poses.json lists more, and
/// "; out.mp4 not written" for a video; with no frame done:
///   "interrupted by SIGTERM before a frame was done: nothing written; out.mp4 not written".
std::string interruption_line(const InterruptedRender& run);

/// Called with each file's path as soon as it is complete.
using FileWritten = std::function<void(const std::filesystem::path&)>;

/// Runs the whole render. Returns the files written, in order: each frame's PNG (unless
/// no_frames, or kept by Overwrite::nothing), the video (with `video`), then poses.json;
/// `on_file_written` (when set) is told of each as it is written. Writes nothing on stdout;
/// diagnostics (verbose, progress) go to stderr. Checks everything that can fail early before a
/// file is written: the options, the scene, every frame's poses, the output names, an existing
/// poses.json (readable, and of this scene and these settings, unless Overwrite::everything),
/// the video format and ffmpeg, GL_MAX_SAMPLES and the size limits, the output folders. Throws InputError for bad input (option or scene location named) and
/// quatcam::Error for failures of GL, ffmpeg or the disk.
/// SIGINT and SIGTERM (base/interrupt.h, with install_interrupt_handling) stop the run after the
/// current frame, or during a wait on ffmpeg: the video and every temporary file are removed,
/// the frames done stay whole, poses.json is written for them (merged as above) and
/// base::Interrupted is thrown with interruption_line. A second signal stops at once, removing
/// the temporary files; the frames on disk are whole, poses.json is not updated.
/// A scene file with a camera rig (scene::Scene::rig) is rendered by run_rig_render_job
/// (pipeline/rig_render.h), one camera after the other.
std::vector<std::filesystem::path> run_render_job(const RenderJobOptions& options,
                                                  const FileWritten& on_file_written = {});

/// run_render_job of a scene already prepared (prepare_scene), of one camera.
std::vector<std::filesystem::path> run_prepared_render_job(const RenderJobOptions& options, PreparedScene prepared,
                                                           const FileWritten& on_file_written = {});

}  // namespace quatcam::pipeline
