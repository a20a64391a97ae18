#pragma once
// Parsers for the value types of scene files, shared by the sections of the document.

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "document/yaml_reader.h"

namespace quatcam::document {

/// Every `orientation` notation of CONVENTIONS.md: {w,x,y,z}, {wxyz: […]}, {xyzw: […]},
/// {axis, angle_deg | angle_rad}, {euler_deg | euler_rad, order}, {look_at, up}, {matrix}.
/// `position` is where the oriented thing is (for look_at). Returns a unit quaternion.
/// Input rule (CONVENTIONS): a quaternion within math::kInputUnitTolerance of unit norm is
/// normalised, a matrix within it of orthonormal projected to the nearest rotation, each noted
/// in value.normalisations(); farther off is an InputError at the value naming it and its norm.
Eigen::Quaterniond parse_orientation(const Value& value, const Eigen::Vector3d& position);

/// '#rrggbb' or [r, g, b] in 0…1, sRGB; returns LINEAR RGB.
Eigen::Vector3f parse_color(const Value& value, std::string_view what);

}  // namespace quatcam::document
