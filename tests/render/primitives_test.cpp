// Points, lines, shading modes and tone mapping (render/draw_list.h: Topology, Shading,
// ToneMapping) on the real OSMesa context. Small images, one sample per pixel where a size in
// pixels is measured, so that coverage is whole pixels.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>

#include "base/error.h"
#include "image/color.h"
#include "render/context.h"
#include "render/renderer.h"
#include "render_test_support.h"
#include "support/expect_error.h"

namespace quatcam::render {
namespace {

using quatcam::test::expect_precondition_error;

using test::context;
using test::square;

/// A camera at the origin looking along -Z with fy = fx = `f` pixels, centred.
DrawList scene_of(int width, int height, double f = 100.0) {
  DrawList list;
  list.camera.intrinsics = camera::Intrinsics{f, f, (width - 1) / 2.0, (height - 1) / 2.0};
  return list;
}

std::shared_ptr<Mesh> points_at(const std::vector<Eigen::Vector3f>& positions) {
  auto mesh = std::make_shared<Mesh>();
  mesh->name = "points";
  mesh->topology = Topology::points;
  mesh->positions = positions;
  for (std::uint32_t i = 0; i < positions.size(); ++i) mesh->indices.push_back(i);
  return mesh;
}

Material coloured(const Eigen::Vector3f& color) {
  Material m;
  m.base_color = color;
  return m;
}

/// Pixels of row-major RGB `out` whose red channel exceeds 128, in a window.
int lit_pixels(const image::Image& out, int x0, int y0, int x1, int y1, int channel = 0) {
  int n = 0;
  for (int y = std::max(0, y0); y < std::min(out.height, y1); ++y) {
    for (int x = std::max(0, x0); x < std::min(out.width, x1); ++x) n += out.row(y)[out.channels * x + channel] > 128;
  }
  return n;
}

TEST(Points, AreRoundSplatsOfTheirDiameterInPixels) {
  Renderer renderer(context());
  DrawList list = scene_of(41, 41);
  Material m = coloured({1.0f, 1.0f, 1.0f});
  m.point_size_px = 15.0f;
  list.items.push_back({points_at({{0.0f, 0.0f, -2.0f}}), Eigen::Affine3d::Identity(), m});
  const image::Image out = renderer.render(list, {41, 41, 1});
  // A disc of diameter 15: about pi 7.5^2 = 177 pixels, not the 225 of its square.
  const int n = lit_pixels(out, 0, 0, 41, 41);
  EXPECT_NEAR(n, 177, 12);
  EXPECT_GT(out.row(20)[3 * 20], 250);            // the centre
  EXPECT_LT(out.row(20 - 7)[3 * (20 - 7)], 10);   // a corner of the square, outside the disc
  EXPECT_GT(out.row(20)[3 * (20 - 7)], 250);      // the disc's left edge, on its row
}

TEST(Points, SizeInMetresShrinksWithDepthAsFyTimesSizeOverZ) {
  Renderer renderer(context());
  constexpr double kF = 200.0;
  DrawList list = scene_of(121, 61, kF);
  Material m = coloured({1.0f, 1.0f, 1.0f});
  m.point_size_m = 0.2f;  // 20 px at 2 m, 10 px at 4 m
  // Left point at depth 2 (u = 30), right one at depth 4 (u = 90): x = (u - cx) z / f.
  list.items.push_back({points_at({{static_cast<float>((30 - 60) * 2 / kF), 0.0f, -2.0f},
                                   {static_cast<float>((90 - 60) * 4 / kF), 0.0f, -4.0f}}),
                        Eigen::Affine3d::Identity(), m});
  const image::Image out = renderer.render(list, {121, 61, 1});
  // Widths along the centre row.
  EXPECT_NEAR(lit_pixels(out, 0, 30, 60, 31), 20, 1);
  EXPECT_NEAR(lit_pixels(out, 60, 30, 121, 31), 10, 1);
}

TEST(Points, ShowTheMaterialColourTimesTheVertexColourUnlit) {
  Renderer renderer(context());
  DrawList list = scene_of(21, 21);
  list.lights.clear();  // no light at all: points are unlit anyway
  auto mesh = points_at({{0.0f, 0.0f, -2.0f}});
  mesh->colors = {{1.0f, 0.5f, 0.0f, 1.0f}};
  Material m = coloured({0.5f, 1.0f, 1.0f});
  m.point_size_px = 7.0f;
  list.items.push_back({mesh, Eigen::Affine3d::Identity(), m});
  const image::Image out = renderer.render(list, {21, 21, 1});
  const std::uint8_t* p = out.row(10) + 3 * 10;
  EXPECT_NEAR(p[0], image::linear_to_srgb8(Eigen::Vector3f(0.5f, 0.5f, 0.0f))[0], 1);
  EXPECT_NEAR(p[1], image::linear_to_srgb8(Eigen::Vector3f(0.5f, 0.5f, 0.0f))[1], 1);
  EXPECT_EQ(p[2], 0);
}

std::shared_ptr<Mesh> segment(const Eigen::Vector3f& a, const Eigen::Vector3f& b) {
  auto mesh = std::make_shared<Mesh>();
  mesh->name = "segment";
  mesh->topology = Topology::lines;
  mesh->positions = {a, b};
  mesh->indices = {0, 1};
  return mesh;
}

TEST(Lines, AreTheirWidthInPixelsAndCutAtTheNearPlane) {
  Renderer renderer(context());
  for (float width : {1.0f, 5.0f}) {
    SCOPED_TRACE(width);
    DrawList list = scene_of(61, 41);
    Material m = coloured({1.0f, 1.0f, 1.0f});
    m.line_width_px = width;
    // A horizontal segment through the centre row, and one from in front of the camera to
    // behind it (down the view axis, off to the right): its visible part still draws.
    list.items.push_back({segment({-1.0f, 0.0f, -2.0f}, {1.0f, 0.0f, -2.0f}), Eigen::Affine3d::Identity(), m});
    Material vertical = m;
    vertical.base_color = {0.0f, 1.0f, 0.0f};
    list.items.push_back({segment({0.0f, 0.3f, -3.0f}, {0.0f, 0.3f, 3.0f}), Eigen::Affine3d::Identity(), vertical});
    const image::Image out = renderer.render(list, {61, 41, 1});
    // Column 10 crosses the horizontal line only: `width` pixels of red.
    EXPECT_EQ(lit_pixels(out, 10, 0, 11, 41), static_cast<int>(width));
    // The segment through the camera shows as a vertical green line from the centre upwards.
    EXPECT_GT(lit_pixels(out, 0, 0, 61, 15, 1), 5);
  }
}

TEST(Shading, WireframeDrawsTheEdgesOnlyAndEdgesDrawThemOverTheFaces) {
  Renderer renderer(context());
  for (Shading shading : {Shading::wireframe, Shading::edges}) {
    DrawList list = scene_of(41, 41);
    list.background = {0.0f, 0.0f, 1.0f};
    Material m = coloured({1.0f, 1.0f, 1.0f});
    m.unlit = true;
    m.shading = shading;
    m.brdf = Brdf::gltf;
    m.double_sided = false;  // the faces are culled when turned away; the edges never are
    m.line_width_px = 3.0f;
    m.edge_color = {1.0f, 0.0f, 0.0f};
    // Square of 30 px (half 0.3 at 2 m, f = 100), its diagonal edge from (5, 35) to (35, 5).
    list.items.push_back({square(0.3f, -2.0f), Eigen::Affine3d::Identity(), m});
    const image::Image out = renderer.render(list, {41, 41, 1});
    const std::uint8_t* inside = out.row(26) + 3 * 26;   // in a face, off every edge
    const std::uint8_t* on_edge = out.row(20) + 3 * 20;  // on the diagonal
    const std::uint8_t* border = out.row(20) + 3 * 5;    // on the left edge
    if (shading == Shading::wireframe) {
      EXPECT_EQ(inside[2], 255) << "background shows through";
      EXPECT_EQ(on_edge[0], 255);
      EXPECT_EQ(border[1], 255) << "edges in the material colour";
    } else {
      EXPECT_EQ(inside[0], 255);
      EXPECT_EQ(inside[1], 255) << "the face is drawn";
      EXPECT_EQ(on_edge[1], 0) << "the edge colour over it";
      EXPECT_EQ(border[0], 255);
      EXPECT_EQ(border[1], 0);
    }
  }
}

TEST(Shading, NormalsWriteHalfNPlusHalfToTheImage) {
  Renderer renderer(context());
  DrawList list = scene_of(21, 21);
  Material m;
  m.shading = Shading::normals;
  // A square facing +X in world, turned to face the camera: world normal (1, 0, 0)... the
  // camera is rotated instead: it looks along world -X, so the square's +X face faces it.
  list.camera.world_from_camera = Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY());
  Eigen::Affine3d world_from_square(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitY()));
  list.items.push_back({square(1.0f, -2.0f), world_from_square, m});
  const image::Image out = renderer.render(list, {21, 21, 1});
  const std::uint8_t* p = out.row(10) + 3 * 10;
  EXPECT_NEAR(p[0], 255, 1);  // n = (1, 0, 0): (255, 128, 128)
  EXPECT_NEAR(p[1], 128, 1);
  EXPECT_NEAR(p[2], 128, 1);
}

