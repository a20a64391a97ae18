#pragma once
// Interpolating cubic B-splines (`interpolation: bspline_through`, docs/scene-files.md): the
// control points (or control rotations) of the uniform cubic B-splines of anim/track.h chosen
// so that the curve passes through the given keys at their times, still C² everywhere inside.

#include <vector>

#include "anim/track.h"

namespace quatcam::anim {

/// Control points c_0 … c_{n−1} for VectorInterpolation::bspline that make the curve pass
/// through `keys` at their times. With track.h's mirrored ends the curve at key k is
/// (c_{k−1} + 4 c_k + c_{k+1}) / 6 inside and c_k at both ends, so c_0 = p_0, c_{n−1} = p_{n−1}
/// and c_{k−1} + 4 c_k + c_{k+1} = 6 p_k for 0 < k < n−1: a tridiagonal, strictly diagonally
/// dominant system, solved exactly (Thomas's algorithm). The keys' times and easing are kept.
/// Throws PreconditionError for no keys.
std::vector<VectorKey> bspline_controls_through(const std::vector<VectorKey>& keys);

/// Control rotations for OrientationInterpolation::bspline (the cumulative form) that make the
/// curve pass through `keys` at their times. The curve at key k is nonlinear in the controls,
/// so they are found by a fixed-point (Jacobi) iteration from c = keys: each inner control is
/// turned by the rotation that remains from the curve at t_k to key k, taken 1.5 times (the
/// weight of c_k at t_k is 4/6), c_k ← (q_k q̄(t_k))^1.5 c_k, the curve evaluated by
/// RotationTrack itself, until every key is met within kBsplineThroughTolerance rad (the first
/// and last key always are, as with plain bspline). Throws PreconditionError when it does not
/// get there in kBsplineThroughIterations steps (keys that turn by close to 180° a step); the
/// caller reports that as an input error.
inline constexpr double kBsplineThroughTolerance = 1e-12;
inline constexpr int kBsplineThroughIterations = 200;
std::vector<RotationKey> bspline_controls_through(const std::vector<RotationKey>& keys);

}  // namespace quatcam::anim
