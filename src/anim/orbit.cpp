#include "anim/orbit.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "base/error.h"

namespace quatcam::anim {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

/// The orbit's angle at t_s clamped into [start, end], and its rate dθ/dt (inside).
struct Angle {
  double theta = 0.0;
  double rate = 0.0;  // rad/s
};

Angle angle(const Orbit& orbit, double t_s) {
  if (std::isnan(t_s)) throw PreconditionError("Orbit::at", "t_s is NaN");
  const double span = orbit.end_s - orbit.start_s;
  const double u = t_s <= orbit.start_s ? 0.0 : t_s >= orbit.end_s ? 1.0 : (t_s - orbit.start_s) / span;
  // As the orbit's keys were made: θ = (start_deg + 360° · turns · u) in radians.
  return {(orbit.start_deg + 360.0 * orbit.turns * u) * kDegToRad, 2.0 * std::numbers::pi * orbit.turns / span};
}

}  // namespace

Eigen::Vector3d Orbit::at(double t_s) const {
  const double theta = angle(*this, t_s).theta;
  return centre + Eigen::Vector3d(radius_m * std::sin(theta), height_m, radius_m * std::cos(theta));
}

VectorMotion Orbit::motion_at(double t_s) const {
  const Angle a = angle(*this, t_s);
  VectorMotion motion;
  motion.value = at(t_s);
  if (t_s == start_s || t_s == end_s) {
    motion.order = 0;  // the hold before or after meets the moving circle: the velocity jumps
    return motion;
  }
  if (t_s < start_s || t_s > end_s) return motion;  // holding still: zero rates of order 2
  const double s = std::sin(a.theta), c = std::cos(a.theta), w = a.rate;
  // p = centre + r (sin θ, ·, cos θ): ṗ = r θ̇ (cos θ, 0, −sin θ), p̈ = −r θ̇² (sin θ, 0, cos θ).
  motion.velocity = radius_m * w * Eigen::Vector3d(c, 0.0, -s);
  motion.acceleration = -radius_m * w * w * Eigen::Vector3d(s, 0.0, c);
  return motion;
}

}  // namespace quatcam::anim
