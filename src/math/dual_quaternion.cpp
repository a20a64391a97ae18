#include "math/dual_quaternion.h"

#include <cmath>
#include <string>

#include "math/interpolation.h"

namespace quatcam::math {
namespace {

void require_unit_dq(const DualQuaternion& dq, std::string_view function) {
  if (!is_unit(dq)) {
    throw PreconditionError(function, "dual quaternion real = " + to_string_wxyz(dq.real) +
                                          ", dual = " + to_string_wxyz(dq.dual) +
                                          " is not unit (|r| = 1 and ⟨r|d⟩ = 0 within 1e-6)");
  }
}

}  // namespace

DualQuaternion to_dual_quaternion(const Pose& pose) {
  require_unit(pose.rotation, "to_dual_quaternion", "pose.rotation");
  // d = ½ (0, t) q
  return DualQuaternion{pose.rotation, scale(0.5, multiply(pure(pose.translation), pose.rotation))};
}

Pose to_pose(const DualQuaternion& unit_dq) {
  require_unit_dq(unit_dq, "to_pose");
  // t = Im(2 d r̄)
  return Pose{unit_dq.real, 2.0 * multiply(unit_dq.dual, conjugate(unit_dq.real)).vec()};
}

DualQuaternion multiply(const DualQuaternion& a, const DualQuaternion& b) {
  return DualQuaternion{multiply(a.real, b.real),
                        add(multiply(a.real, b.dual), multiply(a.dual, b.real))};
}

DualQuaternion conjugate(const DualQuaternion& dq) {
  return DualQuaternion{conjugate(dq.real), conjugate(dq.dual)};
}

bool is_unit(const DualQuaternion& dq, double tolerance) {
  return is_unit(dq.real, tolerance) && std::abs(dot(dq.real, dq.dual)) <= tolerance;
}

Eigen::Vector3d transform_point(const DualQuaternion& unit_dq, const Eigen::Vector3d& p) {
  return to_pose(unit_dq) * p;
}

ScrewMotion to_screw(const Pose& motion) {
  require_unit(motion.rotation, "to_screw", "motion.rotation");
  ScrewMotion screw;
  const Eigen::Quaterniond q =
      motion.rotation.w() < 0.0 ? scale(-1.0, motion.rotation) : motion.rotation;  // shorter way
  const double n = q.vec().norm();
  const Eigen::Vector3d& t = motion.translation;
  if (n == 0.0) {
    const double length = t.norm();
    if (length > 0.0) screw.unit_axis = t / length;
    screw.slide = length;
    return screw;
  }
  screw.unit_axis = q.vec() / n;
  screw.angle_rad = 2.0 * std::atan2(n, q.w());
  screw.slide = t.dot(screw.unit_axis);
  const Eigen::Vector3d t_perp = t - screw.slide * screw.unit_axis;
  // c = ½ (t⊥ + cot(θ/2) u × t⊥), with cot(θ/2) = w / |v|
  screw.point = 0.5 * (t_perp + (q.w() / n) * screw.unit_axis.cross(t_perp));
  return screw;
}

Pose screw_power(const Pose& motion, double t) {
  require_unit(motion.rotation, "screw_power", "motion.rotation");
  if (!std::isfinite(t)) {
    throw PreconditionError("screw_power", "t = " + detail::format_number(t) + " is not finite");
  }
  const Eigen::Quaterniond q =
      motion.rotation.w() < 0.0 ? scale(-1.0, motion.rotation) : motion.rotation;  // shorter way
  const Eigen::Vector3d& translation = motion.translation;
  const double n = q.vec().norm();
  if (n == 0.0) return Pose{Eigen::Quaterniond::Identity(), t * translation};  // pure slide
  const Eigen::Vector3d u = q.vec() / n;
  const double half_theta = std::atan2(n, q.w());  // θ/2 in [0, π/2]
  const double h = translation.dot(u);
  const Eigen::Vector3d t_perp = translation - h * u;
  // The rotation part: (cos(tθ/2), sin(tθ/2) u).
  const double half_angle = t * half_theta;
  const Eigen::Quaterniond rotation = from_scalar_vector(std::cos(half_angle), std::sin(half_angle) * u);
  // (I − R^t) c for the axis point c, rewritten without cot(θ/2):
  //   ρ [cos((1−t)θ/2) t⊥ − sin((1−t)θ/2) u × t⊥],  ρ = sin(tθ/2) / sin(θ/2), sin(θ/2) = n.
  const double rho = std::sin(half_angle) / n;
  const double rest = (1.0 - t) * half_theta;
  const Eigen::Vector3d moved =
      (t * h) * u + rho * (std::cos(rest) * t_perp - std::sin(rest) * u.cross(t_perp));
  return Pose{rotation, moved};
}

Pose sclerp(const Pose& a, const Pose& b, double t) {
  require_unit(a.rotation, "sclerp", "a.rotation");
  require_unit(b.rotation, "sclerp", "b.rotation");
  if (!std::isfinite(t)) {
    throw PreconditionError("sclerp", "t = " + detail::format_number(t) + " is not finite");
  }
  if (t == 0.0) return a;
  if (t == 1.0) return b;
  return a * screw_power(a.inverse() * b, t);
}

DualQuaternion sclerp(const DualQuaternion& a, const DualQuaternion& b, double t) {
  return to_dual_quaternion(sclerp(to_pose(a), to_pose(b), t));
}

}  // namespace quatcam::math
