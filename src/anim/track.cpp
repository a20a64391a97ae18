#include "anim/track.h"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <string_view>
#include <system_error>
#include <utility>

#include "anim/segment.h"
#include "math/dual_quaternion.h"
#include "math/interpolation.h"
#include "math/quaternion.h"

namespace quatcam::anim {
namespace {

// Every track finds its segment with detail::locate, so they agree on boundaries.
using detail::locate;
using detail::SegmentParameter;

// The re-timed speed of a constant-speed path deviates from its mean over one chord of the
// arc-length table by at most the relative change of |c'| across that chord, which is at most
// (|c''| / |c'|) Δu. Choosing Δu <= kSpeedStep / max(|c''| / |c'|) keeps it at 0.05 %, half of
// the 0.1 % we promise, leaving room for a maximum that falls between two probes.
constexpr double kSpeedStep = 5e-4;
// Probes per cubic segment for max(|c''| / |c'|): c'' is linear and |c'|² quartic in u, so a
// steep maximum narrower than 1/128 needs a near-stop of the curve (where the promise is void).
constexpr int kSpeedProbes = 128;
// Cap of chords per segment: reached only near a point where the curve stops (|c'| -> 0), where
// no density gives 0.1 %; 2^15 chords of 2 doubles each are 0.5 MiB per segment.
constexpr std::size_t kMaxChordsPerSegment = std::size_t{1} << 15;
// Chords per B-spline segment for its length (length() only; B-splines are not re-timed): the
// chord sum of a smooth cubic falls short of its arc by O(1/chords²), 1e-5 relative or better.
constexpr std::size_t kBsplineChords = 256;
// The keys are unit only to kUnitTolerance (1e-6), so a chord between two quaternions (or from
// one to the antipode of the other) shorter than that is decided by the keys' rounding, not by
// the keys: its direction is not defined by the data.
constexpr double kMinChord = math::kUnitTolerance;

// The shortest decimal text that reads back as the same double ("0.1", "1e-09", "nan", "inf").
std::string number_text(double value) {
  std::array<char, 32> buffer{};  // enough for any double's shortest form (at most 24 chars)
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string vector_text(const Eigen::Vector3d& v) {
  return "(" + number_text(v.x()) + ", " + number_text(v.y()) + ", " + number_text(v.z()) + ")";
}

std::string key_name(std::size_t i) { return "keys[" + std::to_string(i) + "]"; }

// At least one key, finite times, strictly increasing. Shared by every track.
template <typename Key>
void require_sorted_times(const std::vector<Key>& keys, std::string_view function) {
  if (keys.empty()) throw PreconditionError(function, "no keys (a track needs at least one)");
  for (std::size_t i = 0; i < keys.size(); ++i) {
    const double t = keys[i].t_s;
    if (!std::isfinite(t)) {
      throw PreconditionError(function,
                              key_name(i) + ".t_s = " + number_text(t) + " is not finite");
    }
    if (i > 0 && !(t > keys[i - 1].t_s)) {
      throw PreconditionError(
          function,
          std::string(t == keys[i - 1].t_s ? "duplicate key time: " : "keys out of order: ") +
              key_name(i) + ".t_s = " + number_text(t) + " is not after " + key_name(i - 1) +
              ".t_s = " + number_text(keys[i - 1].t_s));
    }
  }
}

template <typename Key>
std::vector<double> key_times(const std::vector<Key>& keys) {
  std::vector<double> times;
  times.reserve(keys.size());
  for (const Key& key : keys) times.push_back(key.t_s);
  return times;
}

void require_time(double t_s, std::string_view function) {
  if (std::isnan(t_s)) throw PreconditionError(function, "t_s is NaN");
}

// A uniform B-spline's keys: every interval within kEvenSpacing (relative) of the first.
void require_even_times(const std::vector<double>& times_s, std::string_view function) {
  for (std::size_t i = 2; i < times_s.size(); ++i) {
    const double first = times_s[1] - times_s[0], here = times_s[i] - times_s[i - 1];
    if (std::abs(here - first) > kEvenSpacing * first) {
      throw PreconditionError(function, "bspline needs evenly spaced key times: " + key_name(i) + " is " +
                                            number_text(here) + " s after " + key_name(i - 1) +
                                            ", the first interval " + number_text(first) + " s");
    }
  }
}

// ease() without the range check, for u that the tracks computed themselves in [0, 1]; T is
// double, or math::Jet for a moving u (the same polynomials, differentiated by the chain rule).
template <typename T>
T eased(Easing easing, const T& u) {
  switch (easing) {
    case Easing::none:
      return u;
    case Easing::in:
      return u * u;
    case Easing::out:
      return 1.0 - (1.0 - u) * (1.0 - u);
    case Easing::in_out:
      return u * u * (3.0 - 2.0 * u);
  }
  throw PreconditionError("ease", "unknown Easing " + std::to_string(static_cast<int>(easing)));
}

std::string_view name(VectorInterpolation interpolation) {
  switch (interpolation) {
    case VectorInterpolation::linear:
      return "linear";
    case VectorInterpolation::cubic:
      return "cubic";
    case VectorInterpolation::step:
      return "step";
    case VectorInterpolation::bspline:
      return "bspline";
  }
  throw PreconditionError("VectorTrack", "unknown VectorInterpolation " +
                                             std::to_string(static_cast<int>(interpolation)));
}

std::string_view name(OrientationInterpolation interpolation) {
  switch (interpolation) {
    case OrientationInterpolation::slerp:
      return "slerp";
    case OrientationInterpolation::squad:
      return "squad";
    case OrientationInterpolation::nlerp:
      return "nlerp";
    case OrientationInterpolation::step:
      return "step";
    case OrientationInterpolation::componentwise:
      return "componentwise";
    case OrientationInterpolation::euler:
      return "euler";
    case OrientationInterpolation::bspline:
      return "bspline";
  }
  throw PreconditionError("RotationTrack", "unknown OrientationInterpolation " +
                                               std::to_string(static_cast<int>(interpolation)));
}

void require_known(Easing easing, std::string_view function, std::size_t i) {
  if (easing != Easing::none && easing != Easing::in && easing != Easing::out &&
      easing != Easing::in_out) {
    throw PreconditionError(
        function,
        key_name(i) + ".ease = " + std::to_string(static_cast<int>(easing)) + " is not an Easing");
  }
}

// The distance from the origin to the chord [a, b] of R⁴ (coeffs() (x, y, z, w); the order does
// not matter): the smallest |(1 − u) a + u b| over u in [0, 1].
double chord_distance_from_zero(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const Eigen::Vector4d d = b.coeffs() - a.coeffs();
  const double dd = d.squaredNorm();
  const double u = dd > 0.0 ? std::clamp(-a.coeffs().dot(d) / dd, 0.0, 1.0) : 0.0;
  return (a.coeffs() + u * d).norm();
}

void require_valid_order(const math::EulerSequence& order) {
  const auto& axes = order.axes;
  const bool in_range =
      std::all_of(axes.begin(), axes.end(), [](int a) { return a >= 0 && a <= 2; });
  if (!in_range || axes[0] == axes[1] || axes[1] == axes[2]) {
    throw PreconditionError("RotationTrack", "euler_order axes (" + std::to_string(axes[0]) + ", " +
                                                 std::to_string(axes[1]) + ", " +
                                                 std::to_string(axes[2]) +
                                                 ") are not a valid Euler sequence");
  }
}

}  // namespace

double ease(Easing easing, double u) {
  if (!(u >= 0.0 && u <= 1.0)) {
    throw PreconditionError("ease", "u = " + number_text(u) + " is outside [0, 1]");
  }
  return eased(easing, u);
}

// ---- VectorTrack -------------------------------------------------------------------------------

VectorTrack::VectorTrack(std::vector<VectorKey> sorted_keys, VectorInterpolation interpolation,
                         bool constant_speed)
    : keys_(std::move(sorted_keys)),
      interpolation_(interpolation),
      constant_speed_(constant_speed) {
  require_sorted_times(keys_, "VectorTrack");
  const std::string_view interpolation_name = name(interpolation_);  // throws for an unknown one
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    if (!keys_[i].value.allFinite()) {
      throw PreconditionError("VectorTrack", key_name(i) + ".value = " +
                                                 vector_text(keys_[i].value) + " is not finite");
    }
    require_known(keys_[i].ease, "VectorTrack", i);
  }
  if (constant_speed_ && interpolation_ == VectorInterpolation::step) {
    throw PreconditionError("VectorTrack", "constant_speed with " +
                                               std::string(interpolation_name) +
                                               " interpolation: a step path has no speed");
  }
  if (constant_speed_ && interpolation_ == VectorInterpolation::bspline) {
    throw PreconditionError("VectorTrack", "constant_speed with bspline interpolation: a B-spline is not re-timed");
  }
  times_s_ = key_times(keys_);
  if (interpolation_ == VectorInterpolation::bspline) require_even_times(times_s_, "VectorTrack");
  const std::size_t n = keys_.size();
  if (interpolation_ == VectorInterpolation::cubic) {
    // Catmull-Rom tangents in time: m_i = (p_{i+1} − p_{i−1}) / (t_{i+1} − t_{i−1}) inside,
    // one-sided differences at the ends (a single key needs none).
    tangents_.assign(n, Eigen::Vector3d::Zero());
    for (std::size_t i = 0; n > 1 && i < n; ++i) {
      const std::size_t lo = i == 0 ? 0 : i - 1;
      const std::size_t hi = i + 1 == n ? i : i + 1;
      tangents_[i] = (keys_[hi].value - keys_[lo].value) / (times_s_[hi] - times_s_[lo]);
    }
  }
  if (constant_speed_ || interpolation_ == VectorInterpolation::cubic ||
      interpolation_ == VectorInterpolation::bspline) {
    build_arc_table();
  }
}

Eigen::Vector3d VectorTrack::segment_value(std::size_t i, double u) const {
  const Eigen::Vector3d& p0 = keys_[i].value;
  const Eigen::Vector3d& p1 = keys_[i + 1].value;
  switch (interpolation_) {
    case VectorInterpolation::linear:
      return (1.0 - u) * p0 + u * p1;  // exact at both ends
    case VectorInterpolation::step:
      return p0;
    case VectorInterpolation::cubic: {
      // Cubic Hermite with the tangents in units per second, scaled by the segment's duration h:
      // p(u) = h00 p0 + h10 h m0 + h01 p1 + h11 h m1.
      const double h = times_s_[i + 1] - times_s_[i];
      const detail::HermiteBasis b = detail::hermite_basis(u);
      return b.h00 * p0 + (b.h10 * h) * tangents_[i] + b.h01 * p1 + (b.h11 * h) * tangents_[i + 1];
    }
    case VectorInterpolation::bspline:
      return segment_jet(i, math::Jet{u, 0.0, 0.0}).v;  // one formula for value and derivatives
  }
  throw PreconditionError("VectorTrack", "unknown VectorInterpolation");  // checked at construction
}

Eigen::Vector3d VectorTrack::curve_at(double t_s) const {
  const SegmentParameter segment = locate(times_s_, t_s);
  if (segment.u == 0.0 && !(interpolation_ == VectorInterpolation::bspline && segment.inside)) {
    return keys_[segment.index].value;
  }
  return segment_value(segment.index, segment.u);
}

std::size_t VectorTrack::chords_in_segment(std::size_t i) const {
  if (interpolation_ == VectorInterpolation::bspline) return kBsplineChords;
  if (interpolation_ != VectorInterpolation::cubic) return 1;  // a straight chord is exact
  // The largest |c''(u)| / |c'(u)| over the probes, c the segment as a function of u.
  const double h = times_s_[i + 1] - times_s_[i];
  const Eigen::Vector3d& p0 = keys_[i].value;
  const Eigen::Vector3d& p1 = keys_[i + 1].value;
  const Eigen::Vector3d m0 = h * tangents_[i], m1 = h * tangents_[i + 1];
  double rate = 0.0;
  for (int j = 0; j <= kSpeedProbes; ++j) {
    const double u = static_cast<double>(j) / kSpeedProbes;
    const Eigen::Vector3d velocity = (6.0 * u * u - 6.0 * u) * (p0 - p1) +
                                     (3.0 * u * u - 4.0 * u + 1.0) * m0 +
                                     (3.0 * u * u - 2.0 * u) * m1;
    const Eigen::Vector3d acceleration =
        (12.0 * u - 6.0) * (p0 - p1) + (6.0 * u - 4.0) * m0 + (6.0 * u - 2.0) * m1;
    const double speed = velocity.norm(), bend = acceleration.norm();
    if (bend == 0.0) continue;                      // locally straight at constant speed
    if (speed == 0.0) return kMaxChordsPerSegment;  // the curve stops here
    rate = std::max(rate, bend / speed);
  }
  const double chords = std::ceil(rate / kSpeedStep);
  if (!(chords < static_cast<double>(kMaxChordsPerSegment))) return kMaxChordsPerSegment;
  return std::max<std::size_t>(1, static_cast<std::size_t>(chords));
}

void VectorTrack::build_arc_table() {
  arc_t_.assign(1, times_s_.front());
  arc_length_.assign(1, 0.0);
  key_arc_length_.assign(1, 0.0);
  Eigen::Vector3d previous = keys_.front().value;
  for (std::size_t i = 0; i + 1 < keys_.size(); ++i) {
    const std::size_t chords = chords_in_segment(i);
    const double h = times_s_[i + 1] - times_s_[i];
    for (std::size_t j = 1; j <= chords; ++j) {
      // The table holds every key exactly, so that each segment's share starts at its key.
      const bool last = j == chords;
      const double u = static_cast<double>(j) / static_cast<double>(chords);
      const Eigen::Vector3d p = last ? keys_[i + 1].value : segment_value(i, u);
      arc_t_.push_back(last ? times_s_[i + 1] : times_s_[i] + u * h);
      arc_length_.push_back(arc_length_.back() + (p - previous).norm());
      previous = p;
    }
    key_arc_length_.push_back(arc_length_.back());
  }
}

Eigen::Vector3d VectorTrack::at(double t_s) const {
  require_time(t_s, "VectorTrack::at");
  if (!constant_speed_) {
    const SegmentParameter segment = locate(times_s_, t_s);
    // An approximating B-spline passes its inner keys' times away from the keys.
    if (segment.u == 0.0 && !(interpolation_ == VectorInterpolation::bspline && segment.inside)) {
      return keys_[segment.index].value;
    }
    return segment_value(segment.index, eased(keys_[segment.index + 1].ease, segment.u));
  }
  const double total = arc_length_.back();
  const double t_first = times_s_.front(), t_last = times_s_.back();
  if (!(t_s > t_first)) return keys_.front().value;
  if (t_s >= t_last || total == 0.0) return keys_.back().value;  // total 0: every key the same
  // Constant speed: the distance grows linearly in time. The share of segment i is where that
  // distance lies in [s_i, s_{i+1}); its key's easing reshapes the distance within the share.
  const double s_linear = (t_s - t_first) / (t_last - t_first) * total;
  const auto share_end = std::upper_bound(key_arc_length_.begin(), key_arc_length_.end(), s_linear);
  const auto i = static_cast<std::size_t>(share_end - key_arc_length_.begin()) - 1;
  if (i + 1 >= keys_.size()) return keys_.back().value;  // s_linear rounded up to the total
  const double share = key_arc_length_[i + 1] - key_arc_length_[i];  // > 0: upper_bound skips ties
  const double v = (s_linear - key_arc_length_[i]) / share;          // in [0, 1]
  const double s = key_arc_length_[i] + eased(keys_[i + 1].ease, v) * share;
  // The monotone inverse of the table: the chord k holding s, then linear in time along it.
  // arc_length_[0] = 0 <= s, so chord_end is past the first entry; s = L falls in the last chord.
  const auto chord_end = std::upper_bound(arc_length_.begin() + 1, arc_length_.end() - 1, s);
  const auto k = static_cast<std::size_t>(chord_end - arc_length_.begin()) - 1;
  const double chord = arc_length_[k + 1] - arc_length_[k];
  const double w = chord > 0.0 ? (s - arc_length_[k]) / chord : 0.0;
  return curve_at(arc_t_[k] + w * (arc_t_[k + 1] - arc_t_[k]));
}

double VectorTrack::length() const {
  if (!arc_length_.empty()) return arc_length_.back();  // cubic, or constant speed
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < keys_.size(); ++i) {
    total += (keys_[i + 1].value - keys_[i].value).norm();
  }
  return total;
}

