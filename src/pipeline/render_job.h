#pragma once
// `render`: a scene file, or a model file made into a scene, into PNG frames DIR/frame_NNNN.png,
// an optional video and DIR/poses.json. Each frame's poses are computed once (before anything
// is written, so a bad path fails early), then drawn, encoded and recorded.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace quatcam::pipeline {

/// What the command line asks of a render run; absent values come from the scene file.
struct RenderJobOptions {
  std::string input;       ///< scene file (.yaml, .yml, .json) or model file (anything assimp reads)
  std::string output_dir;  ///< folder of the frames and poses.json (created if missing)
  std::optional<int> width;    ///< --width (model files: also the auto-framing's aspect)
  std::optional<int> height;   ///< --height
  std::optional<int> samples;  ///< --samples
  std::optional<int> scale;    ///< --scale
  std::optional<std::string> frames;     ///< --frames A:B
  std::optional<std::string> video;      ///< --video FILE (.mp4, .webm, .gif)
  bool no_frames = false;                ///< the video (and poses.json) only
  std::optional<double> fps;             ///< replaces render.fps (0, 1000]
  std::optional<int> turntable;          ///< model files only: frames of one orbit
  std::optional<std::string> animation;  ///< model files only: animation by name
  std::optional<std::string> camera;     ///< model files only: camera by name
  bool verbose = false;   ///< GL version, renderer, ffmpeg command and timing on stderr
  bool progress = false;  ///< a progress line on stderr after each frame
};

/// Called with each file's path as soon as it is complete.
using FileWritten = std::function<void(const std::filesystem::path&)>;

/// Runs the whole render. Returns the files written, in order: each frame's PNG (unless
/// no_frames), the video (with `video`), then poses.json; `on_file_written` (when set) is told
/// of each as it is written. Writes nothing on stdout; diagnostics (verbose, progress) go to
/// stderr. Checks everything that can fail early before a file is written: the options, the
/// scene, every frame's poses, the video format and ffmpeg, GL_MAX_SAMPLES and the size limits,
/// the output folders. Throws InputError for bad input (option or scene location named) and
/// quatcam::Error for failures of GL, ffmpeg or the disk.
std::vector<std::filesystem::path> run_render_job(const RenderJobOptions& options,
                                                  const FileWritten& on_file_written = {});

}  // namespace quatcam::pipeline
