// `quatcam render SCENE|MODEL -o DIR`: renders every frame of a scene (or of a model file made
// into a scene by scene::scene_from_model) to DIR/frame_NNNN.png (or a -o pattern) and, with
// --video, into a video. The work is pipeline::run_render_job; this file maps options and
// prints the files written.

#include <fmt/format.h>
#include <unistd.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <string_view>

#include "base/error.h"
#include "cli/backend_options.h"
#include "cli/commands.h"
#include "cli/input_options.h"
#include "pipeline/render_job.h"

namespace quatcam::cli {
namespace {

/// QUATCAM_PROGRESS_INTERVAL: seconds between the progress lines off a terminal (default 5;
/// 0 prints one per frame, which is how the tests see them without waiting).
double progress_interval_s() {
  const char* text = std::getenv("QUATCAM_PROGRESS_INTERVAL");
  if (!text) return 5.0;
  const std::string_view view(text);
  double seconds = -1.0;
  const auto [end, ec] = std::from_chars(view.data(), view.data() + view.size(), seconds);
  if (ec != std::errc() || end != view.data() + view.size() || !std::isfinite(seconds) || seconds < 0.0) {
    throw InputError(fmt::format("QUATCAM_PROGRESS_INTERVAL='{}' is not a number of seconds >= 0", view));
  }
  return seconds;
}

int run_render(pipeline::RenderJobOptions options, const BackendFlags& backend, const GlobalFlags& flags) {
  options.verbose = flags.verbose;
  options.context = context_options(backend);
  options.progress_interval_s = progress_interval_s();
  options.progress = flags.quiet                  ? pipeline::Progress::none
                     : isatty(STDERR_FILENO) != 0 ? pipeline::Progress::terminal
                                                  : pipeline::Progress::log;
  // Each path is printed (and flushed, stdout may be a pipe) as soon as its file is complete, so
  // a failure later still lists them.
  pipeline::run_render_job(options, [](const std::filesystem::path& file) {
    fmt::print("{}\n", file.string());
    std::fflush(stdout);
  });
  return 0;
}

}  // namespace

void add_render_command(CLI::App& app, const GlobalFlags& flags, int& exit_code) {
  auto options = std::make_shared<pipeline::RenderJobOptions>();
  CLI::App* cmd = app.add_subcommand(
      "render",
      "Render a scene file, or a model file on its own (its camera and animation, or "
      "auto-framed), to PNG frames DIR/frame_0000.png, ... (one frame for a static scene), "
      "optionally a video (--video, with ffmpeg), and DIR/poses.json with every frame's exact "
      "camera and object poses. Prints each written file's path on stdout. A later run into the "
      "same folder (another --frames range, --no-overwrite to resume) adds its frames to "
      "poses.json; one of another scene or other settings is refused.");
  cmd->add_option("scene", options->input,
                  "Scene file (.yaml, .yml, .json), or a model file (anything assimp reads: .glb, "
                  ".gltf, .obj, .fbx, ...) rendered on its own")
      ->required();
  cmd->add_option("-o,--output", options->output,
                  "Folder for the frames (created if missing), or a file name pattern: "
                  "DIR/name_####.png (Blender: # run = zero-padded frame number) or "
                  "DIR/name_%04d.png (ffmpeg); poses.json goes into its folder")
      ->required();
  cmd->add_option("--start-number", options->start_number,
                  "Added to the frame number in file names (ffmpeg's -start_number; default 0): "
                  "--start-number 1 names frame 0 ..._0001.png");
  CLI::Option* overwrite =
      cmd->add_flag_callback("--overwrite", [options] { options->overwrite = pipeline::Overwrite::everything; },
                             "Replace existing frames (the default) and also a poses.json of another "
                             "scene or other settings, which is otherwise refused");
  CLI::Option* keep = cmd->add_flag_callback(
      "--no-overwrite", [options] { options->overwrite = pipeline::Overwrite::nothing; },
      "Keep every file already in the folder, rendering only the missing frames (resume); poses.json still "
      "lists them all");
  keep->excludes(overwrite);
  cmd->add_flag_callback("--skip-existing", [options] { options->overwrite = pipeline::Overwrite::partial; },
                         "Keep the whole frames already in the folder, rendering the missing and partial ones "
                         "(a PNG without its IEND chunk at the end, e.g. a copy cut short): resume a shard or "
                         "a run; poses.json still lists them all")
      ->excludes(overwrite)
      ->excludes(keep);
  add_size_options(*cmd, *options);
  cmd->add_option("--samples", options->samples,
                  "Multisamples per pixel, 1 = no anti-aliasing (overrides render.samples; at "
                  "most GL_MAX_SAMPLES, 4 on llvmpipe)");
  cmd->add_option("--background", options->background,
                  "Background '#rrggbb', 'r,g,b' (sRGB, 0…1) or 'transparent' (RGBA frames), "
                  "overriding render.background");
  add_frame_options(*cmd, options->frames, "render");
  CLI::Option* video = cmd->add_option(
      "--video", options->video,
      "Also encode the frames into a video FILE with ffmpeg: .mp4 (H.264, even width and height), "
      ".webm (VP9) or .gif; written whole or not at all");
  cmd->add_flag("--no-frames", options->no_frames,
                "Write no PNG frames, only the --video (and DIR/poses.json)")
      ->needs(video);
  cmd->add_option_function<std::string>(
         "--png-compression",
         [options](const std::string& name) { options->png_compression = image::parse_png_compression(name); },
         "PNG compression of the frames (libdeflate), overriding render.png.compression: fast (level 2, "
         "Up filter: encodes about 1.4x faster, files about 5 % larger), default (level 6, Up filter) or "
         "small (level 12, adaptive filters: about 40x slower, files 8-12 % smaller); see docs/performance.md")
      ->check(CLI::IsMember({"fast", "default", "small"}));
  cmd->add_option_function<std::string>(
         "--outputs",
         [options](const std::string& list) { options->outputs = scene::parse_outputs(list, SourceLoc{"--outputs"}); },
         "What each frame writes, replacing render.outputs: a comma-separated list of color, depth, normal, "
         "instance, class, flow (default: color); see docs/ground-truth.md");
  cmd->add_option("--threads", options->threads,
                  "PNG encoder threads beside rendering (default: one per core; 0 encodes between "
                  "frames); the files are the same for any number")
      ->check(CLI::Range(0, 256));
  cmd->add_option_function<std::string>(
         "--layout", [options](const std::string& name) { options->layout = pipeline::layout_named(name); },
         "Write the frames and index files of a dataset into -o DIR: euroc (mav0/cam0/data/<ns>.png, data.csv, "
         "sensor.yaml, the ground truth, and imu0/ for a camera imu), tum-rgbd (rgb/<t>.png, rgb.txt, "
         "groundtruth.txt), nerfstudio (images/, transforms.json) or bop (<scene>/rgb/, depth/, mask/, mask_visib/, "
         "scene_camera.json, scene_gt.json, scene_gt_info.json); see docs/datasets.md")
      ->check(CLI::IsMember(pipeline::layout_names()));
  cmd->add_option("--bop-scene-id", options->bop_scene_id,
                  "--layout bop: the scene's id, its folder's name with 6 digits (default 0: 000000)")
      ->check(CLI::Range(0, 999999));
  add_model_options(*cmd, *options);
  cmd->add_flag("--strict", options->strict,
                "Refuse (exit 2, nothing written) a model whose texture is missing or cannot be "
                "decoded, instead of a warning and a magenta and black checker");
  auto backend = std::make_shared<BackendFlags>();
  add_backend_options(*cmd, *backend);
  cmd->callback([options, backend, &flags, &exit_code] { exit_code = run_render(*options, *backend, flags); });
}

}  // namespace quatcam::cli
