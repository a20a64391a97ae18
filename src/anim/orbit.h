#pragma once
// An orbit evaluated in closed form (`orbit:` of docs/scene-files.md): a circle about +Y,
// p(θ) = centre + (r sin θ, height, r cos θ), θ(t) = θ₀ + 2π·turns·(t − start)/(end − start),
// with its exact velocity and acceleration, so that a look-at orientation on it has exact
// angular rates and an IMU can ride on it.

#include <Eigen/Core>

#include "anim/track.h"

namespace quatcam::anim {

struct Orbit {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius_m = 1.0;   ///< > 0
  double height_m = 0.0;
  double turns = 1.0;      ///< non-zero; negative turns clockwise seen from above
  double start_deg = 0.0;  ///< θ₀
  double start_s = 0.0;
  double end_s = 1.0;      ///< > start_s

  /// The position at t_s (the first point before start, the last after end). Throws
  /// PreconditionError for a NaN t_s.
  Eigen::Vector3d at(double t_s) const;
  /// at(t_s), the same bits, with its velocity and acceleration. Before start the first point holds,
  /// after end the last (velocity and acceleration 0, order 2); at start and at end exactly the
  /// path is continuous but its velocity jumps (order 0, as a track's first and last key).
  /// Throws PreconditionError for a NaN t_s.
  VectorMotion motion_at(double t_s) const;
};

}  // namespace quatcam::anim
