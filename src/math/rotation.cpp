#include "math/rotation.h"

#include <Eigen/SVD>

#include <cmath>
#include <numbers>
#include <string>

namespace quatcam::math {
namespace {

std::string vec_text(const Eigen::Vector3d& v) {
  return "(" + detail::format_number(v.x()) + ", " + detail::format_number(v.y()) + ", " +
         detail::format_number(v.z()) + ")";
}

void require_unit_axis(const Eigen::Vector3d& unit_axis, std::string_view function) {
  const double n = unit_axis.norm();
  if (!(std::abs(n - 1.0) <= kUnitTolerance)) {
    throw PreconditionError(function, "unit_axis = " + vec_text(unit_axis) +
                                          " is not of unit length (within 1e-6)");
  }
}

void require_finite_angle(double angle_rad, std::string_view function) {
  if (!std::isfinite(angle_rad)) {
    throw PreconditionError(function, "angle_rad is not finite");
  }
}

bool valid(const EulerSequence& seq) {
  for (int a : seq.axes) {
    if (a < 0 || a > 2) return false;
  }
  return seq.axes[0] != seq.axes[1] && seq.axes[1] != seq.axes[2];
}

void require_valid(const EulerSequence& seq, std::string_view function) {
  if (!valid(seq)) {
    throw PreconditionError(function, "Euler sequence axes (" + std::to_string(seq.axes[0]) +
                                          ", " + std::to_string(seq.axes[1]) + ", " +
                                          std::to_string(seq.axes[2]) +
                                          ") are not three axes 0..2 without equal neighbours");
  }
}

// The turn by angle_rad about coordinate axis 0 = x, 1 = y, 2 = z.
Eigen::Quaterniond elementary(int axis, double angle_rad) {
  Eigen::Vector3d v = Eigen::Vector3d::Zero();
  v[axis] = std::sin(0.5 * angle_rad);
  return from_scalar_vector(std::cos(0.5 * angle_rad), v);
}

double wrap_pi(double angle) {
  // One step suffices: every angle below is a sum of two values in [−π, π].
  if (angle < -std::numbers::pi) return angle + 2.0 * std::numbers::pi;
  if (angle > std::numbers::pi) return angle - 2.0 * std::numbers::pi;
  return angle;
}

}  // namespace

Eigen::Quaterniond from_axis_angle(const Eigen::Vector3d& axis, double angle_rad) {
  if (!axis.allFinite()) {
    throw PreconditionError("from_axis_angle", "axis " + vec_text(axis) + " is not finite");
  }
  const double largest = axis.lpNorm<Eigen::Infinity>();
  if (largest == 0.0) {
    throw PreconditionError("from_axis_angle", "axis is zero; a rotation axis needs a direction");
  }
  require_finite_angle(angle_rad, "from_axis_angle");
  // Scale by the largest part first so that |axis| neither under- nor overflows.
  const Eigen::Vector3d scaled = axis / largest;
  const Eigen::Vector3d unit_axis = scaled / scaled.norm();
  const double half = 0.5 * angle_rad;
  return from_scalar_vector(std::cos(half), std::sin(half) * unit_axis);
}

AxisAngle to_axis_angle(const Eigen::Quaterniond& unit_q) {
  require_unit(unit_q, "to_axis_angle", "unit_q");
  const double n = unit_q.vec().stableNorm();  // no underflow for turns of 1e-200
  AxisAngle result;
  result.angle_rad = 2.0 * std::atan2(n, std::abs(unit_q.w()));  // in [0, π]
  if (n > 0.0) {
    // w < 0: −q is the same rotation with w > 0; flipping the axis keeps θ in [0, π].
    result.unit_axis = (unit_q.w() < 0.0 ? -1.0 : 1.0) * unit_q.vec() / n;
  }
  return result;
}

Eigen::Vector3d to_rotation_vector(const Eigen::Quaterniond& unit_q) {
  const AxisAngle aa = to_axis_angle(unit_q);
  return aa.angle_rad * aa.unit_axis;
}

Eigen::Quaterniond from_rotation_vector(const Eigen::Vector3d& rotation_vector_rad) {
  if (!rotation_vector_rad.allFinite()) {
    throw PreconditionError("from_rotation_vector",
                            "rotation vector " + vec_text(rotation_vector_rad) + " is not finite");
  }
  return exp(pure(0.5 * rotation_vector_rad));
}

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(),  //
      v.z(), 0.0, -v.x(),   //
      -v.y(), v.x(), 0.0;
  return m;
}

Eigen::Vector3d rodrigues_rotate(const Eigen::Vector3d& unit_axis, double angle_rad,
                                 const Eigen::Vector3d& v) {
  require_unit_axis(unit_axis, "rodrigues_rotate");
  require_finite_angle(angle_rad, "rodrigues_rotate");
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  // v cos θ + (u × v) sin θ + (1 − cos θ)(u·v) u
  return c * v + s * unit_axis.cross(v) + ((1.0 - c) * unit_axis.dot(v)) * unit_axis;
}

