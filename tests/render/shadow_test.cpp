// Shadow maps (docs/lighting.md "Shadows"): a box over a floor, its shadow where the analytic
// one falls, none without shadows, a spot light's, and no swimming when the camera moves.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

#include "diagram/primitives.h"
#include "render/shadow_view.h"
#include "render/renderer.h"
#include "render/render_test_support.h"

namespace quatcam::render {
namespace {

using test::context;

constexpr int kWidth = 160;
constexpr int kHeight = 120;
// The box: 0.6 m on a side, floating with its bottom 0.3 m above the floor (y = 0).
const Eigen::Vector3d kBoxLo(-0.3, 0.3, -0.3);
const Eigen::Vector3d kBoxHi(0.3, 0.9, 0.3);
constexpr double kFloorHalf = 2.0;

camera::Camera look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target) {
  camera::Camera cam;
  cam.intrinsics = camera::intrinsics_from_fov_y(50.0 * std::numbers::pi / 180.0, kWidth, kHeight);
  const Eigen::Vector3d back = (eye - target).normalized();  // the GL camera looks along -Z
  const Eigen::Vector3d right = Eigen::Vector3d::UnitY().cross(back).normalized();
  Eigen::Matrix3d r;
  r.col(0) = right;
  r.col(1) = back.cross(right);
  r.col(2) = back;
  cam.world_from_camera = Eigen::Isometry3d::Identity();
  cam.world_from_camera.linear() = r;
  cam.world_from_camera.translation() = eye;
  return cam;
}

/// Whether the ray o + t d, t in (t0, t1), meets the box (slab test).
bool hits_box(const Eigen::Vector3d& o, const Eigen::Vector3d& d, double t0, double t1) {
  for (int k = 0; k < 3; ++k) {
    if (std::abs(d[k]) < 1e-12) {
      if (o[k] < kBoxLo[k] || o[k] > kBoxHi[k]) return false;
      continue;
    }
    double a = (kBoxLo[k] - o[k]) / d[k];
    double b = (kBoxHi[k] - o[k]) / d[k];
    if (a > b) std::swap(a, b);
    t0 = std::max(t0, a);
    t1 = std::min(t1, b);
  }
  return t0 < t1;
}

/// The floor point seen at pixel (x, y), if the floor (not the box) is seen there.
std::optional<Eigen::Vector3d> floor_point(const camera::Camera& cam, int x, int y, double floor_half = kFloorHalf) {
  const camera::Intrinsics& k = cam.intrinsics;
  // OpenCV ray to the GL camera frame (y and z flipped), then to the world.
  const Eigen::Vector3d ray_gl((x - k.cx) / k.fx, -(y - k.cy) / k.fy, -1.0);
  const Eigen::Vector3d d = cam.world_from_camera.linear() * ray_gl;
  const Eigen::Vector3d o = cam.world_from_camera.translation();
  if (!(d.y() < 0.0)) return std::nullopt;
  const double t = -o.y() / d.y();
  const Eigen::Vector3d p = o + t * d;
  if (std::abs(p.x()) > floor_half || std::abs(p.z()) > floor_half || hits_box(o, d, 0.0, t)) return std::nullopt;
  return p;
}

struct Scene {
  camera::Camera camera = look_at({0.0, 5.0, 2.0}, {0.0, 0.0, -0.3});
  Light light;
  bool shadows = true;
  int map_size = 2048;
  bool ambient_only = false;
  double floor_half = kFloorHalf;
  int cascades = 0;  // Shadows::cascades: 0 auto
};

image::Image render(const Scene& s) {
  DrawList list;
  list.camera = s.camera;
  Material white;
  white.base_color = {0.8f, 0.8f, 0.8f};
  white.roughness = 1.0f;
  Eigen::Affine3d floor = Eigen::Affine3d::Identity();
  floor.scale(Eigen::Vector3d(2 * s.floor_half, 1.0, 2 * s.floor_half));
  list.items.push_back({diagram::make_plane(), floor, white});
  Eigen::Affine3d box = Eigen::Affine3d::Identity();
  box.translate(0.5 * (kBoxLo + kBoxHi));
  box.scale(kBoxHi - kBoxLo);
  list.items.push_back({diagram::make_cube(), box, white});
  Light ambient;
  ambient.type = Light::Type::ambient;
  ambient.intensity = 0.15f;
  list.lights = {ambient};
  if (!s.ambient_only) list.lights.push_back(s.light);
  list.shadows.enabled = s.shadows;
  list.shadows.map_size = s.map_size;
  list.shadows.cascades = s.cascades;
  Renderer renderer(context());
  return renderer.render(list, {kWidth, kHeight, 1});
}

int red(const image::Image& img, int x, int y) { return img.row(y)[3 * x]; }

Light sun() {
  Light light;
  light.type = Light::Type::directional;
  light.direction_world = Eigen::Vector3d(-0.5, -1.0, -0.3).normalized();
  light.intensity = 2.0f;
  return light;
}

Light spot() {
  Light light;
  light.type = Light::Type::spot;
  light.position_world = Eigen::Vector3d(0.4, 2.5, 0.3);
  light.direction_world = Eigen::Vector3d(0.0, -1.0, 0.0);
  light.inner_cone_rad = static_cast<float>(40.0 * std::numbers::pi / 180.0);
  light.outer_cone_rad = static_cast<float>(60.0 * std::numbers::pi / 180.0);
  light.intensity = 12.0f;
  return light;
}

/// Per pixel: -1 no floor seen, 0 lit floor, 1 floor in the analytic shadow of the box.
std::vector<int> analytic(const Scene& s) {
  std::vector<int> out(kWidth * kHeight, -1);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const std::optional<Eigen::Vector3d> p = floor_point(s.camera, x, y, s.floor_half);
      if (!p) continue;
      const bool shadowed = s.light.type == Light::Type::directional
                                ? hits_box(*p, -s.light.direction_world, 1e-9, 1e9)
                                : hits_box(*p, s.light.position_world - *p, 1e-9, 1.0);
      out[y * kWidth + x] = shadowed ? 1 : 0;
    }
  }
  return out;
}

