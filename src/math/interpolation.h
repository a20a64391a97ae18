#pragma once
// Interpolation of rotations: slerp, nlerp and Shoemake's squad. Unit quaternions, Hamilton
// product, active rotations (../shared/CONVENTIONS.md); q and −q are the same rotation and the
// shorter arc is taken unless Arc::long_way is asked for. Eigen stores coeffs() as (x, y, z, w).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <numbers>
#include <span>
#include <vector>

#include "math/quaternion.h"

namespace quatcam::math {

/// Which of the two arcs between the rotations a and b to follow.
enum class Arc {
  shortest,  ///< b is negated when ⟨a|b⟩ < 0: a turn of at most 180°
  long_way,  ///< b is kept as given: from a to b along the great circle of S³ through them
};

/// Spherical interpolation slerp(a, b, t) = a (conj(a) b)^t, for t in [0, 1] (other t extrapolate
/// along the same great circle). Hamilton product, active rotations, unit inputs. Exact at the
/// ends: a at t = 0, b (or −b, the same rotation) at t = 1. Constant angular speed, and the norm of
/// the result is that of the inputs up to rounding.
/// Shorter arc by default (b is negated when ⟨a|b⟩ < 0); Arc::long_way keeps b as given.
/// Evaluated as a cos(tθ) + ê sin(tθ) with ê = (b' − ⟨a|b'⟩a) / |b' − ⟨a|b'⟩a| and the angle θ on
/// S³ from the chord, θ = 2 asin(|a − b'|/2) (or π − 2 asin(|a + b'|/2) beyond π/2): no arccos
/// of a dot product near ±1 and no division of sines, so it stays accurate when a and b nearly
/// coincide and when they are nearly opposite.
/// Throws PreconditionError when |a| or |b| is off 1 by more than kUnitTolerance, when t is not
/// finite, or for Arc::long_way from q to exactly −q (every great circle joins them).
inline Eigen::Quaterniond slerp(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b,
                                double t, Arc arc = Arc::shortest);

/// Normalised linear interpolation nlerp(a, b, t) = ((1 − t) a + t b') / |(1 − t) a + t b'| with
/// b' = ±b chosen as in slerp (b' = −b when ⟨a|b⟩ < 0 for Arc::shortest). The same path as slerp
/// but not at constant speed; a at t = 0, b' at t = 1. Throws PreconditionError when |a| or |b| is
/// off 1 by more than kUnitTolerance, t is not finite, or the sum is zero (long way, b = −a, t = ½).
Eigen::Quaterniond nlerp(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double t,
                         Arc arc = Arc::shortest);

/// Shoemake's inner control point at key q_i between q_{i−1} and q_{i+1}:
///   s_i = q_i exp(−(log(conj(q_i) q_{i+1}) + log(conj(q_i) q_{i−1})) / 4)   (Shoemake 1987).
/// The keys must already lie in one hemisphere (⟨q_{i−1}|q_i⟩ >= 0, ⟨q_i|q_{i+1}⟩ >= 0; see
/// align_hemispheres). Throws PreconditionError when a key is off unit length by more than
/// kUnitTolerance.
Eigen::Quaterniond squad_control_point(const Eigen::Quaterniond& unit_prev,
                                       const Eigen::Quaterniond& unit_q,
                                       const Eigen::Quaterniond& unit_next);

/// Shoemake's spherical cubic on one segment, from q0 (t = 0) to q1 (t = 1), with inner control
/// points s0, s1 (squad_control_point):
///   squad(q0, s0, s1, q1, t) = slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2t(1 − t)),
/// each slerp with Arc::long_way (the keys are aligned beforehand, so no sign may flip inside a
/// segment). Passes through q0 and q1 exactly; its tangent is continuous across segments.
/// Throws PreconditionError when an input is off unit length by more than kUnitTolerance.
Eigen::Quaterniond squad(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& s0,
                         const Eigen::Quaterniond& s1, const Eigen::Quaterniond& q1, double t);

/// Squad between q1 (t = 0) and q2 (t = 1) with neighbours q0 and q3: aligns q1, q2, q3 to the
/// hemisphere of their predecessor (q0 as given), computes s1 = squad_control_point(q0, q1, q2),
/// s2 = squad_control_point(q1, q2, q3) and returns squad(q1, s1, s2, q2, t). The result is one of
/// ±the rotation; compare as rotations. Throws as squad_control_point and squad.
Eigen::Quaterniond squad_segment(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1,
                                 const Eigen::Quaterniond& q2, const Eigen::Quaterniond& q3,
                                 double t);

/// A copy of unit_keys in which each key is negated where needed so that ⟨k_{i−1}|k_i⟩ >= 0 (the
/// first key is kept): the same rotations, joined by their shorter arcs. Throws PreconditionError
/// when a key is off unit length by more than kUnitTolerance.
std::vector<Eigen::Quaterniond> align_hemispheres(std::span<const Eigen::Quaterniond> unit_keys);

/// The inner control points s_i of a whole sequence of aligned keys (align_hemispheres first):
/// s_i = squad_control_point(k_{i−1}, k_i, k_{i+1}) inside, s_0 = k_0 and s_{n−1} = k_{n−1} at the
/// ends (the choice that mirrors the missing neighbour). Segment i is then
/// squad(k_i, s_i, s_{i+1}, k_{i+1}, t). Throws as squad_control_point.
std::vector<Eigen::Quaterniond> squad_control_points(
    std::span<const Eigen::Quaterniond> aligned_unit_keys);

// ---- inline definitions (slerp sits in inner loops; its error paths are out of line) ------------

namespace detail {
/// Throws the PreconditionError of slerp's first broken precondition: |a| or |b| off 1 by more
/// than kUnitTolerance (as require_unit), or t not finite.
[[noreturn]] void throw_slerp_precondition(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b,
                                           double t);
/// Throws PreconditionError("slerp", "Arc::long_way from a = wxyz(...) to b = −a has no defined arc").
[[noreturn]] void throw_slerp_antipodal(const Eigen::Quaterniond& a);
}  // namespace detail

inline Eigen::Quaterniond slerp(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b,
                                double t, Arc arc) {
  // coeffs() is (x, y, z, w) on both sides; slerp treats them as plain 4-vectors.
  const Eigen::Vector4d va = a.coeffs();
  Eigen::Vector4d vb = b.coeffs();
  // The preconditions in one branch (non-short-circuit &): |a|, |b| within kUnitTolerance of 1
  // (squared, as require_unit) and t finite; the cold path says which one failed.
  const double na = va.squaredNorm(), nb = vb.squaredNorm();
  if (!((na >= detail::kUnitSquaredLow) & (na <= detail::kUnitSquaredHigh) &
        (nb >= detail::kUnitSquaredLow) & (nb <= detail::kUnitSquaredHigh) &
        (std::abs(t) <= std::numeric_limits<double>::max()))) [[unlikely]] {
    detail::throw_slerp_precondition(a, b, t);
  }
  double d = va.dot(vb);  // cos θ, θ the angle between a and b' on S³
  // −b is the same rotation, on a's side of S³. A multiplication rather than a branch: the sign
  // is a coin toss for random pairs, and a mispredicted branch costs as much as the trigonometry.
  const double sign = (arc == Arc::shortest && d < 0.0) ? -1.0 : 1.0;
  vb *= sign;
  d *= sign;
  if (t == 1.0) return Eigen::Quaterniond(vb);  // exact at t = 1 (t = 0 is exact below)
  // θ from the chord: |a − b'| = 2 sin(θ/2) is well conditioned for θ <= π/2 (the shorter arc
  // always), |a + b'| = 2 cos(θ/2) for θ > π/2 (the long way only). Accurate for every θ, unlike
  // acos(d) near d = ±1, and cheaper than atan2.
  const double theta = d >= 0.0 ? 2.0 * std::asin(0.5 * (va - vb).norm())
                                 : std::numbers::pi - 2.0 * std::asin(0.5 * (va + vb).norm());
  // e: the part of b' orthogonal to a, of length sin θ; slerp = a cos(tθ) + (e / |e|) sin(tθ).
  const Eigen::Vector4d e = vb - d * va;
  const double sin_theta = e.norm();
  if (sin_theta == 0.0) [[unlikely]] {
    if (d > 0.0) return a;  // b' == a
    detail::throw_slerp_antipodal(a);
  }
  const double angle = t * theta;
  return Eigen::Quaterniond(
      Eigen::Vector4d(std::cos(angle) * va + (std::sin(angle) / sin_theta) * e));
}

}  // namespace quatcam::math