TEST(Shading, FlatIgnoresTheVertexNormals) {
  Renderer renderer(context());
  DrawList list = scene_of(21, 21);
  Light light;
  light.direction_world = {0.0, 0.0, -1.0};
  light.intensity = 2.0f;
  list.lights = {light};
  auto bent = square(1.0f, -2.0f);
  bent->normals.assign(4, Eigen::Vector3f(0.8f, 0.0f, 0.6f));  // 37 degrees off the face normal
  Material flat;
  flat.shading = Shading::flat;
  list.items.push_back({square(1.0f, -2.0f), Eigen::Affine3d::Identity(), Material{}});
  const image::Image truth = renderer.render(list, {21, 21, 1});
  list.items = {{bent, Eigen::Affine3d::Identity(), flat}};
  const image::Image out = renderer.render(list, {21, 21, 1});
  list.items = {{bent, Eigen::Affine3d::Identity(), Material{}}};
  const image::Image smooth = renderer.render(list, {21, 21, 1});
  EXPECT_NEAR(out.row(10)[30], truth.row(10)[30], 1);
  EXPECT_LT(smooth.row(10)[30] + 10, truth.row(10)[30]) << "the bent normals do darken smooth shading";
}

/// The 8-bit sRGB value of linear v.
int srgb8(float v) { return image::linear_to_srgb8(v); }