Eigen::Matrix3d rodrigues_matrix(const Eigen::Vector3d& unit_axis, double angle_rad) {
  require_unit_axis(unit_axis, "rodrigues_matrix");
  require_finite_angle(angle_rad, "rodrigues_matrix");
  const double c = std::cos(angle_rad), s = std::sin(angle_rad);
  // I cos θ + [u]× sin θ + (1 − cos θ) u uᵀ
  return c * Eigen::Matrix3d::Identity() + s * cross_matrix(unit_axis) +
         (1.0 - c) * unit_axis * unit_axis.transpose();
}

bool is_rotation_matrix(const Eigen::Matrix3d& m, double tolerance) {
  if (!m.allFinite()) return false;
  const Eigen::Matrix3d gram = m.transpose() * m - Eigen::Matrix3d::Identity();
  if (!(gram.cwiseAbs().maxCoeff() <= tolerance)) return false;
  return m.determinant() > 0.0;
}

Eigen::Matrix3d nearest_rotation(const Eigen::Matrix3d& m) {
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Matrix3d& u = svd.matrixU();
  const Eigen::Matrix3d& v = svd.matrixV();
  // d flips the axis of the smallest singular value when U Vᵀ is a reflection.
  const double d = (u * v.transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  return u * Eigen::Vector3d(1.0, 1.0, d).asDiagonal() * v.transpose();
}

Eigen::Quaterniond rotation_within(const Eigen::Matrix3d& m, double tolerance, const SourceLoc& loc,
                                   std::string_view what, NormalisationReport* report) {
  if (!is_rotation_matrix(m, tolerance)) {
    const double gram = (m.transpose() * m - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff();
    throw InputError(loc, std::string(what) + " is not a rotation: max |RᵀR − I| = " +
                              detail::format_number(gram) + ", det = " +
                              detail::format_number(m.determinant()) +
                              "; expected orthonormal rows to " + detail::format_number(tolerance) +
                              " and determinant +1");
  }
  const Eigen::Matrix3d r = nearest_rotation(m);
  if (report) report->note_matrix((m - r).norm(), loc);
  return from_rotation_matrix(r);
}

Eigen::Quaterniond from_rotation_matrix(const Eigen::Matrix3d& m) {
  if (!is_rotation_matrix(m, 1e-6)) {
    throw PreconditionError("from_rotation_matrix",
                            "the matrix is not a rotation (orthonormal to 1e-6, determinant +1)");
  }
  // Shepperd (1978): 4w² = 1 + tr, 4x² = 1 + m00 − m11 − m22, 4y² = 1 − m00 + m11 − m22,
  // 4z² = 1 − m00 − m11 + m22. Take the largest by a square root (never near 0: it is >= 1/4 of
  // the sum 4), and the others from 4wx = m21 − m12, 4wy = m02 − m20, 4wz = m10 − m01,
  // 4xy = m01 + m10, 4xz = m02 + m20, 4yz = m12 + m21.
  const double trace = m.trace();
  double w = 0.0, x = 0.0, y = 0.0, z = 0.0;
  if (trace >= m(0, 0) && trace >= m(1, 1) && trace >= m(2, 2)) {
    const double r = std::sqrt(1.0 + trace);  // 2|w|
    const double s = 0.5 / r;                 // 1 / (4w)
    w = 0.5 * r;
    x = (m(2, 1) - m(1, 2)) * s;
    y = (m(0, 2) - m(2, 0)) * s;
    z = (m(1, 0) - m(0, 1)) * s;
  } else if (m(0, 0) >= m(1, 1) && m(0, 0) >= m(2, 2)) {
    const double r = std::sqrt(1.0 + m(0, 0) - m(1, 1) - m(2, 2));  // 2|x|
    const double s = 0.5 / r;
    x = 0.5 * r;
    w = (m(2, 1) - m(1, 2)) * s;
    y = (m(0, 1) + m(1, 0)) * s;
    z = (m(0, 2) + m(2, 0)) * s;
  } else if (m(1, 1) >= m(2, 2)) {
    const double r = std::sqrt(1.0 - m(0, 0) + m(1, 1) - m(2, 2));  // 2|y|
    const double s = 0.5 / r;
    y = 0.5 * r;
    w = (m(0, 2) - m(2, 0)) * s;
    x = (m(0, 1) + m(1, 0)) * s;
    z = (m(1, 2) + m(2, 1)) * s;
  } else {
    const double r = std::sqrt(1.0 - m(0, 0) - m(1, 1) + m(2, 2));  // 2|z|
    const double s = 0.5 / r;
    z = 0.5 * r;
    w = (m(1, 0) - m(0, 1)) * s;
    x = (m(0, 2) + m(2, 0)) * s;
    y = (m(1, 2) + m(2, 1)) * s;
  }
  Eigen::Quaterniond q = from_wxyz(w, x, y, z);
  if (w < 0.0) q = scale(-1.0, q);  // the same rotation, with w >= 0
  return normalized(q);
}

std::optional<EulerSequence> parse_euler_sequence(std::string_view name) {
  if (name.size() != 3) return std::nullopt;
  EulerSequence seq;
  int upper = 0;
  for (std::size_t n = 0; n < 3; ++n) {
    const char c = name[n];
    switch (c) {
      case 'X': case 'Y': case 'Z':
        seq.axes[n] = c - 'X';
        ++upper;
        break;
      case 'x': case 'y': case 'z':
        seq.axes[n] = c - 'x';
        break;
      default:
        return std::nullopt;
    }
  }
  if (upper != 0 && upper != 3) return std::nullopt;  // mixed case
  seq.intrinsic = upper == 3;
  if (!valid(seq)) return std::nullopt;
  return seq;
}

std::string to_string(const EulerSequence& seq) {
  std::string name;
  for (int a : seq.axes) {
    const char base = seq.intrinsic ? 'X' : 'x';
    name += (a >= 0 && a <= 2) ? static_cast<char>(base + a) : '?';
  }
  return name;
}

bool is_proper_euler(const EulerSequence& seq) { return seq.axes[0] == seq.axes[2]; }

Eigen::Quaterniond from_euler(const EulerSequence& seq, const Eigen::Vector3d& angles_rad) {
  require_valid(seq, "from_euler");
  if (!angles_rad.allFinite()) {
    throw PreconditionError("from_euler", "angles " + vec_text(angles_rad) + " are not finite");
  }
  const Eigen::Quaterniond q0 = elementary(seq.axes[0], angles_rad[0]);
  const Eigen::Quaterniond q1 = elementary(seq.axes[1], angles_rad[1]);
  const Eigen::Quaterniond q2 = elementary(seq.axes[2], angles_rad[2]);
  // Intrinsic ABC: q_A(a) q_B(b) q_C(c). Extrinsic abc: "a, then b, then c" = q_c(c) q_b(b) q_a(a).
  return seq.intrinsic ? multiply(multiply(q0, q1), q2) : multiply(multiply(q2, q1), q0);
}

EulerAngles to_euler(const Eigen::Quaterniond& unit_q, const EulerSequence& seq) {
  require_unit(unit_q, "to_euler", "unit_q");
  require_valid(seq, "to_euler");
  // Bernardes & Viollet (2022), as in SciPy's _compute_euler_from_quat: the method is written for
  // extrinsic sequences; an intrinsic "ABC" is the extrinsic "cba" with the angles reversed.
  const bool extrinsic = !seq.intrinsic;
  int i = extrinsic ? seq.axes[0] : seq.axes[2];
  const int j = seq.axes[1];
  int k = extrinsic ? seq.axes[2] : seq.axes[0];
  const bool symmetric = i == k;
  if (symmetric) k = 3 - i - j;  // the axis not used
  // +1 for an even permutation (i, j, k) of (0, 1, 2), −1 for an odd one.
  const int sign = (i - j) * (j - k) * (k - i) / 2;

  const Eigen::Vector4d q = unit_q.coeffs();  // coeffs() is (x, y, z, w): q[0..2] = x, y, z; q[3] = w
  double a, b, c, d;
  if (symmetric) {
    a = q[3];
    b = q[i];
    c = q[j];
    d = q[k] * sign;
  } else {
    // Tait–Bryan: rotate the problem by 90° about the middle axis so it becomes proper Euler.
    a = q[3] - q[j];
    b = q[i] + q[k] * sign;
    c = q[j] + q[3];
    d = q[k] * sign - q[i];
  }

  EulerAngles result;
  Eigen::Vector3d& angles = result.angles_rad;
  angles[1] = 2.0 * std::atan2(std::hypot(c, d), std::hypot(a, b));  // in [0, π]
  // SciPy's gimbal-lock threshold: within 1e-7 rad of 0 or π, the first and third axes coincide.
  constexpr double kGimbalThreshold = 1e-7;
  enum class Case { regular, at_zero, at_pi };
  Case which = Case::regular;
  if (std::abs(angles[1]) <= kGimbalThreshold) {
    which = Case::at_zero;
  } else if (std::abs(angles[1] - std::numbers::pi) <= kGimbalThreshold) {
    which = Case::at_pi;
  }

  const int first = extrinsic ? 0 : 2;
  const int third = extrinsic ? 2 : 0;
  const double half_sum = std::atan2(b, a);
  const double half_diff = std::atan2(d, c);
  if (which == Case::regular) {
    angles[first] = half_sum - half_diff;
    angles[third] = half_sum + half_diff;
  } else {
    // Only the sum (at 0) or the difference (at π) is determined: the third angle of the output
    // is set to 0 and the first carries the whole turn, as in SciPy.
    angles[2] = 0.0;
    angles[0] = which == Case::at_zero ? 2.0 * half_sum
                                       : 2.0 * half_diff * (extrinsic ? -1.0 : 1.0);
    result.gimbal_lock = true;
  }
  if (!symmetric) {
    angles[third] *= sign;
    angles[1] -= 0.5 * std::numbers::pi;
  }
  for (int n = 0; n < 3; ++n) angles[n] = wrap_pi(angles[n]);
  return result;
}

double angular_distance(const Eigen::Quaterniond& unit_a, const Eigen::Quaterniond& unit_b) {
  require_unit(unit_a, "angular_distance", "unit_a");
  require_unit(unit_b, "angular_distance", "unit_b");
  // coeffs() (x, y, z, w) on both sides; the order does not matter for sums and norms.
  const Eigen::Vector4d b = dot(unit_a, unit_b) < 0.0 ? Eigen::Vector4d(-unit_b.coeffs())
                                                      : Eigen::Vector4d(unit_b.coeffs());
  // |a − b| = 2 sin(φ/4), |a + b| = 2 cos(φ/4) for the rotation angle φ of conj(a) b.
  // stableNorm: a distance of 1e-300 must not underflow to 0 in the squares.
  return 4.0 * std::atan2((unit_a.coeffs() - b).stableNorm(), (unit_a.coeffs() + b).stableNorm());
}

AngularVelocity angular_velocity_between(const Eigen::Quaterniond& unit_q0,
                                         const Eigen::Quaterniond& unit_q1, double dt_s) {
  require_unit(unit_q0, "angular_velocity_between", "unit_q0");
  require_unit(unit_q1, "angular_velocity_between", "unit_q1");
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    throw PreconditionError("angular_velocity_between",
                            "dt_s = " + detail::format_number(dt_s) + " is not positive and finite");
  }
  const Eigen::Quaterniond q1 = dot(unit_q0, unit_q1) < 0.0 ? scale(-1.0, unit_q1) : unit_q1;  // shorter arc
  AngularVelocity out;
  out.body = (2.0 / dt_s) * log(multiply(conjugate(unit_q0), q1)).vec();
  out.world = (2.0 / dt_s) * log(multiply(q1, conjugate(unit_q0))).vec();
  return out;
}

Eigen::Quaterniond integrate_angular_velocity(const Eigen::Quaterniond& unit_q,
                                              const Eigen::Vector3d& omega_rad_s, double dt_s,
                                              RateFrame frame) {
  require_unit(unit_q, "integrate_angular_velocity", "unit_q");
  if (!omega_rad_s.allFinite() || !std::isfinite(dt_s)) {
    throw PreconditionError("integrate_angular_velocity", "omega or dt_s is not finite");
  }
  const Eigen::Quaterniond turn = exp(pure(0.5 * dt_s * omega_rad_s));
  return frame == RateFrame::body ? multiply(unit_q, turn) : multiply(turn, unit_q);
}

bool look_at_defined(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                     const Eigen::Vector3d& up) {
  if (!eye.allFinite() || !target.allFinite() || !up.allFinite()) return false;
  const Eigen::Vector3d view = target - eye;
  const double view_norm = view.norm();
  const double up_norm = up.norm();
  if (!(view_norm > 0.0) || !(up_norm > 0.0)) return false;
  return (view / view_norm).cross(up / up_norm).norm() > kLookAtParallelTolerance;
}

Eigen::Quaterniond look_at(const Eigen::Vector3d& eye, const Eigen::Vector3d& target,
                           const Eigen::Vector3d& up) {
  if (!look_at_defined(eye, target, up)) {
    throw PreconditionError("look_at", "eye " + vec_text(eye) + ", target " + vec_text(target) +
                                           ", up " + vec_text(up) +
                                           ": target equals eye, or up is zero or parallel to "
                                           "the view direction");
  }
  const Eigen::Vector3d f = (target - eye).normalized();
  const Eigen::Vector3d x = f.cross(up).normalized();
  const Eigen::Vector3d y = x.cross(f);
  Eigen::Matrix3d world_from_camera;
  world_from_camera.col(0) = x;   // camera +X (right)
  world_from_camera.col(1) = y;   // camera +Y (up in the image)
  world_from_camera.col(2) = -f;  // camera +Z points backwards: the camera looks along −Z
  return from_rotation_matrix(world_from_camera);
}

}  // namespace quatcam::math
