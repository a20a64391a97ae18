#include "render/shadow_view.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace quatcam::render {

namespace {

/// A right-handed frame whose third row is `forward`: rows right, up, forward. The up hint is
/// fixed per direction (+Y, or +X for a light travelling nearly along Y), so the frame turns
/// with the light only.
Eigen::Matrix3d light_frame(const Eigen::Vector3d& forward) {
  const Eigen::Vector3d f = forward.normalized();
  const Eigen::Vector3d hint = std::abs(f.y()) < 0.99 ? Eigen::Vector3d::UnitY() : Eigen::Vector3d::UnitX();
  const Eigen::Vector3d right = hint.cross(f).normalized();
  const Eigen::Vector3d up = f.cross(right);
  Eigen::Matrix3d rows;
  rows.row(0) = right;
  rows.row(1) = up;
  rows.row(2) = f;
  return rows;
}

}  // namespace

Sphere merge(const Sphere& a, const Sphere& b) {
  if (a.radius_m < 0.0) return b;
  if (b.radius_m < 0.0) return a;
  const Eigen::Vector3d d = b.centre - a.centre;
  const double dist = d.norm();
  if (dist + b.radius_m <= a.radius_m) return a;
  if (dist + a.radius_m <= b.radius_m) return b;
  const double radius = 0.5 * (dist + a.radius_m + b.radius_m);
  return Sphere{a.centre + d * ((radius - a.radius_m) / dist), radius};
}

namespace {

/// A directional light's orthographic view of the window around `window` (its centre and
/// radius across the light), with the depth range of `depth` (along the light).
ShadowView orthographic_view(const Light& light, const Sphere& window, const Sphere& depth, int map_size) {
  const double n = map_size;
  // Never a zero-size window: a single point still gets a (tiny) map.
  const double r = std::max(window.radius_m, 1e-6);
  const Eigen::Matrix3d rows = light_frame(light.direction_world);
  const Eigen::Vector3d c = rows * window.centre;
  // Half-width h with one texel to spare on each side, so that the snapped window (moved by
  // less than a texel) still holds the whole sphere.
  const double h = r * n / (n - 2.0);
  const double texel = 2.0 * h / n;
  const double sx = std::floor(c.x() / texel) * texel;
  const double sy = std::floor(c.y() / texel) * texel;
  const double zc = (rows.row(2) * depth.centre)(0);
  const double zr = std::max(depth.radius_m, 1e-6) * 1.01;  // depth half-range, a little margin
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  m.block<1, 3>(0, 0) = rows.row(0) / h;
  m(0, 3) = -sx / h;
  m.block<1, 3>(1, 0) = rows.row(1) / h;
  m(1, 3) = -sy / h;
  m.block<1, 3>(2, 0) = rows.row(2) / zr;
  m(2, 3) = -zc / zr;
  m(3, 3) = 1.0;
  ShadowView view;
  view.clip_from_world = m;
  view.texel = texel;
  view.perspective = false;
  return view;
}

/// The camera's view of the casters: the depth range [lo, hi] along its axis that holds them,
/// within its near and far planes; nullopt when none is in front.
struct ViewRange {
  double lo, hi;
};
std::optional<ViewRange> view_range(const Sphere& casters, const Eigen::Isometry3d& world_from_camera,
                                    const Eigen::Matrix4d& clip_from_camera) {
  if (casters.radius_m < 0.0) return std::nullopt;
  // The near and far planes' depths from the projection: unproject the centre at NDC z = -1, 1.
  const Eigen::Matrix4d camera_from_clip = clip_from_camera.inverse();
  const auto depth_at = [&](double z_ndc) {
    const Eigen::Vector4d p = camera_from_clip * Eigen::Vector4d(0.0, 0.0, z_ndc, 1.0);
    return -p.z() / p.w();  // the GL camera looks along -Z
  };
  const Eigen::Vector3d forward = -world_from_camera.linear().col(2);
  const double d = forward.dot(casters.centre - world_from_camera.translation());
  const double lo = std::max(depth_at(-1.0), d - casters.radius_m);
  const double hi = std::min(depth_at(1.0), d + casters.radius_m);
  if (!(hi > lo) || !(hi > 0.0)) return std::nullopt;
  return ViewRange{lo, hi};
}

/// The sphere around the camera's view between depths a < b (its eight corners), world frame.
Sphere slice_sphere(const Eigen::Isometry3d& world_from_camera, const Eigen::Matrix4d& clip_from_camera, double a,
                    double b) {
  const Eigen::Matrix4d camera_from_clip = clip_from_camera.inverse();
  Eigen::Vector3d corners[8];
  int k = 0;
  for (const double x : {-1.0, 1.0}) {
    for (const double y : {-1.0, 1.0}) {
      // The corner ray's points on the near and far planes; the point at depth t lies between.
      const Eigen::Vector4d pn = camera_from_clip * Eigen::Vector4d(x, y, -1.0, 1.0);
      const Eigen::Vector4d pf = camera_from_clip * Eigen::Vector4d(x, y, 1.0, 1.0);
      const Eigen::Vector3d n = pn.head<3>() / pn.w();
      const Eigen::Vector3d f = pf.head<3>() / pf.w();
      for (const double t : {a, b}) {
        const double u = (t - (-n.z())) / ((-f.z()) - (-n.z()));
        corners[k++] = n + u * (f - n);
      }
    }
  }
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& c : corners) centre += c / 8.0;
  double radius = 0.0;
  for (const Eigen::Vector3d& c : corners) radius = std::max(radius, (c - centre).norm());
  return Sphere{world_from_camera * centre, radius};
}

}  // namespace

