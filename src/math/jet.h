#pragma once
// Second-order forward differentiation in one variable (time, in quatcam): a value carried with
// its first and second derivatives through arithmetic by the chain rule (truncated Taylor
// arithmetic, as the "jets" of automatic differentiation; Griewank & Walther 2008, ch. 13).
// The motion of every path is computed with these, so its velocity and acceleration are those
// of the formula that gives its pose, not of a difference quotient.
//
// Quaternion jets hold Eigen's coeffs() order (x, y, z, w) in their 4-vectors; products are
// Hamilton products (CONVENTIONS.md).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>

namespace quatcam::math {

/// f(t), f'(t), f''(t) of a scalar function at one t.
struct Jet {
  double v = 0.0;   ///< value
  double d = 0.0;   ///< first derivative
  double dd = 0.0;  ///< second derivative
};

/// The variable itself, t = value (t' = 1, t'' = 0).
inline Jet variable_jet(double value) { return {value, 1.0, 0.0}; }

inline Jet operator+(const Jet& a, const Jet& b) { return {a.v + b.v, a.d + b.d, a.dd + b.dd}; }
inline Jet operator-(const Jet& a, const Jet& b) { return {a.v - b.v, a.d - b.d, a.dd - b.dd}; }
inline Jet operator-(const Jet& a) { return {-a.v, -a.d, -a.dd}; }
inline Jet operator+(const Jet& a, double b) { return {a.v + b, a.d, a.dd}; }
inline Jet operator+(double a, const Jet& b) { return b + a; }
inline Jet operator-(const Jet& a, double b) { return {a.v - b, a.d, a.dd}; }
inline Jet operator-(double a, const Jet& b) { return {a - b.v, -b.d, -b.dd}; }
inline Jet operator*(double s, const Jet& a) { return {s * a.v, s * a.d, s * a.dd}; }
inline Jet operator*(const Jet& a, double s) { return s * a; }
/// (ab)' = a'b + ab', (ab)'' = a''b + 2a'b' + ab''.
inline Jet operator*(const Jet& a, const Jet& b) {
  return {a.v * b.v, a.d * b.v + a.v * b.d, a.dd * b.v + 2.0 * a.d * b.d + a.v * b.dd};
}

/// f(x) from f, f' and f'' at x.v: (f∘x)' = f'(x) x', (f∘x)'' = f''(x) x'² + f'(x) x''.
inline Jet chain(const Jet& x, double f, double f1, double f2) {
  return {f, f1 * x.d, f2 * x.d * x.d + f1 * x.dd};
}

/// 1 / x (x.v != 0; the caller checks).
inline Jet reciprocal(const Jet& x) {
  const double r = 1.0 / x.v;
  return chain(x, r, -r * r, 2.0 * r * r * r);
}
inline Jet operator/(const Jet& a, const Jet& b) { return a * reciprocal(b); }
inline Jet operator/(const Jet& a, double s) { return (1.0 / s) * a; }

inline Jet sin(const Jet& x) {
  const double s = std::sin(x.v), c = std::cos(x.v);
  return chain(x, s, c, -s);
}
inline Jet cos(const Jet& x) {
  const double s = std::sin(x.v), c = std::cos(x.v);
  return chain(x, c, -s, -c);
}
/// √x for x.v > 0 (the derivatives are infinite at 0; the caller keeps away from it).
inline Jet sqrt(const Jet& x) {
  const double r = std::sqrt(x.v);
  return chain(x, r, 0.5 / r, -0.25 / (r * x.v));
}
/// atan2(y, x) for (x, y) != 0: θ' = (x y' − y x') / r², r² = x² + y², and its derivative.
Jet atan2(const Jet& y, const Jet& x);

/// A vector-valued function with its first two derivatives. N = 3: a position; N = 4: a
/// quaternion in Eigen's coeffs() order (x, y, z, w).
template <int N>
struct VectorJet {
  using Vector = Eigen::Matrix<double, N, 1>;
  Vector v = Vector::Zero();
  Vector d = Vector::Zero();
  Vector dd = Vector::Zero();
};
using Vector3Jet = VectorJet<3>;
using QuaternionJet = VectorJet<4>;  ///< coeffs() order (x, y, z, w)

/// A constant: value v, derivatives 0.
template <int N>
VectorJet<N> constant_jet(const Eigen::Matrix<double, N, 1>& v) {
  return {v, Eigen::Matrix<double, N, 1>::Zero(), Eigen::Matrix<double, N, 1>::Zero()};
}
inline QuaternionJet constant_jet(const Eigen::Quaterniond& q) { return constant_jet<4>(q.coeffs()); }

template <int N>
VectorJet<N> operator+(const VectorJet<N>& a, const VectorJet<N>& b) {
  return {a.v + b.v, a.d + b.d, a.dd + b.dd};
}
template <int N>
VectorJet<N> operator-(const VectorJet<N>& a, const VectorJet<N>& b) {
  return {a.v - b.v, a.d - b.d, a.dd - b.dd};
}
/// A scalar function times a vector function, by the product rule.
template <int N>
VectorJet<N> operator*(const Jet& s, const VectorJet<N>& a) {
  return {s.v * a.v, s.d * a.v + s.v * a.d, s.dd * a.v + 2.0 * s.d * a.d + s.v * a.dd};
}
/// A scalar function times a constant vector.
template <int N>
VectorJet<N> operator*(const Jet& s, const Eigen::Matrix<double, N, 1>& a) {
  return {s.v * a, s.d * a, s.dd * a};
}
/// A constant matrix (a rotation) applied to a vector function.
inline Vector3Jet operator*(const Eigen::Matrix3d& m, const Vector3Jet& a) {
  return {m * a.v, m * a.d, m * a.dd};
}
template <int N>
Jet dot(const VectorJet<N>& a, const VectorJet<N>& b) {
  return {a.v.dot(b.v), a.d.dot(b.v) + a.v.dot(b.d),
          a.dd.dot(b.v) + 2.0 * a.d.dot(b.d) + a.v.dot(b.dd)};
}
/// a / |a| for a.v != 0.
template <int N>
VectorJet<N> normalized(const VectorJet<N>& a) {
  return reciprocal(sqrt(dot(a, a))) * a;
}
inline Vector3Jet cross(const Vector3Jet& a, const Vector3Jet& b) {
  return {a.v.cross(b.v), a.d.cross(b.v) + a.v.cross(b.d),
          a.dd.cross(b.v) + 2.0 * a.d.cross(b.d) + a.v.cross(b.dd)};
}

/// The Hamilton product a b of quaternion functions (coeffs() order), by the product rule.
QuaternionJet multiply(const QuaternionJet& a, const QuaternionJet& b);
/// The conjugate (−x, −y, −z, w) of each derivative.
QuaternionJet conjugate(const QuaternionJet& q);
/// The quaternion (cos(φ/2), sin(φ/2) axis) of a turn by the angle function φ about a constant
/// unit axis.
QuaternionJet axis_angle_jet(const Eigen::Vector3d& unit_axis, const Jet& angle_rad);

/// World-frame angular velocity and acceleration of a path of unit quaternions q(t) (body to
/// world), from q̇ = ½ ω_world q: ω_world = 2 vec(q̇ q̄), α_world = ω̇_world = 2 vec(q̈ q̄) (the
/// real part of q̇ q̇̄ drops out of the vector part). Body-frame values are q̄ ω q.
struct AngularRates {
  Eigen::Vector3d velocity_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration_world = Eigen::Vector3d::Zero();
};
AngularRates angular_rates(const QuaternionJet& unit_q);
/// The same for a rotation given by the functions of its matrix columns c_k (each ċ_k = ω × c_k):
/// ω = ½ Σ c_k × ċ_k, α = ½ Σ c_k × (c̈_k − ω × ċ_k).
AngularRates angular_rates(const Vector3Jet& column_x, const Vector3Jet& column_y,
                           const Vector3Jet& column_z);

/// The time derivatives of a body's world pose at one time (CONVENTIONS.md "Velocities"):
/// velocity and acceleration of its origin in world coordinates (m/s, m/s²), angular velocity
/// and acceleration in world axes (rad/s, rad/s²; body axes are q̄ ω q). `linear_order` and
/// `angular_order` count the derivatives that exist at that time: 2 both, 1 the velocity only
/// (the acceleration differs on the two sides: a key of a C¹ path), 0 neither (a corner of a
/// C⁰ path, a jump, or a pose whose derivatives are not computed). Values beyond the order are 0.
struct PoseRates {
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  Eigen::Vector3d acceleration = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_velocity_world = Eigen::Vector3d::Zero();
  Eigen::Vector3d angular_acceleration_world = Eigen::Vector3d::Zero();
  int linear_order = 2;
  int angular_order = 2;
};

}  // namespace quatcam::math
