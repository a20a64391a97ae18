#pragma once
// Rotations as unit quaternions and their other faces: axis–angle, rotation vectors, Rodrigues'
// formula, rotation matrices, the 12 Euler sequences of SciPy, angular distance and look-at.
// Conventions (../shared/CONVENTIONS.md): Hamilton product, active rotations p' = q p q̄,
// counter-clockwise about the axis for a positive angle, "q1 then q2" = q2 q1, q and −q the
// same rotation. Angles are radians. Eigen's Quaterniond stores coeffs() as (x, y, z, w).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <optional>
#include <string>
#include <string_view>

#include "math/quaternion.h"

namespace quatcam::math {

// ---- axis–angle, rotation vector, Rodrigues ----------------------------------------------------

/// q = (cos(θ/2), sin(θ/2) u) with u = axis / |axis|: the turn by θ = angle_rad about u,
/// counter-clockwise when u points at the viewer. The axis need not be unit length.
/// Throws PreconditionError for a zero or non-finite axis or a non-finite angle.
Eigen::Quaterniond from_axis_angle(const Eigen::Vector3d& axis, double angle_rad);

/// A turn by angle_rad about unit_axis (right-hand rule).
struct AxisAngle {
  Eigen::Vector3d unit_axis = Eigen::Vector3d::UnitX();
  double angle_rad = 0.0;
};

/// Axis–angle of a rotation: θ = 2 atan2(|v|, |w|) in [0, π] (accurate at 0 and π), u = sign(w)
/// v / |v|, so q and −q give the same answer. The identity gives θ = 0 about the x axis (any axis
/// would do). Throws PreconditionError when |unit_q| is off 1 by more than kUnitTolerance.
AxisAngle to_axis_angle(const Eigen::Quaterniond& unit_q);

/// Rotation vector θ u (θ in [0, π]) of unit_q: twice the vector part of log(q) for w >= 0.
/// Throws PreconditionError when |unit_q| is off 1 by more than kUnitTolerance.
Eigen::Vector3d to_rotation_vector(const Eigen::Quaterniond& unit_q);

/// exp((0, r/2)) = (cos(|r|/2), sin(|r|/2) r/|r|): the turn by |r| about r; the zero vector gives
/// the identity. Throws PreconditionError for a non-finite part.
Eigen::Quaterniond from_rotation_vector(const Eigen::Vector3d& rotation_vector_rad);

/// The cross-product matrix [v]×, with [v]× p = v × p. Never throws.
Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v);

/// Rodrigues' formula v_rot = v cos θ + (u × v) sin θ + (1 − cos θ)(u·v) u: v turned by θ about
/// unit_axis u (right-hand rule), equal to S_q(v) for q = from_axis_angle(u, θ).
/// Throws PreconditionError when |unit_axis| is off 1 by more than kUnitTolerance.
Eigen::Vector3d rodrigues_rotate(const Eigen::Vector3d& unit_axis, double angle_rad,
                                 const Eigen::Vector3d& v);

/// Rodrigues' matrix R = I cos θ + [u]× sin θ + (1 − cos θ) u uᵀ, with R v = rodrigues_rotate(u, θ, v)
/// and R = to_rotation_matrix(from_axis_angle(u, θ)).
/// Throws PreconditionError when |unit_axis| is off 1 by more than kUnitTolerance.
Eigen::Matrix3d rodrigues_matrix(const Eigen::Vector3d& unit_axis, double angle_rad);

// ---- rotation matrices -------------------------------------------------------------------------

/// True when m is finite, orthonormal to `tolerance` (every entry of mᵀm − I within it) and
/// det(m) > 0 (orthonormal forces det = ±1, so this means det = +1). Never throws.
bool is_rotation_matrix(const Eigen::Matrix3d& m, double tolerance = 1e-6);

/// The rotation nearest to m in the Frobenius norm, the orthogonal polar factor of m:
/// R = U diag(1, 1, d) Vᵀ from the SVD m = U Σ Vᵀ, with d = sign det(U Vᵀ) so that det R = +1
/// (Higham, "Computing the polar decomposition", SIAM J. Sci. Stat. Comput. 7(4), 1986).
/// Exact (to rounding) for a rotation. Precondition, not checked: m finite.
Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m);

