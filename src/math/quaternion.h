#pragma once
// Quaternion algebra on Eigen::Quaterniond, in the conventions of ../shared/CONVENTIONS.md:
// Hamilton convention (i² = j² = k² = ijk = −1, so ij = k, jk = i, ki = j), q = w + x i + y j + z k
// = (s, v) with s = w and v = (x, y, z), active rotations p' = q p q̄, and "q1 then q2" = q2 q1.
//
// Storage order: Eigen's constructor Quaterniond(w, x, y, z) takes w first, but Eigen stores and
// exposes coeffs() as (x, y, z, w). Every function here that takes or returns four numbers says
// which order it means; outside `math`, build quaternions with from_wxyz / from_xyzw only.
//
// The small, hot operations (product, rotation of a vector, unit checks) are inline so that they
// compile to the same code as Eigen's own; the rest lives in quaternion.cpp.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <string>
#include <string_view>

#include "base/error.h"

namespace quatcam::math {

/// Inside the library a quaternion whose norm differs from 1 by at most 1e-6 counts as unit
/// length: require_unit and every precondition use it. A bound on rounding, not an input rule.
inline constexpr double kUnitTolerance = 1e-6;

/// CONVENTIONS' input rule: an orientation given as input (scene file, command line, trajectory
/// or model file) whose norm differs from 1 by at most 1e-3 is normalised; farther off is an
/// input error. 1e-3 because published data rounds: TUM RGB-D prints 4 decimals (|q| off 1 by
/// up to ~2e-4), people type 0.7071 for sqrt(1/2) (off by 7e-5), model files store floats.
/// A rotation matrix within 1e-3 of orthonormal is projected to the nearest rotation.
inline constexpr double kInputUnitTolerance = 1e-3;

/// What reading one input normalised, for `--verbose` (CONVENTIONS: "reports the largest
/// correction"). A loader fills one and returns it with what it read; the command prints
/// to_string(report) when it is verbose. Corrections up to kUnitTolerance are rounding (a value
/// written with 17 digits, an exact 1): they are applied but not counted.
struct NormalisationReport {
  int quaternions = 0;              ///< quaternions whose norm was off 1 by more than kUnitTolerance
  int matrices = 0;                 ///< matrices projected that were off orthonormal by more
  double largest_correction = 0.0;  ///< the largest | 1 − |q| |, or ‖M − R‖ (Frobenius) of a matrix
  SourceLoc largest_at;             ///< where the largest correction was made

