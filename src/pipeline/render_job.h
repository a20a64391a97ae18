#pragma once
// `render`: a scene file, or a model file made into a scene, into PNG frames DIR/frame_NNNN.png,
// an optional video and DIR/poses.json. Each frame's poses are computed once (before anything
// is written, so a bad path fails early), then drawn, encoded and recorded.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/scene_input.h"

namespace quatcam::pipeline {

/// What the command line asks of a render run: what to draw and at what size (InputOptions,
/// shared with `poses`), and where and how to write it; absent values come from the scene file.
struct RenderJobOptions : InputOptions {
  std::string output_dir;  ///< folder of the frames and poses.json (created if missing)
  std::optional<std::string> frames;     ///< --frames A:B
  std::optional<std::string> video;      ///< --video FILE (.mp4, .webm, .gif)
  bool no_frames = false;                ///< the video (and poses.json) only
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