// ---- RotationTrack -----------------------------------------------------------------------------

RotationTrack::RotationTrack(std::vector<RotationKey> sorted_keys,
                             OrientationInterpolation interpolation,
                             std::optional<math::EulerSequence> euler_order)
    : keys_(std::move(sorted_keys)), interpolation_(interpolation), euler_order_(euler_order) {
  check_keys();
  times_s_ = key_times(keys_);
  switch (interpolation_) {
    case OrientationInterpolation::slerp:
    case OrientationInterpolation::nlerp:
      align_arcs();
      break;
    case OrientationInterpolation::squad:
      align_arcs();
      make_squad_controls();
      break;
    case OrientationInterpolation::componentwise:
      check_componentwise();
      break;
    case OrientationInterpolation::euler:
      unwrap_euler();
      break;
    case OrientationInterpolation::bspline:
      require_even_times(times_s_, "RotationTrack");
      align_arcs();
      make_bspline_controls();
      break;
    case OrientationInterpolation::step:
      break;
  }
}

void RotationTrack::make_bspline_controls() {
  const std::size_t n = aligned_.size();
  if (n < 2) return;  // one key: held
  // Mirrored ends q_{−1} = q_0 q̄_1 q_0 and q_n = q_{n−1} q̄_{n−2} q_{n−1}: Ω_0 = Ω_1, Ω_n = Ω_{n−1}.
  bspline_before_ = math::multiply(math::multiply(aligned_[0], math::conjugate(aligned_[1])), aligned_[0]);
  const auto omega = [](const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) -> Eigen::Vector3d {
    return math::log(math::multiply(math::conjugate(a), b)).vec();  // real part ln|·| ≈ 0
  };
  bspline_log_.assign(1, omega(bspline_before_, aligned_[0]));
  for (std::size_t k = 1; k < n; ++k) bspline_log_.push_back(omega(aligned_[k - 1], aligned_[k]));
  bspline_log_.push_back(bspline_log_.back());
}