/// Whether every pixel within `r` of (x, y) has the same analytic label (off the edge).
bool far_from_edge(const std::vector<int>& label, int x, int y, int r) {
  for (int dy = -r; dy <= r; ++dy) {
    for (int dx = -r; dx <= r; ++dx) {
      const int u = std::clamp(x + dx, 0, kWidth - 1);
      const int v = std::clamp(y + dy, 0, kHeight - 1);
      if (label[v * kWidth + u] != label[y * kWidth + x]) return false;
    }
  }
  return true;
}

/// Shadowed floor pixels (2 px or more from the analytic edge) get the ambient light only, lit
/// ones the same as without shadows; returns the numbers of pixels checked (shadowed, lit).
std::pair<int, int> expect_analytic_shadow(const Scene& s) {
  Scene off = s;
  off.shadows = false;
  Scene ambient = s;
  ambient.ambient_only = true;
  const image::Image on_img = render(s);
  const image::Image off_img = render(off);
  const image::Image ambient_img = render(ambient);
  const std::vector<int> label = analytic(s);
  int shadowed = 0, lit = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      const int l = label[y * kWidth + x];
      if (l < 0 || !far_from_edge(label, x, y, 2)) continue;
      const int on = red(on_img, x, y), no = red(off_img, x, y), amb = red(ambient_img, x, y);
      if (l == 1) {
        ++shadowed;
        // Darker than lit floor by the light's whole direct term.
        EXPECT_GE(no - amb, 30) << x << "," << y;
        EXPECT_NEAR(on, amb, 2) << "shadowed pixel " << x << "," << y;
      } else {
        ++lit;
        EXPECT_NEAR(on, no, 1) << "lit pixel " << x << "," << y;
      }
    }
  }
  return {shadowed, lit};
}

TEST(Shadows, DirectionalShadowOfABoxFallsWhereTheAnalyticOneDoes) {
  Scene s;
  s.light = sun();
  const auto [shadowed, lit] = expect_analytic_shadow(s);
  EXPECT_GT(shadowed, 30);
  EXPECT_GT(lit, 5000);
}

// A box on a floor 1 km across, seen from close by: one map of every caster would give texels
// of 1000 m / 512 ≈ 2 m, wider than the box; the cascades sized to the view give centimetres.
TEST(Shadows, CascadesKeepTheShadowOfABoxOnAVastFloor) {
  Scene s;
  s.light = sun();
  s.floor_half = 500.0;
  s.map_size = 512;
  const auto [shadowed, lit] = expect_analytic_shadow(s);  // auto: cascades (1 fails)
  EXPECT_GT(shadowed, 30);
  EXPECT_GT(lit, 3000);
}

