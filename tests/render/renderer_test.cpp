// Renderer tests on a real GL context (the backend QUATCAM_BACKEND names, else auto: OSMesa
// where built, else EGL): nothing is mocked. A context that cannot be made fails these tests
// with the reason, it never skips them.

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <set>

#include <fmt/format.h>

#include "base/error.h"
#include "image/downscale.h"
#include "render/context.h"
#include "render/mesh_variant.h"
#include "render/program.h"
#include "render/renderer.h"
#include "render_test_support.h"
#include "scene/scene.h"
#include "support/expect_error.h"
#include "test_paths.h"

namespace quatcam::render {
namespace {

using quatcam::test::expect_input_error;
using quatcam::test::expect_precondition_error;
using quatcam::test::kNoSourceLoc;

using test::context;
using test::square;

Material unlit(const Eigen::Vector3f& color) {
  Material m;
  m.base_color = color;
  m.unlit = true;
  return m;
}

DrawList empty_scene(int width, int height) {
  DrawList list;
  list.camera.intrinsics = camera::intrinsics_from_fov_y(0.8, width, height);
  return list;
}

TEST(Context, GrantsCoreProfile33OrNewerWithoutWindowSystem) {
  const ContextInfo& info = context().info();
  EXPECT_GE(info.major * 10 + info.minor, 33) << info.gl_version;
  EXPECT_NE(info.gl_version.find("Core Profile"), std::string::npos) << info.gl_version;
  EXPECT_FALSE(info.gl_renderer.empty());
  EXPECT_GE(info.max_samples, 1);
  EXPECT_GE(info.max_renderbuffer_size, 1024);
  std::cout << "GL_VERSION " << info.gl_version << "\nGL_RENDERER " << info.gl_renderer
            << "\nGL_MAX_SAMPLES " << info.max_samples << "\n";
}

TEST(Renderer, ClearsToTheBackgroundEncodedAsSrgb) {
  Renderer renderer(context());
  DrawList list = empty_scene(32, 24);
  // Linear values in the middle of their 8-bit sRGB steps, so half-float storage cannot tip
  // the rounding: sRGB 188 (0.7363), 128 (0.5020), 0.
  list.background = {0.5028865f, 0.2158605f, 0.0f};
  const image::Image out = renderer.render(list, {32, 24, 4});
  ASSERT_EQ(out.channels, 3);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      const std::uint8_t* p = out.row(y) + 3 * x;
      ASSERT_EQ(p[0], 188);
      ASSERT_EQ(p[1], 128);
      ASSERT_EQ(p[2], 0);
    }
  }
}

TEST(Renderer, AmbientLightIsAppliedInLinearSpace) {
  Renderer renderer(context());
  DrawList list = empty_scene(16, 16);
  Material m;
  m.base_color = {0.5028865f, 0.2158605f, 0.0512695f};  // centres of sRGB steps 188, 128, 64
  list.items.push_back({square(10.0f, -2.0f), Eigen::Affine3d::Identity(), m});
  Light ambient;
  ambient.type = Light::Type::ambient;
  ambient.intensity = 1.0f;
  list.lights = {ambient};
  const image::Image out = renderer.render(list, {16, 16, 1});
  const std::uint8_t* p = out.row(8) + 3 * 8;
  // radiance = base * ambient (no diffuse falloff): 8-bit sRGB of the linear values.
  EXPECT_EQ(p[0], 188);
  EXPECT_EQ(p[1], 128);
  EXPECT_EQ(p[2], 64);
}

// A world point must land on the pixel that CONVENTIONS.md's intrinsics predict:
// u = fx X / Z + cx, v = fy Y / Z + cy in the OpenCV frame, centre of the top-left pixel at 0.
TEST(Renderer, PointLandsOnThePixelTheIntrinsicsPredict) {
  Renderer renderer(context());
  constexpr int kWidth = 80;
  constexpr int kHeight = 60;
  DrawList list;
  list.camera.intrinsics = camera::Intrinsics{90.0, 70.0, 35.25, 31.75};  // off-centre on purpose
  list.background = {0.0f, 0.0f, 0.0f};
  // OpenCV camera-frame point; in the OpenGL camera frame y and z flip.
  const Eigen::Vector3d p_cv(0.31, -0.17, 2.0);
  const double u = 90.0 * p_cv.x() / p_cv.z() + 35.25;
  const double v = 70.0 * p_cv.y() / p_cv.z() + 31.75;
  // A square 3 px wide around the point, drawn white and unlit: its weighted centroid is (u, v).
  const float half = static_cast<float>(1.5 * p_cv.z() / 90.0);
  Eigen::Affine3d world_from_square = Eigen::Affine3d::Identity();
  world_from_square.translation() = Eigen::Vector3d(p_cv.x(), -p_cv.y(), -p_cv.z());
  world_from_square.scale(Eigen::Vector3d(1.0, 90.0 / 70.0, 1.0));  // 3 px tall too
  list.items.push_back({square(half, 0.0f), world_from_square, unlit({1.0f, 1.0f, 1.0f})});
  const image::Image out = renderer.render(list, {kWidth, kHeight, 4});
  double sum = 0.0, su = 0.0, sv = 0.0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      // Undo sRGB so that coverage, not its encoding, weighs the centroid.
      const double c = out.row(y)[3 * x] / 255.0;
      const double w = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
      sum += w;
      su += w * x;
      sv += w * y;
    }
  }
  ASSERT_GT(sum, 5.0);  // about 9 pixels' worth of white
  // 0.05 px: 4x multisampling quantises coverage of each edge pixel in quarters.
  EXPECT_NEAR(su / sum, u, 0.05);
  EXPECT_NEAR(sv / sum, v, 0.05);
}

