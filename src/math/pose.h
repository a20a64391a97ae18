#pragma once
// Rigid motions: a rotation (unit quaternion, Hamilton, active) followed by a translation.
// Poses are named after the frames they join, read right to left (world_from_camera), so that
// products check themselves: world_from_object = world_from_camera * camera_from_object.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "math/jet.h"
#include "math/quaternion.h"

namespace quatcam::math {

/// A rigid motion p' = rotation * p + translation, i.e. S_q(p) + t with q = rotation (unit; Eigen
/// stores it as coeffs() (x, y, z, w)). Named after the frames it joins (world_from_camera): it
/// maps coordinates in the right-hand frame to coordinates in the left-hand one. The members are
/// plain data; the functions below throw PreconditionError when |rotation| is off 1 by more than
/// kUnitTolerance (build it with normalized_within or from_axis_angle).
struct Pose {
  Eigen::Quaterniond rotation = Eigen::Quaterniond::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  /// The same motion as an Eigen::Isometry3d: linear part to_rotation_matrix(rotation),
  /// translation part `translation`. Throws PreconditionError for a non-unit rotation.
  Eigen::Isometry3d isometry() const;

  /// The 4×4 homogeneous matrix [[R, t], [0, 0, 0, 1]] with R = to_rotation_matrix(rotation).
  /// Throws PreconditionError for a non-unit rotation.
  Eigen::Matrix4d matrix() const;

  /// The inverse motion b_from_a of a_from_b: rotation q̄, translation −(q̄ t q); p = inverse() *
  /// (*this * p). Throws PreconditionError for a non-unit rotation.
  Pose inverse() const;

  /// Applies the motion to a point: rotation * p + translation (S_q(p) + t).
  /// Throws PreconditionError for a non-unit rotation.
  Eigen::Vector3d operator*(const Eigen::Vector3d& p) const;
};

/// Composition a_from_c = a_from_b * b_from_c ("b_from_c, then a_from_b"): rotation q_ab q_bc,
/// translation q_ab t_bc q̄_ab + t_ab, so (a_from_b * b_from_c) * p = a_from_b * (b_from_c * p).
/// Throws PreconditionError when a rotation is off unit length by more than kUnitTolerance.
Pose operator*(const Pose& a_from_b, const Pose& b_from_c);

/// `r` with the derivatives beyond its orders set to 0 (PoseRates' rule). Never throws.
PoseRates truncated_rates(PoseRates r);

/// The rates of world_from_local = world_from_parent * parent_from_local, the local pose's rates
/// given in the parent's frame (a rigid attachment: local rates zero of order 2). With R the
/// parent's rotation, r = R p_l and ω_l, v_l turned by R:
///   ω = ω_p + R ω_l,                 α = α_p + ω_p × R ω_l + R α_l,
///   v = v_p + ω_p × r + R v_l,       a = a_p + α_p × r + ω_p × (ω_p × r) + 2 ω_p × R v_l + R a_l.
/// Orders: the angular one is the smaller of both; the linear one also needs the parent's
/// angular derivatives (r turns with the parent). Derivatives beyond the orders are 0.
/// Throws PreconditionError for a non-unit parent rotation.
PoseRates composed_rates(const Pose& world_from_parent, const PoseRates& parent, const Pose& parent_from_local,
                         const PoseRates& local);

/// gl_from_cv: the OpenCV camera frame (x right, y down, z forward) is the OpenGL camera frame
/// (looks along −Z, +Y up) turned 180° about X, q = (cos 90°, sin 90° (1, 0, 0)) =
/// wxyz(0, 1, 0, 0), exactly. world_from_cv = world_from_gl ⊗ gl_from_cv. Never throws.
inline Eigen::Quaterniond gl_from_cv() { return from_wxyz(0.0, 1.0, 0.0, 0.0); }

/// cv_from_gl = conj(gl_from_cv()) = wxyz(0, −1, 0, 0), exactly (every other part +0).
/// world_from_gl = world_from_cv ⊗ cv_from_gl. Never throws.
inline Eigen::Quaterniond cv_from_gl() { return from_wxyz(0.0, -1.0, 0.0, 0.0); }

}  // namespace quatcam::math
