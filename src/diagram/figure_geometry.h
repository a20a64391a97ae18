#pragma once
// The geometry of the teaching figures (assets/figures/), derived from a few plain parameters by
// the math module: Rodrigues' decomposition, gimbal rings, interpolated orientations and the
// paths they trace, compositions, axis–angle parts, a camera's convention card. Nothing here is
// typed in: change an angle and every derived point follows. Plain data, no meshes; the scene
// turns it into diagram building blocks (scene/diagram_elements.cpp).
// Conventions (CONVENTIONS.md): Hamilton product, active rotations, "q1 then q2" = q2 q1,
// radians, SciPy's Euler names, OpenGL camera frame (looks along −Z), OpenCV pixels.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <vector>

#include "math/pose.h"
#include "math/rotation.h"
#include "render/draw_list.h"

namespace quatcam::diagram {

/// Points centre + R(unit_axis, s) start for s = 0, angle_rad/segments, …, angle_rad
/// (segments + 1 points, Rodrigues' rotation): an arc of the circle through centre + start about
/// unit_axis, counter-clockwise for a positive angle. Throws PreconditionError when |unit_axis| is
/// off 1 by more than kUnitTolerance or segments < 1.
std::vector<Eigen::Vector3d> arc_points(const Eigen::Vector3d& centre, const Eigen::Vector3d& unit_axis,
                                        const Eigen::Vector3d& start, double angle_rad, int segments);

/// Figure 1: v turned by θ about u, and the parts of Rodrigues' formula
///   v_rot = v∥ + v⊥ cos θ + (u × v) sin θ,  v∥ = (u·v) u,  v⊥ = v − v∥,  |u × v| = |v⊥|.
/// The tip of v sweeps the circle of radius |v⊥| about u centred at v∥.
struct RodriguesFigure {
  Eigen::Vector3d unit_axis;    ///< u = axis / |axis|
  Eigen::Vector3d v;
  Eigen::Vector3d v_rot;        ///< math::rodrigues_rotate(u, θ, v)
  Eigen::Vector3d v_parallel;   ///< (u·v) u, also the centre of the swept circle
  Eigen::Vector3d v_perp;       ///< v − v∥
  Eigen::Vector3d v_perp_rot;   ///< v_rot − v∥ = v⊥ cos θ + (u × v) sin θ
  Eigen::Vector3d u_cross_v;    ///< u × v, v⊥ turned by 90° about u
  double circle_radius = 0.0;   ///< |v⊥|
  double angle_rad = 0.0;       ///< θ
};
/// Throws PreconditionError for a zero or non-finite axis, a non-finite v or angle, or a v
/// parallel to the axis (|v⊥| below 1e-9 |v|: no circle to draw).
RodriguesFigure rodrigues_figure(const Eigen::Vector3d& axis, const Eigen::Vector3d& v, double angle_rad);

/// One ring of a gimbal (figure 2). Ring 0 (outer) turns by the first Euler angle about the
/// first axis, ring 1 (middle) is carried by it and turns by the second angle about the second
/// axis, ring 2 (inner) by the third about the third: world_from_ring is the product of the
/// intrinsic factors so far, q_A(a), q_A(a) q_B(b), q_A(a) q_B(b) q_C(c).
struct GimbalRing {
  int pivot_axis = 0;                 ///< 0 x, 1 y, 2 z: the local axis the ring turns about
  int normal_axis = 0;                ///< local axis normal to the ring's plane (see gimbal_figure)
  Eigen::Quaterniond world_from_ring = Eigen::Quaterniond::Identity();
  Eigen::Vector3d pivot_world;        ///< the pivot axis in world coordinates (unit)
  Eigen::Vector3d normal_world;       ///< the ring's plane normal in world coordinates (unit)
  double angle_rad = 0.0;             ///< this ring's Euler angle
};
/// Figure 2: the three rings of an Euler sequence and the attitude they give.
struct GimbalFigure {
  std::array<GimbalRing, 3> rings;
  Eigen::Quaterniond attitude = Eigen::Quaterniond::Identity();  ///< math::from_euler(seq, angles)
  /// Angle in [0, π/2] between the outer and the inner pivot axes (as lines): 0 at gimbal lock.
  double outer_inner_angle_rad = 0.0;
  /// True when outer_inner_angle_rad < 1e-7 (SciPy's gimbal-lock threshold, as math::to_euler).
  bool locked = false;
};
/// The rings of `seq` at angles_rad (in the order of seq.axes). An extrinsic sequence "abc" with
/// angles (α, β, γ) is the intrinsic "CBA" with (γ, β, α) (the same rotation), so its gimbal is
/// that one's. Each ring lies in the plane spanned by its pivot axis and the pivot of the ring it
/// carries (the inner ring: of the ring that carries it); normal_axis is the third axis, the
/// classic instrument gimbal, whose outer and middle rings become coplanar at lock.
/// Throws PreconditionError for an invalid sequence or a non-finite angle.
GimbalFigure gimbal_figure(const math::EulerSequence& seq, const Eigen::Vector3d& angles_rad);

/// How figure 3 interpolates between two orientations given by Euler angles.
enum class InterpolationMethod {
  slerp,  ///< math::slerp of the two quaternions (shorter arc)
  nlerp,  ///< math::nlerp: normalised linear interpolation of the quaternions (shorter arc)
  euler,  ///< linear interpolation of the three Euler angles, then math::from_euler
};
/// The orientation at t in [0, 1] between from_euler(seq, from_angles_rad) and
/// from_euler(seq, to_angles_rad) by `method`. Exact at t = 0 and t = 1 (as rotations).
/// Throws PreconditionError for an invalid sequence, non-finite angles or t.
Eigen::Quaterniond interpolate_orientation(InterpolationMethod method, const math::EulerSequence& seq,
                                           const Eigen::Vector3d& from_angles_rad,
                                           const Eigen::Vector3d& to_angles_rad, double t);
/// rotate(q, unit body_axis) for each q: the path a body axis traces on the unit sphere.
/// Throws PreconditionError when |body_axis| is not 1 within 1e-6 or a q is not unit.
std::vector<Eigen::Vector3d> sphere_path(const std::vector<Eigen::Quaterniond>& orientations,
                                         const Eigen::Vector3d& unit_body_axis);

/// Figure 6: q = (cos θ/2, sin θ/2 u) of an axis–angle.
struct AxisAngleFigure {
  Eigen::Vector3d unit_axis;                              ///< u
  double angle_rad = 0.0;                                 ///< θ
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  ///< math::from_axis_angle(u, θ)
  double w = 1.0;                                         ///< cos(θ/2) = q.w()
  Eigen::Vector3d vector_part = Eigen::Vector3d::Zero();  ///< sin(θ/2) u = q.vec()
};
/// Throws PreconditionError for a zero or non-finite axis or a non-finite angle.
AxisAngleFigure axis_angle_figure(const Eigen::Vector3d& axis, double angle_rad);

/// Figure 7: a camera's convention card. All points are world coordinates.
struct CameraCard {
  Eigen::Vector3d centre;                 ///< the camera's optical centre
  std::array<Eigen::Vector3d, 3> gl_axes;  ///< OpenGL camera x (right), y (up), z (backwards), unit
  std::array<Eigen::Vector3d, 3> cv_axes;  ///< OpenCV camera x (right), y (down), z (forward), unit
  /// The centres of the corner pixels (u, v) = (0, 0), (W−1, 0), (W−1, H−1), (0, H−1), in that
  /// order, back-projected to depth `depth_m` along the view direction (OpenCV z).
  std::array<Eigen::Vector3d, 4> corners;
  std::array<Eigen::Vector2d, 4> corner_pixels;  ///< their (u, v)
  Eigen::Vector3d principal_point;  ///< (cx, cy) at depth_m
};
/// The card of a camera with world_from_camera (OpenGL frame), intrinsics for width x height,
/// frustum drawn to depth_m > 0: a pixel (u, v) lies along the OpenCV ray ((u − cx)/fx, (v − cy)/fy, 1).
/// Throws PreconditionError for a non-positive focal length, size or depth.
CameraCard camera_card(const math::Pose& world_from_camera, const camera::Intrinsics& intrinsics,
                       int width, int height, double depth_m);

}  // namespace quatcam::diagram