void RotationTrack::check_keys() const {
  require_sorted_times(keys_, "RotationTrack");
  const std::string_view interpolation_name = name(interpolation_);  // throws for an unknown one
  const std::size_t n = keys_.size();
  for (std::size_t i = 0; i < n; ++i) {
    math::require_unit(keys_[i].value, "RotationTrack", key_name(i) + ".value");
    require_known(keys_[i].ease, "RotationTrack", i);
  }
  const bool has_arcs = interpolation_ == OrientationInterpolation::slerp ||
                        interpolation_ == OrientationInterpolation::nlerp ||
                        interpolation_ == OrientationInterpolation::squad;
  for (std::size_t i = 0; i < n; ++i) {
    if (keys_[i].long_way && !has_arcs) {
      throw PreconditionError("RotationTrack",
                              key_name(i) + ".long_way is set, but " +
                                  std::string(interpolation_name) +
                                  " interpolation has no choice of arc (long_way applies to "
                                  "slerp, nlerp and squad)");
    }
  }

}

void RotationTrack::align_arcs() {
  const std::size_t n = keys_.size();
  // One sign per key along the chain: ⟨k_{i−1}'|k_i'⟩ >= 0 for the shorter arc, <= 0 for the
  // longer one; every segment then follows its arc as given (Arc::long_way in math's terms).
  aligned_.reserve(n);
  aligned_.push_back(keys_.front().value);
  for (std::size_t i = 1; i < n; ++i) {
    const Eigen::Quaterniond& previous = aligned_.back();
    Eigen::Quaterniond key = keys_[i].value;
    const double d = math::dot(previous, key);
    // At d = 0 (a half turn) both arcs are half turns, in opposite directions: the shorter
    // one keeps the key as given (as math::slerp does), the longer one takes the other.
    if (keys_[i].long_way ? d >= 0.0 : d < 0.0) key = math::scale(-1.0, key);
    if (keys_[i].long_way && (key.coeffs() + previous.coeffs()).norm() < kMinChord) {
      throw PreconditionError("RotationTrack",
                              key_name(i) + ".long_way between " + key_name(i - 1) + " = " +
                                  math::to_string_wxyz(keys_[i - 1].value) + " and " +
                                  key_name(i) + " = " + math::to_string_wxyz(keys_[i].value) +
                                  ", the same rotation: no arc is defined");
    }
    aligned_.push_back(key);
  }
}