TEST(Renderer, NearerSurfaceWinsWhateverTheDrawOrder) {
  Renderer renderer(context());
  for (bool near_first : {true, false}) {
    DrawList list = empty_scene(16, 16);
    const DrawItem near{square(5.0f, -2.0f), Eigen::Affine3d::Identity(), unlit({1.0f, 0.0f, 0.0f})};
    const DrawItem far{square(5.0f, -3.0f), Eigen::Affine3d::Identity(), unlit({0.0f, 0.0f, 1.0f})};
    list.items = near_first ? std::vector<DrawItem>{near, far} : std::vector<DrawItem>{far, near};
    const image::Image out = renderer.render(list, {16, 16, 4});
    const std::uint8_t* p = out.row(8) + 3 * 8;
    EXPECT_EQ(p[0], 255) << "near drawn first: " << near_first;
    EXPECT_EQ(p[2], 0) << "near drawn first: " << near_first;
  }
}

TEST(Renderer, TransparentBackgroundGivesStraightAlpha) {
  Renderer renderer(context());
  DrawList list = empty_scene(40, 40);
  list.transparent_background = true;
  list.background = {1.0f, 1.0f, 1.0f};  // ignored when transparent
  // Half-size 0.31 at 2 m puts the edges 0.17 px into a pixel: some of its 4 samples covered.
  list.items.push_back({square(0.31f, -2.0f), Eigen::Affine3d::Identity(), unlit({0.5028865f, 0.2158605f, 0.0512695f})});
  const image::Image out = renderer.render(list, {40, 40, 4});
  ASSERT_EQ(out.channels, 4);
  EXPECT_EQ(out.row(0)[3], 0) << "corner is empty: alpha 0";
  const std::uint8_t* centre = out.row(20) + 4 * 20;
  EXPECT_EQ(centre[3], 255);
  EXPECT_EQ(centre[0], 188);
  int partial = 0;
  for (int y = 0; y < 40; ++y) {
    for (int x = 0; x < 40; ++x) {
      const std::uint8_t* p = out.row(y) + 4 * x;
      if (p[3] > 0 && p[3] < 255) {
        ++partial;
        // Straight alpha: an edge pixel keeps the surface colour, only its alpha drops.
        EXPECT_NEAR(p[0], 188, 1) << x << "," << y;
      }
    }
  }
  EXPECT_GT(partial, 0) << "multisampled edges have partial coverage";
}

TEST(Renderer, SameDrawListGivesIdenticalPixels) {
  Renderer renderer(context());
  DrawList list = empty_scene(64, 48);
  Material lit;
  list.items.push_back({square(0.5f, -2.0f), Eigen::Affine3d(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY())), lit});
  Light key;
  key.direction_world = Eigen::Vector3d(0.3, -0.4, -1.0).normalized();
  key.intensity = 3.0f;
  list.lights = {key};
  const image::Image a = renderer.render(list, {64, 48, 4});
  const image::Image b = renderer.render(list, {64, 48, 4});
  EXPECT_EQ(a, b);
}

TEST(Renderer, RefusesMoreSamplesThanTheContextOffersNamingTheMaximum) {
  const ContextInfo& info = context().info();
  try {
    check_render_size({64, 64, info.max_samples + 1}, info);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("GL_MAX_SAMPLES " + std::to_string(info.max_samples)),
              std::string::npos)
        << e.what();
  }
}

TEST(Renderer, RefusesSizesBeyondTheDocumentedLimits) {
  const ContextInfo& info = context().info();
  expect_input_error([&] { (void)check_render_size({0, 10, 1}, info); },
                     kNoSourceLoc, "image size 0x10 must be at least 1x1");
  expect_input_error([&] { (void)check_render_size({10, -1, 1}, info); },
                     kNoSourceLoc, "image size 10x-1 must be at least 1x1");
  expect_input_error([&] { (void)check_render_size({kMaxImageSide + 1, 10, 1}, info); },
                     kNoSourceLoc,
                     "image size 16385x10 exceeds the limit of 16384 pixels per side");
  expect_input_error([&] { (void)check_render_size({10, 10, 0}, info); },
                     kNoSourceLoc, "samples 0 must be at least 1");
  // Within each side's limit but beyond the framebuffer budget (2^27 samples).
  expect_input_error(
      [&] {
        (void)check_render_size({16384, 16384, 1}, info);
      },
      kNoSourceLoc,
      "framebuffer of 16384x16384 pixels x 1 samples = 268435456 samples exceeds the limit of "
      "134217728");
  EXPECT_NO_THROW(check_render_size({1920, 1080, 4}, info));
}

TEST(Renderer, RejectsMeshWhoseArraysDisagree) {
  Renderer renderer(context());
  DrawList list = empty_scene(8, 8);
  auto mesh = std::make_shared<Mesh>(*square(1.0f, -2.0f));
  mesh->normals.pop_back();
  list.items.push_back({mesh, Eigen::Affine3d::Identity(), Material{}});
  expect_precondition_error([&] { (void)renderer.render(list, {8, 8, 1}); },
                            "Renderer::render", "mesh 'square': 4 positions, 3 normals");
}

TEST(Program, CompileErrorNamesTheShaderFileAndTheDriversLog) {
  (void)context();
  try {
    Program program("broken.vert", "#version 330 core\nvoid main() { gl_Position = no_such_thing; }\n",
                    "mesh.frag", "#version 330 core\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n");
    FAIL() << "expected quatcam::Error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("broken.vert"), std::string::npos) << what;
    EXPECT_NE(what.find("no_such_thing"), std::string::npos) << what;
  }
}

TEST(Program, EveryMeshVariantCompilesAndLinks) {
  (void)context();
  std::set<unsigned> keys;
  for (unsigned bits = 0; bits < 512; ++bits) {
    const MeshVariant v{(bits & 1) != 0,  (bits & 2) != 0,  (bits & 4) != 0,   (bits & 8) != 0,
                        (bits & 16) != 0, (bits & 32) != 0, (bits & 64) != 0,  (bits & 128) != 0,
                        (bits & 256) != 0};
    keys.insert(v.key());
    const std::string fragment = mesh_fragment_source(v);
    EXPECT_NE(fragment.find(fmt::format("#define QC_ENVIRONMENT {}\n", int{v.environment})), std::string::npos);
    EXPECT_NO_THROW(mesh_program(v)) << v.defines();
  }
  EXPECT_EQ(keys.size(), 512u);  // a key per feature set: no two variants share a cached program
}

