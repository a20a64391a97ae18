#pragma once
// Rigid motions: a rotation (unit quaternion, Hamilton, active) followed by a translation.
// Poses are named after the frames they join, read right to left (world_from_camera), so that
// products check themselves: world_from_object = world_from_camera * camera_from_object.

#include <Eigen/Core>
#include <Eigen/Geometry>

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

/// gl_from_cv: the OpenCV camera frame (x right, y down, z forward) is the OpenGL camera frame
/// (looks along −Z, +Y up) turned 180° about X, q = (cos 90°, sin 90° (1, 0, 0)) =
/// wxyz(0, 1, 0, 0), exactly. world_from_cv = world_from_gl ⊗ gl_from_cv. Never throws.
inline Eigen::Quaterniond gl_from_cv() { return from_wxyz(0.0, 1.0, 0.0, 0.0); }

/// cv_from_gl = conj(gl_from_cv()) = wxyz(0, −1, 0, 0), exactly (every other part +0).
/// world_from_gl = world_from_cv ⊗ cv_from_gl. Never throws.
inline Eigen::Quaterniond cv_from_gl() { return from_wxyz(0.0, -1.0, 0.0, 0.0); }

}  // namespace quatcam::math