std::vector<ShadowView> cascade_views(const Light& light, const Sphere& casters, const Eigen::Isometry3d& world_from_camera,
                                      const Eigen::Matrix4d& clip_from_camera, int map_size, int count) {
  std::vector<ShadowView> out;
  if (light.type != Light::Type::directional || map_size < 4 || count < 1) return out;
  const std::optional<ViewRange> range = view_range(casters, world_from_camera, clip_from_camera);
  if (!range) return out;
  const double lo = std::max(range->lo, range->hi * 1e-4);
  const double hi = range->hi;
  constexpr double kLambda = 0.75;  // practical split scheme: 1 logarithmic, 0 uniform
  double a = lo;
  for (int k = 1; k <= count; ++k) {
    const double f = static_cast<double>(k) / count;
    const double b = k == count ? hi : kLambda * lo * std::pow(hi / lo, f) + (1.0 - kLambda) * (lo + (hi - lo) * f);
    Sphere window = slice_sphere(world_from_camera, clip_from_camera, a, b);
    window.radius_m = std::min(window.radius_m, casters.radius_m * 1.0001 + 1e-9);
    if (window.radius_m >= casters.radius_m) window.centre = casters.centre;  // no larger than one map
    ShadowView view = orthographic_view(light, window, casters, map_size);
    view.far_m = b;
    out.push_back(view);
    a = b;
  }
  return out;
}

int auto_cascades(const Sphere& casters, const Eigen::Isometry3d& world_from_camera, const Eigen::Matrix4d& clip_from_camera) {
  const std::optional<ViewRange> range = view_range(casters, world_from_camera, clip_from_camera);
  if (!range) return 1;
  const Sphere view = slice_sphere(world_from_camera, clip_from_camera, range->lo, range->hi);
  return casters.radius_m > kAutoCascadeRatio * view.radius_m ? kAutoCascades : 1;
}

std::optional<ShadowView> shadow_view(const Light& light, const Sphere& casters, int map_size) {
  if (casters.radius_m < 0.0 || map_size < 4) return std::nullopt;
  const double n = map_size;
  // Never a zero-size window: a single point still gets a (tiny) map.
  const double r = std::max(casters.radius_m, 1e-6);
  ShadowView view;
  if (light.type == Light::Type::directional) return orthographic_view(light, casters, casters, map_size);
  if (light.type != Light::Type::spot) return std::nullopt;
  const Eigen::Matrix3d rows = light_frame(light.direction_world);
  const Eigen::Vector3d& p = light.position_world;
  const double dist = (rows.row(2) * (casters.centre - p))(0);
  double far = dist + r;
  if (light.range_m > 0.0f) far = std::min(far, static_cast<double>(light.range_m));
  if (!(far > 0.0)) return std::nullopt;  // every caster behind the light
  const double near = std::max({dist - r, far * 1e-3, 1e-4});
  if (!(near < far)) return std::nullopt;
  const double half_angle =
      std::min(static_cast<double>(light.outer_cone_rad), kMaxSpotShadowHalfAngleDeg * std::numbers::pi / 180.0);
  const double t = std::tan(half_angle);
  // View frame: x right, y up, z = depth along the axis; clip w = z.
  Eigen::Matrix4d view_from_world = Eigen::Matrix4d::Identity();
  view_from_world.topLeftCorner<3, 3>() = rows;
  view_from_world.block<3, 1>(0, 3) = -rows * p;
  Eigen::Matrix4d clip_from_view = Eigen::Matrix4d::Zero();
  clip_from_view(0, 0) = 1.0 / t;
  clip_from_view(1, 1) = 1.0 / t;
  clip_from_view(2, 2) = (far + near) / (far - near);
  clip_from_view(2, 3) = -2.0 * far * near / (far - near);
  clip_from_view(3, 2) = 1.0;
  view.clip_from_world = clip_from_view * view_from_world;
  view.texel = 2.0 * t / n;
  view.perspective = true;
  return view;
}

}  // namespace quatcam::render