TEST(Program, MeshFragWithoutVariantDefinesIsRefused) {
  (void)context();
  try {
    Program("mesh.vert", "mesh.frag");
    FAIL() << "mesh.frag compiled without its variant's defines";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("mesh_fragment_source"), std::string::npos) << e.what();
  }
}

TEST(MeshVariant, FollowsTheMaterialAndTheEnvironment) {
  Material m;
  DrawList off;
  DrawList on;
  on.environment.enabled = true;
  Light spot;
  spot.type = Light::Type::spot;
  on.lights = {Light{}, spot};
  EXPECT_EQ(mesh_variant(m, off).key(), 0u);  // classic, untextured, lit: the plain variant
  EXPECT_TRUE(mesh_variant(m, on).environment);
  EXPECT_TRUE(mesh_variant(m, on).positional_lights);
  EXPECT_FALSE(mesh_variant(m, off).positional_lights);
  m.shading = Shading::unlit;
  EXPECT_TRUE(mesh_variant(m, on).unlit);
  EXPECT_FALSE(mesh_variant(m, on).environment);  // unlit surfaces take no light
  EXPECT_FALSE(mesh_variant(m, on).positional_lights);
  m.shading = Shading::normals;
  EXPECT_TRUE(mesh_variant(m, off).normals);
  EXPECT_FALSE(mesh_variant(m, off).unlit);
  Material textured;
  textured.base_color_texture.image = std::make_shared<image::Image>(1, 1, 3);
  EXPECT_FALSE(mesh_variant(textured, off).textures);  // the classic BRDF samples no texture
  textured.brdf = Brdf::gltf;
  EXPECT_TRUE(mesh_variant(textured, off).gltf);
  EXPECT_TRUE(mesh_variant(textured, off).textures);
  EXPECT_FALSE(mesh_variant(textured, off).alpha_test);  // opaque: no discard, early depth test
  textured.alpha_mode = AlphaMode::mask;
  EXPECT_TRUE(mesh_variant(textured, off).alpha_test);
  textured.alpha_mode = AlphaMode::opaque;
  textured.opacity = 0.5f;
  EXPECT_TRUE(mesh_variant(textured, off).alpha_test);
  // The prefiltered specular: glTF under an environment that has its chain.
  EXPECT_FALSE(mesh_variant(textured, on).environment_specular);  // no chain: the irradiance
  on.environment.specular = std::make_shared<const std::vector<image::RadianceMap>>(1);
  EXPECT_TRUE(mesh_variant(textured, on).environment_specular);
  EXPECT_FALSE(mesh_variant(Material{}, on).environment_specular);  // the classic BRDF: diffuse only
}

TEST(Projection, FovIntrinsicsFollowTheConventions) {
  const camera::Intrinsics k = camera::intrinsics_from_fov_y(M_PI / 2, 640, 480);
  EXPECT_NEAR(k.fy, 240.0, 1e-12);  // (h/2) / tan(45°)
  EXPECT_EQ(k.fx, k.fy);
  EXPECT_EQ(k.cx, 319.5);
  EXPECT_EQ(k.cy, 239.5);
}

// ---- translucency (Material::opacity) ---------------------------------------------------------

/// sRGB encoding of a linear value, as the renderer rounds it.
int srgb8(double linear) {
  const double e = linear <= 0.0031308 ? 12.92 * linear : 1.055 * std::pow(linear, 1.0 / 2.4) - 0.055;
  return static_cast<int>(std::lround(e * 255.0));
}

/// One pixel of an RGB(A) image, as ints.
std::array<int, 4> pixel_at(const image::Image& image, int x, int y) {
  const std::uint8_t* p = image.row(y) + image.channels * x;
  return {p[0], p[1], p[2], image.channels == 4 ? p[3] : 255};
}

Material translucent(const Eigen::Vector3f& color, float opacity) {
  Material m = unlit(color);
  m.opacity = opacity;
  return m;
}

/// A closed axis-aligned cube of half-size `half` around the origin (8 corners, 12 triangles).
std::shared_ptr<const Mesh> cube(float half) {
  auto mesh = std::make_shared<Mesh>();
  mesh->name = "cube";
  for (int i = 0; i < 8; ++i) {
    const Eigen::Vector3f p((i & 1) ? half : -half, (i & 2) ? half : -half, (i & 4) ? half : -half);
    mesh->positions.push_back(p);
    mesh->normals.push_back(p.normalized());
  }
  mesh->indices = {0, 2, 1, 1, 2, 3, 4, 5, 6, 5, 7, 6, 0, 1, 4, 1, 5, 4,
                   2, 6, 3, 3, 6, 7, 0, 4, 2, 2, 4, 6, 1, 3, 5, 3, 7, 5};
  return mesh;
}

// Half-float framebuffer storage and 8-bit rounding: one sRGB step.
constexpr int kBlendTolerance = 1;

TEST(Renderer, TranslucentItemBlendsWithTheBackgroundAtItsOpacity) {
  Renderer renderer(context());
  DrawList list = empty_scene(32, 32);
  list.background = {0.0f, 0.0f, 1.0f};
  list.items.push_back({square(5.0f, -2.0f), Eigen::Affine3d::Identity(), translucent({1.0f, 0.0f, 0.0f}, 0.25f)});
  const auto p = pixel_at(renderer.render(list, {32, 32, 4}), 16, 16);
  // Linear light: 0.25 red + 0.75 blue.
  EXPECT_NEAR(p[0], srgb8(0.25), kBlendTolerance);
  EXPECT_EQ(p[1], 0);
  EXPECT_NEAR(p[2], srgb8(0.75), kBlendTolerance);
}

