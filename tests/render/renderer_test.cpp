// Renderer tests on the real OSMesa context: nothing is mocked. A context that cannot be made
// fails these tests with the reason (OSMesa is a required dependency), it never skips them.

#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "math/error.h"
#include "render/context.h"
#include "render/program.h"
#include "render/renderer.h"

namespace quatcam::render {
namespace {

/// One context for the whole program: OSMesa contexts are cheap but not free.
Context& context() {
  static Context instance;
  return instance;
}

/// A square of half-size `half` in the plane z = `z` of the frame it is placed in, facing +Z.
std::shared_ptr<const Mesh> square(float half, float z) {
  auto mesh = std::make_shared<Mesh>();
  mesh->name = "square";
  mesh->positions = {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
  mesh->normals.assign(4, Eigen::Vector3f::UnitZ());
  mesh->indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

Material unlit(const Eigen::Vector3f& color) {
  Material m;
  m.base_color = color;
  m.unlit = true;
  return m;
}

DrawList empty_scene(int width, int height) {
  DrawList list;
  list.camera.intrinsics = intrinsics_from_fov_y(0.8, width, height);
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
  list.camera.intrinsics = Intrinsics{90.0, 70.0, 35.25, 31.75};  // off-centre on purpose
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
  EXPECT_THROW(check_render_size({0, 10, 1}, info), InputError);
  EXPECT_THROW(check_render_size({10, -1, 1}, info), InputError);
  EXPECT_THROW(check_render_size({kMaxImageSide + 1, 10, 1}, info), InputError);
  EXPECT_THROW(check_render_size({10, 10, 0}, info), InputError);
  // Within each side's limit but beyond the framebuffer budget (2^27 samples).
  EXPECT_THROW(check_render_size({16384, 16384, 1}, info), InputError);
  EXPECT_NO_THROW(check_render_size({1920, 1080, 4}, info));
}

TEST(Renderer, RejectsMeshWhoseArraysDisagree) {
  Renderer renderer(context());
  DrawList list = empty_scene(8, 8);
  auto mesh = std::make_shared<Mesh>(*square(1.0f, -2.0f));
  mesh->normals.pop_back();
  list.items.push_back({mesh, Eigen::Affine3d::Identity(), Material{}});
  EXPECT_THROW(renderer.render(list, {8, 8, 1}), PreconditionError);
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

TEST(Program, EmbeddedShadersCompileAndLink) {
  (void)context();
  EXPECT_NO_THROW(Program("mesh.vert", "mesh.frag"));
}

TEST(Projection, FovIntrinsicsFollowTheConventions) {
  const Intrinsics k = intrinsics_from_fov_y(M_PI / 2, 640, 480);
  EXPECT_NEAR(k.fy, 240.0, 1e-12);  // (h/2) / tan(45°)
  EXPECT_EQ(k.fx, k.fy);
  EXPECT_EQ(k.cx, 319.5);
  EXPECT_EQ(k.cy, 239.5);
}

}  // namespace
}  // namespace quatcam::render
