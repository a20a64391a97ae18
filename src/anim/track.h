#pragma once
// Keyframe tracks: a channel (position, scale or orientation) given at key times and
// interpolated between them. Times are seconds. Before the first key a track holds the first
// key's value, after the last key the last key's value (clamped extrapolation).
//
// Conventions (CONVENTIONS.md): Hamilton quaternions, active rotations, unit keys; q and -q
// are the same rotation and interpolation takes the shorter arc unless a key asks otherwise.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "math/jet.h"
#include "math/pose.h"
#include "math/rotation.h"

namespace quatcam::anim {

/// Easing of one segment, applied to its local parameter u in [0, 1]:
/// none u; in u²; out 1 − (1 − u)²; in_out 3u² − 2u³ (smoothstep). Each keeps u(0) = 0, u(1) = 1.
enum class Easing { none, in, out, in_out };

/// Interpolation of a position or scale channel.
///   linear  p0 + u (p1 − p0);
///   cubic   Catmull-Rom as a cubic Hermite in time, tangents m_i = (p_{i+1} − p_{i−1}) /
///           (t_{i+1} − t_{i−1}) inside and one-sided differences at the ends: passes through
///           every key, velocity continuous (C¹) at every inner key, also for uneven key times;
///   step    the earlier key's value until the next key's time;
///   bspline uniform cubic B-spline with the keys as CONTROL points (it passes through the first
///           and last key only): on segment i, p(u) = Σ_j B_j(u) c_{i−1+j}, j = 0…3, with
///           B_0 = (1 − u)³/6, B_1 = (3u³ − 6u² + 4)/6, B_2 = (−3u³ + 3u² + 3u + 1)/6, B_3 = u³/6,
///           c_k = p_k and the mirrored ends c_{−1} = 2p_0 − p_1, c_n = 2p_{n−1} − p_{n−2}
///           (zero acceleration at the ends). C² everywhere inside; the key times must be evenly
///           spaced (a uniform spline in time).
enum class VectorInterpolation { linear, cubic, step, bspline };

/// Interpolation of an orientation channel.
///   slerp          constant angular speed along the arc (math::slerp), per segment;
///   squad          Shoemake's spherical cubic through all keys, C¹ at inner keys (angular
///                  velocity continuous), inner points adjusted for uneven key times;
///   nlerp          normalised linear interpolation of the quaternions;
///   step           the earlier key's value until the next key's time;
///   componentwise  each of w, x, y, z interpolated linearly on its own, then normalised, WITHOUT
///                  choosing a hemisphere (as some animation tools do; for teaching);
///   euler          linear in the Euler angles of `euler_order` (for teaching);
///   bspline        cumulative uniform cubic B-spline on unit quaternions with the keys as control
///                  rotations (Kim, Kim & Shin 1995): on segment i
///                  q(u) = q_{i−1} Π_{j=1…3} exp(B̃_j(u) Ω_{i−1+j}),  Ω_k = log(q̄_{k−1} q_k),
///                  B̃_1 = (5 + 3u − 3u² + u³)/6, B̃_2 = (1 + 3u + 3u² − 2u³)/6, B̃_3 = u³/6
///                  (the cumulative sums of B_j above), mirrored ends q_{−1} = q_0 q̄_1 q_0 and
///                  q_n = q_{n−1} q̄_{n−2} q_{n−1}: C² on SO(3), passing through the first and
///                  last key; key times evenly spaced.
enum class OrientationInterpolation { slerp, squad, nlerp, step, componentwise, euler, bspline };

/// One key of a position or scale channel. `ease` shapes the segment that ENDS at this key.
struct VectorKey {
  double t_s = 0.0;
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  Easing ease = Easing::none;
};

/// One key of an orientation channel (a unit quaternion). `ease` shapes, and `long_way` picks
/// the longer arc of, the segment that ENDS at this key.
struct RotationKey {
  double t_s = 0.0;
  Eigen::Quaterniond value = Eigen::Quaterniond::Identity();
  Easing ease = Easing::none;
  bool long_way = false;
};

/// u eased (see Easing). Throws PreconditionError for u outside [0, 1].
double ease(Easing easing, double u);

/// A position channel's value at t with its time derivatives (units per second, per second²),
/// computed from the formula of the path (math/jet.h), chain rule through easing included.
/// `order` counts the derivatives that exist at t: 2 velocity and acceleration; 1 the velocity
/// only (the two sides of t disagree on the acceleration: a key of a C¹ cubic); 0 neither (a
/// corner of a linear path, a step's jump). Inside a segment, before the first key and after the
/// last (where the value holds) it is 2. Derivatives beyond `order` are 0.
struct VectorMotion {
  Eigen::Vector3d value = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  int order = 2;
};

/// An orientation channel's value at t with its world-frame angular velocity and acceleration
/// (rad/s, rad/s²; q̇ = ½ ω_world q), `order` as in VectorMotion.
struct RotationMotion {
  Eigen::Quaterniond value = Eigen::Quaterniond::Identity();
  math::AngularRates rates;
  int order = 2;
};

/// Two sides of a time agree when their values (and derivatives) differ by at most this, relative
/// to max(1, their size): they come from two segments' formulas, equal up to rounding where the
/// path is smooth, and apart by the size of a jump where it is not.
inline constexpr double kSideTolerance = 1e-9;

/// B-spline key times count as evenly spaced when every interval is within this, relative, of
/// the first (times typed in decimals, 0.1 apart, differ by rounding only).
inline constexpr double kEvenSpacing = 1e-9;

/// A position or scale channel.
class VectorTrack {
 public:
  /// Keys with strictly increasing, finite t_s (at least one) and finite values. With
  /// constant_speed, the curve is re-timed by arc length so that the distance travelled grows
  /// linearly in time from the first key's time to the last (the keys' own times then only bound
  /// the path; the cubic's shape still follows them). Per-key easing then applies to the segment's
  /// share of the re-timed path: the traveller reaches key i at t_0 + (s_i / L)(t_{n−1} − t_0)
  /// (s_i the arc length up to key i, L the whole length), and between keys i and i+1 the distance
  /// covered is s_i + ease_{i+1}(v)(s_{i+1} − s_i), v the local time in that share.
  /// The arc-length table holds the curve at every key time and, inside each cubic segment,
  /// uniformly in u as densely as the curve's speed variation asks for (|c''| / |c'|), so that the
  /// re-timed speed stays within 0.1 % of L / (t_{n−1} − t_0) (up to 2^15 chords a segment; only
  /// near a point where the curve stops, a cusp, is that not reachable). Linear segments need no
  /// inner samples.
  /// Throws PreconditionError for no keys, unsorted, duplicate or non-finite times, non-finite
  /// values, constant_speed with VectorInterpolation::step (a step path has no speed) or bspline
  /// (not re-timed), or bspline keys whose times are not evenly spaced (to kEvenSpacing).
  VectorTrack(std::vector<VectorKey> sorted_keys, VectorInterpolation interpolation,
              bool constant_speed = false);

