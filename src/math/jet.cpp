#include "math/jet.h"

#include "math/quaternion.h"

namespace quatcam::math {
namespace {

// A coeffs() 4-vector (x, y, z, w) as the quaternion it holds (any length).
Eigen::Quaterniond quaternion_of(const Eigen::Vector4d& xyzw) { return Eigen::Quaterniond(xyzw); }

Eigen::Vector4d product(const Eigen::Vector4d& a, const Eigen::Vector4d& b) {
  return multiply(quaternion_of(a), quaternion_of(b)).coeffs();
}

}  // namespace

Jet atan2(const Jet& y, const Jet& x) {
  const double r2 = x.v * x.v + y.v * y.v;
  const double cross = x.v * y.d - y.v * x.d;  // x y' − y x'
  const double first = cross / r2;
  // (x y' − y x')' = x y'' − y x''; (r²)' = 2 (x x' + y y').
  const double second =
      ((x.v * y.dd - y.v * x.dd) - first * 2.0 * (x.v * x.d + y.v * y.d)) / r2;
  return {std::atan2(y.v, x.v), first, second};
}

QuaternionJet multiply(const QuaternionJet& a, const QuaternionJet& b) {
  // Bilinear, so the product rule holds term by term.
  return {product(a.v, b.v), product(a.d, b.v) + product(a.v, b.d),
          product(a.dd, b.v) + 2.0 * product(a.d, b.d) + product(a.v, b.dd)};
}

QuaternionJet conjugate(const QuaternionJet& q) {
  const Eigen::Vector4d flip(-1.0, -1.0, -1.0, 1.0);  // coeffs() order (x, y, z, w)
  return {q.v.cwiseProduct(flip), q.d.cwiseProduct(flip), q.dd.cwiseProduct(flip)};
}

QuaternionJet axis_angle_jet(const Eigen::Vector3d& unit_axis, const Jet& angle_rad) {
  const Jet half = 0.5 * angle_rad;
  const Jet s = sin(half), c = cos(half);
  const Eigen::Vector4d axis(unit_axis.x(), unit_axis.y(), unit_axis.z(), 0.0);
  return s * axis + c * Eigen::Vector4d(Eigen::Vector4d::UnitW());
}

AngularRates angular_rates(const QuaternionJet& unit_q) {
  const Eigen::Quaterniond q_bar = conjugate(quaternion_of(unit_q.v));
  AngularRates rates;
  rates.velocity_world = 2.0 * multiply(quaternion_of(unit_q.d), q_bar).vec();
  rates.acceleration_world = 2.0 * multiply(quaternion_of(unit_q.dd), q_bar).vec();
  return rates;
}

AngularRates angular_rates(const Vector3Jet& column_x, const Vector3Jet& column_y,
                           const Vector3Jet& column_z) {
  AngularRates rates;
  for (const Vector3Jet* c : {&column_x, &column_y, &column_z}) {
    rates.velocity_world += 0.5 * c->v.cross(c->d);
  }
  for (const Vector3Jet* c : {&column_x, &column_y, &column_z}) {
    rates.acceleration_world += 0.5 * c->v.cross(c->dd - rates.velocity_world.cross(c->d));
  }
  return rates;
}

}  // namespace quatcam::math