TEST(Renderer, TranslucentItemsAreSortedBackToFrontWhateverTheListOrder) {
  Renderer renderer(context());
  std::vector<image::Image> results;
  for (bool near_first : {true, false}) {
    DrawList list = empty_scene(32, 32);
    list.background = {0.0f, 0.0f, 1.0f};
    const DrawItem near{square(5.0f, -2.0f), Eigen::Affine3d::Identity(), translucent({0.0f, 1.0f, 0.0f}, 0.5f)};
    const DrawItem far{square(5.0f, -3.0f), Eigen::Affine3d::Identity(), translucent({1.0f, 0.0f, 0.0f}, 0.5f)};
    list.items = near_first ? std::vector<DrawItem>{near, far} : std::vector<DrawItem>{far, near};
    results.push_back(renderer.render(list, {32, 32, 4}));
    // green over (red over blue): 0.5 g + 0.25 r + 0.25 b.
    const auto p = pixel_at(results.back(), 16, 16);
    EXPECT_NEAR(p[0], srgb8(0.25), kBlendTolerance) << near_first;
    EXPECT_NEAR(p[1], srgb8(0.5), kBlendTolerance) << near_first;
    EXPECT_NEAR(p[2], srgb8(0.25), kBlendTolerance) << near_first;
  }
  EXPECT_EQ(results[0], results[1]);
}

TEST(Renderer, TranslucentClosedMeshShowsOneLayerAndOpaqueItemsHideIt) {
  Renderer renderer(context());
  DrawList list = empty_scene(32, 32);
  list.background = {0.0f, 0.0f, 0.0f};
  Eigen::Affine3d at = Eigen::Affine3d::Identity();
  at.translation() = Eigen::Vector3d(0.0, 0.0, -4.0);
  list.items.push_back({cube(0.5f), at, translucent({1.0f, 1.0f, 1.0f}, 0.5f)});
  // An opaque red square in front of the cube's right half.
  Eigen::Affine3d right = Eigen::Affine3d::Identity();
  right.translation() = Eigen::Vector3d(0.6, 0.0, -3.0);
  list.items.push_back({square(0.5f, 0.0f), right, unlit({1.0f, 0.0f, 0.0f})});
  const image::Image out = renderer.render(list, {32, 32, 4});
  // The front face only, once: 0.5 (two layers would give 0.75).
  const auto cube_centre = pixel_at(out, 13, 16);
  EXPECT_NEAR(cube_centre[0], srgb8(0.5), kBlendTolerance);
  EXPECT_NEAR(cube_centre[1], srgb8(0.5), kBlendTolerance);
  const auto covered = pixel_at(out, 20, 16);
  EXPECT_EQ(covered[0], 255);
  EXPECT_EQ(covered[1], 0);
}

TEST(Renderer, TranslucentItemOnTransparentBackgroundKeepsItsColourAtAlphaOpacity) {
  Renderer renderer(context());
  DrawList list = empty_scene(32, 32);
  list.transparent_background = true;
  list.items.push_back({square(5.0f, -2.0f), Eigen::Affine3d::Identity(),
                        translucent({0.5028865f, 0.2158605f, 0.0512695f}, 0.25f)});
  const auto p = pixel_at(renderer.render(list, {32, 32, 4}), 16, 16);
  EXPECT_NEAR(p[3], 64, kBlendTolerance);  // 0.25 x 255
  EXPECT_NEAR(p[0], 188, kBlendTolerance);  // straight alpha: the colour itself
  EXPECT_NEAR(p[1], 128, kBlendTolerance);
  EXPECT_NEAR(p[2], 64, kBlendTolerance);
}

TEST(Renderer, RejectsOpacityOutsideTheUnitInterval) {
  Renderer renderer(context());
  DrawList list = empty_scene(8, 8);
  list.items.push_back({square(1.0f, -2.0f), Eigen::Affine3d::Identity(), translucent({1, 1, 1}, 1.5f)});
  expect_precondition_error([&] { (void)renderer.render(list, {8, 8, 1}); },
                            "Renderer::render", "mesh 'square': opacity 1.5 is outside [0, 1]");
}

// ---- orthographic projection -----------------------------------------------------------------

/// Weighted centroid (u, v) of the linear light of channel 0, and its total.
Eigen::Vector3d light_centroid(const image::Image& out) {
  double sum = 0.0, su = 0.0, sv = 0.0;
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      const double c = out.row(y)[out.channels * x] / 255.0;
      const double w = c <= 0.04045 ? c / 12.92 : std::pow((c + 0.055) / 1.055, 2.4);
      sum += w;
      su += w * x;
      sv += w * y;
    }
  }
  return {su / sum, sv / sum, sum};
}

TEST(Renderer, OrthographicPointLandsOnItsPredictedPixelAtAnyDepth) {
  Renderer renderer(context());
  constexpr int kWidth = 80;
  constexpr int kHeight = 60;
  for (double depth_m : {2.0, 9.0}) {
    DrawList list;
    list.camera.projection = camera::Projection::orthographic;
    list.camera.ortho_height_m = 3.0;                          // s = 60 / 3 = 20 px per metre
    // fx, fy unused; cx, cy put the point on a pixel centre (u = 41, v = 28), so the square's
    // edges fall on pixel edges and multisampling adds no quantisation: the centroid is exact.
    list.camera.intrinsics = camera::Intrinsics{0.0, 0.0, 34.8, 31.4};
    const Eigen::Vector3d p_cv(0.31, -0.17, depth_m);
    const double s = kHeight / 3.0;
    const double u = s * p_cv.x() + 34.8;
    const double v = s * p_cv.y() + 31.4;
    // A 3 px square at the point, whatever the depth (orthographic).
    Eigen::Affine3d at = Eigen::Affine3d::Identity();
    at.translation() = Eigen::Vector3d(p_cv.x(), -p_cv.y(), -p_cv.z());
    list.items.push_back({square(static_cast<float>(1.5 / s), 0.0f), at, unlit({1.0f, 1.0f, 1.0f})});
    const image::Image out = renderer.render(list, {kWidth, kHeight, 4});
    const Eigen::Vector3d c = light_centroid(out);
    EXPECT_NEAR(c.z(), 9.0, 0.5) << depth_m;  // 3 x 3 pixels of white: no perspective shrink
    EXPECT_NEAR(c.x(), u, 0.01) << depth_m;   // half-float storage; a half-pixel slip gives 0.5
    EXPECT_NEAR(c.y(), v, 0.01) << depth_m;
    const camera::PixelProjection predicted = camera::project_to_pixel(list.camera, kWidth, kHeight,
                                                       at.translation());
    EXPECT_NEAR(predicted.uv.x(), u, 1e-12);
    EXPECT_NEAR(predicted.uv.y(), v, 1e-12);
    EXPECT_NEAR(predicted.depth_m, depth_m, 1e-12);
  }
}

