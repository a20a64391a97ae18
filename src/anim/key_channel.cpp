#include "anim/key_channel.h"

#include <array>
#include <charconv>
#include <cmath>
#include <string>
#include <system_error>

#include "anim/segment.h"
#include "base/error.h"
#include "math/interpolation.h"

namespace quatcam::anim {
namespace {

// The shortest decimal text that reads back as the same double ("0.25", "1e-09", "nan").
std::string number_text(double value) {
  std::array<char, 32> buffer{};  // enough for any double's shortest form (at most 24 chars)
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

template <typename T>
void check(const KeyChannel<T>& channel) {
  if (channel.times_s.empty() || channel.values.size() != channel.times_s.size()) {
    throw PreconditionError("sample", std::to_string(channel.times_s.size()) + " times and " +
                                          std::to_string(channel.values.size()) +
                                          " values; expected as many, at least one");
  }
  if (channel.interpolation == KeyInterpolation::cubic_spline &&
      (channel.in_tangents.size() != channel.times_s.size() ||
       channel.out_tangents.size() != channel.times_s.size())) {
    throw PreconditionError("sample", "a cubic_spline channel needs an in and an out tangent per key");
  }
}

// The segment holding t_s (detail::locate); inside it, its keys must be in order.
template <typename T>
detail::SegmentParameter segment_of(const KeyChannel<T>& channel, double t_s) {
  const detail::SegmentParameter segment = detail::locate(channel.times_s, t_s);
  if (segment.inside &&
      !(channel.times_s[segment.index + 1] - channel.times_s[segment.index] > 0.0)) {
    throw PreconditionError("sample", "key times out of order at key " + std::to_string(segment.index));
  }
  return segment;
}

}  // namespace

std::string_view to_string(KeyInterpolation interpolation) {
  switch (interpolation) {
    case KeyInterpolation::step: return "step";
    case KeyInterpolation::linear: return "linear";
    case KeyInterpolation::cubic_spline: return "cubic_spline";
  }
  return "?";
}

Eigen::Vector3d sample(const KeyChannel<Eigen::Vector3d>& channel, double t_s) {
  check(channel);
  const detail::SegmentParameter segment = segment_of(channel, t_s);
  const std::size_t k = segment.index;
  // Outside the keys, and at the first key, the key's value as stored (no arithmetic on it).
  if (!segment.inside) return channel.values[k];
  const double s = segment.u;
  switch (channel.interpolation) {
    case KeyInterpolation::step: return channel.values[k];
    case KeyInterpolation::linear: return (1.0 - s) * channel.values[k] + s * channel.values[k + 1];
    case KeyInterpolation::cubic_spline: {
      const double dt = channel.times_s[k + 1] - channel.times_s[k];
      const detail::HermiteBasis h = detail::hermite_basis(s);
      return h.h00 * channel.values[k] + h.h10 * dt * channel.out_tangents[k] + h.h01 * channel.values[k + 1] +
             h.h11 * dt * channel.in_tangents[k + 1];
    }
  }
  throw PreconditionError("sample", "unknown interpolation");
}

Eigen::Quaterniond sample(const KeyChannel<Eigen::Quaterniond>& channel, double t_s) {
  check(channel);
  const detail::SegmentParameter segment = segment_of(channel, t_s);
  const std::size_t k = segment.index;
  if (!segment.inside) return channel.values[k];
  const double s = segment.u;
  switch (channel.interpolation) {
    case KeyInterpolation::step: return channel.values[k];
    case KeyInterpolation::linear: return math::slerp(channel.values[k], channel.values[k + 1], s);
    case KeyInterpolation::cubic_spline: {
      // Componentwise on the stored 4-vectors (Eigen's coeffs(), x y z w), then normalised: the
      // glTF rule; no hemisphere alignment (the tangents are relative to the values as stored).
      const double dt = channel.times_s[k + 1] - channel.times_s[k];
      const detail::HermiteBasis h = detail::hermite_basis(s);
      const Eigen::Vector4d p = h.h00 * channel.values[k].coeffs() + h.h10 * dt * channel.out_tangents[k].coeffs() +
                                h.h01 * channel.values[k + 1].coeffs() + h.h11 * dt * channel.in_tangents[k + 1].coeffs();
      const double n = p.norm();
      if (!(n > 0.0) || !std::isfinite(n)) {
        throw PreconditionError("sample", "cubic rotation of zero or non-finite length at t = " +
                                              number_text(t_s) + " s");
      }
      return Eigen::Quaterniond(p / n);  // Eigen's Vector4 constructor reads x, y, z, w
    }
  }
  throw PreconditionError("sample", "unknown interpolation");
}

}  // namespace quatcam::anim
