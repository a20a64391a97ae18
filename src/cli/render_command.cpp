// `quatcam render SCENE|MODEL -o DIR`: renders every frame of a scene (or of a model file made
// into a scene by scene::scene_from_model) to DIR/frame_NNNN.png and, with --video, into a video.
// The work is pipeline::run_render_job; this file maps options and prints the files written.

#include <fmt/format.h>
#include <unistd.h>

#include <filesystem>
#include <memory>

#include "cli/commands.h"
#include "cli/input_options.h"
#include "pipeline/render_job.h"

namespace quatcam::cli {
namespace {

int run_render(pipeline::RenderJobOptions options, const GlobalFlags& flags) {
  options.verbose = flags.verbose;
  options.progress = !flags.quiet && isatty(STDERR_FILENO);
  // Each path is printed as soon as its file is complete, so a failure later still lists them.
  pipeline::run_render_job(options, [](const std::filesystem::path& file) { fmt::print("{}\n", file.string()); });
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
      "camera and object poses. Prints each written file's path on stdout.");
  cmd->add_option("scene", options->input,
                  "Scene file (.yaml, .yml, .json), or a model file (anything assimp reads: .glb, "
                  ".gltf, .obj, .fbx, ...) rendered on its own")
      ->required();
  cmd->add_option("-o,--output", options->output_dir, "Folder for the frames (created if missing)")
      ->required();
  add_size_options(*cmd, *options);
  cmd->add_option("--samples", options->samples,
                  "Multisamples per pixel, 1 = no anti-aliasing (overrides render.samples; at "
                  "most GL_MAX_SAMPLES, 4 on llvmpipe)");
  cmd->add_option("--background", options->background,
                  "Background '#rrggbb', 'r,g,b' (sRGB, 0…1) or 'transparent' (RGBA frames), "
                  "overriding render.background");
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
  add_model_options(*cmd, *options);
  cmd->callback([options, &flags, &exit_code] { exit_code = run_render(*options, flags); });
}

}  // namespace quatcam::cli