/// The input rule for rotation matrices (CONVENTIONS): when m is finite, orthonormal to
/// `tolerance` (input uses kInputUnitTolerance; every entry of mᵀm − I within it) and
/// det(m) > 0, returns the unit quaternion of nearest_rotation(m) and notes ‖m − R‖ (Frobenius)
/// in `report` when given. Otherwise throws InputError(loc, "<what> is not a rotation: max
/// |RᵀR − I| = …, det = …; expected …").
Eigen::Quaterniond rotation_within(const Eigen::Matrix3d& m, double tolerance, const SourceLoc& loc,
                                   std::string_view what, NormalisationReport* report = nullptr);

/// The unit quaternion of a rotation matrix by Shepperd's method (J. Guidance and Control 1(3),
/// 1978): the largest of 4w², 4x², 4y², 4z² (from the trace and the diagonal) is taken by a square
/// root, the other parts from the off-diagonal sums and differences divided by it, so accuracy
/// holds everywhere, 180° turns included. Returned with w >= 0 (for w = 0, the largest part
/// positive) and normalised, which only removes rounding for a true rotation matrix.
/// Throws PreconditionError when !is_rotation_matrix(rotation, 1e-6).
Eigen::Quaterniond from_rotation_matrix(const Eigen::Matrix3d& rotation);

/// The rotation matrix R of unit_q, R v = S_q(v):
///   R = [[1−2(y²+z²), 2(xy−wz), 2(xz+wy)], [2(xy+wz), 1−2(x²+z²), 2(yz−wx)],
///        [2(xz−wy), 2(yz+wx), 1−2(x²+y²)]].
/// The columns are the images of the local x, y, z axes. q and −q give the same R.
/// Precondition, not checked here (like rotate, a per-element primitive of inner loops; check
/// once with require_unit where the quaternion enters): | |unit_q| − 1 | <= kUnitTolerance; for a
/// non-unit q the matrix is not orthonormal. Never throws.
inline Eigen::Matrix3d to_rotation_matrix(const Eigen::Quaterniond& unit_q) {
  const double w = unit_q.w(), x = unit_q.x(), y = unit_q.y(), z = unit_q.z();
  const double tx = 2.0 * x, ty = 2.0 * y, tz = 2.0 * z;
  const double twx = tx * w, twy = ty * w, twz = tz * w;
  const double txx = tx * x, txy = ty * x, txz = tz * x;
  const double tyy = ty * y, tyz = tz * y, tzz = tz * z;
  Eigen::Matrix3d r;
  r(0, 0) = 1.0 - (tyy + tzz);
  r(0, 1) = txy - twz;
  r(0, 2) = txz + twy;
  r(1, 0) = txy + twz;
  r(1, 1) = 1.0 - (txx + tzz);
  r(1, 2) = tyz - twx;
  r(2, 0) = txz - twy;
  r(2, 1) = tyz + twx;
  r(2, 2) = 1.0 - (txx + tyy);
  return r;
}

// ---- Euler angles (SciPy's naming) --------------------------------------------------------------

/// A sequence of three axes (0 = x, 1 = y, 2 = z). intrinsic: about the rotating (body) axes,
/// written in upper case ("ZYX"); extrinsic: about the fixed axes, lower case ("zyx").
struct EulerSequence {
  std::array<int, 3> axes{};
  bool intrinsic = true;
};

/// Parses SciPy's names: three letters from x, y, z, all upper case (intrinsic, "ZYX") or all
/// lower case (extrinsic, "zyx"), with no two equal adjacent axes ("XYX" is a proper Euler
/// sequence and valid; "XXY" is not). nullopt for mixed case, other letters or another length.
/// Never throws.
std::optional<EulerSequence> parse_euler_sequence(std::string_view name);

/// The name SciPy would use: "ZYX" for intrinsic z, y, x; "zyx" for extrinsic. Never throws.
std::string to_string(const EulerSequence& seq);

/// True when the first and third axes are the same (proper Euler, e.g. ZXZ); false for
/// Tait–Bryan sequences (three different axes, e.g. ZYX). Never throws.
bool is_proper_euler(const EulerSequence& seq);

/// The rotation of Euler angles (a, b, c) = angles_rad about seq.axes (A, B, C), as SciPy's
/// Rotation.from_euler(name, angles): intrinsic "ABC" is q_A(a) q_B(b) q_C(c) (turn about A, then
/// about the new B, then the new C); extrinsic "abc" is q_c(c) q_b(b) q_a(a) (about the fixed a,
/// then b, then c). Roll–pitch–yaw is intrinsic ZYX with angles (yaw, pitch, roll). The result is
/// the raw product (its w may be negative). Throws PreconditionError for an invalid sequence
/// (axes outside 0..2 or equal neighbours) or a non-finite angle.
Eigen::Quaterniond from_euler(const EulerSequence& seq, const Eigen::Vector3d& angles_rad);

