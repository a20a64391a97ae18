// The effective-size rule of render and figure (overrides, scale and dpi, limits) and the
// samples rule against GL_MAX_SAMPLES, without a GL context.

#include "pipeline/output_size.h"

#include <gtest/gtest.h>

#include "pipeline/pipeline_test_support.h"
#include "scene/scene.h"

namespace quatcam::pipeline {
namespace {

using testing_support::expect_input_error;

scene::RenderSettings settings_of(int width, int height, int samples) {
  scene::RenderSettings settings;
  settings.width = width;
  settings.height = height;
  settings.samples = samples;
  return settings;
}

TEST(EffectiveSize, WithoutOverridesIsTheScenesSize) {
  const OutputSize out = effective_size(settings_of(320, 240, 4), {});
  EXPECT_EQ(out.size.width, 320);
  EXPECT_EQ(out.size.height, 240);
  EXPECT_EQ(out.size.samples, 4);
  EXPECT_EQ(out.scale, 1.0);
  EXPECT_FALSE(out.dpi.has_value());
}

TEST(EffectiveSize, OverridesReplaceWidthHeightAndSamples) {
  const OutputSize out = effective_size(settings_of(320, 240, 4), {100, 50, 1, std::nullopt});
  EXPECT_EQ(out.size.width, 100);
  EXPECT_EQ(out.size.height, 50);
  EXPECT_EQ(out.size.samples, 1);
}

TEST(EffectiveSize, SceneScaleMultipliesTheSidesAndKeepsItsDpi) {
  scene::RenderSettings settings = settings_of(101, 50, 4);
  settings.scale = 2.5;  // render.dpi: 240
  settings.dpi = 240.0;
  const OutputSize out = effective_size(settings, {});
  EXPECT_EQ(out.size.width, 253);  // round(252.5), halves away from zero
  EXPECT_EQ(out.size.height, 125);
  EXPECT_EQ(out.scale, 2.5);
  EXPECT_EQ(out.dpi, 240.0);
}

TEST(EffectiveSize, ScaleOptionReplacesTheScenesScaleAndSetsDpi) {
  scene::RenderSettings settings = settings_of(100, 50, 4);
  settings.scale = 2.0;
  settings.dpi = 192.0;
  const OutputSize out = effective_size(settings, {60, std::nullopt, std::nullopt, 3});
  EXPECT_EQ(out.size.width, 180);  // --width is before scale
  EXPECT_EQ(out.size.height, 150);
  EXPECT_EQ(out.scale, 3.0);
  EXPECT_EQ(out.dpi, 3 * scene::kNominalDpi);
}

TEST(EffectiveSize, OverridesOutOfRangeNameTheOptionAndTheRange) {
  const scene::RenderSettings settings = settings_of(64, 48, 4);
  expect_input_error([&] { (void)effective_size(settings, {0, std::nullopt, std::nullopt, std::nullopt}); },
                     {}, "--width 0 is outside 1…16384");
  expect_input_error([&] { (void)effective_size(settings, {std::nullopt, 16385, std::nullopt, std::nullopt}); },
                     {}, "--height 16385 is outside 1…16384");
  expect_input_error([&] { (void)effective_size(settings, {std::nullopt, std::nullopt, 0, std::nullopt}); },
                     {}, "--samples 0 is outside 1…65536");
  expect_input_error([&] { (void)effective_size(settings, {std::nullopt, std::nullopt, std::nullopt, 9}); },
                     {}, "--scale 9 is outside 1…8");
  expect_input_error([&] { (void)effective_size(settings, {std::nullopt, std::nullopt, std::nullopt, 0}); },
                     {}, "--scale 0 is outside 1…8");
}

TEST(EffectiveSize, ScaledImageBeyondTheSideLimitIsRefused) {
  expect_input_error([] { (void)effective_size(settings_of(64, 48, 4), {4000, std::nullopt, std::nullopt, 5}); },
                     {}, "scaled width 20000 is outside 1…16384");
  expect_input_error([] { (void)effective_size(settings_of(64, 4000, 4), {std::nullopt, std::nullopt, std::nullopt, 8}); },
                     {}, "scaled height 32000 is outside 1…16384");
}

TEST(EffectiveSize, ScaleIsCheckedFirst) {
  // Both --scale and --width are wrong: the message names --scale, as the command always did.
  expect_input_error([] { (void)effective_size(settings_of(64, 48, 4), {0, std::nullopt, std::nullopt, 9}); },
                     {}, "--scale 9 is outside 1…8");
  expect_input_error([] { check_overrides({0, std::nullopt, 0, 9}); }, {}, "--scale 9 is outside 1…8");
  expect_input_error([] { check_overrides({std::nullopt, std::nullopt, 70000, std::nullopt}); }, {},
                     "--samples 70000 is outside 1…65536");
  EXPECT_NO_THROW(check_overrides({16384, 1, 65536, 8}));
}

TEST(CheckSamples, AtMostTheContextsMaximumPasses) {
  EXPECT_NO_THROW(check_samples(4, false, settings_of(64, 48, 4), 4, "llvmpipe"));
  EXPECT_NO_THROW(check_samples(1, true, settings_of(64, 48, 4), 4, "llvmpipe"));
}

TEST(CheckSamples, SceneValueBeyondTheMaximumNamesItsLocation) {
  const scene::Scene scene = scene::parse_scene("render: {width: 64, height: 48, samples: 8}\n", "scene.yaml");
  expect_input_error([&] { check_samples(8, false, scene.render, 4, "llvmpipe"); },
                     scene.render.samples_loc,
                     "samples 8 exceeds GL_MAX_SAMPLES 4 of this OpenGL context (llvmpipe); expected 1…4");
  EXPECT_EQ(scene.render.samples_loc.file, "scene.yaml");
  EXPECT_EQ(scene.render.samples_loc.line, 1);
}

TEST(CheckSamples, OptionBeyondTheMaximumNamesTheOption) {
  const scene::Scene scene = scene::parse_scene("render: {width: 64, height: 48, samples: 2}\n", "scene.yaml");
  expect_input_error([&] { check_samples(16, true, scene.render, 4, "llvmpipe"); }, {},
                     "--samples 16 exceeds GL_MAX_SAMPLES 4 of this OpenGL context (llvmpipe); expected 1…4");
}

}  // namespace
}  // namespace quatcam::pipeline
