#pragma once
// Inside anim: the segment search and the cubic Hermite basis that every keyed channel shares
// (the tracks of track.h and the key channels of key_channel.h), so that they agree on segment
// boundaries and give the same bits for the same cubic.

#include <cstddef>
#include <vector>

namespace quatcam::anim::detail {

/// The segment of the keys' times holding t: index i and u = (t − t_i) / (t_{i+1} − t_i).
/// u = 0 means the key i itself: at t_i, before the first key (i = 0, also for a NaN t) and from
/// the last key on (i = n − 1), which is the clamped extrapolation. t_{i+1} belongs to segment
/// i+1 (or is the last key). `inside` is t_0 < t < t_{n−1}: then i + 1 < n and t_i <= t < t_{i+1}.
/// sorted_times_s must hold at least one time, ascending; the quotient is not checked (two equal
/// times found as a segment give u = ±inf or NaN: callers that do not check their keys up front
/// check t_{i+1} − t_i).
struct SegmentParameter {
  std::size_t index = 0;
  double u = 0.0;
  bool inside = false;
};
SegmentParameter locate(const std::vector<double>& sorted_times_s, double t_s);

/// The cubic Hermite basis at u (glTF 2.0 Appendix C):
///   p(u) = h00 p0 + h10 m0 + h01 p1 + h11 m1, with
///   h00 = 2u³ − 3u² + 1,  h10 = u³ − 2u² + u,  h01 = 3u² − 2u³,  h11 = u³ − u²,
/// m0 and m1 the tangents scaled to the segment (units per second times its duration).
struct HermiteBasis {
  double h00 = 1.0;
  double h10 = 0.0;
  double h01 = 0.0;
  double h11 = 0.0;
};
HermiteBasis hermite_basis(double u);

}  // namespace quatcam::anim::detail
