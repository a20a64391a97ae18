#include "pipeline/figure_job.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "base/error.h"
#include "figure/figure_file.h"
#include "figure/layout.h"
#include "image/png_io.h"
#include "math/quaternion.h"
#include "pipeline/output_size.h"
#include "quatcam_version.h"
#include "model/model.h"
#include "pipeline/view_warning.h"
#include "render/context.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "text/font.h"

namespace quatcam::pipeline {
namespace {

/// The grid style of `figure`, its pixel sizes times `scale`.
figure::FigureStyle figure_style(const figure::Figure& figure, double scale) {
  figure::FigureStyle style;
  style.columns = figure.columns;
  style.gap_px = static_cast<int>(std::lround(figure.gap_px * scale));
  style.caption_size_px = figure.caption_size_px * scale;
  style.title_size_px = figure.title_size_px * scale;
  style.title = figure.title;
  style.background = figure.background;
  return style;
}

}  // namespace

std::filesystem::path run_figure_job(const FigureJobOptions& options) {
  if (options.figure_file.has_value() == options.card_file.has_value()) {
    throw InputError("figure needs exactly one of a FIGURE file and --card FILE");
  }
  const SizeOverrides overrides{std::nullopt, std::nullopt, options.samples, options.scale};
  check_overrides(overrides);
  // A model file is not YAML: say what it is instead of quoting it as a bad figure or pose file.
  const std::string& input = options.figure_file ? *options.figure_file : *options.card_file;
  if (model::has_model_extension(input)) {
    throw InputError(SourceLoc{input, 0, 0},
                     fmt::format("this is a model file; {} takes {} (render a model with `quatcam render {} -o DIR`)",
                                 options.figure_file ? "figure" : "--card", options.figure_file ? "a figure file (YAML)" : "a scene or pose file",
                                 input));
  }
  math::NormalisationReport normalisations;
  figure::Figure figure;
  if (options.figure_file) {
    figure = figure::load_figure(*options.figure_file);
    for (const figure::FigureView& view : figure.views) normalisations.merge(view.scene.normalisations);
  } else {
    const figure::CardCamera card = figure::read_card_camera(*options.card_file, options.frame);
    normalisations = card.normalisations;
    figure = figure::convention_card_figure(card);
  }
  if (options.verbose && !normalisations.empty()) fmt::print(stderr, "quatcam: {}\n", math::to_string(normalisations));
  render::Context context(options.context);
  const render::ContextInfo& gl = context.info();
  if (options.verbose) fmt::print(stderr, "quatcam: GL backend {}\nquatcam: GL_RENDERER {}\n", gl.backend, gl.gl_renderer);
  render::Renderer renderer(context);
  std::vector<image::Image> views;
  std::vector<std::string> captions;
  int view_number = 0;
  for (figure::FigureView& view : figure.views) {
    ++view_number;
    scene::Scene& s = view.scene;
    const OutputSize out = effective_size(s.render, overrides);
    s.render.scale = out.scale;
    s.render.dpi = out.dpi;
    check_samples(out.size.samples, options.samples.has_value(), s.render, gl.max_samples, gl.gl_renderer);
    render::check_render_size(out.size, gl);
    const render::DrawList list = scene::build_draw_list(s, scene::poses_at(s, 0.0), out.size.width, out.size.height);
    EmptyViewLog empty_view;
    empty_view.check(0, list, out.size.width, out.size.height);
    if (!empty_view.empty()) {
      fmt::print(stderr, "quatcam: warning: {}\n",
                 empty_view.message(fmt::format("{} view {}{}", input, view_number, view.caption.empty() ? "" : fmt::format(" ('{}')", view.caption))));
    }
    views.push_back(renderer.render(list, out.size));
    captions.push_back(view.caption);
  }
  const double scale = options.scale ? *options.scale : 1.0;
  const image::Image composed = figure::compose_figure(text::default_font(), views, captions, figure_style(figure, scale));
  const std::filesystem::path output = options.output;
  image::write_png(output, composed,
                   {{"Software", "quatcam " QUATCAM_VERSION}, {"Source", gl.gl_renderer},
                    {"quatcam:figure", options.figure_file ? *options.figure_file : "card of " + *options.card_file}});
  return output;
}

}  // namespace quatcam::pipeline
