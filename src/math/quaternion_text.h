#pragma once
// Reading quaternions, numbers and matrices from text: the notations of ../shared/CONVENTIONS.md
// plus the course's written form. Pure string parsing, no I/O. Every error is an InputError whose
// SourceLoc column points at the offending character (1-based, counted from origin.column, or
// from 1 when origin has none) and whose message quotes the text, says what was expected and
// repeats the column, e.g. "cannot read quaternion '0.5+x': expected a number, or i, j, k after
// a sign (column 5)".
//
// Quaternion notations (spaces allowed between tokens):
//   0.7071+0.7071k, 1 - 2i + 3j + 0.5*k, -i   written form w + xi + yj + zk (any order, each part
//                                             at most once, a bare i means 1i)
//   wxyz:[w, x, y, z]   wxyz(w, x, y, z)      explicit order (commas or spaces between numbers)
//   xyzw:[x, y, z, w]   xyzw(x, y, z, w)      ROS / glTF order
//   {w: 1, x: 0, y: 0, z: 0}                  named parts, any order, all four (JSON-style quoted
//                                             keys too, so `quatcam quat --json` output reads back)
//   {wxyz: [..]}  {xyzw: [..]}                explicit order in braces
//   {axis: [ux, uy, uz], angle_deg: 90}       or angle_rad; the axis need not be unit, not zero
//   {euler_deg: [a, b, c], order: ZYX}        or euler_rad; SciPy's names (ZYX intrinsic, zyx extrinsic)
//   {matrix: [[r00, r01, r02], [..], [..]]}   rows of a rotation matrix (orthonormal to 1e-3, det +1;
//                                             projected to the nearest rotation, CONVENTIONS)
// The first four give the quaternion as written (no normalisation: algebra such as `quat mul`
// works on the numbers given; callers that need a rotation apply normalized_within with
// kInputUnitTolerance); axis–angle, Euler and matrix give a unit quaternion.
// Eigen stores the result as coeffs() = (x, y, z, w).

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string_view>

#include "base/error.h"
#include "math/rotation.h"

namespace quatcam::math {

/// Parses a quaternion in any notation listed above. The whole text must be one quaternion
/// (surrounding spaces allowed). Throws InputError (see the file comment for its location and
/// message) for anything else: a malformed number, an unknown key, a part given twice, a missing
/// part, a zero axis, an unknown Euler order, a matrix that is not a rotation, trailing text.
Eigen::Quaterniond parse_quaternion(std::string_view text, const SourceLoc& origin = {});

/// Parses one finite decimal number: optional sign, digits with an optional point, optional
/// exponent ("-1.5e-3"); surrounding spaces allowed; no inf, nan, hex or trailing text.
/// Throws InputError for anything else or for a value out of double's range.
double parse_number(std::string_view text, const SourceLoc& origin = {});

/// Parses SciPy's Euler-sequence names ("ZYX" intrinsic, "zyx" extrinsic, see
/// parse_euler_sequence). Throws InputError naming the accepted forms otherwise.
EulerSequence parse_euler_order(std::string_view text, const SourceLoc& origin = {});

/// Parses a 3×3 matrix given as rows, "[[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]]"
/// (commas or spaces between numbers). Any matrix is accepted; whether it is a rotation is the
/// caller's check (is_rotation_matrix). Throws InputError for malformed text or a wrong shape.
Eigen::Matrix3d parse_matrix3(std::string_view text, const SourceLoc& origin = {});

}  // namespace quatcam::math