void RotationTrack::check_componentwise() const {
  const std::size_t n = keys_.size();
  for (std::size_t i = 0; i + 1 < n; ++i) {
    const double distance = chord_distance_from_zero(keys_[i].value, keys_[i + 1].value);
    if (distance < kMinChord) {
      throw PreconditionError(
          "RotationTrack", "componentwise from " + key_name(i) + " = " +
                               math::to_string_wxyz(keys_[i].value) + " to " + key_name(i + 1) +
                               " = " + math::to_string_wxyz(keys_[i + 1].value) + " passes " +
                               number_text(distance) +
                               " from zero (below 1e-6): no direction to normalise");
    }
  }
}

void RotationTrack::unwrap_euler() {
  const std::size_t n = keys_.size();
  if (!euler_order_) {
    throw PreconditionError("RotationTrack", "euler interpolation without an euler_order");
  }
  require_valid_order(*euler_order_);
  euler_rad_.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::Vector3d angles = math::to_euler(keys_[i].value, *euler_order_).angles_rad;
    if (i > 0) {
      // Unwrap: move each angle by a multiple of 2π to within π of the previous key's.
      for (int j = 0; j < 3; ++j) {
        const double previous = euler_rad_.back()[j];
        angles[j] = previous + std::remainder(angles[j] - previous, 2.0 * std::numbers::pi);
      }
    }
    euler_rad_.push_back(angles);
  }
}

