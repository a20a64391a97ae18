#include "math/interpolation.h"

#include <cmath>
#include <numbers>
#include <string>

namespace quatcam::math {
namespace {

void require_finite_t(double t, std::string_view function) {
  if (!std::isfinite(t)) {
    throw PreconditionError(function, "t = " + detail::format_number(t) + " is not finite");
  }
}

}  // namespace

namespace detail {
void throw_slerp_precondition(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double t) {
  require_unit(a, "slerp", "a");
  require_unit(b, "slerp", "b");
  throw PreconditionError("slerp", "t = " + format_number(t) + " is not finite");
}
void throw_slerp_antipodal(const Eigen::Quaterniond& a) {
  throw PreconditionError("slerp", "Arc::long_way from a = " + to_string_wxyz(a) +
                                       " to b = −a has no defined arc");
}
}  // namespace detail

Eigen::Quaterniond nlerp(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double t,
                         Arc arc) {
  require_unit(a, "nlerp", "a");
  require_unit(b, "nlerp", "b");
  require_finite_t(t, "nlerp");
  // coeffs() is (x, y, z, w) on both sides.
  Eigen::Vector4d vb = b.coeffs();
  if (arc == Arc::shortest && a.coeffs().dot(vb) < 0.0) vb = -vb;
  if (t == 0.0) return a;
  if (t == 1.0) return Eigen::Quaterniond(vb);
  const Eigen::Vector4d sum = (1.0 - t) * a.coeffs() + t * vb;
  const double n = sum.norm();
  if (n == 0.0) {
    throw PreconditionError("nlerp", "the weighted sum of a = " + to_string_wxyz(a) + " and b = " +
                                         to_string_wxyz(b) + " is zero at t = " +
                                         detail::format_number(t));
  }
  return Eigen::Quaterniond(Eigen::Vector4d(sum / n));
}

Eigen::Quaterniond squad_control_point(const Eigen::Quaterniond& unit_prev,
                                       const Eigen::Quaterniond& unit_q,
                                       const Eigen::Quaterniond& unit_next) {
  require_unit(unit_prev, "squad_control_point", "unit_prev");
  require_unit(unit_q, "squad_control_point", "unit_q");
  require_unit(unit_next, "squad_control_point", "unit_next");
  const Eigen::Quaterniond inv_q = conjugate(unit_q);  // q⁻¹ = q̄ for a unit q
  // s_i = q_i exp(−(log(q̄_i q_{i+1}) + log(q̄_i q_{i−1})) / 4)   (Shoemake 1987)
  const Eigen::Quaterniond sum =
      add(log(multiply(inv_q, unit_next)), log(multiply(inv_q, unit_prev)));
  return multiply(unit_q, exp(scale(-0.25, sum)));
}

Eigen::Quaterniond squad(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& s0,
                         const Eigen::Quaterniond& s1, const Eigen::Quaterniond& q1, double t) {
  require_finite_t(t, "squad");
  // squad = slerp(slerp(q0, q1, t), slerp(s0, s1, t), 2t(1 − t)); the keys are aligned, so every
  // slerp follows the arc as given.
  const Eigen::Quaterniond outer = slerp(q0, q1, t, Arc::long_way);
  const Eigen::Quaterniond inner = slerp(s0, s1, t, Arc::long_way);
  return slerp(outer, inner, 2.0 * t * (1.0 - t), Arc::long_way);
}

Eigen::Quaterniond squad_segment(const Eigen::Quaterniond& q0, const Eigen::Quaterniond& q1,
                                 const Eigen::Quaterniond& q2, const Eigen::Quaterniond& q3,
                                 double t) {
  const Eigen::Quaterniond keys[] = {q0, q1, q2, q3};
  const std::vector<Eigen::Quaterniond> aligned = align_hemispheres(keys);
  const Eigen::Quaterniond s1 = squad_control_point(aligned[0], aligned[1], aligned[2]);
  const Eigen::Quaterniond s2 = squad_control_point(aligned[1], aligned[2], aligned[3]);
  return squad(aligned[1], s1, s2, aligned[2], t);
}

std::vector<Eigen::Quaterniond> align_hemispheres(std::span<const Eigen::Quaterniond> unit_keys) {
  std::vector<Eigen::Quaterniond> aligned;
  aligned.reserve(unit_keys.size());
  for (std::size_t i = 0; i < unit_keys.size(); ++i) {
    require_unit(unit_keys[i], "align_hemispheres", "unit_keys[" + std::to_string(i) + "]");
    Eigen::Quaterniond key = unit_keys[i];
    if (i > 0 && dot(aligned.back(), key) < 0.0) key = scale(-1.0, key);
    aligned.push_back(key);
  }
  return aligned;
}

std::vector<Eigen::Quaterniond> squad_control_points(
    std::span<const Eigen::Quaterniond> aligned_unit_keys) {
  const std::size_t n = aligned_unit_keys.size();
  std::vector<Eigen::Quaterniond> controls;
  controls.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    if (i == 0 || i + 1 == n) {
      require_unit(aligned_unit_keys[i], "squad_control_points",
                   "aligned_unit_keys[" + std::to_string(i) + "]");
      controls.push_back(aligned_unit_keys[i]);  // mirrored neighbour: s = k at the ends
    } else {
      controls.push_back(squad_control_point(aligned_unit_keys[i - 1], aligned_unit_keys[i],
                                             aligned_unit_keys[i + 1]));
    }
  }
  return controls;
}

}  // namespace quatcam::math