TEST(Projection, OrthographicClipMatrixMatchesTheDocumentedPixelMapping) {
  camera::Camera camera;
  camera.projection = camera::Projection::orthographic;
  camera.ortho_height_m = 4.0;
  camera.intrinsics = camera::Intrinsics{1.0, 1.0, 49.5, 29.5};
  camera.near_m = 0.5;
  camera.far_m = 10.0;
  const Eigen::Matrix4d m = camera::clip_from_camera(camera, 100, 60);
  // GL camera point (X, Y, -Z): pixel u = (x_ndc + 1) W / 2 - 0.5, v = (1 - y_ndc) H / 2 - 0.5.
  const Eigen::Vector4d clip = m * Eigen::Vector4d(0.7, 0.4, -3.0, 1.0);
  EXPECT_NEAR((clip.x() / clip.w() + 1.0) * 50.0 - 0.5, 15.0 * 0.7 + 49.5, 1e-12);
  EXPECT_NEAR((1.0 - clip.y() / clip.w()) * 30.0 - 0.5, -15.0 * 0.4 + 29.5, 1e-12);
  EXPECT_NEAR((m * Eigen::Vector4d(0, 0, -0.5, 1)).z(), -1.0, 1e-12);  // near -> -1
  EXPECT_NEAR((m * Eigen::Vector4d(0, 0, -10.0, 1)).z(), 1.0, 1e-12);  // far -> 1
  camera.ortho_height_m = 0.0;
  expect_precondition_error([&] { (void)camera::clip_from_camera(camera, 100, 60); },
                            "clip_from_camera", "got ortho_height_m 0, near_m 0.5, far_m 10");
}

// ---- labels ---------------------------------------------------------------------------------

/// A white label without outline at `anchor_world`, camera at the origin looking along -Z.
Label white_label(const Eigen::Vector3d& anchor_world, const std::string& text, float size_px) {
  Label label;
  label.anchor_world = anchor_world;
  label.text = text;
  label.size_px = size_px;
  label.color = {1.0f, 1.0f, 1.0f};
  label.outline_px = 0.0f;
  return label;
}

/// Bounding box (x0, y0, x1, y1) of pixels whose red channel exceeds 128.
Eigen::Vector4i bright_box(const image::Image& out) {
  Eigen::Vector4i box(1 << 30, 1 << 30, -1, -1);
  for (int y = 0; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) {
      if (out.row(y)[out.channels * x] <= 128) continue;
      box = Eigen::Vector4i(std::min(box[0], x), std::min(box[1], y), std::max(box[2], x), std::max(box[3], y));
    }
  }
  return box;
}

TEST(Renderer, LabelPixelsAppearWhereItsAnchorProjectsOnTopOfGeometry) {
  Renderer renderer(context());
  constexpr int kWidth = 120;
  constexpr int kHeight = 90;
  DrawList list = empty_scene(kWidth, kHeight);
  // An opaque black square in front of the anchor: labels are never occluded.
  list.background = {0.2f, 0.2f, 0.2f};
  list.items.push_back({square(3.0f, -1.0f), Eigen::Affine3d::Identity(), unlit({0.0f, 0.0f, 0.0f})});
  const Eigen::Vector3d anchor(0.4, 0.25, -3.0);
  list.labels.push_back(white_label(anchor, "X", 24.0f));
  const image::Image out = renderer.render(list, {kWidth, kHeight, 4});
  const camera::PixelProjection p = camera::project_to_pixel(list.camera, kWidth, kHeight, anchor);
  ASSERT_GT(p.depth_m, 0.0);
  const Eigen::Vector3d c = light_centroid(out);
  ASSERT_GT(c.z(), 20.0);  // the X's strokes
  // Align::center: the layout box is centred on the anchor; an X's ink is centred horizontally
  // and its cap height (0.73 em) sits a little above the box's middle (ascender 0.93, descender
  // 0.24 em): ink centre = middle - (0.93 - 0.24) / 2 em + 0.73 / 2 em = 0.02 em above.
  EXPECT_NEAR(c.x(), p.uv.x(), 1.0);
  EXPECT_NEAR(c.y(), p.uv.y(), 1.5);
  // Nothing bright far from the anchor.
  const Eigen::Vector4i box = bright_box(out);
  EXPECT_GE(box[0], p.uv.x() - 12);
  EXPECT_LE(box[2], p.uv.x() + 12);
  EXPECT_GE(box[1], p.uv.y() - 12);
  EXPECT_LE(box[3], p.uv.y() + 12);
}