  /// Counts a correction (ignored up to kUnitTolerance) and keeps the largest one's place.
  void note_quaternion(double correction, const SourceLoc& at);
  void note_matrix(double correction, const SourceLoc& at);
  /// Adds `other`'s counts; keeps the larger of the two largest corrections.
  void merge(const NormalisationReport& other);
  bool empty() const { return quaternions == 0 && matrices == 0; }
};

/// One line for stderr without the "quatcam: " prefix, e.g. "normalised 12 quaternions;
/// largest correction 4.3e-05 at groundtruth.txt:1:37" ("… 3 quaternions and 1 rotation
/// matrix; …"). An empty report gives "".
std::string to_string(const NormalisationReport& report);

// ---- construction and text ------------------------------------------------------------------

/// The quaternion w + x i + y j + z k from its parts in the order (w, x, y, z). No normalisation.
/// (Eigen stores it as coeffs() = (x, y, z, w).) Never throws.
inline Eigen::Quaterniond from_wxyz(double w, double x, double y, double z) {
  return Eigen::Quaterniond(w, x, y, z);  // Eigen's constructor takes (w, x, y, z)
}

/// The quaternion w + x i + y j + z k from its parts in ROS/glTF order (x, y, z, w), which is
/// also Eigen's coeffs() order. No normalisation. Never throws.
inline Eigen::Quaterniond from_xyzw(double x, double y, double z, double w) {
  return Eigen::Quaterniond(w, x, y, z);  // Eigen's constructor takes (w, x, y, z)
}

/// The quaternion (s, v) = s + v.x i + v.y j + v.z k. No normalisation. Never throws.
inline Eigen::Quaterniond from_scalar_vector(double s, const Eigen::Vector3d& v) {
  return Eigen::Quaterniond(s, v.x(), v.y(), v.z());
}

/// The pure quaternion (0, v), the form a vector takes in S_q(p) = q p q̄. Never throws.
inline Eigen::Quaterniond pure(const Eigen::Vector3d& v) { return from_scalar_vector(0.0, v); }

/// The parts in the order (w, x, y, z) as a 4-vector: the coordinates that left_matrix and
/// right_matrix act on. (Eigen's coeffs() would give (x, y, z, w).) Never throws.
inline Eigen::Vector4d to_wxyz_vector(const Eigen::Quaterniond& q) {
  return {q.w(), q.x(), q.y(), q.z()};
}

/// The quaternion whose parts in the order (w, x, y, z) are `wxyz`. No normalisation.
inline Eigen::Quaterniond from_wxyz_vector(const Eigen::Vector4d& wxyz) {
  return from_wxyz(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
}

/// "wxyz(w, x, y, z)" with 8 significant digits per part, e.g. "wxyz(0.70710678, 0, 0, 0.70710678)"
/// (exponents as in "1e-9");
/// −0 prints as 0, non-finite parts as nan / inf / -inf. The order is spelled out, never implied.
std::string to_string_wxyz(const Eigen::Quaterniond& q);

/// "xyzw(x, y, z, w)" (ROS/glTF order), formatted as to_string_wxyz.
std::string to_string_xyzw(const Eigen::Quaterniond& q);

// ---- algebra ----------------------------------------------------------------------------------

/// Scalar part Re(q) = w.
inline double real_part(const Eigen::Quaterniond& q) { return q.w(); }

/// Vector part Im(q) = (x, y, z).
inline Eigen::Vector3d vector_part(const Eigen::Quaterniond& q) { return q.vec(); }

/// Sum q1 + q2, part by part. Never throws.
inline Eigen::Quaterniond add(const Eigen::Quaterniond& q1, const Eigen::Quaterniond& q2) {
  return Eigen::Quaterniond(q1.coeffs() + q2.coeffs());  // coeffs() (x, y, z, w) on both sides
}

/// Difference q1 − q2, part by part. Never throws.
inline Eigen::Quaterniond subtract(const Eigen::Quaterniond& q1, const Eigen::Quaterniond& q2) {
  return Eigen::Quaterniond(q1.coeffs() - q2.coeffs());  // coeffs() (x, y, z, w) on both sides
}

/// Scalar multiple s q = (s w, s x, s y, s z). Never throws.
inline Eigen::Quaterniond scale(double s, const Eigen::Quaterniond& q) {
  return Eigen::Quaterniond(s * q.coeffs());  // coeffs() (x, y, z, w)
}

/// Euclidean dot product ⟨q1|q2⟩ = w1 w2 + x1 x2 + y1 y2 + z1 z2 = Re(q1 q̄2). Never throws.
inline double dot(const Eigen::Quaterniond& q1, const Eigen::Quaterniond& q2) {
  return q1.w() * q2.w() + q1.x() * q2.x() + q1.y() * q2.y() + q1.z() * q2.z();
}

/// Hamilton product q1 q2 = (s1 s2 − v1·v2, s1 v2 + s2 v1 + v1 × v2). Not commutative;
/// "rotate by q1, then by q2" is multiply(q2, q1). Evaluated by Eigen's q1 * q2, which uses this
/// very formula (Hamilton convention) and SIMD where the target has it. Never throws.
inline Eigen::Quaterniond multiply(const Eigen::Quaterniond& q1, const Eigen::Quaterniond& q2) {
  return q1 * q2;
}

/// Conjugate q̄ = (s, −v). conj(q1 q2) = conj(q2) conj(q1). Never throws.
inline Eigen::Quaterniond conjugate(const Eigen::Quaterniond& q) {
  return Eigen::Quaterniond(q.w(), -q.x(), -q.y(), -q.z());
}

/// Squared norm |q|² = q q̄ = w² + x² + y² + z². Never throws.
inline double squared_norm(const Eigen::Quaterniond& q) { return dot(q, q); }

/// Norm |q| = sqrt(w² + x² + y² + z²), computed without overflow or underflow for any finite q
/// (Eigen's stableNorm). |q1 q2| = |q1| |q2|. Never throws.
double norm(const Eigen::Quaterniond& q);

/// Inverse q⁻¹ = q̄ / |q|², so q q⁻¹ = q⁻¹ q = 1; for a unit q it is q̄.
/// Throws PreconditionError when q is zero or has a NaN or infinite part.
Eigen::Quaterniond inverse(const Eigen::Quaterniond& q);

/// True when | |q| − 1 | <= tolerance (default kUnitTolerance, CONVENTIONS' 1e-6).
/// False for any NaN or infinite part. Never throws.
bool is_unit(const Eigen::Quaterniond& q, double tolerance = kUnitTolerance);

/// q / |q| for any non-zero finite q, whatever its norm: the explicit, unbounded normalisation
/// (input uses normalized_within instead). Throws PreconditionError for zero, NaN or infinite q.
Eigen::Quaterniond normalized(const Eigen::Quaterniond& q);

/// The loader's one normalisation (CONVENTIONS): returns q / |q| when | |q| − 1 | <= tolerance
/// (input uses kInputUnitTolerance) and notes the correction | |q| − 1 | in `report` when given.
/// Otherwise throws InputError(loc, ...) whose message names the value as wxyz(...), its norm
/// and the remedy ("normalise it"); a zero quaternion, or one with a NaN or infinite part, is an
/// InputError that says so (NaN is never reported as a norm).
Eigen::Quaterniond normalized_within(const Eigen::Quaterniond& q, double tolerance,
                                     const SourceLoc& loc, NormalisationReport* report = nullptr);

namespace detail {
/// A number with 8 significant digits as in to_string_wxyz ("0.70710678", "0", "-1e-09", "nan").
std::string format_number(double value);
/// Throws PreconditionError("function", "<name> = wxyz(...) has norm N, not within 1e-6 of 1").
[[noreturn]] void throw_not_unit(std::string_view function, std::string_view name,
                                 const Eigen::Quaterniond& q);
// | |q| − 1 | <= kUnitTolerance  <=>  (1 − tol)² <= |q|² <= (1 + tol)²; the squared form needs
// no square root and is false for NaN.
inline constexpr double kUnitSquaredLow = (1.0 - kUnitTolerance) * (1.0 - kUnitTolerance);
inline constexpr double kUnitSquaredHigh = (1.0 + kUnitTolerance) * (1.0 + kUnitTolerance);
}  // namespace detail

/// Precondition check used throughout the library: returns when | |q| − 1 | <= kUnitTolerance,
/// else throws PreconditionError naming `function`, the argument `name`, q as wxyz(...) and |q|.
/// NaN or infinite parts fail the check.
inline void require_unit(const Eigen::Quaterniond& q, std::string_view function,
                         std::string_view name) {
  const double n2 = squared_norm(q);
  if (!(n2 >= detail::kUnitSquaredLow && n2 <= detail::kUnitSquaredHigh)) [[unlikely]] {
    detail::throw_not_unit(function, name, q);
  }
}

// ---- matrices of multiplication ----------------------------------------------------------------

/// M(q), the 4×4 matrix of left multiplication p ↦ q p acting on (w, x, y, z) column vectors
/// (not Eigen's coeffs() order): to_wxyz_vector(q p) = M(q) to_wxyz_vector(p).
/// M(1) = I, M(q1 q2) = M(q1) M(q2), M(q̄) = M(q)ᵀ. M(i) = [[0,−1,0,0],[1,0,0,0],[0,0,0,−1],[0,0,1,0]].
Eigen::Matrix4d left_matrix(const Eigen::Quaterniond& q);

/// The 4×4 matrix of right multiplication p ↦ p q on (w, x, y, z) column vectors:
/// to_wxyz_vector(p q) = right_matrix(q) to_wxyz_vector(p). right_matrix(1) = I,
/// right_matrix(q1 q2) = right_matrix(q2) right_matrix(q1); it commutes with every left_matrix.
Eigen::Matrix4d right_matrix(const Eigen::Quaterniond& q);

// ---- polar form, exp, log, pow ----------------------------------------------------------------

/// q = norm (cos θ + u sin θ) with θ = angle_rad in [0, π] and u = unit_axis a unit vector.
struct PolarForm {
  double norm = 0.0;
  double angle_rad = 0.0;
  Eigen::Vector3d unit_axis = Eigen::Vector3d::UnitX();
};

/// Polar form of q: norm |q|, θ = atan2(|v|, s) in [0, π] (accurate at θ → 0 and θ → π, no
/// arccos), u = v / |v|. For a real q (v = 0) u is the x axis by convention (any axis is valid);
/// q = 0 gives norm 0, θ = 0. Throws PreconditionError for a NaN or infinite part.
PolarForm polar_form(const Eigen::Quaterniond& q);

/// Exponential exp(q) = e^s (cos |v| + (v / |v|) sin |v|), using sin|v|/|v| → 1 at v = 0, so no
/// division by a vanishing |v|. exp(log q) = q. Never throws (NaN in, NaN out).
Eigen::Quaterniond exp(const Eigen::Quaterniond& q);

/// Principal logarithm log(q) = (ln |q|, θ u) with θ = atan2(|v|, s) in [0, π], u = v / |v|; the
/// vector part is v · (θ / |v|), so no sine is divided at θ → 0 or θ → π. log(1) = 0. For a
/// negative real q (θ = π, no axis) the x axis is used: (ln|q|, π, 0, 0), still with exp(log q) = q.
/// For a unit q, log q = (0, θ u) is half the rotation vector. Throws PreconditionError for q = 0
/// or a NaN or infinite part.
Eigen::Quaterniond log(const Eigen::Quaterniond& q);

/// Real power q^t = |q|^t (cos tθ + u sin tθ) = exp(t log q) on the principal branch (θ, u as in
/// polar_form). For unit q, (q^t)^s = q^(ts) while |t| <= 1; q^0 = 1, q^1 = q, q^−1 = q⁻¹.
/// 0^t = 0 for t > 0. Throws PreconditionError for q = 0 with t <= 0, for a NaN or infinite part,
/// or a non-finite t.
Eigen::Quaterniond pow(const Eigen::Quaterniond& q, double t);

// ---- rotation of vectors ----------------------------------------------------------------------

/// S_q(p) = q p q̄ for any quaternion p (not just pure ones): for unit q it is linear, keeps the
/// norm, maps scalars to themselves and pure quaternions to pure ones, and S_{q2} ∘ S_{q1} =
/// S_{q2 q1}. For a non-unit q the result is scaled by |q|². Never throws.
Eigen::Quaterniond sandwich(const Eigen::Quaterniond& q, const Eigen::Quaterniond& p);

/// Active rotation of a vector, v' = Im(q (0, v) q̄), evaluated as v + w t + u × t with
/// t = 2 (u × v), u = Im(q) (the same formula as Eigen's q * v). Counter-clockwise about the axis
/// for a positive angle (right-hand rule).
/// Precondition, not checked here: | |unit_q| − 1 | <= kUnitTolerance. This is the per-element
/// primitive of inner loops, and the library checks once, before the loop (STYLE): call
/// require_unit where a quaternion enters (the loader's normalized_within, Pose, slerp and the
/// conversions all do). For a non-unit q the result is not a rotation of v. Never throws.
inline Eigen::Vector3d rotate(const Eigen::Quaterniond& unit_q, const Eigen::Vector3d& v) {
  const Eigen::Vector3d u = unit_q.vec();
  const Eigen::Vector3d t = 2.0 * u.cross(v);
  return v + unit_q.w() * t + u.cross(t);
}

}  // namespace quatcam::math
