#pragma once
// Unit dual quaternions for rigid motions, and screw-linear interpolation (ScLERP).
// A dual quaternion is r + ε d with ε² = 0 and r, d quaternions (Hamilton, Eigen coeffs() order
// (x, y, z, w)). The pose p' = S_q(p) + t is the unit dual quaternion q + ε ½ (0, t) q.
// Reference: K. Daniilidis, "Hand-eye calibration using dual quaternions", IJRR 18(3), 1999;
// L. Kavan et al., "Geometric skinning with approximate dual quaternion blending", ToG 27(4), 2008.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "math/pose.h"
#include "math/quaternion.h"

namespace quatcam::math {

/// r + ε d. Unit when |r| = 1 and ⟨r|d⟩ = 0; then it is a rigid motion.
struct DualQuaternion {
  Eigen::Quaterniond real = Eigen::Quaterniond::Identity();
  Eigen::Quaterniond dual = Eigen::Quaterniond(0.0, 0.0, 0.0, 0.0);  // (w, x, y, z) = 0
};

/// The unit dual quaternion of a pose: real = q, dual = ½ (0, t) q.
/// Throws PreconditionError when |pose.rotation| is off 1 by more than kUnitTolerance.
DualQuaternion to_dual_quaternion(const Pose& pose);

/// The pose of a unit dual quaternion: rotation = real, translation = Im(2 d r̄).
/// Throws PreconditionError when !is_unit(dq).
Pose to_pose(const DualQuaternion& unit_dq);

/// Product (r1 + ε d1)(r2 + ε d2) = r1 r2 + ε (r1 d2 + d1 r2): the composition of rigid motions in
/// the same order as Pose's operator* (to_pose(a * b) = to_pose(a) * to_pose(b)). Never throws.
DualQuaternion multiply(const DualQuaternion& a, const DualQuaternion& b);

/// Quaternion conjugate of both parts, r̄ + ε d̄: the inverse of a unit dual quaternion.
/// Never throws.
DualQuaternion conjugate(const DualQuaternion& dq);

/// True when | |r| − 1 | <= tolerance and |⟨r|d⟩| <= tolerance (the dual part of |dq|² is 2⟨r|d⟩).
/// Never throws.
bool is_unit(const DualQuaternion& dq, double tolerance = kUnitTolerance);

/// Applies a unit dual quaternion to a point: S_r(p) + Im(2 d r̄).
/// Throws PreconditionError when !is_unit(dq).
Eigen::Vector3d transform_point(const DualQuaternion& unit_dq, const Eigen::Vector3d& p);

/// A screw motion: turn by angle_rad about the line through `point` along unit_axis (right-hand
/// rule) together with a slide of `slide` along unit_axis (Chasles' theorem).
struct ScrewMotion {
  Eigen::Vector3d unit_axis = Eigen::Vector3d::UnitX();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< the point of the axis nearest the origin
  double angle_rad = 0.0;                           ///< in [0, π]
  double slide = 0.0;
};

/// The screw of a rigid motion: θ and u from the rotation (shorter way, θ in [0, π]), slide t·u,
/// and the axis point c = ½ (t⊥ + cot(θ/2) u × t⊥) with t⊥ = t − (t·u) u. For θ = 0 (a pure
/// translation) the axis is t/|t| through the origin (the x axis for the identity).
/// Throws PreconditionError when |motion.rotation| is off 1 by more than kUnitTolerance.
ScrewMotion to_screw(const Pose& motion);

/// The real power of a rigid motion along its screw: turn tθ about the same axis line and slide
/// t·slide, so power(m, 0) = identity, power(m, 1) = m and power(m, s) * power(m, t) =
/// power(m, s + t). Translation t(τ) = τ h u + ρ (cos((1−τ)θ/2) t⊥ − sin((1−τ)θ/2) u × t⊥) with
/// ρ = sin(τθ/2)/sin(θ/2) (ρ = τ at θ = 0), which has no cot(θ/2) and stays exact for small turns.
/// Throws PreconditionError for a non-unit rotation or a non-finite t.
Pose screw_power(const Pose& motion, double t);

/// Screw-linear interpolation ScLERP(a, b, t) = a (a⁻¹ b)^t: a at t = 0, b at t = 1, and in between
/// the one screw motion (constant turning and sliding about a fixed line, a helix for any point)
/// that carries a into b, the shorter way round. For world_from_camera poses the camera moves
/// along a helix that couples turning and travelling.
/// Throws PreconditionError when a rotation is off unit length by more than kUnitTolerance or t is
/// not finite.
Pose sclerp(const Pose& a, const Pose& b, double t);

/// ScLERP between unit dual quaternions, a (a* b)^t, as sclerp on their poses; the result is the
/// unit dual quaternion of that pose. Throws PreconditionError when !is_unit(a) or !is_unit(b).
DualQuaternion sclerp(const DualQuaternion& a, const DualQuaternion& b, double t);

}  // namespace quatcam::math
