#include "cli/input_options.h"

#include <fmt/format.h>

#include <string>
#include <vector>

namespace quatcam::cli {
namespace {

/// An option X,Y,Z of three numbers into `target`.
void add_vector_option(CLI::App& cmd, const std::string& name, std::optional<Eigen::Vector3d>& target,
                       const std::string& help) {
  cmd.add_option_function<std::vector<double>>(
         name, [&target](const std::vector<double>& v) { target = Eigen::Vector3d(v[0], v[1], v[2]); }, help)
      ->expected(3)
      ->delimiter(',')
      ->type_name("X,Y,Z");
}

}  // namespace

void add_size_options(CLI::App& cmd, pipeline::InputOptions& options) {
  CLI::Option* width = cmd.add_option("--width", options.width, "Image width in pixels (overrides render.width)");
  CLI::Option* height = cmd.add_option("--height", options.height, "Image height in pixels (overrides render.height)");
  cmd.add_option_function<std::string>(
         "--resolution",
         [&options](const std::string& text) {
           // WxH, as F3D's --resolution and ffmpeg's -s take it.
           const std::size_t x = text.find('x');
           std::size_t used_w = 0;
           std::size_t used_h = 0;
           int w = 0;
           int h = 0;
           bool ok = x != std::string::npos && x > 0 && x + 1 < text.size();
           try {
             if (ok) w = std::stoi(text.substr(0, x), &used_w);
             if (ok) h = std::stoi(text.substr(x + 1), &used_h);
           } catch (const std::exception&) {
             ok = false;
           }
           if (!ok || used_w != x || used_h != text.size() - x - 1) {
             throw CLI::ValidationError("--resolution", fmt::format("'{}' is not WIDTHxHEIGHT (e.g. 1280x720)", text));
           }
           options.width = w;
           options.height = h;
         },
         "Image size WIDTHxHEIGHT in pixels, as F3D and ffmpeg take it (the same as --width and --height)")
      ->type_name("WxH")
      ->excludes(width)
      ->excludes(height);
  cmd.add_option("--scale", options.scale,
                 "Integer 1…8: the same picture at N times the width and height, labels and "
                 "other pixel sizes N times larger, PNG resolution 96 N dpi (overrides "
                 "render.scale and render.dpi)");
  cmd.add_option("--fps", options.fps,
                 "Frames per second, overriding render.fps (a model: its animation or turntable)");
}

void add_frame_options(CLI::App& cmd, pipeline::FrameSelection& frames, const std::string& what) {
  CLI::Option* range = cmd.add_option(
      "--frames", frames.frames,
      fmt::format("Frames A:B to {} (end exclusive; A:, :B and a single A work too); frame i is at "
                  "t = i / fps; files keep their global numbers",
                  what));
  cmd.add_option("--start", frames.start, "First frame (Blender's start frame, inclusive; not with --frames)")
      ->excludes(range);
  cmd.add_option("--end", frames.end,
                 "Last frame (Blender's end frame, inclusive: --start 2 --end 4 is --frames 2:5; not "
                 "with --frames)")
      ->excludes(range);
  cmd.add_option("--shard", frames.shard,
                 fmt::format("K/N: only the K-th (0 … N-1) of N contiguous blocks of the frames (of --frames, "
                             "--start/--end, or all), for {}ing a job on N machines; files keep their global "
                             "numbers{}",
                             what, what == "render" ? " and the poses go to poses.shard-K-of-N.json (joined by "
                                                      "`quatcam poses --merge`)"
                                                    : ""));
}

void add_model_options(CLI::App& cmd, pipeline::InputOptions& options) {
  cmd.add_option("--turntable", options.turntable,
                 "Model file only: N frames of one orbit around the auto-framed model");
  cmd.add_option("--animation", options.animation,
                 "Model file only: the animation to play, by name (default: the first)");
  cmd.add_option("--camera", options.camera,
                 "Model file only: the model's camera to look through, by name (default: the "
                 "first; none: auto-framed)");
  add_vector_option(cmd, "--camera-position", options.camera_position,
                    "Model file only: put the camera at X,Y,Z (world, metres), looking at "
                    "--camera-target (default the centre of the model's box), as F3D does");
  add_vector_option(cmd, "--camera-target", options.camera_target,
                    "Model file only: the point X,Y,Z the camera looks at (F3D's focal point); "
                    "without --camera-position the auto-framed camera moves with it");
  add_vector_option(cmd, "--up", options.camera_up,
                    "Model file only: the camera's up direction X,Y,Z (default 0,1,0)");
  cmd.add_option("--fov", options.fov_y_deg,
                 "Model file only: vertical field of view in degrees, 0 < DEG < 180 (default the "
                 "model camera's, else 45)");
}

}  // namespace quatcam::cli
