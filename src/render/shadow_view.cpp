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

std::optional<ShadowView> shadow_view(const Light& light, const Sphere& casters, int map_size) {
  if (casters.radius_m < 0.0 || map_size < 4) return std::nullopt;
  const double n = map_size;
  // Never a zero-size window: a single point still gets a (tiny) map.
  const double r = std::max(casters.radius_m, 1e-6);
  ShadowView view;
  if (light.type == Light::Type::directional) {
    const Eigen::Matrix3d rows = light_frame(light.direction_world);
    const Eigen::Vector3d c = rows * casters.centre;
    // Half-width h with one texel to spare on each side, so that the snapped window (moved by
    // less than a texel) still holds the whole sphere.
    const double h = r * n / (n - 2.0);
    const double texel = 2.0 * h / n;
    const double sx = std::floor(c.x() / texel) * texel;
    const double sy = std::floor(c.y() / texel) * texel;
    const double zr = r * 1.01;  // depth half-range, a little margin
    Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
    m.block<1, 3>(0, 0) = rows.row(0) / h;
    m(0, 3) = -sx / h;
    m.block<1, 3>(1, 0) = rows.row(1) / h;
    m(1, 3) = -sy / h;
    m.block<1, 3>(2, 0) = rows.row(2) / zr;
    m(2, 3) = -c.z() / zr;
    m(3, 3) = 1.0;
    view.clip_from_world = m;
    view.texel = texel;
    view.perspective = false;
    return view;
  }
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