/// Euler angles with the gimbal-lock flag.
struct EulerAngles {
  Eigen::Vector3d angles_rad = Eigen::Vector3d::Zero();  ///< in the order of seq.axes
  bool gimbal_lock = false;
};

/// Euler angles of unit_q as SciPy's as_euler (Bernardes & Viollet, "Quaternion to Euler angles
/// conversion: a direct, general and computationally efficient method", PLoS ONE 17(11), 2022):
/// first and third angles in [−π, π]; the second in [0, π] for proper Euler sequences and in
/// [−π/2, π/2] for Tait–Bryan ones. At gimbal lock (second angle within 1e-7 rad of 0 or π for
/// proper Euler, of ±π/2 for Tait–Bryan — SciPy's threshold) the first and third axes coincide,
/// only their sum or difference is determined: the third angle is set to 0, the first carries the
/// whole turn, gimbal_lock is true, and from_euler(seq, angles) is still the rotation of unit_q.
/// Throws PreconditionError when |unit_q| is off 1 by more than kUnitTolerance or seq is invalid.
EulerAngles to_euler(const Eigen::Quaterniond& unit_q, const EulerSequence& seq);

// ---- distance and look-at -------------------------------------------------------------------

/// Angle in [0, π] of the rotation that takes a to b, i.e. of conj(a) b, with q and −q treated as
/// equal: 4 atan2(|a − b'|, |a + b'|) where b' = ±b with ⟨a|b'⟩ >= 0 (|a − b'| = 2 sin(φ/4) and
/// |a + b'| = 2 cos(φ/4) for unit a, b'; accurate for nearly equal and nearly opposite rotations). Throws PreconditionError when |unit_a| or |unit_b| is off 1
/// by more than kUnitTolerance.
double angular_distance(const Eigen::Quaterniond& unit_a, const Eigen::Quaterniond& unit_b);

// ---- angular velocity ---------------------------------------------------------------------

/// The constant angular velocity (rad/s) that turns unit_q0 into unit_q1 in dt_s seconds along
/// the shorter arc: with q1' = ±q1 on q0's side (⟨q0|q1'⟩ >= 0),
///   body:  ω_b = 2 vec(log(q̄0 q1')) / dt   (q̇ = ½ q ω_b, so q1' = q0 exp(½ ω_b dt)),
///   world: ω_w = 2 vec(log(q1' q̄0)) / dt = q0 ω_b q̄0   (q̇ = ½ ω_w q).
/// Throws PreconditionError for a non-unit input or dt_s that is not positive and finite.
struct AngularVelocity {
  Eigen::Vector3d body = Eigen::Vector3d::Zero();
  Eigen::Vector3d world = Eigen::Vector3d::Zero();
};
AngularVelocity angular_velocity_between(const Eigen::Quaterniond& unit_q0,
                                         const Eigen::Quaterniond& unit_q1, double dt_s);

/// Which axes an angular velocity is given in.
enum class RateFrame { body, world };

/// Exact (exponential-map) integration of a constant angular velocity ω (rad/s) over dt_s from
/// unit_q: body axes q exp(½ ω dt), world axes exp(½ ω dt) q. A negative dt_s integrates
/// backwards. Throws PreconditionError for a non-unit q or a non-finite ω or dt_s.
Eigen::Quaterniond integrate_angular_velocity(const Eigen::Quaterniond& unit_q,
                                              const Eigen::Vector3d& omega_rad_s, double dt_s,
                                              RateFrame frame);

/// sin of the angle between `up` and the view direction below which look_at is undefined: the
/// right vector f × up would then be dominated by rounding.
inline constexpr double kLookAtParallelTolerance = 1e-6;

/// True when look_at(eye, target, up) is defined: all finite, target != eye, and |f̂ × û| >
/// kLookAtParallelTolerance for f̂ the unit view direction and û = up / |up| (up not zero).
/// Callers check this first and report an input error. Never throws.
bool look_at_defined(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                     const Eigen::Vector3d& up);

/// Camera-to-world orientation (CONVENTIONS' camera frame: looks along local −Z, +Y up, +X right)
/// whose local −Z points from eye to target and whose local +Y is as close to `up` as possible:
/// the rotation with columns x = f × up / |f × up|, y = x × f, z = −f, f = (target − eye)/|…|.
/// Throws PreconditionError when !look_at_defined(eye, target, up) (target == eye, up zero or
/// parallel to the view direction, or a non-finite part).
Eigen::Quaterniond look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                           const Eigen::Vector3d& up);

}  // namespace quatcam::math