  /// The value at t_s: the first key's value for t_s <= t_0, the last key's for t_s >= t_{n−1}
  /// (±infinity included), exact at every key time. Throws PreconditionError for a NaN t_s.
  Eigen::Vector3d at(double t_s) const;
  /// at(t_s) with its velocity and acceleration (VectorMotion). A constant_speed path is
  /// differentiated as it is sampled: through the piecewise-linear arc-length table, so its speed
  /// is constant to the table's 0.1 % and its acceleration is that of the table's pieces.
  /// Throws PreconditionError for a NaN t_s.
  VectorMotion motion_at(double t_s) const;
  const std::vector<VectorKey>& keys() const { return keys_; }
  /// Path length from the first key to the last of the curve as interpolated (before any
  /// re-timing; easing does not change it): linear the sum of |p_{i+1} − p_i| (exact); cubic the
  /// sum of chords of the arc-length table (short of the arc by less than 1e-8 relative);
  /// step the sum of the jumps |p_{i+1} − p_i|. 0 for one key. Never throws.
  double length() const;

 private:
  /// The curve on segment i at its own (un-eased) local parameter u in [0, 1].
  Eigen::Vector3d segment_value(std::size_t i, double u) const;
  /// The curve at t_s before re-timing and without easing (the arc-length table's curve).
  Eigen::Vector3d curve_at(double t_s) const;
  /// How many chords the arc-length table spends on segment i (see the constructor).
  std::size_t chords_in_segment(std::size_t i) const;
  /// Fills arc_t_, arc_length_ and key_arc_length_.
  void build_arc_table();
  /// The curve on segment i at the (un-eased) local parameter function u, with derivatives.
  math::Vector3Jet segment_jet(std::size_t i, const math::Jet& u) const;
  /// The keyed path at t_s on segment i (easing applied), t_s in [t_i, t_{i+1}].
  math::Vector3Jet keyed_jet(std::size_t i, double t_s) const;
  /// The constant-speed path at t_s in [t_0, t_{n−1}], as at() samples it.
  math::Vector3Jet constant_speed_jet(double t_s) const;
  std::vector<VectorKey> keys_;
  std::vector<double> times_s_;            // keys_[i].t_s, for the segment search
  std::vector<Eigen::Vector3d> tangents_;  // cubic only: dp/dt at each key (units per second)
  VectorInterpolation interpolation_;
  bool constant_speed_;
  std::vector<double> arc_t_;           // constant_speed or cubic: sample times of the curve ...
  std::vector<double> arc_length_;      // ... and the cumulative length at each
  std::vector<double> key_arc_length_;  // the cumulative length at each key
};

/// An orientation channel.
class RotationTrack {
 public:
  /// Keys with strictly increasing, finite t_s (at least one), each unit (within
  /// math::kUnitTolerance; kept as given, not normalised). euler_order is required for
  /// OrientationInterpolation::euler and ignored otherwise.
  /// Per segment [t_i, t_{i+1}], u = ease_{i+1}((t − t_i) / (t_{i+1} − t_i)):
  ///   slerp, nlerp  from k_i to ±k_{i+1}, the sign chosen along the chain of keys so that the arc
  ///                 is the shorter one (⟨k_i|k_{i+1}'⟩ >= 0), or the longer one when key i+1 has
  ///                 long_way (⟨k_i|k_{i+1}'⟩ <= 0: 0→90° about z the long way passes 225°);
  ///   squad         the same aligned keys, squad(k_i, s_i⁺, s_{i+1}⁻, k_{i+1}, u) with inner
  ///                 points adjusted for uneven key times so that the body-frame angular velocity
  ///                 at an inner key is, from both sides (Catmull-Rom's tangent on S³, rad/s),
  ///                 2 (log(k̄_i k_{i+1}) − log(k̄_i k_{i−1})) / (t_{i+1} − t_{i−1});
  ///                 s = k at the first and last key, so two keys give exactly slerp (eased u:
  ///                 eased slerp);
  ///   componentwise ((1 − u) k_i + u k_{i+1}) / |…| with the keys' signs as given;
  ///   euler         from_euler(order, (1 − u) e_i + u e_{i+1}) with e_i = to_euler(k_i), each
  ///                 angle unwrapped by a multiple of 2π so that it changes by at most π a segment.
  /// long_way is meaningful for slerp, nlerp and squad only.
  /// Throws PreconditionError for no keys, unsorted, duplicate or non-finite times, a non-unit key,
  /// euler without an order or with an invalid one, long_way on a key of a step, componentwise or
  /// euler track, long_way between two keys that are the same rotation (no defined arc), or for
  /// componentwise between keys whose chord passes within 1e-6 of zero (k_{i+1} ≈ −k_i: the
  /// normalised direction would be rounding).
  RotationTrack(std::vector<RotationKey> sorted_keys, OrientationInterpolation interpolation,
                std::optional<math::EulerSequence> euler_order = std::nullopt);

