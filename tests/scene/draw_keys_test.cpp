// The scene keys of how objects are drawn (docs/materials.md): shading, point_size,
// point_size_m, line_width on objects and under render:, and render.exposure / tone_mapping.

#include <gtest/gtest.h>

#include "scene/scene.h"
#include "scene/scene_test_support.h"

namespace quatcam::scene::test {
namespace {

render::DrawList draw_list_of(const std::string& text) {
  const Scene scene = parse(text);
  return build_draw_list(scene, poses_at(scene, 0.0), 64, 48);
}

TEST(DrawKeys, ObjectKeysOverrideTheRenderDefaults) {
  const render::DrawList list = draw_list_of(
      "render: {shading: wireframe, point_size: 5, line_width: 2, exposure: -1.5, tone_mapping: aces}\n"
      "objects:\n"
      "  - {primitive: cube}\n"
      "  - {primitive: sphere, shading: edges, point_size_m: 0.02, line_width: 4}\n"
      "  - {primitive: cone, shading: normals, point_size: 7}\n");
  ASSERT_EQ(list.items.size(), 3u);
  EXPECT_EQ(list.items[0].material.shading, render::Shading::wireframe);
  EXPECT_EQ(list.items[0].material.point_size_px, 5.0f);
  EXPECT_EQ(list.items[0].material.line_width_px, 2.0f);
  EXPECT_EQ(list.items[1].material.shading, render::Shading::edges);
  EXPECT_EQ(list.items[1].material.point_size_m, 0.02f);
  EXPECT_EQ(list.items[1].material.line_width_px, 4.0f);
  EXPECT_EQ(list.items[2].material.shading, render::Shading::normals);
  EXPECT_EQ(list.items[2].material.point_size_px, 7.0f);
  EXPECT_EQ(list.items[2].material.point_size_m, 0.0f);
  EXPECT_EQ(list.exposure_ev, -1.5f);
  EXPECT_EQ(list.tone_mapping, render::ToneMapping::aces);
}

TEST(DrawKeys, DefaultsChangeNothing) {
  const render::DrawList list = draw_list_of("objects:\n  - {primitive: cube}\n");
  EXPECT_EQ(list.items.at(0).material.shading, render::Shading::smooth);
  EXPECT_EQ(list.tone_mapping, render::ToneMapping::none);
  EXPECT_EQ(list.exposure_ev, 0.0f);
}

TEST(DrawKeys, BadValuesAreOneLineErrorsAtTheValue) {
  expect_scene_error_at("objects:\n  - {primitive: cube, shading: glossy}\n", "glossy",
                        "unknown shading 'glossy'; expected flat, smooth, unlit, normals, wireframe or edges");
  expect_scene_error_at("objects:\n  - {primitive: cube, point_size: -2}\n", "-2",
                        "point_size (pixels) must be a positive size, got -2");
  expect_scene_error_at("render: {line_width: 0}\n", "0}", "line_width (pixels) must be a positive size, got 0");
  expect_scene_error_at("objects:\n  - {primitive: cube, point_size: 2, point_size_m: 0.1}\n", "0.1",
                        "point_size (pixels) and point_size_m (metres) are both given");
  expect_scene_error_at("render: {tone_mapping: filmic}\n", "filmic",
                        "unknown tone_mapping 'filmic'; expected none, aces or khronos_pbr_neutral");
  expect_scene_error_at("render: {exposure: 80}\n", "80", "exposure must be a number of stops within -64…64, got 80");
}

}  // namespace
}  // namespace quatcam::scene::test
