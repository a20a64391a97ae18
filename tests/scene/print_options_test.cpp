// Scene keys for print output: render.scale / render.dpi, camera projection, material opacity.

#include <gtest/gtest.h>

#include "scene/scene.h"
#include "scene/scene_test_support.h"

namespace quatcam::scene::test {
namespace {

constexpr const char* kCamera = "camera: {position: [0, 0, 3]}\n";

TEST(PrintOptions, ScaleAndDpiSetTheOutputScaleAndResolution) {
  const Scene plain = parse(kCamera);
  EXPECT_EQ(plain.render.scale, 1.0);
  EXPECT_FALSE(plain.render.dpi);
  const Scene scaled = parse(std::string("render: {width: 100, height: 50, scale: 3}\n") + kCamera);
  EXPECT_EQ(scaled.render.scale, 3.0);
  EXPECT_EQ(scaled.render.dpi, 288.0);  // 3 x the nominal 96 dpi
  EXPECT_EQ(scaled.render.width, 100);  // width and height stay at scale 1
  const Scene dpi = parse(std::string("render: {width: 64, height: 48, dpi: 300}\n") + kCamera);
  EXPECT_EQ(dpi.render.scale, 300.0 / 96.0);
  EXPECT_EQ(dpi.render.dpi, 300.0);
  EXPECT_EQ(scaled_side(64, dpi.render.scale), 200);  // 64 x 3.125
  EXPECT_EQ(scaled_side(48, dpi.render.scale), 150);
  EXPECT_EQ(scaled_side(1, 0.1), 1);  // never below one pixel
  // The draw list carries the scale for pixel sizes (labels).
  EXPECT_EQ(build_draw_list(scaled, poses_at(scaled, 0.0), 300, 150).pixel_scale, 3.0f);
}

TEST(PrintOptions, BadScaleOrDpiIsReportedWhereGiven) {
  expect_input_error([] { parse("render: {scale: 0}\n"); }, 1, 17, "scale must be an integer within 1…8, got 0");
  expect_input_error([] { parse("render: {scale: 9}\n"); }, 1, 17, "scale must be an integer within 1…8, got 9");
  expect_input_error([] { parse("render: {scale: 1.5}\n"); }, 1, 17, "scale");
  expect_input_error([] { parse("render: {dpi: -3}\n"); }, 1, 15, "dpi must be positive");
  expect_input_error([] { parse("render: {dpi: 1000}\n"); }, 1, 15, "dpi 1000 exceeds 768");
  expect_input_error([] { parse("render: {scale: 2, dpi: 300}\n"); }, 1, 25, "both scale and dpi");
  expect_input_error([] { parse("render: {width: 4000, scale: 5}\n"); }, 1, 30,
                     "4000x480 at scale 5 gives 20000x2400, beyond the limit of 16384");
}

TEST(PrintOptions, OrthographicCameraNeedsOrthoHeightAndReachesTheDrawList) {
  const Scene scene = parse("camera: {projection: orthographic, ortho_height: 2.5, position: [0, 0, 3]}\n");
  EXPECT_EQ(scene.camera.projection, camera::Projection::orthographic);
  EXPECT_EQ(scene.camera.ortho_height_m, 2.5);
  const render::DrawList list = build_draw_list(scene, poses_at(scene, 0.0), 64, 48);
  EXPECT_EQ(list.camera.projection, camera::Projection::orthographic);
  EXPECT_EQ(list.camera.ortho_height_m, 2.5);
  EXPECT_EQ(list.camera.intrinsics.cx, 31.5);  // the principal point stays the image centre
  EXPECT_EQ(parse(kCamera).camera.projection, camera::Projection::perspective);
  expect_input_error([] { parse("camera: {projection: orthographic}\n"); }, 1, 9, "ortho_height");
  expect_input_error([] { parse("camera: {projection: fisheye}\n"); }, 1, 22,
                     "projection must be perspective or orthographic, got 'fisheye'");
  expect_input_error([] { parse("camera: {projection: orthographic, ortho_height: 2, fov_y_deg: 40}\n"); },
                     1, 64, "an orthographic camera takes ortho_height, not fov_y_deg");
  expect_input_error([] { parse("camera: {ortho_height: 2}\n"); }, 1, 24, "ortho_height needs projection: orthographic");
  expect_input_error([] { parse("camera: {projection: orthographic, ortho_height: 0}\n"); }, 1, 50,
                     "ortho_height must be positive");
}

TEST(PrintOptions, MaterialOpacityReachesTheDrawItem) {
  const Scene scene = parse(std::string(kCamera) +
                            "objects:\n  - {name: a, primitive: cube, material: {opacity: 0.3}}\n");
  EXPECT_FLOAT_EQ(build_draw_list(scene, poses_at(scene, 0.0), 64, 48).items.at(0).material.opacity, 0.3f);
  expect_input_error([] { parse("objects:\n  - {name: a, primitive: cube, material: {opacity: 1.2}}\n"); },
                     2, 52, "opacity must be within 0…1, got 1.2");
}

}  // namespace
}  // namespace quatcam::scene::test
