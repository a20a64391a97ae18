#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "document/values.h"
#include "image/color.h"
#include "math/quaternion.h"
#include "math/rotation.h"

namespace quatcam::document {
namespace {

constexpr double kDegToRad = std::numbers::pi / 180.0;

std::string join_keys(const std::vector<std::string>& keys) {
  std::string out;
  for (const std::string& k : keys) out += (out.empty() ? "'" : ", '") + k + "'";
  return out;
}

[[noreturn]] void mixed(const Map& map) {
  map.self().fail(fmt::format(
      "orientation has keys {} that belong to no single notation; use one of {{w, x, y, z}}, "
      "{{wxyz}}, {{xyzw}}, {{axis, angle_deg|angle_rad}}, {{euler_deg|euler_rad, order}}, "
      "{{look_at, up}}, {{matrix}}",
      join_keys(map.keys())));
}

/// True when the map's keys are exactly `required` plus any of `optional`.
bool keys_are(const Map& map, std::initializer_list<std::string_view> required,
              std::initializer_list<std::string_view> optional = {}) {
  for (std::string_view k : required)
    if (!map.has(k)) return false;
  for (const std::string& k : map.keys()) {
    bool ok = false;
    for (std::string_view r : required) ok = ok || r == k;
    for (std::string_view o : optional) ok = ok || o == k;
    if (!ok) return false;
  }
  return true;
}

Eigen::Quaterniond unit(const Eigen::Quaterniond& q, const Value& where) {
  return math::normalized_within(q, math::kInputUnitTolerance, where.loc(), where.normalisations());
}

Eigen::Quaterniond parse_look_at(const Map& map, const Eigen::Vector3d& position) {
  const Value target_value = map.get("look_at");
  const Eigen::Vector3d target = target_value.as_vec3("look_at");
  Eigen::Vector3d up = Eigen::Vector3d::UnitY();
  std::optional<Value> up_value = map.find("up");
  if (up_value) up = up_value->as_vec3("up");
  const Eigen::Vector3d view = target - position;
  // 1e-9 m: closer than any meaningful scene distance, far above rounding of typed values.
  if (view.norm() < 1e-9) {
    target_value.fail(fmt::format("look_at target [{}, {}, {}] equals the position; expected a "
                                  "point away from it",
                                  target.x(), target.y(), target.z()));
  }
  if (up.norm() < 1e-12) (up_value ? *up_value : target_value).fail("up must not be zero");
  // sin of the angle between up and the view below 1e-6: the image's up is undetermined.
  if (view.normalized().cross(up.normalized()).norm() < 1e-6) {
    (up_value ? *up_value : target_value)
        .fail(fmt::format("up [{}, {}, {}] is parallel to the view direction [{}, {}, {}]; "
                          "expected an up vector across the view",
                          up.x(), up.y(), up.z(), view.x(), view.y(), view.z()));
  }
  return math::look_at(position, target, up);
}

Eigen::Quaterniond parse_matrix(const Value& value) {
  const std::vector<Value> rows = value.as_sequence("matrix");
  if (rows.size() != 3) value.fail(fmt::format("expected 3 rows of 3 numbers for matrix, got {}", value.describe()));
  Eigen::Matrix3d m;
  for (int r = 0; r < 3; ++r) {
    const std::vector<double> row = rows[static_cast<std::size_t>(r)].as_doubles(3, "a matrix row");
    for (int c = 0; c < 3; ++c) m(r, c) = row[static_cast<std::size_t>(c)];
  }
  return math::rotation_within(m, math::kInputUnitTolerance, value.loc(), "matrix", value.normalisations());
}

}  // namespace

Eigen::Quaterniond parse_orientation(const Value& value, const Eigen::Vector3d& position) {
  // The keys of every notation; which ones appear together decides the notation.
  const Map map(value, "orientation",
                {"w", "x", "y", "z", "wxyz", "xyzw", "axis", "angle_deg", "angle_rad",
                 "euler_deg", "euler_rad", "order", "look_at", "up", "matrix"});
  if (map.keys().empty()) value.fail("orientation is empty; expected one notation, e.g. {w: 1, x: 0, y: 0, z: 0}");

  if (keys_are(map, {"w", "x", "y", "z"})) {
    const Eigen::Quaterniond q = math::from_wxyz(
        map.get("w").as_double("w"), map.get("x").as_double("x"), map.get("y").as_double("y"),
        map.get("z").as_double("z"));
    return unit(q, value);
  }
  if (map.has("w") || map.has("x") || map.has("y") || map.has("z")) {
    if (keys_are(map, {}, {"w", "x", "y", "z"})) {
      value.fail(fmt::format("orientation by parts needs all of w, x, y, z; got {}", join_keys(map.keys())));
    }
    mixed(map);
  }
  if (keys_are(map, {"wxyz"})) {
    const Value v = map.get("wxyz");
    const std::vector<double> q = v.as_doubles(4, "wxyz");
    return unit(math::from_wxyz(q[0], q[1], q[2], q[3]), v);
  }
  if (keys_are(map, {"xyzw"})) {
    const Value v = map.get("xyzw");
    const std::vector<double> q = v.as_doubles(4, "xyzw");
    return unit(math::from_xyzw(q[0], q[1], q[2], q[3]), v);
  }
  if (map.has("axis")) {
    const bool deg = map.has("angle_deg");
    if (!(keys_are(map, {"axis", "angle_deg"}) || keys_are(map, {"axis", "angle_rad"}))) {
      if (!map.has("angle_deg") && !map.has("angle_rad")) value.fail("axis needs angle_deg or angle_rad");
      mixed(map);
    }
    const Value axis_value = map.get("axis");
    const Eigen::Vector3d axis = axis_value.as_vec3("axis");
    if (axis.norm() < 1e-12) axis_value.fail("axis [0, 0, 0] has no direction; expected a non-zero vector");
    const double angle = deg ? map.get("angle_deg").as_double("angle_deg") * kDegToRad
                             : map.get("angle_rad").as_double("angle_rad");
    return math::from_axis_angle(axis, angle);
  }
  if (map.has("angle_deg") || map.has("angle_rad")) value.fail("an angle needs an axis");
  if (map.has("euler_deg") || map.has("euler_rad")) {
    const bool deg = map.has("euler_deg");
    if (!(keys_are(map, {"euler_deg", "order"}) || keys_are(map, {"euler_rad", "order"}))) {
      if (!map.has("order")) {
        value.fail("Euler angles need an explicit order, e.g. order: ZYX (intrinsic, upper case) "
                   "or xyz (extrinsic, lower case)");
      }
      mixed(map);
    }
    const Value order_value = map.get("order");
    const std::string order = order_value.as_string("order");
    const auto sequence = math::parse_euler_sequence(order);
    if (!sequence) {
      order_value.fail(fmt::format("Euler order '{}' is not a sequence; expected three axis letters "
                                   "as in SciPy: upper case intrinsic (ZYX, XYZ, ZXZ, …) or lower "
                                   "case extrinsic (xyz, zyx, …), no axis twice in a row",
                                   order));
    }
    const Value angles_value = map.get(deg ? "euler_deg" : "euler_rad");
    Eigen::Vector3d angles = angles_value.as_vec3(deg ? "euler_deg" : "euler_rad");
    if (deg) angles *= kDegToRad;
    return math::from_euler(*sequence, angles);
  }
  if (map.has("order")) value.fail("order needs euler_deg or euler_rad");
  if (map.has("look_at")) {
    if (!keys_are(map, {"look_at"}, {"up"})) mixed(map);
    return parse_look_at(map, position);
  }
  if (map.has("up")) value.fail("up needs look_at");
  if (keys_are(map, {"matrix"})) return parse_matrix(map.get("matrix"));
  mixed(map);
}

Eigen::Vector3f parse_color(const Value& value, std::string_view what) {
  if (value.is_null()) {
    value.fail(fmt::format("expected a colour for {}, got nothing (in YAML, quote '#rrggbb': an "
                           "unquoted # starts a comment)",
                           what));
  }
  Eigen::Vector3f srgb;
  if (value.is_scalar()) {
    const std::string text = value.as_string(what);
    const std::optional<Eigen::Vector3f> hex = image::parse_hex_srgb(text);
    if (!hex) value.fail(fmt::format("expected a colour '#rrggbb' or [r, g, b] for {}, got '{}'", what, quote_excerpt(text)));
    srgb = *hex;
  } else {
    const std::vector<double> rgb = value.as_doubles(3, what);
    for (int c = 0; c < 3; ++c) {
      const double v = rgb[static_cast<std::size_t>(c)];
      if (v < 0.0 || v > 1.0) {
        value.fail(fmt::format("colour component {} of {} is outside 0…1", v, what));
      }
      srgb[c] = static_cast<float>(v);
    }
  }
  return image::srgb_to_linear(srgb);
}

}  // namespace quatcam::document