TEST(Shadows, CascadesSliceTheViewAndHoldTheirSlices) {
  const Scene s;
  const Eigen::Matrix4d clip = camera::clip_from_camera(s.camera, kWidth, kHeight);
  const Sphere vast{Eigen::Vector3d::Zero(), 700.0};
  EXPECT_EQ(auto_cascades(vast, s.camera.world_from_camera, clip), kAutoCascades);
  EXPECT_EQ(auto_cascades(Sphere{Eigen::Vector3d(0.0, 0.5, 0.0), 1.5}, s.camera.world_from_camera, clip), 1);
  const std::vector<ShadowView> views = cascade_views(sun(), vast, s.camera.world_from_camera, clip, 512, 4);
  ASSERT_EQ(views.size(), 4u);
  for (std::size_t k = 1; k < views.size(); ++k) {
    EXPECT_GT(views[k].far_m, views[k - 1].far_m);
    EXPECT_GT(views[k].texel, views[k - 1].texel);  // nearer slices get finer texels
  }
  EXPECT_NEAR(views.back().far_m, s.camera.far_m, 1e-9);  // the view ends before the floor does
  EXPECT_LT(views.front().texel, 0.05);                   // centimetres, not the 2.7 m of one map
  // Every point of the view in a slice lies inside that slice's map.
  const Eigen::Matrix4d camera_from_clip = clip.inverse();
  double near = s.camera.near_m;
  for (const ShadowView& v : views) {
    for (double x : {-1.0, 1.0}) {
      for (double y : {-1.0, 1.0}) {
        for (double depth : {near, v.far_m}) {
          Eigen::Vector4d a = camera_from_clip * Eigen::Vector4d(x, y, -1.0, 1.0);
          Eigen::Vector4d b = camera_from_clip * Eigen::Vector4d(x, y, 1.0, 1.0);
          const Eigen::Vector3d pa = a.head<3>() / a.w(), pb = b.head<3>() / b.w();
          const Eigen::Vector3d p = pa + (pb - pa) * ((depth + pa.z()) / (pa.z() - pb.z()));
          const Eigen::Vector4d c = v.clip_from_world * (s.camera.world_from_camera * p).homogeneous();
          EXPECT_LE(std::abs(c.x()), 1.0) << depth;
          EXPECT_LE(std::abs(c.y()), 1.0) << depth;
        }
      }
    }
    near = v.far_m;
  }
  // Turning the camera on the spot keeps every cascade's texel (its window's size).
  camera::Camera turned = s.camera;
  turned.world_from_camera.linear() = Eigen::AngleAxisd(0.7, Eigen::Vector3d::UnitY()).toRotationMatrix() *
                                      s.camera.world_from_camera.linear();
  const std::vector<ShadowView> after = cascade_views(sun(), vast, turned.world_from_camera, clip, 512, 4);
  ASSERT_EQ(after.size(), views.size());
  for (std::size_t k = 0; k < views.size(); ++k) EXPECT_NEAR(after[k].texel, views[k].texel, 1e-12);
}

TEST(Shadows, SpotShadowOfABoxFallsWhereTheAnalyticOneDoes) {
  Scene s;
  s.light = spot();
  const auto [shadowed, lit] = expect_analytic_shadow(s);
  EXPECT_GT(shadowed, 30);
  EXPECT_GT(lit, 3000);
}

TEST(Shadows, ALightThatCastsNoShadowAndShadowsOffDarkenNothing) {
  Scene s;
  s.light = sun();
  s.shadows = false;
  const image::Image off = render(s);
  s.shadows = true;
  s.light.casts_shadow = false;
  const image::Image no_cast = render(s);
  EXPECT_EQ(off.pixels, no_cast.pixels);
  // And the floor under the box is as bright as the floor beside it: no darkening at all.
  const std::vector<int> label = analytic(s);
  Scene ambient = s;
  ambient.ambient_only = true;
  const image::Image amb = render(ambient);
  int checked = 0;
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      if (label[y * kWidth + x] != 1) continue;
      ++checked;
      EXPECT_GE(red(off, x, y) - red(amb, x, y), 30) << x << "," << y;
    }
  }
  EXPECT_GT(checked, 100);
}

/// Where, along the floor line z = z0 from x = x0 towards +x, the image first turns from lit to
/// shadowed (the brightness halfway between the ambient and the lit level), by bilinear samples
/// of the image at the projected floor points every millimetre.
double edge_x(const image::Image& img, const camera::Camera& cam, double z0, double x0, double x1, double lit,
              double dark) {
  const double half = 0.5 * (lit + dark);
  for (double x = x0; x < x1; x += 0.001) {
    const camera::PixelProjection p = camera::project_to_pixel(cam, kWidth, kHeight, {x, 0.0, z0});
    const int u = static_cast<int>(std::floor(p.uv.x()));
    const int v = static_cast<int>(std::floor(p.uv.y()));
    if (u < 0 || v < 0 || u + 1 >= kWidth || v + 1 >= kHeight) continue;
    const double fu = p.uv.x() - u, fv = p.uv.y() - v;
    const double value = (1 - fv) * ((1 - fu) * red(img, u, v) + fu * red(img, u + 1, v)) +
                         fv * ((1 - fu) * red(img, u, v + 1) + fu * red(img, u + 1, v + 1));
    if (value < half) return x;
  }
  return std::nan("");
}