TEST(Renderer, LabelOffsetIsInPixelsWithYUpAndAlignPicksTheBoxPoint) {
  Renderer renderer(context());
  constexpr int kWidth = 120;
  constexpr int kHeight = 90;
  const Eigen::Vector3d anchor(0.0, 0.0, -3.0);
  DrawList list = empty_scene(kWidth, kHeight);
  list.labels.push_back(white_label(anchor, "X", 20.0f));
  const Eigen::Vector3d base = light_centroid(renderer.render(list, {kWidth, kHeight, 1}));
  list.labels[0].offset_px = {15.0f, 10.0f};
  const Eigen::Vector3d moved = light_centroid(renderer.render(list, {kWidth, kHeight, 1}));
  EXPECT_NEAR(moved.x() - base.x(), 15.0, 0.1);
  EXPECT_NEAR(moved.y() - base.y(), -10.0, 0.1);  // +y is up: rows decrease
  // left: the box's left edge at the anchor, so the ink starts just right of it.
  list.labels[0].offset_px = {0.0f, 0.0f};
  list.labels[0].align = Label::Align::left;
  const Eigen::Vector4i left = bright_box(renderer.render(list, {kWidth, kHeight, 1}));
  const double u = (kWidth - 1) / 2.0;
  EXPECT_GE(left[0], u - 1);
  EXPECT_LE(left[0], u + 3);
  // bottom: the text sits above the anchor.
  list.labels[0].align = Label::Align::bottom;
  const Eigen::Vector4i bottom = bright_box(renderer.render(list, {kWidth, kHeight, 1}));
  EXPECT_LT(bottom[3], (kHeight - 1) / 2.0);
}

TEST(Renderer, LabelBehindTheCameraIsSkippedAndOutlineReadsOnAnyBackground) {
  Renderer renderer(context());
  DrawList list = empty_scene(64, 48);
  list.background = {1.0f, 1.0f, 1.0f};
  list.labels.push_back(white_label({0.0, 0.0, 3.0}, "X", 20.0f));  // behind: +Z in GL is back
  const image::Image behind = renderer.render(list, {64, 48, 1});
  for (std::uint8_t v : behind.pixels) ASSERT_EQ(v, 255);
  // A white label with a black outline on white: the outline shows.
  list.labels[0].anchor_world = {0.0, 0.0, -3.0};
  list.labels[0].outline_px = 2.0f;
  list.labels[0].outline_color = {0.0f, 0.0f, 0.0f};
  const image::Image outlined = renderer.render(list, {64, 48, 1});
  EXPECT_EQ(*std::min_element(outlined.pixels.begin(), outlined.pixels.end()), 0);
}

TEST(Renderer, PixelScaleDoublesLabelSizeAndOffset) {
  Renderer renderer(context());
  const Eigen::Vector3d anchor(0.3, 0.2, -3.0);
  std::array<Eigen::Vector4i, 2> boxes;
  std::array<Eigen::Vector3d, 2> centres;
  for (int scale : {1, 2}) {
    const int w = 100 * scale, h = 80 * scale;
    DrawList list = empty_scene(w, h);
    list.pixel_scale = static_cast<float>(scale);
    list.labels.push_back(white_label(anchor, "Hy", 20.0f));
    list.labels[0].offset_px = {6.0f, 4.0f};
    const image::Image out = renderer.render(list, {w, h, 1});
    boxes[static_cast<std::size_t>(scale - 1)] = bright_box(out);
    centres[static_cast<std::size_t>(scale - 1)] = light_centroid(out);
  }
  const double w1 = boxes[0][2] - boxes[0][0] + 1, w2 = boxes[1][2] - boxes[1][0] + 1;
  const double h1 = boxes[0][3] - boxes[0][1] + 1, h2 = boxes[1][3] - boxes[1][1] + 1;
  EXPECT_NEAR(w2 / w1, 2.0, 0.15);  // whole pixels of a ~25 px wide box
  EXPECT_NEAR(h2 / h1, 2.0, 0.15);
  // Same place in the picture: centre of pixel u at scale 2 is (u + 0.5) 2 - 0.5. Within 1 px
  // of scale 2 (half a pixel at scale 1): glyph edges are anti-aliased in sRGB values, which
  // the linear-light centroid weighs unevenly, more so at the smaller size.
  EXPECT_NEAR(centres[1].x(), (centres[0].x() + 0.5) * 2.0 - 0.5, 1.0);
  EXPECT_NEAR(centres[1].y(), (centres[0].y() + 0.5) * 2.0 - 0.5, 1.0);
}

TEST(Renderer, LabelWithBadMarkupOrSizeIsRefused) {
  Renderer renderer(context());
  DrawList list = empty_scene(16, 16);
  list.labels.push_back(white_label({0.0, 0.0, -3.0}, "v_", 10.0f));
  expect_input_error([&] { (void)renderer.render(list, {16, 16, 1}); },
                     kNoSourceLoc,
                     "text 'v_': at byte 1: '_' must be followed by letters, digits or {...}");
  list.labels[0].text = "v";
  list.labels[0].size_px = 0.0f;
  expect_precondition_error([&] { (void)renderer.render(list, {16, 16, 1}); },
                            "Renderer::render", "label 'v': size_px 0 must be > 0");
  list.labels[0].size_px = 10.0f;
  list.pixel_scale = 0.0f;
  expect_precondition_error([&] { (void)renderer.render(list, {16, 16, 1}); },
                            "Renderer::render", "pixel_scale 0 must be positive");
}

// ---- scale: the same picture at a higher resolution -------------------------------------------