void RotationTrack::make_squad_controls() {
  const std::size_t n = keys_.size();
  // Squad on segment i is squad(k_i, s_i⁺, s_{i+1}⁻, k_{i+1}, u), u = (t − t_i) / h_i. Its
  // derivative (Shoemake's squad = slerp(slerp(k_i, k_{i+1}, u), slerp(s_i⁺, s_{i+1}⁻, u),
  // 2u(1 − u)); at u = 0 the outer weight is 0 with slope 2, at u = 1 it is 0 with slope −2):
  //   dq/du (u = 0) = k_i (a + 2 log(k̄_i s_i⁺)),  a = log(k̄_i k_{i+1}),
  //   dq/du (u = 1) = k_{i+1} (log(k̄_i k_{i+1}) − 2 log(k̄_{i+1} s_{i+1}⁻)).
  // So at an inner key i, with b = log(k̄_i k_{i−1}), the rates per second are
  //   leaving:  (a + 2 log(k̄_i s_i⁺)) / h_i,   arriving: (−b − 2 log(k̄_i s_i⁻)) / h_{i−1}.
  // Setting both to Catmull-Rom's tangent on S³, v = (a − b) / (h_{i−1} + h_i) (the tangent of
  // VectorTrack's cubic, in the tangent space at k_i), gives
  //   s_i⁺ = k_i exp((h_i v − a) / 2),   s_i⁻ = k_i exp((−b − h_{i−1} v) / 2).
  // For h_{i−1} = h_i both are Shoemake's s_i = k_i exp(−(a + b) / 4) (Shoemake 1987); for
  // uneven times they differ, and one shared s_i would make the angular velocity jump by the
  // ratio of the durations. (Our derivation; the same time scaling of the tangents as in the
  // non-uniform Catmull-Rom splines of Kochanek & Bartels 1984.) Ends: s = k, as
  // math::squad_control_points does, so two keys give slerp.
  control_in_ = aligned_;
  control_out_ = aligned_;
  for (std::size_t i = 1; i + 1 < n; ++i) {
    const Eigen::Quaterniond& k = aligned_[i];
    const Eigen::Quaterniond k_bar = math::conjugate(k);
    // Vector parts only: the real part of log is ln|·|, within 1e-6 of 0 for these unit keys.
    const Eigen::Vector3d a = math::log(math::multiply(k_bar, aligned_[i + 1])).vec();
    const Eigen::Vector3d b = math::log(math::multiply(k_bar, aligned_[i - 1])).vec();
    const double h_before = times_s_[i] - times_s_[i - 1];
    const double h_after = times_s_[i + 1] - times_s_[i];
    const Eigen::Vector3d v = (a - b) / (h_before + h_after);
    control_out_[i] = math::multiply(k, math::exp(math::pure(0.5 * (h_after * v - a))));
    control_in_[i] = math::multiply(k, math::exp(math::pure(0.5 * (-b - h_before * v))));
  }
}

Eigen::Quaterniond RotationTrack::at(double t_s) const {
  require_time(t_s, "RotationTrack::at");
  const SegmentParameter segment = locate(times_s_, t_s);
  const std::size_t i = segment.index;
  if (interpolation_ == OrientationInterpolation::bspline && segment.inside) {
    // One formula for value and derivatives; normalised against the rounding of three products.
    const Eigen::Quaterniond q(Eigen::Vector4d(segment_jet(i, t_s).v));
    return math::normalized(q);
  }
  if (segment.u == 0.0) return aligned_.empty() ? keys_[i].value : aligned_[i];
  const double u = eased(keys_[i + 1].ease, segment.u);
  switch (interpolation_) {
    case OrientationInterpolation::bspline:
      break;  // inside, above
    case OrientationInterpolation::slerp:
      return math::slerp(aligned_[i], aligned_[i + 1], u, math::Arc::long_way);  // arc chosen above
    case OrientationInterpolation::nlerp:
      return math::nlerp(aligned_[i], aligned_[i + 1], u, math::Arc::long_way);
    case OrientationInterpolation::squad:
      return math::squad(aligned_[i], control_out_[i], control_in_[i + 1], aligned_[i + 1], u);
    case OrientationInterpolation::step:
      return keys_[i].value;
    case OrientationInterpolation::componentwise: {
      // coeffs() is (x, y, z, w) on both sides; the keys' signs as given, on purpose.
      const Eigen::Vector4d sum =
          (1.0 - u) * keys_[i].value.coeffs() + u * keys_[i + 1].value.coeffs();
      return Eigen::Quaterniond(Eigen::Vector4d(sum / sum.norm()));  // |sum| >= 1e-6, checked
    }
    case OrientationInterpolation::euler:
      return math::from_euler(*euler_order_, (1.0 - u) * euler_rad_[i] + u * euler_rad_[i + 1]);
  }
  throw PreconditionError("RotationTrack::at", "unknown OrientationInterpolation");  // checked
}

// ---- ScrewTrack --------------------------------------------------------------------------------

ScrewTrack::ScrewTrack(std::vector<PoseKey> sorted_keys) : keys_(std::move(sorted_keys)) {
  require_sorted_times(keys_, "ScrewTrack");
  for (std::size_t i = 0; i < keys_.size(); ++i) {
    math::require_unit(keys_[i].pose.rotation, "ScrewTrack", key_name(i) + ".pose.rotation");
    if (!keys_[i].pose.translation.allFinite()) {
      throw PreconditionError("ScrewTrack", key_name(i) + ".pose.translation = " +
                                                vector_text(keys_[i].pose.translation) +
                                                " is not finite");
    }
    require_known(keys_[i].ease, "ScrewTrack", i);
  }
  times_s_ = key_times(keys_);
}

math::Pose ScrewTrack::at(double t_s) const {
  require_time(t_s, "ScrewTrack::at");
  const SegmentParameter segment = locate(times_s_, t_s);
  const std::size_t i = segment.index;
  if (segment.u == 0.0) return keys_[i].pose;
  return math::sclerp(keys_[i].pose, keys_[i + 1].pose, eased(keys_[i + 1].ease, segment.u));
}

}  // namespace quatcam::anim

// ---- derivatives -------------------------------------------------------------------------------

