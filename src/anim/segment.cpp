#include "anim/segment.h"

#include <algorithm>

namespace quatcam::anim::detail {

SegmentParameter locate(const std::vector<double>& sorted_times_s, double t_s) {
  if (!(t_s > sorted_times_s.front())) return {0, 0.0, false};  // NaN too: the first key holds
  if (t_s >= sorted_times_s.back()) return {sorted_times_s.size() - 1, 0.0, false};
  const auto next = std::upper_bound(sorted_times_s.begin(), sorted_times_s.end(), t_s);
  const auto i = static_cast<std::size_t>(next - sorted_times_s.begin()) - 1;
  // t_i <= t < t_{i+1}, so the rounded quotient lies in [0, 1].
  return {i, (t_s - sorted_times_s[i]) / (sorted_times_s[i + 1] - sorted_times_s[i]), true};
}

HermiteBasis hermite_basis(double u) {
  const double u2 = u * u, u3 = u2 * u;
  return {2.0 * u3 - 3.0 * u2 + 1.0, u3 - 2.0 * u2 + u, 3.0 * u2 - 2.0 * u3, u3 - u2};
}

}  // namespace quatcam::anim::detail
