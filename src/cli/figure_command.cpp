// `quatcam figure FIGURE.yaml -o out.png`: renders each view of a figure file and composes them
// in a grid with captions and a title into one PNG. `quatcam figure --card FILE -o out.png`:
// the convention card of the camera of a scene or pose file.

#include <fmt/format.h>

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "base/error.h"
#include "cli/commands.h"
#include "figure/figure_file.h"
#include "figure/layout.h"
#include "image/png_io.h"
#include "quatcam_version.h"
#include "render/context.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "text/font.h"

namespace quatcam::cli {
namespace {

struct FigureOptions {
  std::optional<std::string> figure_file;
  std::optional<std::string> card_file;
  std::string output;
  int frame = 0;
  std::optional<int> scale;
  std::optional<int> samples;
};

image::Rgb to_rgb8(const Eigen::Vector3f& srgb) {
  image::Rgb rgb{};
  for (int c = 0; c < 3; ++c) {
    rgb[static_cast<std::size_t>(c)] = static_cast<std::uint8_t>(std::lround(std::clamp(srgb[c], 0.0f, 1.0f) * 255.0f));
  }
  return rgb;
}

int run_figure(const FigureOptions& options, const GlobalFlags& flags) {
  if (options.figure_file.has_value() == options.card_file.has_value()) {
    throw InputError("figure needs exactly one of a FIGURE file and --card FILE");
  }
  if (options.scale && (*options.scale < 1 || *options.scale > scene::kMaxScale)) {
    throw InputError(fmt::format("--scale {} is outside 1…{}", *options.scale, scene::kMaxScale));
  }
  if (options.samples && (*options.samples < 1 || *options.samples > 1 << 16)) {
    throw InputError(fmt::format("--samples {} is outside 1…65536", *options.samples));
  }
  scene::Figure figure = options.figure_file ? scene::load_figure(*options.figure_file)
                                             : scene::convention_card_figure(scene::read_card_camera(*options.card_file, options.frame));
  const double scale = options.scale ? *options.scale : 1.0;
  render::Context context;
  const render::ContextInfo& gl = context.info();
  if (flags.verbose) fmt::print(stderr, "quatcam: GL_RENDERER {}\n", gl.gl_renderer);
  render::Renderer renderer(context);
  std::vector<image::Image> views;
  std::vector<std::string> captions;
  for (scene::FigureView& view : figure.views) {
    scene::Scene& s = view.scene;
    if (options.scale) s.render.scale = scale;
    render::RenderSize size{scene::scaled_side(s.render.width, s.render.scale),
                            scene::scaled_side(s.render.height, s.render.scale), s.render.samples};
    if (options.samples) size.samples = *options.samples;
    if (size.samples > gl.max_samples) {
      const SourceLoc where = options.samples ? SourceLoc{} : s.render.samples_loc;
      throw InputError(where, fmt::format("{}samples {} exceeds GL_MAX_SAMPLES {} of this OpenGL context ({}); "
                                          "expected 1…{}",
                                          options.samples ? "--" : "", size.samples, gl.max_samples, gl.gl_renderer,
                                          gl.max_samples));
    }
    render::check_render_size(size, gl);
    const render::DrawList draw_list = scene::build_draw_list(s, 0.0, size.width, size.height);
    views.push_back(renderer.render(draw_list, size));
    captions.push_back(view.caption);
  }
  image::FigureStyle style;
  style.columns = figure.columns;
  style.gap_px = static_cast<int>(std::lround(figure.gap_px * scale));
  style.caption_size_px = figure.caption_size_px * scale;
  style.title_size_px = figure.title_size_px * scale;
  style.title = figure.title;
  style.background = to_rgb8(figure.background_srgb);
  const image::Image out = image::compose_figure(image::default_font(), views, captions, style);
  image::write_png(options.output, out,
                   {{"Software", "quatcam " QUATCAM_VERSION}, {"Source", gl.gl_renderer},
                    {"quatcam:figure", options.figure_file ? *options.figure_file : "card of " + *options.card_file}});
  fmt::print("{}\n", options.output);
  return 0;
}

}  // namespace

void add_figure_command(CLI::App& app, const GlobalFlags& flags, int& exit_code) {
  auto options = std::make_shared<FigureOptions>();
  CLI::App* cmd = app.add_subcommand(
      "figure",
      "Render a figure file (views of scenes in a grid, with captions and a title) into one PNG, "
      "or with --card the convention card of a scene's or pose file's camera. Prints the "
      "written file's path on stdout.");
  cmd->add_option("figure", options->figure_file, "Figure file (YAML), see README 'Figures'");
  cmd->add_option("--card", options->card_file,
                  "Scene (.yaml) or pose file (quatcam poses.json, TUM, COLMAP images.txt) whose camera the "
                  "convention card shows");
  cmd->add_option("--frame", options->frame, "Frame of --card's file (default 0)");
  cmd->add_option("-o,--output", options->output, "Output PNG (written whole or not at all)")->required();
  cmd->add_option("--scale", options->scale,
                  "Render every view and the text at N times the pixels (1…8), for print");
  cmd->add_option("--samples", options->samples, "Multisamples per pixel (overrides each view's render.samples)");
  cmd->callback([options, &flags, &exit_code] { exit_code = run_figure(*options, flags); });
}

}  // namespace quatcam::cli