TEST(Renderer, ScaleTwoDownscaledMatchesScaleOne) {
  Renderer renderer(context());
  constexpr int kWidth = 160;
  constexpr int kHeight = 120;
  std::array<image::Image, 2> images;
  for (int scale : {1, 2}) {
    DrawList list;
    // Off-centre explicit intrinsics, scaled as scene::camera_intrinsics does.
    const camera::Intrinsics k{150.0, 150.0, 82.0, 57.0};
    list.camera.intrinsics = camera::Intrinsics{k.fx * scale, k.fy * scale, (k.cx + 0.5) * scale - 0.5,
                                        (k.cy + 0.5) * scale - 0.5};
    list.camera.world_from_camera.translation() = Eigen::Vector3d(0.0, 0.0, 3.0);
    list.background = {0.05f, 0.05f, 0.08f};
    list.pixel_scale = static_cast<float>(scale);
    Light key;
    key.direction_world = Eigen::Vector3d(-0.4, -0.6, -0.7).normalized();
    key.intensity = 3.0f;
    Light ambient;
    ambient.type = Light::Type::ambient;
    ambient.intensity = 0.1f;
    list.lights = {key, ambient};
    Material orange;
    orange.base_color = {0.9f, 0.4f, 0.1f};
    list.items.push_back({cube(0.6f), Eigen::Affine3d(Eigen::AngleAxisd(0.6, Eigen::Vector3d(1, 1, 0).normalized())), orange});
    Eigen::Affine3d ghost_at(Eigen::Translation3d(0.9, 0.3, -0.5));
    list.items.push_back({cube(0.4f), ghost_at, translucent({0.2f, 0.5f, 1.0f}, 0.4f)});
    Label label = white_label({-0.8, 0.8, 0.0}, "θ_1 × v_rot", 16.0f);
    label.outline_px = 2.0f;
    label.outline_color = {0.0f, 0.0f, 0.0f};
    label.offset_px = {4.0f, 3.0f};
    label.align = Label::Align::bottom_left;
    list.labels.push_back(label);
    images[static_cast<std::size_t>(scale - 1)] = renderer.render(list, {kWidth * scale, kHeight * scale, 4});
  }
  const image::Image small = image::downscale_box(images[1], kWidth);
  ASSERT_EQ(small.width, kWidth);
  ASSERT_EQ(small.height, kHeight);
  // Edges differ: 4 samples per pixel at scale 1 against 16 (4 x 2 x 2) after the box filter,
  // and text rasterised at twice the size. The bulk of the picture must agree closely.
  double total = 0.0;
  int far_off = 0;
  for (std::size_t i = 0; i < small.pixels.size(); ++i) {
    const int d = std::abs(int{small.pixels[i]} - int{images[0].pixels[i]});
    total += d;
    if (d > 40) ++far_off;
  }
  const double mean = total / static_cast<double>(small.pixels.size());
  const double share = static_cast<double>(far_off) / static_cast<double>(small.pixels.size());
  std::cout << "scale 2 downscaled vs scale 1: mean |delta| " << mean << ", share > 40: " << share << "\n";
  EXPECT_LT(mean, 1.5);      // edges and glyph anti-aliasing only
  EXPECT_LT(share, 0.005);   // a few glyph-edge pixels
}

TEST(Renderer, SceneAtScaleTwoDownscaledMatchesScaleOne) {
  // The path of `quatcam render --scale N`: render.scale set, both sides scaled_side(), the draw
  // list built for that size (intrinsics and pixel_scale follow).
  Renderer renderer(context());
  scene::Scene scene =
      scene::load_scene(std::filesystem::path(quatcam::test::kTestDataDir) / "render" / "print_figure.yaml");
  std::array<image::Image, 2> images;
  for (int scale : {1, 2}) {
    scene.render.scale = scale;
    const int w = scene::scaled_side(scene.render.width, scene.render.scale);
    const int h = scene::scaled_side(scene.render.height, scene.render.scale);
    const DrawList list = scene::build_draw_list(scene, scene::poses_at(scene, 0.0), w, h);
    EXPECT_EQ(list.pixel_scale, static_cast<float>(scale));
    EXPECT_EQ(list.camera.projection, camera::Projection::orthographic);
    ASSERT_EQ(list.labels.size(), 2u);
    images[static_cast<std::size_t>(scale - 1)] = renderer.render(list, {w, h, scene.render.samples});
  }
  ASSERT_EQ(images[1].width, 2 * images[0].width);
  ASSERT_EQ(images[1].height, 2 * images[0].height);
  const image::Image small = image::downscale_box(images[1], images[0].width);
  // As ScaleTwoDownscaledMatchesScaleOne: edges and glyph anti-aliasing differ, nothing else.
  double total = 0.0;
  int far_off = 0;
  for (std::size_t i = 0; i < small.pixels.size(); ++i) {
    const int d = std::abs(int{small.pixels[i]} - int{images[0].pixels[i]});
    total += d;
    if (d > 40) ++far_off;
  }
  const double mean = total / static_cast<double>(small.pixels.size());
  const double share = static_cast<double>(far_off) / static_cast<double>(small.pixels.size());
  std::cout << "scene at scale 2 downscaled vs scale 1: mean |delta| " << mean
            << ", share > 40: " << share << "\n";
  EXPECT_LT(mean, 1.5);
  EXPECT_LT(share, 0.005);
}

}  // namespace
}  // namespace quatcam::render