namespace quatcam::anim {
namespace {

using math::Jet;
using math::QuaternionJet;
using math::Vector3Jet;

// s(t) = (t − t_i) / (t_{i+1} − t_i) on segment i, as a function of t.
Jet local_parameter(const std::vector<double>& times_s, std::size_t i, double t_s) {
  const double h = times_s[i + 1] - times_s[i];
  return {(t_s - times_s[i]) / h, 1.0 / h, 0.0};
}

bool close(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return (a - b).norm() <= kSideTolerance * std::max({1.0, a.norm(), b.norm()});
}

// How many derivatives two one-sided jets of a vector path share (see VectorMotion::order).
int agreement(const Vector3Jet& left, const Vector3Jet& right) {
  if (!close(left.v, right.v) || !close(left.d, right.d)) return 0;
  return close(left.dd, right.dd) ? 2 : 1;
}

// The same for rotation paths: the same rotation (q or −q), then the same rates.
int agreement(const QuaternionJet& left, const QuaternionJet& right) {
  if (!close(left.v, right.v) && !close(left.v, -right.v)) return 0;
  const math::AngularRates l = math::angular_rates(left), r = math::angular_rates(right);
  if (!close(l.velocity_world, r.velocity_world)) return 0;
  return close(l.acceleration_world, r.acceleration_world) ? 2 : 1;
}

// The jets of a keyed channel on both sides of t_s: inside a segment both are that segment's;
// at key i the segment ending there (the held first value at key 0) and the one starting there
// (the held last value at the last key); before the first key and after the last, the held value.
template <typename JetT, typename Segment, typename HeldFirst, typename HeldLast>
std::pair<JetT, JetT> sides(const std::vector<double>& times_s, double t_s, Segment segment,
                            HeldFirst held_first, HeldLast held_last) {
  const std::size_t n = times_s.size();
  if (n == 1 || t_s < times_s.front()) return {held_first(), held_first()};
  if (t_s > times_s.back()) return {held_last(), held_last()};
  const detail::SegmentParameter at = locate(times_s, t_s);
  if (at.u != 0.0) {
    const JetT inside = segment(at.index, t_s);
    return {inside, inside};
  }
  const std::size_t i = at.index;
  return {i == 0 ? held_first() : segment(i - 1, t_s), i + 1 == n ? held_last() : segment(i, t_s)};
}

// cos(uθ) a + sin(uθ) ê, the slerp from a to b (as given: the arc is chosen by the caller) with
// the formula of math::slerp, for a moving u.
QuaternionJet slerp_jet(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, const Jet& u) {
  const Eigen::Vector4d va = a.coeffs(), vb = b.coeffs();  // (x, y, z, w)
  const double d = va.dot(vb);
  const double theta = d >= 0.0 ? 2.0 * std::asin(0.5 * (va - vb).norm())
                                : std::numbers::pi - 2.0 * std::asin(0.5 * (va + vb).norm());
  const Eigen::Vector4d e = vb - d * va;
  const double sin_theta = e.norm();
  if (sin_theta == 0.0) return math::constant_jet<4>(va);  // b == a: slerp holds a
  const Jet angle = theta * u;
  return math::cos(angle) * va + math::sin(angle) * Eigen::Vector4d(e / sin_theta);
}

// Below this distance on S³ the general slerp of two moving ends divides by rounding; the
// second-order expansion of the exponential replaces it (its error is of the order of this
// distance times the rates, far below rounding of the rates at larger distances).
constexpr double kSmallArc = 1e-7;

// slerp(A, B, w) = A exp(w log(Ā B)) with A, B and w all moving (squad's outer slerp).
QuaternionJet slerp_jet(const QuaternionJet& a, const QuaternionJet& b, const Jet& w) {
  const Jet d = math::dot(a, b);
  const QuaternionJet e = b - d * a;  // the part of B orthogonal to A, of length sin θ
  const Jet e2 = math::dot(e, e);
  if (e2.v < kSmallArc * kSmallArc) {
    // A ≈ B: Ā B = exp(L) with L ≈ vec(Ā B) to second order, and exp(X) ≈ 1 + X + X²/2, exact in
    // the value and both derivatives where A = B (squad's ends, where w = 0 too).
    QuaternionJet l = math::multiply(math::conjugate(a), b);
    l.v.w() = 0.0;
    l.d.w() = 0.0;
    l.dd.w() = 0.0;
    const QuaternionJet x = w * l;
    const QuaternionJet one = math::constant_jet<4>(Eigen::Vector4d(Eigen::Vector4d::UnitW()));
    const QuaternionJet half_x2 = Jet{0.5, 0.0, 0.0} * math::multiply(x, x);
    return math::multiply(a, one + x + half_x2);
  }
  const Jet sin_theta = math::sqrt(e2);
  const Jet angle = w * math::atan2(sin_theta, d);
  return math::cos(angle) * a + (math::sin(angle) / sin_theta) * e;
}

}  // namespace

math::Vector3Jet VectorTrack::segment_jet(std::size_t i, const Jet& u) const {
  const Eigen::Vector3d& p0 = keys_[i].value;
  const Eigen::Vector3d& p1 = keys_[i + 1].value;
  switch (interpolation_) {
    case VectorInterpolation::linear:
      return math::constant_jet<3>(p0) + u * Eigen::Vector3d(p1 - p0);
    case VectorInterpolation::step:
      return math::constant_jet<3>(p0);
    case VectorInterpolation::bspline: {
      const std::size_t n = keys_.size();
      // c_{i−1} … c_{i+2}, mirrored beyond the ends (the header's formula).
      const auto control = [&](std::ptrdiff_t k) -> Eigen::Vector3d {
        if (k < 0) return 2.0 * keys_[0].value - keys_[1].value;
        if (static_cast<std::size_t>(k) >= n) return 2.0 * keys_[n - 1].value - keys_[n - 2].value;
        return keys_[static_cast<std::size_t>(k)].value;
      };
      const auto k = static_cast<std::ptrdiff_t>(i);
      const Jet u2 = u * u, u3 = u2 * u, v = 1.0 - u;
      const Jet b0 = (v * v * v) / 6.0, b1 = (3.0 * u3 - 6.0 * u2 + 4.0) / 6.0;
      const Jet b2 = (-3.0 * u3 + 3.0 * u2 + 3.0 * u + 1.0) / 6.0, b3 = u3 / 6.0;
      return b0 * control(k - 1) + b1 * control(k) + b2 * control(k + 1) + b3 * control(k + 2);
    }
    case VectorInterpolation::cubic: {
      // The Hermite basis of detail::hermite_basis as polynomials in the moving u.
      const double h = times_s_[i + 1] - times_s_[i];
      const Jet u2 = u * u, u3 = u2 * u;
      const Jet h00 = 2.0 * u3 - 3.0 * u2 + 1.0, h10 = u3 - 2.0 * u2 + u;
      const Jet h01 = 3.0 * u2 - 2.0 * u3, h11 = u3 - u2;
      return h00 * p0 + h10 * Eigen::Vector3d(h * tangents_[i]) + h01 * p1 +
             h11 * Eigen::Vector3d(h * tangents_[i + 1]);
    }
  }
  throw PreconditionError("VectorTrack", "unknown VectorInterpolation");  // checked at construction
}

math::Vector3Jet VectorTrack::keyed_jet(std::size_t i, double t_s) const {
  return segment_jet(i, eased(keys_[i + 1].ease, local_parameter(times_s_, i, t_s)));
}

math::Vector3Jet VectorTrack::constant_speed_jet(double t_s) const {
  // at()'s steps, each on functions of t: the linear distance, its share and easing, the chord of
  // the arc-length table, then the curve at the table's time.
  const double total = arc_length_.back();
  const double t_first = times_s_.front(), t_last = times_s_.back();
  const Jet s_linear = Jet{(t_s - t_first) / (t_last - t_first), 1.0 / (t_last - t_first), 0.0} * total;
  const auto share_end = std::upper_bound(key_arc_length_.begin(), key_arc_length_.end(), s_linear.v);
  auto i = static_cast<std::size_t>(share_end - key_arc_length_.begin()) - 1;
  if (i + 1 >= keys_.size()) i = keys_.size() - 2;  // the last key: the end of the last share
  const double share = key_arc_length_[i + 1] - key_arc_length_[i];
  const Jet s = key_arc_length_[i] + eased(keys_[i + 1].ease, (s_linear - key_arc_length_[i]) / share) * share;
  const auto chord_end = std::upper_bound(arc_length_.begin() + 1, arc_length_.end() - 1, s.v);
  const auto k = static_cast<std::size_t>(chord_end - arc_length_.begin()) - 1;
  const double chord = arc_length_[k + 1] - arc_length_[k];
  const Jet w = chord > 0.0 ? (s - arc_length_[k]) / chord : Jet{};
  const Jet tau = arc_t_[k] + w * (arc_t_[k + 1] - arc_t_[k]);
  // The curve's segment holding the table time (its last segment at the last key).
  std::size_t j = locate(times_s_, tau.v).index;
  if (j + 1 >= keys_.size()) j = keys_.size() - 2;
  return segment_jet(j, (tau - times_s_[j]) / (times_s_[j + 1] - times_s_[j]));
}

VectorMotion VectorTrack::motion_at(double t_s) const {
  require_time(t_s, "VectorTrack::at");
  const auto first = [&] { return math::constant_jet<3>(keys_.front().value); };
  const auto last = [&] { return math::constant_jet<3>(keys_.back().value); };
  std::pair<Vector3Jet, Vector3Jet> jets;
  if (constant_speed_ && arc_length_.back() > 0.0) {
    // The re-timed path's breaks are its first and last key; inside, the table's pieces.
    const std::vector<double> ends{times_s_.front(), times_s_.back()};
    jets = sides<Vector3Jet>(ends, t_s, [&](std::size_t, double t) { return constant_speed_jet(t); }, first, last);
  } else {
    jets = sides<Vector3Jet>(times_s_, t_s, [&](std::size_t i, double t) { return keyed_jet(i, t); }, first, last);
  }
  VectorMotion motion;
  motion.value = at(t_s);
  motion.order = agreement(jets.first, jets.second);
  if (motion.order >= 1) motion.velocity = jets.second.d;
  if (motion.order >= 2) motion.acceleration = jets.second.dd;
  return motion;
}

math::QuaternionJet RotationTrack::segment_jet(std::size_t i, double t_s) const {
  const Jet u = eased(keys_[i + 1].ease, local_parameter(times_s_, i, t_s));
  const auto linear = [&](const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    return math::normalized(math::constant_jet(a) + u * Eigen::Vector4d(b.coeffs() - a.coeffs()));
  };
  switch (interpolation_) {
    case OrientationInterpolation::slerp:
      return slerp_jet(aligned_[i], aligned_[i + 1], u);
    case OrientationInterpolation::nlerp:
      return linear(aligned_[i], aligned_[i + 1]);
    case OrientationInterpolation::componentwise:
      return linear(keys_[i].value, keys_[i + 1].value);
    case OrientationInterpolation::squad:
      // squad = slerp(slerp(k_i, k_{i+1}, u), slerp(s_i⁺, s_{i+1}⁻, u), 2u(1 − u)).
      return slerp_jet(slerp_jet(aligned_[i], aligned_[i + 1], u),
                       slerp_jet(control_out_[i], control_in_[i + 1], u), 2.0 * u * (1.0 - u));
    case OrientationInterpolation::step:
      return math::constant_jet(keys_[i].value);
    case OrientationInterpolation::bspline: {
      // q(u) = q_{i−1} exp(B̃_1 Ω_i) exp(B̃_2 Ω_{i+1}) exp(B̃_3 Ω_{i+2}) (Kim, Kim & Shin 1995);
      // exp(s Ω) is a turn by 2 s |Ω| about Ω / |Ω|.
      const Jet u2 = u * u, u3 = u2 * u;
      const std::array<Jet, 3> weights = {(5.0 + 3.0 * u - 3.0 * u2 + u3) / 6.0,
                                          (1.0 + 3.0 * u + 3.0 * u2 - 2.0 * u3) / 6.0, u3 / 6.0};
      QuaternionJet q = math::constant_jet(i == 0 ? bspline_before_ : aligned_[i - 1]);
      for (std::size_t j = 0; j < 3; ++j) {
        const Eigen::Vector3d& omega = bspline_log_[i + j];
        const double half_angle = omega.norm();
        if (half_angle == 0.0) continue;  // exp(0) = 1
        q = math::multiply(q, math::axis_angle_jet(omega / half_angle, 2.0 * half_angle * weights[j]));
      }
      return q;
    }
    case OrientationInterpolation::euler: {
      // math::from_euler: intrinsic q_A(a) q_B(b) q_C(c), extrinsic q_c(c) q_b(b) q_a(a).
      std::array<QuaternionJet, 3> turns;
      for (int k = 0; k < 3; ++k) {
        const Jet angle = euler_rad_[i][k] + u * (euler_rad_[i + 1][k] - euler_rad_[i][k]);
        turns[static_cast<std::size_t>(k)] = math::axis_angle_jet(
            Eigen::Vector3d::Unit(euler_order_->axes[static_cast<std::size_t>(k)]), angle);
      }
      return euler_order_->intrinsic ? math::multiply(math::multiply(turns[0], turns[1]), turns[2])
                                     : math::multiply(math::multiply(turns[2], turns[1]), turns[0]);
    }
  }
  throw PreconditionError("RotationTrack::at", "unknown OrientationInterpolation");  // checked
}

RotationMotion RotationTrack::motion_at(double t_s) const {
  require_time(t_s, "RotationTrack::at");
  const auto first = [&] { return math::constant_jet(keys_.front().value); };
  const auto last = [&] { return math::constant_jet(keys_.back().value); };
  const auto [left, right] = sides<QuaternionJet>(
      times_s_, t_s, [&](std::size_t i, double t) { return segment_jet(i, t); }, first, last);
  RotationMotion motion;
  motion.value = at(t_s);
  motion.order = agreement(left, right);
  const math::AngularRates rates = math::angular_rates(right);
  if (motion.order >= 1) motion.rates.velocity_world = rates.velocity_world;
  if (motion.order >= 2) motion.rates.acceleration_world = rates.acceleration_world;
  return motion;
}

namespace {

struct PoseJet {
  Vector3Jet position;
  QuaternionJet rotation;  // coeffs() order
};

// math::screw_power(motion, u) for a moving u: the same closed form, differentiated.
PoseJet screw_power_jet(const math::Pose& motion, const Jet& u) {
  const Eigen::Quaterniond q =
      motion.rotation.w() < 0.0 ? math::scale(-1.0, motion.rotation) : motion.rotation;  // shorter way
  const Eigen::Vector3d& translation = motion.translation;
  const double n = q.vec().norm();
  if (n == 0.0) {
    return {u * translation, math::constant_jet(Eigen::Quaterniond::Identity())};  // pure slide
  }
  const Eigen::Vector3d axis = q.vec() / n;
  const double half_theta = std::atan2(n, q.w());
  const double h = translation.dot(axis);
  const Eigen::Vector3d t_perp = translation - h * axis;
  const Jet half_angle = half_theta * u;
  const QuaternionJet rotation = math::axis_angle_jet(axis, 2.0 * half_angle);
  const Jet rho = math::sin(half_angle) / n;
  const Jet rest = half_theta * (1.0 - u);
  const Vector3Jet moved = (h * u) * axis + rho * (math::cos(rest) * t_perp -
                                                   math::sin(rest) * Eigen::Vector3d(axis.cross(t_perp)));
  return {moved, rotation};
}

}  // namespace

ScrewTrack::Motion ScrewTrack::motion_at(double t_s) const {
  require_time(t_s, "ScrewTrack::at");
  const auto held = [](const math::Pose& pose) {
    return PoseJet{math::constant_jet<3>(pose.translation), math::constant_jet(pose.rotation)};
  };
  const auto segment = [&](std::size_t i, double t) {
    const math::Pose& a = keys_[i].pose;
    const Jet u = eased(keys_[i + 1].ease, local_parameter(times_s_, i, t));
    const PoseJet relative = screw_power_jet(a.inverse() * keys_[i + 1].pose, u);
    // a * relative: position t_a + R_a p(u), rotation q_a q(u).
    return PoseJet{math::constant_jet<3>(a.translation) + math::to_rotation_matrix(a.rotation) * relative.position,
                   math::multiply(math::constant_jet(a.rotation), relative.rotation)};
  };
  const auto [left, right] = sides<PoseJet>(
      times_s_, t_s, segment, [&] { return held(keys_.front().pose); }, [&] { return held(keys_.back().pose); });
  Motion motion;
  motion.value = at(t_s);
  motion.rates.linear_order = agreement(left.position, right.position);
  motion.rates.angular_order = agreement(left.rotation, right.rotation);
  if (motion.rates.linear_order >= 1) motion.rates.velocity = right.position.d;
  if (motion.rates.linear_order >= 2) motion.rates.acceleration = right.position.dd;
  const math::AngularRates rates = math::angular_rates(right.rotation);
  if (motion.rates.angular_order >= 1) motion.rates.angular_velocity_world = rates.velocity_world;
  if (motion.rates.angular_order >= 2) motion.rates.angular_acceleration_world = rates.acceleration_world;
  return motion;
}

}  // namespace quatcam::anim
