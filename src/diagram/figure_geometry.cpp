#include "diagram/figure_geometry.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "base/error.h"
#include "math/interpolation.h"
#include "math/quaternion.h"

namespace quatcam::diagram {
namespace {

bool finite(const Eigen::Vector3d& v) { return v.allFinite(); }

Eigen::Vector3d unit(int axis) { return Eigen::Vector3d::Unit(axis); }

/// The axis of {0, 1, 2} that is neither a nor b (a != b).
int third_axis(int a, int b) { return 3 - a - b; }

}  // namespace

std::vector<Eigen::Vector3d> arc_points(const Eigen::Vector3d& centre, const Eigen::Vector3d& unit_axis,
                                        const Eigen::Vector3d& start, double angle_rad, int segments) {
  if (segments < 1) throw PreconditionError("arc_points", fmt::format("segments {} < 1", segments));
  std::vector<Eigen::Vector3d> points;
  points.reserve(static_cast<std::size_t>(segments) + 1);
  for (int i = 0; i <= segments; ++i) {
    const double s = angle_rad * static_cast<double>(i) / static_cast<double>(segments);
    points.push_back(centre + math::rodrigues_rotate(unit_axis, s, start));
  }
  return points;
}

RodriguesFigure rodrigues_figure(const Eigen::Vector3d& axis, const Eigen::Vector3d& v, double angle_rad) {
  if (!finite(axis) || axis.norm() == 0.0) {
    throw PreconditionError("rodrigues_figure", fmt::format("axis [{}, {}, {}] is zero or not finite",
                                                            axis.x(), axis.y(), axis.z()));
  }
  if (!finite(v) || !std::isfinite(angle_rad)) {
    throw PreconditionError("rodrigues_figure", "v or the angle is not finite");
  }
  RodriguesFigure f;
  f.unit_axis = axis.normalized();
  f.v = v;
  f.angle_rad = angle_rad;
  f.v_parallel = f.unit_axis.dot(v) * f.unit_axis;
  f.v_perp = v - f.v_parallel;
  f.circle_radius = f.v_perp.norm();
  // Below 1e-9 |v| the perpendicular part is rounding: v lies along the axis, nothing turns.
  if (!(f.circle_radius > 1e-9 * v.norm())) {
    throw PreconditionError("rodrigues_figure",
                            fmt::format("v [{}, {}, {}] is parallel to the axis (or zero): it does "
                                        "not turn",
                                        v.x(), v.y(), v.z()));
  }
  f.u_cross_v = f.unit_axis.cross(v);
  f.v_rot = math::rodrigues_rotate(f.unit_axis, angle_rad, v);
  f.v_perp_rot = f.v_rot - f.v_parallel;
  return f;
}

GimbalFigure gimbal_figure(const math::EulerSequence& seq, const Eigen::Vector3d& angles_rad) {
  // from_euler checks the sequence and the angles.
  GimbalFigure g;
  g.attitude = math::from_euler(seq, angles_rad);
  std::array<int, 3> axes = seq.axes;
  Eigen::Vector3d angles = angles_rad;
  if (!seq.intrinsic) {
    // extrinsic "abc" (α, β, γ) = q_c(γ) q_b(β) q_a(α) = intrinsic "CBA" (γ, β, α)
    std::reverse(axes.begin(), axes.end());
    angles = Eigen::Vector3d(angles_rad[2], angles_rad[1], angles_rad[0]);
  }
  Eigen::Quaterniond world_from_ring = Eigen::Quaterniond::Identity();
  for (int i = 0; i < 3; ++i) {
    GimbalRing& ring = g.rings[static_cast<std::size_t>(i)];
    ring.pivot_axis = axes[static_cast<std::size_t>(i)];
    ring.angle_rad = angles[i];
    const int neighbour = i < 2 ? axes[static_cast<std::size_t>(i + 1)] : axes[1];
    ring.normal_axis = third_axis(ring.pivot_axis, neighbour);
    world_from_ring = world_from_ring * math::from_axis_angle(unit(ring.pivot_axis), angles[i]);
    ring.world_from_ring = world_from_ring;
    // A ring turns about its own pivot, so its pivot in world is the same before and after its
    // own turn: the carrier's frame applied to the local axis.
    ring.pivot_world = math::rotate(world_from_ring, unit(ring.pivot_axis));
    ring.normal_world = math::rotate(world_from_ring, unit(ring.normal_axis));
  }
  const Eigen::Vector3d& outer = g.rings[0].pivot_world;
  const Eigen::Vector3d& inner = g.rings[2].pivot_world;
  // Angle between the lines: atan2(|a × b|, |a · b|), accurate near 0.
  g.outer_inner_angle_rad = std::atan2(outer.cross(inner).norm(), std::abs(outer.dot(inner)));
  g.locked = g.outer_inner_angle_rad < 1e-7;  // SciPy's threshold, as math::to_euler
  return g;
}

Eigen::Quaterniond interpolate_orientation(InterpolationMethod method, const math::EulerSequence& seq,
                                           const Eigen::Vector3d& from_angles_rad,
                                           const Eigen::Vector3d& to_angles_rad, double t) {
  if (!std::isfinite(t)) throw PreconditionError("interpolate_orientation", "t is not finite");
  const Eigen::Quaterniond from = math::from_euler(seq, from_angles_rad).normalized();
  const Eigen::Quaterniond to = math::from_euler(seq, to_angles_rad).normalized();
  switch (method) {
    case InterpolationMethod::slerp:
      return math::slerp(from, to, t);
    case InterpolationMethod::nlerp:
      return math::nlerp(from, to, t);
    case InterpolationMethod::euler:
      return math::from_euler(seq, (1.0 - t) * from_angles_rad + t * to_angles_rad).normalized();
  }
  throw PreconditionError("interpolate_orientation", "unknown method");
}

std::vector<Eigen::Vector3d> sphere_path(const std::vector<Eigen::Quaterniond>& orientations,
                                         const Eigen::Vector3d& unit_body_axis) {
  if (!(std::abs(unit_body_axis.norm() - 1.0) <= math::kUnitTolerance)) {
    throw PreconditionError("sphere_path", fmt::format("body axis [{}, {}, {}] is not unit length",
                                                       unit_body_axis.x(), unit_body_axis.y(),
                                                       unit_body_axis.z()));
  }
  std::vector<Eigen::Vector3d> path;
  path.reserve(orientations.size());
  for (const Eigen::Quaterniond& q : orientations) {
    math::require_unit(q, "sphere_path", "orientation");
    path.push_back(math::rotate(q, unit_body_axis));
  }
  return path;
}

AxisAngleFigure axis_angle_figure(const Eigen::Vector3d& axis, double angle_rad) {
  AxisAngleFigure f;
  f.q = math::from_axis_angle(axis, angle_rad);  // checks axis and angle
  f.unit_axis = axis.normalized();
  f.angle_rad = angle_rad;
  f.w = f.q.w();
  f.vector_part = f.q.vec();
  return f;
}

CameraCard camera_card(const math::Pose& world_from_camera, const camera::Intrinsics& intrinsics,
                       int width, int height, double depth_m) {
  if (!(intrinsics.fx > 0.0 && intrinsics.fy > 0.0) || width < 1 || height < 1 || !(depth_m > 0.0)) {
    throw PreconditionError("camera_card",
                            fmt::format("fx {}, fy {}, size {}x{}, depth {}: expected positive values",
                                        intrinsics.fx, intrinsics.fy, width, height, depth_m));
  }
  CameraCard card;
  const Eigen::Quaterniond& q = world_from_camera.rotation;
  math::require_unit(q, "camera_card", "world_from_camera.rotation");
  card.centre = world_from_camera.translation;
  for (int i = 0; i < 3; ++i) card.gl_axes[static_cast<std::size_t>(i)] = math::rotate(q, unit(i));
  // OpenCV = OpenGL turned 180° about x: x stays, y and z flip.
  card.cv_axes = {card.gl_axes[0], -card.gl_axes[1], -card.gl_axes[2]};
  const auto back_project = [&](double u, double v) {
    const Eigen::Vector3d ray_cv((u - intrinsics.cx) / intrinsics.fx, (v - intrinsics.cy) / intrinsics.fy, 1.0);
    const Eigen::Vector3d p_cv = depth_m * ray_cv;
    return Eigen::Vector3d(card.centre + p_cv.x() * card.cv_axes[0] + p_cv.y() * card.cv_axes[1] +
                           p_cv.z() * card.cv_axes[2]);
  };
  const double u_max = width - 1.0, v_max = height - 1.0;
  card.corner_pixels = {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(u_max, 0.0),
                        Eigen::Vector2d(u_max, v_max), Eigen::Vector2d(0.0, v_max)};
  for (std::size_t i = 0; i < 4; ++i) {
    card.corners[i] = back_project(card.corner_pixels[i].x(), card.corner_pixels[i].y());
  }
  card.principal_point = back_project(intrinsics.cx, intrinsics.cy);
  return card;
}

}  // namespace quatcam::diagram
