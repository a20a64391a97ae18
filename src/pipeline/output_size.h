#pragma once
// The size a scene is rendered at: its render settings with the command line's overrides
// (width, height, samples, scale), checked against the limits, and the samples rule against
// the OpenGL context's GL_MAX_SAMPLES. Shared by render and figure jobs; needs no GL.

#include <optional>
#include <string_view>

#include "render/draw_list.h"
#include "scene/scene.h"

namespace quatcam::pipeline {

/// Largest --samples taken before the context's own limit is asked (GL_MAX_SAMPLES is far lower).
inline constexpr int kMaxSamplesOverride = 1 << 16;

/// Command-line overrides of a scene's render settings; absent: the scene's own value.
struct SizeOverrides {
  std::optional<int> width;    ///< --width, pixels before scale, 1…render::kMaxImageSide
  std::optional<int> height;   ///< --height, pixels before scale, 1…render::kMaxImageSide
  std::optional<int> samples;  ///< --samples, 1…kMaxSamplesOverride
  std::optional<int> scale;    ///< --scale, 1…scene::kMaxScale; also sets dpi = 96 scale
};

/// What a scene is rendered at once the overrides are applied.
struct OutputSize {
  render::RenderSize size;    ///< scaled width x height in pixels, and the sample count
  double scale = 1.0;         ///< the effective render.scale (pixel sizes such as labels)
  std::optional<double> dpi;  ///< the PNG resolution (pHYs): render.dpi, or kNominalDpi x --scale
};

/// Checks the overrides on their own, in the order --scale, --width, --height, --samples.
/// Throws InputError "--scale 9 is outside 1…8" (the option, the value and the range).
void check_overrides(const SizeOverrides& overrides);

/// The effective size: width and height from the overrides or `settings`, then scaled by
/// scaled_side(side, scale) with scale = --scale or render.scale; samples from --samples or
/// render.samples. --scale also gives dpi = kNominalDpi x scale; otherwise render.dpi stays.
/// Throws InputError as check_overrides does, then "scaled width N is outside 1…16384" (or
/// height) when the scaled image breaks render::kMaxImageSide.
OutputSize effective_size(const scene::RenderSettings& settings, const SizeOverrides& overrides);

/// The samples rule: `samples` must not exceed the context's GL_MAX_SAMPLES `max_samples`.
/// Throws InputError "samples N exceeds GL_MAX_SAMPLES M of this OpenGL context (RENDERER);
/// expected 1…M", at settings.samples_loc when the count is the scene's, or naming --samples
/// (and no location) when `samples_from_option`.
void check_samples(int samples, bool samples_from_option, const scene::RenderSettings& settings,
                   int max_samples, std::string_view gl_renderer);

}  // namespace quatcam::pipeline