TEST(Shadows, DirectionalShadowStaysPutWhenTheCameraMoves) {
  // A coarse map (64 texels: about 9 cm each over the floor's bounding sphere) makes swimming
  // visible: the shadow edge, back-projected to the floor, must stay within a quarter texel.
  Scene a;
  a.light = sun();
  a.map_size = 64;
  Scene b = a;
  b.camera = look_at({0.9, 3.4, 3.9}, {0.25, 0.0, -0.2});
  Scene b_ortho = b;
  b_ortho.camera.projection = camera::Projection::orthographic;
  b_ortho.camera.ortho_height_m = 3.5;
  b_ortho.camera.near_m = 0.1;
  const image::Image img_a = render(a);
  const image::Image img_b = render(b);
  const image::Image img_o = render(b_ortho);
  Scene amb = a;
  amb.ambient_only = true;
  Scene off = a;
  off.shadows = false;
  const image::Image amb_img = render(amb);
  const image::Image off_img = render(off);
  // Levels from the first view: lit floor and ambient-only floor, both flat in x.
  const double lit = red(off_img, kWidth / 2, kHeight / 2 + 20);
  const double dark = red(amb_img, kWidth / 2, kHeight / 2 + 20);
  const double texel = 2.0 * std::hypot(kFloorHalf, kFloorHalf) / 62.0;
  // The shadow lies at x - 0.5 z... about x in -0.65…0.05 for z near 0: find its left edge
  // from the lit floor at x = -1.2 and the right edge from inside (reversed: walk from lit side).
  int lines = 0;
  for (double z0 : {-0.35, -0.25, -0.15}) {
    const double ea = edge_x(img_a, a.camera, z0, -1.2, 0.0, lit, dark);
    const double eb = edge_x(img_b, b.camera, z0, -1.2, 0.0, lit, dark);
    const double eo = edge_x(img_o, b_ortho.camera, z0, -1.2, 0.0, lit, dark);
    ASSERT_TRUE(std::isfinite(ea) && std::isfinite(eb) && std::isfinite(eo)) << z0;
    EXPECT_NEAR(ea, eb, 0.25 * texel) << "z " << z0;
    EXPECT_NEAR(ea, eo, 0.25 * texel) << "z " << z0;
    ++lines;
  }
  EXPECT_EQ(lines, 3);
}

TEST(Shadows, DirectionalViewIsFittedToTheCastersAndSnappedToTexels) {
  Light light = sun();
  const Sphere s{{0.3, 0.2, -0.1}, 2.0};
  const std::optional<ShadowView> v = shadow_view(light, s, 256);
  ASSERT_TRUE(v);
  EXPECT_FALSE(v->perspective);
  // The sphere's extreme points along any axis of the light frame stay inside the clip box.
  for (int k = 0; k < 3; ++k) {
    for (double sign : {-1.0, 1.0}) {
      Eigen::Vector3d dir = Eigen::Vector3d::Zero();
      dir[k] = sign;
      const Eigen::Vector4d c = v->clip_from_world * (s.centre + s.radius_m * dir).homogeneous();
      EXPECT_LE(c.head<3>().cwiseAbs().maxCoeff(), 1.0) << k;
    }
  }
  // Moving the casters by a tenth of a texel moves the window by a whole texel or not at all.
  const Sphere moved{s.centre + Eigen::Vector3d(0.1 * v->texel, 0.0, 0.0), s.radius_m};
  const std::optional<ShadowView> w = shadow_view(light, moved, 256);
  ASSERT_TRUE(w);
  const Eigen::Vector4d origin(0, 0, 0, 1);
  const double shift_texels = ((v->clip_from_world - w->clip_from_world) * origin).head<2>().norm() * 128.0;
  EXPECT_NEAR(shift_texels, std::round(shift_texels), 1e-6);
  // Point and ambient lights have none; a spot has a perspective one.
  light.type = Light::Type::point;
  EXPECT_FALSE(shadow_view(light, s, 256));
  const std::optional<ShadowView> sv = shadow_view(spot(), s, 256);
  ASSERT_TRUE(sv);
  EXPECT_TRUE(sv->perspective);
}

}  // namespace
}  // namespace quatcam::render
