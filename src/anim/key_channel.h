#pragma once
// Key channels as model files store them (glTF 2.0 §3.11 "animation sampler interpolation"):
// values at key times with a sampler mode, and their sampling at a time t. Formats other than
// glTF give linear (assimp keeps no mode). Shares the segment search and the Hermite basis of
// anim/track.h's tracks.
//
// Conventions (CONVENTIONS.md): Hamilton quaternions, active rotations, unit keys; Eigen stores
// a quaternion's coeffs() as (x, y, z, w).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string_view>
#include <vector>

namespace quatcam::anim {

/// How values between two keys are found (glTF 2.0 §3.11 "animation sampler interpolation").
enum class KeyInterpolation {
  step,          ///< the value of the key at or before t
  linear,        ///< lerp; rotations slerp along the shorter arc
  cubic_spline,  ///< cubic Hermite with the keys' in and out tangents; rotations normalised
};
/// "step", "linear", "cubic_spline"; "?" for a value outside the enum. Never throws.
std::string_view to_string(KeyInterpolation interpolation);

/// The keys of one animated property. times_s ascending, in SECONDS (assimp's ticks divided by
/// ticks per second; glTF's own times). For cubic_spline, in_tangents[k] and out_tangents[k] are
/// glTF's a_k and b_k, in value units per second (the segment's duration multiplies them when
/// sampled); empty otherwise. T is Eigen::Vector3d (translation, scale) or Eigen::Quaterniond
/// (rotation: values unit; tangents are plain 4-vectors held as quaternions).
template <typename T>
struct KeyChannel {
  KeyInterpolation interpolation = KeyInterpolation::linear;
  std::vector<double> times_s;
  std::vector<T> values;
  std::vector<T> in_tangents;
  std::vector<T> out_tangents;
};

/// The value of a channel at time t_s (seconds of the animation). Before the first key (and for
/// a NaN t_s) the first value holds, from the last key on the last value (glTF 2.0 §3.11).
/// Between keys k and k+1 with s = (t - t_k) / (t_{k+1} - t_k):
///  - step: v_k;
///  - linear: (1 - s) v_k + s v_{k+1}; rotations math::slerp(v_k, v_{k+1}, s), shorter arc;
///  - cubic_spline: p(s) = (2s³ - 3s² + 1) v_k + (s³ - 2s² + s) m_k + (-2s³ + 3s²) v_{k+1}
///    + (s³ - s²) m_{k+1}, with m_k = b_k (t_{k+1} - t_k) the out-tangent of key k and
///    m_{k+1} = a_{k+1} (t_{k+1} - t_k) the in-tangent of key k+1; a rotation is the 4-vector
///    result normalised (wxyz and xyzw alike, componentwise; no hemisphere alignment).
/// Throws PreconditionError for a channel without keys, values and times of different counts,
/// a cubic channel without a tangent pair per key, key times out of order (or NaN) around t_s,
/// or a cubic rotation whose result has zero or non-finite length.
Eigen::Vector3d sample(const KeyChannel<Eigen::Vector3d>& channel, double t_s);
Eigen::Quaterniond sample(const KeyChannel<Eigen::Quaterniond>& channel, double t_s);

}  // namespace quatcam::anim
