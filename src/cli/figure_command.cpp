// `quatcam figure FIGURE.yaml -o out.png`: renders each view of a figure file and composes them
// in a grid with captions and a title into one PNG. `quatcam figure --card FILE -o out.png`:
// the convention card of the camera of a scene or pose file. The work is
// pipeline::run_figure_job; this file maps options and prints the file written.

#include <fmt/format.h>

#include <memory>

#include "base/error.h"
#include "cli/backend_options.h"
#include "cli/commands.h"
#include "pipeline/figure_job.h"

namespace quatcam::cli {
namespace {

int run_figure(pipeline::FigureJobOptions options, const BackendFlags& backend, const GlobalFlags& flags) {
  options.verbose = flags.verbose;
  options.context = context_options(backend);
  fmt::print("{}\n", pipeline::run_figure_job(options).string());
  return 0;
}

}  // namespace

void add_figure_command(CLI::App& app, const GlobalFlags& flags, int& exit_code) {
  auto options = std::make_shared<pipeline::FigureJobOptions>();
  CLI::App* cmd = app.add_subcommand(
      "figure",
      "Render a figure file (views of scenes in a grid, with captions and a title) into one PNG, "
      "or with --card the convention card of a scene's or pose file's camera. Prints the "
      "written file's path on stdout.");
  cmd->add_option("figure", options->figure_file, "Figure file (YAML), see docs/figures.md");
  cmd->add_option("--card", options->card_file,
                  "Scene (.yaml) or pose file (quatcam poses.json, TUM, COLMAP images.txt) whose camera the "
                  "convention card shows");
  cmd->add_option("--frame", options->frame, "Frame of --card's file (default 0)");
  cmd->add_option("-o,--output", options->output, "Output PNG (written whole or not at all)")->required();
  cmd->add_option("--scale", options->scale,
                  "Render every view and the text at N times the pixels (1…8), for print");
  cmd->add_option("--samples", options->samples, "Multisamples per pixel (overrides each view's render.samples)");
  auto backend = std::make_shared<BackendFlags>();
  add_backend_options(*cmd, *backend);
  cmd->callback([options, backend, &flags, &exit_code] { exit_code = run_figure(*options, *backend, flags); });
}

}  // namespace quatcam::cli