  /// A unit quaternion (either sign: compare as rotations): the first key for t_s <= t_0, the
  /// last for t_s >= t_{n−1} (±infinity included), the key itself at every key time.
  /// Throws PreconditionError for a NaN t_s.
  Eigen::Quaterniond at(double t_s) const;
  /// at(t_s) with its angular velocity and acceleration (RotationMotion), from the formula of
  /// each interpolation: slerp, nlerp, squad (its three slerps differentiated as functions of
  /// their moving ends), componentwise, euler (the product of three turns), step.
  /// Throws PreconditionError for a NaN t_s.
  RotationMotion motion_at(double t_s) const;
  const std::vector<RotationKey>& keys() const { return keys_; }

 private:
  // The constructor's steps, in order: the keys' preconditions, then what the interpolation
  // precomputes (arc signs, componentwise distances from zero, unwrapped Euler angles, squad's
  // inner control points).
  void check_keys() const;
  void align_arcs();
  void check_componentwise() const;
  void unwrap_euler();
  void make_squad_controls();
  void make_bspline_controls();
  /// Segment i at t_s in [t_i, t_{i+1}] (easing applied), coeffs() order, with derivatives.
  math::QuaternionJet segment_jet(std::size_t i, double t_s) const;

  std::vector<RotationKey> keys_;
  std::vector<double> times_s_;               // keys_[i].t_s, for the segment search
  std::vector<Eigen::Quaterniond> aligned_;   // ±keys, signs chosen along the chain (per arc)
  std::vector<Eigen::Quaterniond> control_in_;   // squad: s_i⁻, ending segment i−1
  std::vector<Eigen::Quaterniond> control_out_;  // squad: s_i⁺, starting segment i
  std::vector<Eigen::Vector3d> euler_rad_;    // euler: each key's angles, unwrapped
  Eigen::Quaterniond bspline_before_ = Eigen::Quaterniond::Identity();  // bspline: q_{−1}
  std::vector<Eigen::Vector3d> bspline_log_;  // bspline: vec(Ω_k), k = 0 … n (Ω_0 from q_{−1})
  OrientationInterpolation interpolation_;
  std::optional<math::EulerSequence> euler_order_;
};

/// One key of a whole pose (position and orientation together), for screw motion.
struct PoseKey {
  double t_s = 0.0;
  math::Pose pose;
  Easing ease = Easing::none;
};

/// A pose channel interpolated by screw-linear interpolation (ScLERP of unit dual
/// quaternions): between two keys the body moves along a helix, turning and travelling at
/// constant rates about and along one screw axis (math::sclerp, the shorter way round), at the
/// segment's eased parameter u = ease_{i+1}((t − t_i) / (t_{i+1} − t_i)).
class ScrewTrack {
 public:
  /// Keys with strictly increasing, finite t_s (at least one), unit rotations (within
  /// math::kUnitTolerance) and finite translations. Throws PreconditionError otherwise.
  explicit ScrewTrack(std::vector<PoseKey> sorted_keys);
  /// The pose at t_s, clamped outside the keys, the key itself at every key time.
  /// Throws PreconditionError for a NaN t_s.
  math::Pose at(double t_s) const;
  /// at(t_s) with the world velocity and acceleration of its origin and its world angular
  /// velocity and acceleration, orders as in VectorMotion. Between keys i and i+1 the pose is
  /// k_i (k̄_i k_{i+1})^u: math::screw_power differentiated in u, times du/dt.
  /// Throws PreconditionError for a NaN t_s.
  struct Motion {
    math::Pose value;
    math::PoseRates rates;
  };
  Motion motion_at(double t_s) const;
  const std::vector<PoseKey>& keys() const { return keys_; }

 private:
  std::vector<PoseKey> keys_;
  std::vector<double> times_s_;  // keys_[i].t_s, for the segment search
};

}  // namespace quatcam::anim