TEST(ToneMapping, CurvesAndExposureMapTheLinearFrame) {
  Renderer renderer(context());
  struct Case {
    ToneMapping curve;
    float exposure;
    float background;
    float expected;
  };
  // aces(1) = 2.54 / 3.16; neutral: 0.5 - 0.04 below the knee, 2 -> 0.96 (peak compression
  // 1 - 0.24^2 / 1.44, then fully desaturated grey stays grey); none at +1 stop doubles.
  for (const Case& c : {Case{ToneMapping::aces, 0.0f, 1.0f, 2.54f / 3.16f},
                        Case{ToneMapping::khronos_pbr_neutral, 0.0f, 0.5f, 0.46f},
                        Case{ToneMapping::khronos_pbr_neutral, 0.0f, 2.0f, 0.96f},
                        Case{ToneMapping::none, 1.0f, 0.25f, 0.5f},
                        Case{ToneMapping::none, 0.0f, 3.0f, 1.0f}}) {
    SCOPED_TRACE(static_cast<int>(c.curve));
    SCOPED_TRACE(c.background);
    DrawList list = scene_of(8, 8);
    list.background = Eigen::Vector3f::Constant(c.background);
    list.tone_mapping = c.curve;
    list.exposure_ev = c.exposure;
    const image::Image out = renderer.render(list, {8, 8, 4});
    EXPECT_NEAR(out.row(4)[12], srgb8(c.expected), 1);
  }
}

TEST(ToneMapping, KeepsTheAlphaOfATransparentBackground) {
  Renderer renderer(context());
  DrawList list = scene_of(21, 21);
  list.transparent_background = true;
  list.tone_mapping = ToneMapping::aces;
  Material m = coloured({1.0f, 1.0f, 1.0f});
  m.unlit = true;
  list.items.push_back({square(0.02f, -2.0f), Eigen::Affine3d::Identity(), m});
  const image::Image out = renderer.render(list, {21, 21, 1});
  ASSERT_EQ(out.channels, 4);
  EXPECT_EQ(out.row(0)[3], 0);
  EXPECT_EQ(out.row(10)[4 * 10 + 3], 255);
  EXPECT_NEAR(out.row(10)[4 * 10], srgb8(2.54f / 3.16f), 1);
}

TEST(Points, NonPositiveSizesAreRefused) {
  Renderer renderer(context());
  for (int which = 0; which < 3; ++which) {
    DrawList list = scene_of(8, 8);
    Material m;
    if (which == 0) m.point_size_px = 0.0f;
    if (which == 1) m.point_size_m = -1.0f;
    if (which == 2) m.line_width_px = -2.0f;
    list.items.push_back({points_at({{0.0f, 0.0f, -2.0f}}), Eigen::Affine3d::Identity(), m});
    expect_precondition_error([&] { (void)renderer.render(list, {8, 8, 1}); }, "Renderer::render", "must be > 0");
  }
}

}  // namespace
}  // namespace quatcam::render
