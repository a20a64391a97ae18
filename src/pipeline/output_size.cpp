#include "pipeline/output_size.h"

#include <fmt/format.h>

#include "base/error.h"

namespace quatcam::pipeline {
namespace {

/// A command-line override of a size; errors name the option.
int checked_override(int value, const char* option, int minimum, int maximum) {
  if (value < minimum || value > maximum) {
    throw InputError(fmt::format("{} {} is outside {}…{}", option, value, minimum, maximum));
  }
  return value;
}

}  // namespace

void check_overrides(const SizeOverrides& overrides) {
  if (overrides.scale) checked_override(*overrides.scale, "--scale", 1, scene::kMaxScale);
  if (overrides.width) checked_override(*overrides.width, "--width", 1, render::kMaxImageSide);
  if (overrides.height) checked_override(*overrides.height, "--height", 1, render::kMaxImageSide);
  if (overrides.samples) checked_override(*overrides.samples, "--samples", 1, kMaxSamplesOverride);
}

OutputSize effective_size(const scene::RenderSettings& settings, const SizeOverrides& overrides) {
  OutputSize out;
  out.scale = settings.scale;
  out.dpi = settings.dpi;
  if (overrides.scale) {
    out.scale = checked_override(*overrides.scale, "--scale", 1, scene::kMaxScale);
    out.dpi = scene::kNominalDpi * *overrides.scale;
  }
  render::RenderSize& size = out.size;
  size = {settings.width, settings.height, settings.samples};
  if (overrides.width) size.width = checked_override(*overrides.width, "--width", 1, render::kMaxImageSide);
  if (overrides.height) size.height = checked_override(*overrides.height, "--height", 1, render::kMaxImageSide);
  // render.scale / render.dpi / --scale: the same framing at scale times the pixels.
  size.width = checked_override(scene::scaled_side(size.width, out.scale), "scaled width", 1, render::kMaxImageSide);
  size.height = checked_override(scene::scaled_side(size.height, out.scale), "scaled height", 1, render::kMaxImageSide);
  if (overrides.samples) size.samples = checked_override(*overrides.samples, "--samples", 1, kMaxSamplesOverride);
  return out;
}

void check_samples(int samples, bool samples_from_option, const scene::RenderSettings& settings,
                   int max_samples, std::string_view gl_renderer) {
  if (samples <= max_samples) return;
  // Name where the request came from: the option, or the scene file's value.
  const SourceLoc where = samples_from_option ? SourceLoc{} : settings.samples_loc;
  throw InputError(where, fmt::format("{}samples {} exceeds GL_MAX_SAMPLES {} of this OpenGL "
                                      "context ({}); expected 1…{}",
                                      samples_from_option ? "--" : "", samples, max_samples,
                                      gl_renderer, max_samples));
}

}  // namespace quatcam::pipeline
