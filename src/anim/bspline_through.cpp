#include "anim/bspline_through.h"

#include <cmath>
#include <string>

#include "base/error.h"
#include "math/quaternion.h"

namespace quatcam::anim {

std::vector<VectorKey> bspline_controls_through(const std::vector<VectorKey>& keys) {
  if (keys.empty()) throw PreconditionError("bspline_controls_through", "no keys");
  const std::size_t n = keys.size();
  std::vector<VectorKey> out = keys;
  if (n < 3) return out;  // the ends are met as they are
  // Unknowns c_1 … c_{n−2}; row k: c_{k−1} + 4 c_k + c_{k+1} = 6 p_k, with c_0, c_{n−1} known.
  const std::size_t m = n - 2;
  std::vector<double> diag(m, 4.0);
  std::vector<Eigen::Vector3d> rhs(m);
  for (std::size_t j = 0; j < m; ++j) rhs[j] = 6.0 * keys[j + 1].value;
  rhs.front() -= keys.front().value;
  rhs.back() -= keys.back().value;
  // Thomas: eliminate the sub-diagonal (all ones), then substitute back.
  for (std::size_t j = 1; j < m; ++j) {
    const double w = 1.0 / diag[j - 1];
    diag[j] -= w;
    rhs[j] -= w * rhs[j - 1];
  }
  std::vector<Eigen::Vector3d> c(m);
  c[m - 1] = rhs[m - 1] / diag[m - 1];
  for (std::size_t j = m - 1; j-- > 0;) c[j] = (rhs[j] - c[j + 1]) / diag[j];
  for (std::size_t j = 0; j < m; ++j) out[j + 1].value = c[j];
  return out;
}

std::vector<RotationKey> bspline_controls_through(const std::vector<RotationKey>& keys) {
  if (keys.empty()) throw PreconditionError("bspline_controls_through", "no keys");
  std::vector<RotationKey> controls = keys;
  if (keys.size() < 3) return controls;
  for (int iteration = 0; iteration < kBsplineThroughIterations; ++iteration) {
    // The curve of the current controls, by the track itself (the same formula that is drawn).
    const RotationTrack track(controls, OrientationInterpolation::bspline);
    double worst = 0.0;
    std::vector<Eigen::Quaterniond> turn(keys.size(), Eigen::Quaterniond::Identity());
    for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
      // The remaining rotation in world axes, on the short arc.
      Eigen::Quaterniond r = math::multiply(keys[k].value, math::conjugate(track.at(keys[k].t_s)));
      if (r.w() < 0.0) r.coeffs() = -r.coeffs();
      worst = std::max(worst, 2.0 * std::atan2(r.vec().norm(), r.w()));
      turn[k] = r;
    }
    if (worst <= kBsplineThroughTolerance) return controls;
    // Jacobi's step: near the keys the curve at t_k moves by 4/6 of a turn of c_k (its weight
    // B̃ there), so the turn is taken 6/4 = 1.5 times (the linear iteration's rate is then 1/2).
    for (std::size_t k = 1; k + 1 < keys.size(); ++k) {
      controls[k].value = math::normalized(math::multiply(math::pow(turn[k], 1.5), controls[k].value));
    }
  }
  throw PreconditionError("bspline_controls_through",
                          "the control rotations did not converge in " + std::to_string(kBsplineThroughIterations) +
                              " steps");
}

}  // namespace quatcam::anim