namespace quatcam::render {
namespace {

/// square() with texture coordinates (u, v) = (0, 0) at its bottom-left corner, (1, 1) at its
/// top-right (Mesh::uvs: v up).
std::shared_ptr<const Mesh> textured_square(float half, float z) {
  auto mesh = std::make_shared<Mesh>(*square(half, z));
  mesh->uvs[0] = {{0.0f, 0.0f}, {1.0f, 0.0f}, {1.0f, 1.0f}, {0.0f, 1.0f}};
  return mesh;
}

/// A 2 x 2 RGBA texture: top row red, green; bottom row blue, white (sRGB values 255 or 0,
/// and a mid-grey sRGB 188 in the white's place when `grey`).
std::shared_ptr<const image::Image> quadrants(bool grey = false) {
  auto image = std::make_shared<image::Image>(2, 2, 4);
  const std::uint8_t w = grey ? 188 : 255;
  image->pixels = {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, w, w, w, 255};
  return image;
}

Material gltf_unlit_textured(std::shared_ptr<const image::Image> image) {
  Material m;
  m.brdf = Brdf::gltf;
  m.unlit = true;
  m.base_color = Eigen::Vector3f::Ones();
  m.base_color_texture.image = std::move(image);
  m.base_color_texture.wrap_u = m.base_color_texture.wrap_v = TextureWrap::clamp_to_edge;
  return m;
}

TEST(RendererTextures, ImageTopRowIsAtTheSquaresTopAndColourTexturesDecodeAsSrgb) {
  Renderer renderer(context());
  DrawList list = empty_scene(64, 64);
  list.items.push_back({textured_square(0.8f, -2.0f), Eigen::Affine3d::Identity(), gltf_unlit_textured(quadrants(true))});
  const image::Image out = renderer.render(list, {64, 64, 1});
  const auto at = [&](int x, int y) { return pixel_at(out, x, y); };
  // The square (half-size 0.8 at 2 m, fov 0.8 rad: 0.8 / (2 tan 0.4) of the half-image) spans
  // about pixels 2 … 62; its outer quarters are pure texels (clamp to edge, bilinear between
  // texel centres only in the middle half). Top-left red, top-right green, bottom-left blue,
  // bottom-right grey 188, which an sRGB texture gives back unchanged (a linear upload would
  // brighten it to 225).
  EXPECT_EQ(at(9, 9)[0], 255);
  EXPECT_EQ(at(9, 9)[1], 0);
  EXPECT_EQ(at(54, 9)[1], 255);
  EXPECT_EQ(at(54, 9)[0], 0);
  EXPECT_EQ(at(9, 54)[2], 255);
  EXPECT_EQ(at(9, 54)[0], 0);
  EXPECT_NEAR(at(54, 54)[0], 188, kBlendTolerance);
}

TEST(RendererTextures, MaskDiscardsBelowTheCutoffAndSingleSidedBackFacesAreCulled) {
  Renderer renderer(context());
  DrawList list = empty_scene(32, 32);
  list.background = {0.0f, 0.0f, 1.0f};
  Material mask;
  mask.brdf = Brdf::gltf;
  mask.unlit = true;
  mask.base_color = {1.0f, 0.0f, 0.0f};
  mask.base_alpha = 0.4f;
  mask.alpha_mode = AlphaMode::mask;
  mask.alpha_cutoff = 0.5f;
  list.items.push_back({square(5.0f, -2.0f), Eigen::Affine3d::Identity(), mask});
  EXPECT_EQ(pixel_at(renderer.render(list, {32, 32, 1}), 16, 16)[2], 255);  // discarded: background
  list.items.back().material.alpha_cutoff = 0.3f;
  EXPECT_EQ(pixel_at(renderer.render(list, {32, 32, 1}), 16, 16)[0], 255);  // kept, opaque red
  // Turned half round about Y the square shows its back: culled when single-sided.
  list.items.back().world_from_object =
      Eigen::Translation3d(0, 0, -2) * Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitY()) * Eigen::Translation3d(0, 0, 2);
  list.items.back().material.double_sided = false;
  EXPECT_EQ(pixel_at(renderer.render(list, {32, 32, 1}), 16, 16)[2], 255);
  list.items.back().material.double_sided = true;
  EXPECT_EQ(pixel_at(renderer.render(list, {32, 32, 1}), 16, 16)[0], 255);
}

}  // namespace
}  // namespace quatcam::render

namespace quatcam::render {
namespace {

// llvmpipe behind OSMesa and behind EGL's surfaceless platform is one rasteriser: the same draw
// list gives the same bytes (tests/golden checks it for every golden scene through the CLI).
TEST(Renderer, OsmesaAndEglGiveIdenticalPixels) {
  const std::vector<Backend> built = built_backends();
  if (built.size() < 2) GTEST_SKIP() << "this build has one backend only";
  DrawList list = empty_scene(64, 48);
  Material lit;
  lit.base_color = {0.8f, 0.4f, 0.1f};
  Eigen::Affine3d tilted = Eigen::Affine3d::Identity();
  tilted.rotate(Eigen::AngleAxisd(0.6, Eigen::Vector3d(1.0, 1.0, 0.0).normalized()));
  tilted.pretranslate(Eigen::Vector3d(0.0, 0.0, -3.0));
  list.items.push_back({square(1.0f, 0.0f), tilted, lit});
  Light sun;
  sun.type = Light::Type::directional;
  sun.direction_world = Eigen::Vector3d(-1.0, -2.0, -1.0).normalized();
  sun.intensity = 3.0f;
  list.lights = {sun};
  std::vector<image::Image> images;
  std::vector<std::string> renderers;
  for (const Backend backend : built) {
    Context own(ContextOptions{backend, ""});
    Renderer renderer(own);
    images.push_back(renderer.render(list, {64, 48, 4}));
    renderers.push_back(own.info().backend + ": " + own.info().gl_renderer);
  }
  ASSERT_EQ(images[0].pixels.size(), images[1].pixels.size());
  std::size_t differing = 0;
  std::size_t covered = 0;
  for (std::size_t i = 0; i < images[0].pixels.size(); ++i) {
    differing += images[0].pixels[i] != images[1].pixels[i] ? 1 : 0;
    covered += images[0].pixels[i] != images[0].pixels[i % 3] ? 1 : 0;  // unlike the corner's background
  }
  EXPECT_GT(covered, images[0].pixels.size() / 10) << "the square covers part of the frame";
  EXPECT_EQ(differing, 0u) << renderers[0] << " vs " << renderers[1];
}

// A renderer's GL objects live in its context: after another context came and went, the first
// one draws again once it is made current (Context::make_current reloads the GL functions).
TEST(Renderer, DrawsAgainAfterMakeCurrentWhenAnotherContextCameAndWent) {
  Context first;
  Renderer renderer(first);
  { const Context second; }
  first.make_current();
  DrawList list = empty_scene(8, 8);
  list.background = {0.5028865f, 0.2158605f, 0.0f};  // sRGB 188, 128, 0
  const image::Image out = renderer.render(list, {8, 8, 1});
  const std::uint8_t* p = out.row(4) + 3 * 4;
  EXPECT_EQ(p[0], 188);
  EXPECT_EQ(p[1], 128);
  EXPECT_EQ(p[2], 0);
}

}  // namespace
}  // namespace quatcam::render
