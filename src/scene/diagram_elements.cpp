// `diagrams:` of a scene file: figure-level elements expanded into diagram objects and labels.
// Every coordinate written here comes from diagram/figure_geometry.h (the math module); the element's
// own parameters are the only numbers a figure file holds.

#include "scene/detail/diagram_elements.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "diagram/figure_geometry.h"
#include "document/values.h"
#include "document/yaml_reader.h"
#include "math/quaternion.h"
#include "math/rotation.h"

namespace quatcam::scene::detail {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
constexpr double kDegToRad = kPi / 180.0;

// The course's colour code (sRGB), the same in every figure: world/body axes x red, y green,
// z blue (as diagram.h's triad); the vectors of a rotation each their own hue.
constexpr const char* kAxisColor[3] = {"#d62728", "#2ca02c", "#1f77b4"};
constexpr const char* kAxisColorU = "#6a3d9a";      // u, the rotation axis: purple
constexpr const char* kColorV = "#ff7f0e";          // v: orange
constexpr const char* kColorVRot = "#e7298a";       // v_rot: magenta
constexpr const char* kColorParallel = "#9e7fc2";   // v∥ (along u): light purple
constexpr const char* kColorPerp = "#b35806";       // v⊥ (part of v): dark orange
constexpr const char* kColorCross = "#1b9e9e";      // u × v: teal
constexpr const char* kColorGuide = "#8c8c8c";      // circles, construction lines: grey
constexpr const char* kColorAngle = "#333333";      // angle arcs: near black
constexpr const char* kColorBody = "#c9c9c9";       // bodies: light grey
constexpr const char* kColorSphere = "#b8c4d6";     // unit spheres: pale blue-grey
constexpr const char* kMethodColor[3] = {"#e7298a", "#ff7f0e", "#6a3d9a"};  // slerp, nlerp, euler
constexpr const char* kMethodName[3] = {"slerp", "nlerp", "Euler lerp"};

YAML::Node vec(const Vector3d& v) {
  YAML::Node n(YAML::NodeType::Sequence);
  n.SetStyle(YAML::EmitterStyle::Flow);
  for (int i = 0; i < 3; ++i) n.push_back(v[i]);
  return n;
}

/// `{wxyz: [w, x, y, z]}` — the explicit order of CONVENTIONS.
YAML::Node orientation_node(const Quaterniond& q) {
  YAML::Node n;
  YAML::Node parts(YAML::NodeType::Sequence);
  parts.push_back(q.w());
  parts.push_back(q.x());
  parts.push_back(q.y());
  parts.push_back(q.z());
  n["wxyz"] = parts;
  return n;
}

YAML::Node points_node(const std::vector<Vector3d>& points) {
  YAML::Node n(YAML::NodeType::Sequence);
  for (const Vector3d& p : points) n.push_back(vec(p));
  return n;
}

YAML::Node material(const char* color, double opacity = 1.0) {
  YAML::Node m;
  m["color"] = color;
  m["roughness"] = 0.6;
  if (opacity < 1.0) m["opacity"] = opacity;
  return m;
}

/// `#rrggbb` mixed with white in sRGB: share 1 gives the colour, 0 white.
std::string towards_white(const char* hex, double share) {
  const unsigned long rgb = std::stoul(std::string(hex + 1), nullptr, 16);
  const auto mix = [&](int shift) {
    const double c = static_cast<double>((rgb >> shift) & 0xffu);
    return static_cast<int>(std::lround(255.0 - share * (255.0 - c)));
  };
  return fmt::format("#{:02x}{:02x}{:02x}", mix(16), mix(8), mix(0));
}

/// A label of an object (`label:`), at its shape's default anchor unless `at` is given.
/// Built as L("text").anchor_("middle").dx(8)...
struct LabelArgs {
  explicit LabelArgs(std::string t) : text(std::move(t)) {}
  LabelArgs& at_(const Vector3d& p) { at = p; return *this; }
  LabelArgs& anchor_(std::string a) { anchor = std::move(a); return *this; }
  LabelArgs& dx(double x) { offset_x = x; return *this; }
  LabelArgs& dy(double y) { offset_y = y; return *this; }
  LabelArgs& align_(std::string a) { align = std::move(a); return *this; }
  LabelArgs& size_(double s) { size = s; return *this; }
  LabelArgs& color_(const char* c) { color = c; return *this; }
  std::string text;
  std::optional<Vector3d> at;  ///< object frame (world for world labels)
  std::string anchor;          ///< a named anchor (start, middle, end) instead of `at`
  double offset_x = 0.0, offset_y = 0.0;
  std::string align;            ///< empty: the default (center)
  double size = 0.0;            ///< 0: the default
  const char* color = nullptr;  ///< nullptr: the default (black)
};
using L = LabelArgs;

YAML::Node label_node(const LabelArgs& a) {
  YAML::Node n;
  n["text"] = a.text;
  if (a.at) n["at"] = vec(*a.at);
  else if (!a.anchor.empty()) n["at"] = a.anchor;
  if (a.offset_x != 0.0 || a.offset_y != 0.0) {
    YAML::Node o(YAML::NodeType::Sequence);
    o.SetStyle(YAML::EmitterStyle::Flow);
    o.push_back(a.offset_x);
    o.push_back(a.offset_y);
    n["offset"] = o;
  }
  if (!a.align.empty()) n["align"] = a.align;
  if (a.size > 0.0) n["size"] = a.size;
  if (a.color) n["color"] = a.color;
  return n;
}

/// The generated objects and world labels of one document.
struct Output {
  YAML::Node objects{YAML::NodeType::Sequence};
  YAML::Node labels{YAML::NodeType::Sequence};
  std::string prefix;  ///< "rodrigues0" for the first element
  /// The scene camera's world_from_camera (OpenGL frame) when the file gives a fixed position
  /// and orientation: labels are then placed clear of the geometry as it lands on screen.
  std::optional<math::Pose> view;
};

/// The screen direction (x right, y up, unit) of the world direction d at world point p as the
/// perspective camera out.view sees it: the image of p + εd minus that of p. nullopt without a
/// view, for a point at or behind the camera, or for a d along the line of sight.
std::optional<Eigen::Vector2d> screen_dir(const Output& out, const Vector3d& p, const Vector3d& d) {
  if (!out.view || d.norm() == 0.0) return std::nullopt;
  const Quaterniond camera_from_world = out.view->rotation.conjugate();
  const auto image = [&](const Vector3d& x) -> std::optional<Eigen::Vector2d> {
    const Vector3d c = math::rotate(camera_from_world, x - out.view->translation);
    if (!(c.z() < 0.0)) return std::nullopt;  // OpenGL: the camera looks along −z
    return Eigen::Vector2d(c.x() / -c.z(), c.y() / -c.z());
  };
  const auto a = image(p), b = image(p + 1e-3 * d.normalized());
  if (!a || !b) return std::nullopt;
  const Eigen::Vector2d s = *b - *a;
  if (s.norm() < 1e-9) return std::nullopt;
  return Eigen::Vector2d(s.normalized());
}

/// Puts a label `gap_px` from its point in screen direction s (x right, y up, unit), aligned so
/// its whole box lies on that side: to the right of the point for s = (1, 0) (align left),
/// above it for s = (0, 1) (align bottom), the nearest of the eight directions.
LabelArgs outward(LabelArgs a, const Eigen::Vector2d& s, double gap_px) {
  static constexpr const char* kAlign[8] = {"left", "bottom_left", "bottom", "bottom_right",
                                            "right", "top_right", "top", "top_left"};
  const double sector = std::round(std::atan2(s.y(), s.x()) / (kPi / 4.0));
  const int i = (static_cast<int>(sector) % 8 + 8) % 8;
  a.align = kAlign[i];
  a.offset_x = gap_px * s.x();
  a.offset_y = gap_px * s.y();
  return a;
}

/// A label at world point p pushed outward along world direction d: on screen when out.view
/// is known, else centred at p + reach d/|d| (a view-independent fallback). `at` is written
/// relative to `frame_origin`, the labelled object's position.
LabelArgs beyond(const Output& out, LabelArgs a, const Vector3d& p, const Vector3d& d, double gap_px, double reach,
                 const Vector3d& frame_origin = Vector3d::Zero()) {
  if (const auto s = screen_dir(out, p, d)) return outward(std::move(a.at_(p - frame_origin)), *s, gap_px);
  return std::move(a.at_(p + reach * d.normalized() - frame_origin));
}

/// A label at the head of an arrow that ends on a circle (outward `radial` there, circle
/// `tangent`): along the bisector of the arrow's screen direction and the circle's outward
/// screen normal, so it clears both the head and the circle's line.
LabelArgs beyond_on_circle(const Output& out, LabelArgs a, const Vector3d& p, const Vector3d& along,
                           const Vector3d& radial, const Vector3d& tangent, double gap_px, double reach) {
  const auto s = screen_dir(out, p, along), r = screen_dir(out, p, radial), t = screen_dir(out, p, tangent);
  if (s && r && t) {
    Eigen::Vector2d n(-t->y(), t->x());
    if (n.dot(*r) < 0.0) n = -n;
    if ((*s + n).norm() > 1e-6) return outward(std::move(a.at_(p)), (*s + n).normalized(), gap_px);
  }
  return beyond(out, std::move(a), p, along.normalized() + radial.normalized(), gap_px, reach);
}

/// A label beside the middle of the segment a–b, on the side of world direction `side`
/// (perpendicular to the segment on screen), clear of the segment by gap_px.
LabelArgs beside(const Output& out, LabelArgs a, const Vector3d& from, const Vector3d& to, const Vector3d& side,
                 double gap_px, double reach) {
  const Vector3d mid = 0.5 * (from + to);
  const auto along = screen_dir(out, mid, to - from), toward = screen_dir(out, mid, side);
  if (along && toward) {
    Eigen::Vector2d n(-along->y(), along->x());
    if (n.dot(*toward) < 0.0) n = -n;
    return outward(std::move(a.at_(mid)), n, gap_px);
  }
  return std::move(a.at_(mid + reach * side.normalized()));
}

/// Appends an object `prefix.part` with shape `key: shape`.
YAML::Node add(Output& out, const std::string& part, const char* key, const YAML::Node& shape,
               const YAML::Node& mat) {
  YAML::Node o;
  o["name"] = fmt::format("{}.{}", out.prefix, part);
  o[key] = shape;
  o["material"] = mat;
  out.objects.push_back(o);
  return out.objects[out.objects.size() - 1];
}

YAML::Node arrow(const Vector3d& from, const Vector3d& to, double shaft_radius = 0.0) {
  YAML::Node a;
  a["from"] = vec(from);
  a["to"] = vec(to);
  if (shaft_radius > 0.0) {
    a["shaft_radius"] = shaft_radius;
    a["head_radius"] = 2.8 * shaft_radius;
    a["head_length"] = 8.0 * shaft_radius;
  }
  return a;
}

YAML::Node tube(const std::vector<Vector3d>& points, double radius, bool closed) {
  YAML::Node t;
  t["points"] = points_node(points);
  t["radius"] = radius;
  if (closed) t["closed"] = true;
  return t;
}

/// A dashed segment a–b: `dashes` short tubes, each 60 % of its share.
void dashed(Output& out, const std::string& part, const Vector3d& a, const Vector3d& b, int dashes,
            double radius, const char* color) {
  for (int i = 0; i < dashes; ++i) {
    const double s0 = static_cast<double>(i) / dashes, s1 = (i + 0.6) / dashes;
    add(out, fmt::format("{}{}", part, i), "tube", tube({a + s0 * (b - a), a + s1 * (b - a)}, radius, false),
        material(color));
  }
}

void add_world_label(Output& out, const LabelArgs& a) { out.labels.push_back(label_node(a)); }

/// An angle in degrees or radians: `angle_deg` or `angle_rad` (exactly one).
double angle_of(const Map& map, const char* deg_key, const char* rad_key, const char* what) {
  const bool deg = map.has(deg_key), rad = map.has(rad_key);
  if (deg == rad) {
    map.self().fail(fmt::format("{} needs exactly one of {} and {}", what, deg_key, rad_key));
  }
  return deg ? map.get(deg_key).as_double(deg_key) * kDegToRad : map.get(rad_key).as_double(rad_key);
}

Vector3d nonzero_vec3(const Value& v, const char* what) {
  const Vector3d x = v.as_vec3(what);
  if (x.norm() == 0.0) v.fail(fmt::format("{} must not be zero", what));
  return x;
}

double positive(const Value& v, const char* what) {
  const double x = v.as_double(what);
  if (!(x > 0.0)) v.fail(fmt::format("{} {} must be positive", what, x));
  return x;
}

bool flag(const Map& map, const char* key, bool fallback) {
  auto v = map.find(key);
  return v ? v->as_bool(key) : fallback;
}

std::string fixed(double x, int digits) {
  std::string s = fmt::format("{:.{}f}", x, digits);
  if (s == fmt::format("-{:.{}f}", 0.0, digits)) s.erase(0, 1);  // no "-0.00"
  return s;
}

std::string vec_text(const Vector3d& v, int digits) {
  return fmt::format("({}, {}, {})", fixed(v.x(), digits), fixed(v.y(), digits), fixed(v.z(), digits));
}

// ---- rodrigues ---------------------------------------------------------------------------------

void expand_rodrigues(const Value& value, Output& out) {
  const Map map(value, "rodrigues", {"axis", "v", "angle_deg", "angle_rad", "labels"});
  const Value axis_value = map.require("axis");
  const Vector3d axis = nonzero_vec3(axis_value, "axis");
  const Value v_value = map.require("v");
  const Vector3d v = v_value.as_vec3("v");
  const double theta = angle_of(map, "angle_deg", "angle_rad", "rodrigues");
  const Vector3d u = axis.normalized();
  if ((v - u.dot(v) * u).norm() <= 1e-9 * v.norm() || v.norm() == 0.0) {
    v_value.fail("v is zero or parallel to the axis: it does not turn, and there is no circle to draw");
  }
  const bool labels = flag(map, "labels", true);
  const RodriguesFigure f = rodrigues_figure(axis, v, theta);
  const double len = v.norm();
  const double shaft = 0.012 * len;

  auto labelled = [&](YAML::Node object, LabelArgs a) {
    if (labels) object["label"] = label_node(a);
  };
  // Labels sit clear of the geometry on screen: an arrow's name beyond its head along the
  // arrow as seen, a part's name beside the middle of its segment, away from the rest.
  constexpr double kGap = 9.0;
  const double reach = 0.12 * len;
  // The axis, through the origin, a little beyond the circle's centre.
  const double axis_len = std::max(1.3 * len, std::abs(f.unit_axis.dot(v)) + 0.45 * len);
  const Vector3d axis_tip = axis_len * f.unit_axis;
  labelled(add(out, "u", "arrow", arrow(Vector3d::Zero(), axis_tip, shaft), material(kAxisColorU)),
           beyond(out, L("u"), axis_tip, f.unit_axis, kGap, reach));
  // The circle the tip of v sweeps, centred at v∥ in the plane perpendicular to u.
  std::vector<Vector3d> circle = arc_points(f.v_parallel, f.unit_axis, f.v_perp, 2.0 * kPi, 96);
  circle.pop_back();  // the last point is the first again; the tube is closed
  add(out, "circle", "tube", tube(circle, 0.4 * shaft, true), material(kColorGuide));
  // The middle of the turn (v⊥ turned by θ/2): the wedge between v and v_rot.
  const Vector3d half_turn = math::rodrigues_rotate(f.unit_axis, 0.5 * f.angle_rad, f.v_perp).normalized();
  // v∥ along u, v⊥ from the centre to the tip of v, u × v from the centre.
  const double thin = 0.75 * shaft;
  if (f.v_parallel.norm() > 0.05 * len) {
    // Beside the axis segment, on the side away from the wedge of v and v_rot.
    labelled(add(out, "v_parallel", "arrow", arrow(Vector3d::Zero(), f.v_parallel, thin), material(kColorParallel)),
             beside(out, L("v_{∥}"), Vector3d::Zero(), f.v_parallel, -half_turn, kGap, reach));
  }
  // Beside v⊥, on the side away from the θ arc (which turns towards u × v).
  labelled(add(out, "v_perp", "arrow", arrow(f.v_parallel, f.v, thin), material(kColorPerp)),
           beside(out, L("v_{⊥}"), f.v_parallel, f.v, -f.u_cross_v, kGap, reach));
  const Vector3d cross_tip = f.v_parallel + f.u_cross_v;
  labelled(add(out, "u_cross_v", "arrow", arrow(f.v_parallel, cross_tip, thin), material(kColorCross)),
           beyond_on_circle(out, L("u × v"), cross_tip, f.u_cross_v, f.u_cross_v, f.unit_axis.cross(f.u_cross_v), kGap, reach));
  // v⊥ turned by θ: the rotated perpendicular part, dashed.
  dashed(out, "v_perp_rot", f.v_parallel, f.v_rot, 7, 0.35 * shaft, kColorGuide);
  // v and v_rot from the origin.
  labelled(add(out, "v", "arrow", arrow(Vector3d::Zero(), f.v, shaft), material(kColorV)),
           beyond_on_circle(out, L("v"), f.v, f.v, f.v_perp, f.u_cross_v, kGap, reach));
  labelled(add(out, "v_rot", "arrow", arrow(Vector3d::Zero(), f.v_rot, shaft), material(kColorVRot)),
           beyond_on_circle(out, L("v_{rot}"), f.v_rot, f.v_rot, f.v_perp_rot, f.unit_axis.cross(f.v_perp_rot), kGap, reach));
  // θ: from v⊥ to the turned v⊥ about u, at the circle's centre.
  const double arc_radius = 0.42 * f.circle_radius;
  YAML::Node arc;
  arc["axis"] = vec(f.unit_axis);
  arc["from"] = vec(f.v_perp.normalized());
  arc["angle_rad"] = f.angle_rad;
  arc["radius"] = arc_radius;
  arc["tube_radius"] = 0.5 * shaft;
  arc["head_radius"] = 1.6 * shaft;
  arc["head_length"] = 4.5 * shaft;
  YAML::Node arc_object = add(out, "theta", "arc", arc, material(kColorAngle));
  arc_object["position"] = vec(f.v_parallel);
  // Outside the arc, where it is farthest on screen from the axis line (the axis crosses the
  // arc's middle when the wedge faces the viewer); its middle without a view.
  double label_turn = 0.5;
  if (const auto axis_dir = screen_dir(out, f.v_parallel, f.unit_axis)) {
    double best = -1.0;
    for (double fraction : {0.5, 0.3, 0.7, 0.2, 0.8}) {
      // Not along u × v (a quarter turn), which crosses the arc there.
      if (std::abs(std::abs(fraction * f.angle_rad) - 0.5 * kPi) < 0.35) continue;
      const Vector3d r = math::rodrigues_rotate(f.unit_axis, fraction * f.angle_rad, f.v_perp).normalized();
      const auto side = screen_dir(out, f.v_parallel, r);
      if (!side) continue;
      // |sin| of the screen angle between the axis and the way to the label: 1 is clear of it.
      const double clear = std::abs(axis_dir->x() * side->y() - axis_dir->y() * side->x());
      if (clear > best + 0.15) {
        best = clear;
        label_turn = fraction;
      }
    }
  }
  const Vector3d label_dir = math::rodrigues_rotate(f.unit_axis, label_turn * f.angle_rad, f.v_perp).normalized();
  labelled(arc_object, beyond(out, L("θ").size_(22), f.v_parallel + arc_radius * label_dir, label_dir, 5.0,
                              0.25 * f.circle_radius, f.v_parallel));
}

// ---- gimbal ------------------------------------------------------------------------------------

/// The orientation taking a torus (in the XZ plane, about +Y) to the plane normal to local axis n.
Quaterniond torus_to_axis(int n) {
  if (n == 0) return math::from_axis_angle(Vector3d::UnitZ(), -kPi / 2);  // +Y -> +X
  if (n == 2) return math::from_axis_angle(Vector3d::UnitX(), kPi / 2);   // +Y -> +Z
  return Quaterniond::Identity();
}

void expand_gimbal(const Value& value, Output& out) {
  const Map map(value, "gimbal", {"order", "angles_deg", "angles_rad", "radius", "names", "body", "labels"});
  const std::string order = map.has("order") ? map.get("order").as_string("order") : "ZYX";
  const auto seq = math::parse_euler_sequence(order);
  if (!seq) {
    map.get("order").fail(fmt::format("'{}' is not an Euler sequence; expected three of x, y, z, all "
                                      "upper case (intrinsic, e.g. ZYX) or all lower case (extrinsic)",
                                      order));
  }
  const bool deg = map.has("angles_deg");
  if (deg == map.has("angles_rad")) value.fail("gimbal needs exactly one of angles_deg and angles_rad");
  const Vector3d angles = deg ? Vector3d(map.get("angles_deg").as_vec3("angles_deg") * kDegToRad)
                              : map.get("angles_rad").as_vec3("angles_rad");
  const double radius = map.has("radius") ? positive(map.get("radius"), "radius") : 1.0;
  std::vector<std::string> names;
  if (auto n = map.find("names")) {
    const std::vector<Value> items = n->as_sequence("names");
    if (items.size() != 3) n->fail(fmt::format("names has {} entries; expected 3 (outer, middle, inner ring)", items.size()));
    for (const Value& item : items) names.push_back(item.as_string("name"));
  }
  const bool labels = flag(map, "labels", true);
  const GimbalFigure g = gimbal_figure(*seq, angles);
  constexpr const char* kLetters = "XYZ";
  const double ring_radius[3] = {radius, 0.82 * radius, 0.64 * radius};
  const double tube_radius = 0.028 * radius;
  // The fixed mount of the outer ring: two stubs along its pivot beyond the ring.
  const Vector3d& outer = g.rings[0].pivot_world;
  for (int s : {-1, 1}) {
    add(out, fmt::format("mount{}", s > 0 ? "+" : "-"), "cylinder",
        [&] {
          YAML::Node c;
          c["from"] = vec(s * ring_radius[0] * outer);
          c["to"] = vec(s * 1.22 * radius * outer);
          c["radius"] = 0.035 * radius;
          return c;
        }(),
        material("#555555"));
  }
  for (std::size_t i = 0; i < 3; ++i) {
    const GimbalRing& ring = g.rings[i];
    const char* color = kAxisColor[ring.pivot_axis];
    YAML::Node torus;
    torus["radius"] = ring_radius[i];
    torus["tube_radius"] = tube_radius;
    YAML::Node object = add(out, fmt::format("ring{}", i), "torus", torus, material(color));
    object["orientation"] = orientation_node(ring.world_from_ring * torus_to_axis(ring.normal_axis));
    // The pins it turns on: from this ring out to its carrier (the mount for the outer ring).
    if (i > 0) {
      for (int s : {-1, 1}) {
        YAML::Node c;
        c["from"] = vec(s * ring_radius[i] * ring.pivot_world);
        c["to"] = vec(s * ring_radius[i - 1] * ring.pivot_world);
        c["radius"] = 0.022 * radius;
        add(out, fmt::format("pin{}{}", i, s > 0 ? "+" : "-"), "cylinder", c, material("#555555"));
      }
    }
    // Its pivot axis through the centre, thin, in the ring's colour, with its name.
    const double reach = ring_radius[i] + (0.55 - 0.12 * static_cast<double>(i)) * radius;
    YAML::Node axis_object = add(out, fmt::format("axis{}", i), "arrow",
                                 arrow(-0.25 * radius * ring.pivot_world, reach * ring.pivot_world, 0.011 * radius),
                                 material(color));
    if (labels) {
      const std::string name = names.empty() ? std::string(1, kLetters[ring.pivot_axis]) : names[i];
      const double angle_deg = ring.angle_rad / kDegToRad;
      LabelArgs label = L(fmt::format("{} {}°", name, fixed(angle_deg, 0))).dx(8).dy(8 + 14.0 * static_cast<double>(i)).align_("bottom_left").color_(color);
      // Seen from a fixed camera: beyond the arrow's head along the axis as it lands on screen.
      const Vector3d tip = reach * ring.pivot_world;
      if (const auto s = screen_dir(out, tip, ring.pivot_world)) label = outward(label.at_(tip), *s, 8.0);
      axis_object["label"] = label_node(label);
    }
  }
  if (flag(map, "body", true)) {
    // A flat body on the inner ring, nose along its local x: the attitude the angles give.
    YAML::Node body;
    body["name"] = fmt::format("{}.body", out.prefix);
    body["primitive"] = "cube";
    body["scale"] = vec(Vector3d(0.62, 0.34, 0.07) * radius);
    body["orientation"] = orientation_node(g.attitude.normalized());
    body["material"] = material(kColorBody);
    out.objects.push_back(body);
    YAML::Node nose = add(out, "nose", "arrow",
                          arrow(Vector3d::Zero(), 0.5 * radius * math::rotate(g.attitude.normalized(), Vector3d::UnitX()),
                                0.014 * radius),
                          material("#444444"));
    (void)nose;
  }
  if (labels && g.locked) {
    // Said by the math, not typed: the outer and inner pivots are parallel here.
    add_world_label(out, L("outer ∥ inner axis: gimbal lock").at_(-1.1 * radius * outer).dy(-30).align_("top").color_("#b00020"));
  }
}

// ---- interpolation -----------------------------------------------------------------------------

void expand_interpolation(const Value& value, Output& out) {
  const Map map(value, "interpolation",
                {"from_deg", "to_deg", "order", "methods", "ghosts", "body_axis", "radius", "labels"});
  const Vector3d from = map.require("from_deg").as_vec3("from_deg") * kDegToRad;
  const Vector3d to = map.require("to_deg").as_vec3("to_deg") * kDegToRad;
  const std::string order = map.has("order") ? map.get("order").as_string("order") : "ZYX";
  const auto seq = math::parse_euler_sequence(order);
  if (!seq) map.get("order").fail(fmt::format("'{}' is not an Euler sequence (e.g. ZYX, xyz)", order));
  std::vector<int> methods;
  if (auto m = map.find("methods")) {
    const std::vector<Value> items = m->is_sequence() ? m->as_sequence("methods") : std::vector<Value>{*m};
    for (const Value& item : items) {
      const std::string name = item.as_string("method");
      if (name == "slerp") methods.push_back(0);
      else if (name == "nlerp") methods.push_back(1);
      else if (name == "euler") methods.push_back(2);
      else item.fail(fmt::format("unknown method '{}'{}", name, suggestion(name, {"slerp", "nlerp", "euler"})));
    }
  } else {
    methods = {0, 1, 2};
  }
  int ghosts = 6;
  if (auto v = map.find("ghosts")) {
    ghosts = v->as_int("ghosts");
    if (ghosts < 0 || ghosts > 50) v->fail(fmt::format("ghosts {} is outside 0…50", ghosts));
  }
  Vector3d body_axis = Vector3d::UnitX();
  if (auto v = map.find("body_axis")) body_axis = nonzero_vec3(*v, "body_axis").normalized();
  const double radius = map.has("radius") ? positive(map.get("radius"), "radius") : 1.0;
  const bool labels = flag(map, "labels", true);

  YAML::Node sphere;
  sphere["radius"] = radius;
  add(out, "sphere", "sphere", sphere, material(kColorSphere, 0.18));
  constexpr int kSamples = 96;
  for (int m : methods) {
    const auto method = static_cast<InterpolationMethod>(m);
    const std::string name = fmt::format("{}", std::array{"slerp", "nlerp", "euler"}[static_cast<std::size_t>(m)]);
    std::vector<Quaterniond> path_q;
    for (int k = 0; k <= kSamples; ++k) {
      path_q.push_back(interpolate_orientation(method, *seq, from, to, static_cast<double>(k) / kSamples));
    }
    std::vector<Vector3d> path = sphere_path(path_q, body_axis);
    for (Vector3d& p : path) p *= 1.004 * radius;  // just outside the translucent sphere
    YAML::Node path_object = add(out, name + "_path", "tube", tube(path, 0.012 * radius, false), material(kMethodColor[m]));
    if (labels && methods.size() > 1) {
      path_object["label"] = label_node(L(kMethodName[m]).anchor_("middle").dx(10).dy(-20.0 * m).align_("left").color_(kMethodColor[m]));
    }
    if (ghosts >= 2) {
      // Equal steps of t: where each method puts the body at t = k / (ghosts - 1).
      std::vector<Quaterniond> at_steps;
      for (int k = 0; k < ghosts; ++k) {
        at_steps.push_back(interpolate_orientation(method, *seq, from, to, static_cast<double>(k) / (ghosts - 1)));
      }
      std::vector<Vector3d> marks = sphere_path(at_steps, body_axis);
      for (Vector3d& p : marks) p *= radius;
      YAML::Node points;
      points["points"] = points_node(marks);
      points["radius"] = 0.035 * radius;
      add(out, name + "_steps", "points", points, material(kMethodColor[m]));
      if (methods.size() == 1) {
        // The body itself, ghosted at those steps: a flat box and its body axis.
        YAML::Node poses(YAML::NodeType::Sequence);
        for (const Quaterniond& q : at_steps) {
          YAML::Node p;
          p["position"] = vec(Vector3d::Zero());
          p["orientation"] = orientation_node(q);
          poses.push_back(p);
        }
        YAML::Node ghost;
        ghost["poses"] = poses;
        YAML::Node opacity(YAML::NodeType::Sequence);
        opacity.push_back(0.35);
        opacity.push_back(1.0);
        ghost["opacity"] = opacity;
        YAML::Node body;
        body["name"] = fmt::format("{}.body", out.prefix);
        body["primitive"] = "cube";
        // Longest along the body axis, so the axis reads as the body's nose.
        const Vector3d dims = 0.2 * radius * Vector3d::Ones() + 0.42 * radius * body_axis.cwiseAbs();
        body["scale"] = vec(Vector3d(dims.x(), dims.y() * 0.9, dims.z() * 0.6));
        body["material"] = material(kColorBody);
        body["ghost"] = ghost;
        out.objects.push_back(body);
        // Its body axis at each step, opaque (drawn before the translucent sphere, so none is
        // hidden behind its surface), from pale to the method's full colour.
        for (std::size_t k = 0; k < at_steps.size(); ++k) {
          const double share = 0.3 + 0.7 * static_cast<double>(k) / static_cast<double>(at_steps.size() - 1);
          const std::string color = towards_white(kMethodColor[m], share);
          add(out, fmt::format("body_axis{}", k), "arrow",
              arrow(Vector3d::Zero(), radius * math::rotate(at_steps[k], body_axis), 0.016 * radius),
              material(color.c_str()));
        }
      }
    }
  }
  if (labels) {
    const Quaterniond q0 = math::from_euler(*seq, from).normalized(), q1 = math::from_euler(*seq, to).normalized();
    add_world_label(out, L("q_0").at_(radius * math::rotate(q0, body_axis)).dx(-10).dy(10).align_("bottom_right"));
    add_world_label(out, L("q_1").at_(radius * math::rotate(q1, body_axis)).dx(10).dy(10).align_("bottom_left"));
  }
}

// ---- composition -------------------------------------------------------------------------------

void add_body(Output& out, const std::string& part, const Vector3d& at, const Quaterniond& q, double opacity) {
  YAML::Node body;
  body["name"] = fmt::format("{}.{}", out.prefix, part);
  body["primitive"] = "cube";
  body["scale"] = vec(Vector3d(0.9, 0.5, 0.18));
  body["position"] = vec(at);
  body["orientation"] = orientation_node(q);
  body["material"] = material(kColorBody, opacity);
  out.objects.push_back(body);
  YAML::Node triad;
  triad["length"] = 0.75;
  triad["shaft_radius"] = 0.018;
  YAML::Node labels(YAML::NodeType::Sequence);
  labels.push_back("x");
  labels.push_back("y");
  labels.push_back("z");
  triad["labels"] = labels;
  YAML::Node t = add(out, part + "_axes", "triad", triad, [] {
    YAML::Node m;
    m["color"] = "#ffffff";
    return m;
  }());
  t["position"] = vec(at);
  t["orientation"] = orientation_node(q);
}

void expand_composition(const Value& value, Output& out) {
  const Map map(value, "composition", {"rotations", "names", "spacing", "labels"});
  const Value rotations_value = map.require("rotations");
  const std::vector<Value> items = rotations_value.as_sequence("rotations");
  if (items.size() != 2) {
    rotations_value.fail(fmt::format("rotations has {} entries; expected 2 (applied in that order)", items.size()));
  }
  const Quaterniond first = parse_orientation(items[0], Vector3d::Zero());
  const Quaterniond second = parse_orientation(items[1], Vector3d::Zero());
  std::array<std::string, 2> names{"q_1", "q_2"};
  if (auto n = map.find("names")) {
    const std::vector<Value> name_items = n->as_sequence("names");
    if (name_items.size() != 2) n->fail("names needs 2 entries, one per rotation");
    names = {name_items[0].as_string("name"), name_items[1].as_string("name")};
  }
  const double spacing = map.has("spacing") ? positive(map.get("spacing"), "spacing") : 2.6;
  const bool labels = flag(map, "labels", true);
  // "first, then second" is second * first (CONVENTIONS).
  const Quaterniond both = math::multiply(second, first);
  const std::array<Quaterniond, 3> stages{Quaterniond::Identity(), first, both};
  const std::array<std::string, 3> captions{"start", fmt::format("after {}", names[0]),
                                            fmt::format("{}, then {}: {} {}", names[0], names[1], names[1], names[0])};
  for (std::size_t i = 0; i < 3; ++i) {
    const Vector3d at((static_cast<double>(i) - 1.0) * spacing, 0.0, 0.0);
    add_body(out, fmt::format("stage{}", i), at, stages[i], i == 0 ? 0.55 : 1.0);
    if (labels) {
      add_world_label(out, L(captions[i]).at_(at + Vector3d(0, -1.05, 0)).align_("top"));
    }
    if (i > 0) {
      const Vector3d a = at + Vector3d(-spacing + 0.9, 1.0, 0), b = at + Vector3d(-0.9, 1.0, 0);
      YAML::Node arrow_object = add(out, fmt::format("step{}", i), "arrow", arrow(a, b, 0.016), material("#555555"));
      if (labels) {
        arrow_object["label"] = label_node(L(names[i - 1]).anchor_("middle").dy(8).align_("bottom").size_(20));
      }
    }
  }
  if (labels) {
    add_world_label(out, L(fmt::format("= wxyz({}, {}, {}, {})", fixed(both.w(), 3), fixed(both.x(), 3),
                                              fixed(both.y(), 3), fixed(both.z(), 3))).at_(Vector3d(spacing, -1.05, 0)).dy(-24).align_("top").color_("#555555"));
  }
}

// ---- axis_angle and quaternion_circle -----------------------------------------------------------

void expand_axis_angle(const Value& value, Output& out) {
  const Map map(value, "axis_angle", {"axis", "angle_deg", "angle_rad", "labels", "text_at"});
  const Vector3d axis = nonzero_vec3(map.require("axis"), "axis");
  const double theta = angle_of(map, "angle_deg", "angle_rad", "axis_angle");
  const bool labels = flag(map, "labels", true);
  const Vector3d text_at = map.has("text_at") ? map.get("text_at").as_vec3("text_at") : Vector3d(0, -1.25, 0);
  const AxisAngleFigure f = axis_angle_figure(axis, theta);
  YAML::Node sphere;
  sphere["radius"] = 1.0;
  add(out, "sphere", "sphere", sphere, material(kColorSphere, 0.2));
  YAML::Node u = add(out, "u", "arrow", arrow(Vector3d::Zero(), 1.3 * f.unit_axis, 0.014), material(kAxisColorU));
  if (labels) u["label"] = label_node(L("u").dx(10).align_("left").size_(20));
  // The body frame before (faint) and after the turn.
  YAML::Node triad;
  triad["length"] = 0.8;
  triad["labels"] = false;
  YAML::Node before = add(out, "before", "triad", YAML::Clone(triad), [] {
    YAML::Node m;
    m["color"] = "#ffffff";
    m["opacity"] = 0.3;
    return m;
  }());
  YAML::Node after = add(out, "after", "triad", YAML::Clone(triad), [] {
    YAML::Node m;
    m["color"] = "#ffffff";
    return m;
  }());
  after["orientation"] = orientation_node(f.q);
  after["triad"]["labels"] = YAML::Load("[\"x'\", \"y'\", \"z'\"]");
  // θ about u, around the axis part-way up.
  Vector3d e = f.unit_axis.cross(Vector3d::UnitY());
  if (e.norm() < 0.3) e = f.unit_axis.cross(Vector3d::UnitX());
  YAML::Node arc;
  arc["axis"] = vec(f.unit_axis);
  arc["from"] = vec(e.normalized());
  arc["angle_rad"] = theta;
  arc["radius"] = 0.28;
  arc["tube_radius"] = 0.007;
  YAML::Node arc_object = add(out, "theta", "arc", arc, material(kColorAngle));
  arc_object["position"] = vec(0.95 * f.unit_axis);
  if (labels) arc_object["label"] = label_node(L("θ").anchor_("middle").size_(22));
  if (labels) {
    add_world_label(out, L("q = (cos θ/2, sin θ/2 u)").at_(text_at).align_("top").size_(20));
    add_world_label(out, L(fmt::format("θ = {}°,  u = {}", fixed(theta / kDegToRad, 0), vec_text(f.unit_axis, 3))).at_(text_at).dy(-28).align_("top").color_("#444444"));
    add_world_label(out, L(fmt::format("q = ({}, {})", fixed(f.w, 3), vec_text(f.vector_part, 3))).at_(text_at).dy(-52).align_("top").color_("#444444"));
  }
}

void expand_quaternion_circle(const Value& value, Output& out) {
  const Map map(value, "quaternion_circle", {"angle_deg", "angle_rad", "labels"});
  const double theta = angle_of(map, "angle_deg", "angle_rad", "quaternion_circle");
  const bool labels = flag(map, "labels", true);
  // The plane of (w, |v|): q = cos(θ/2) + sin(θ/2) u lies on the unit circle at angle θ/2.
  const AxisAngleFigure f = axis_angle_figure(Vector3d::UnitZ(), theta);
  const double c = f.w, s = f.vector_part.z();
  const double shaft = 0.01;
  YAML::Node w_axis = add(out, "w_axis", "arrow", arrow(Vector3d(-1.3, 0, 0), Vector3d(1.35, 0, 0), shaft), material("#444444"));
  YAML::Node v_axis = add(out, "v_axis", "arrow", arrow(Vector3d(0, -1.3, 0), Vector3d(0, 1.35, 0), shaft), material("#444444"));
  if (labels) {
    w_axis["label"] = label_node(L("w").dx(8).align_("left").size_(20));
    v_axis["label"] = label_node(L("sin(θ/2) along u").dy(8).align_("bottom").size_(18));
  }
  std::vector<Vector3d> circle = arc_points(Vector3d::Zero(), Vector3d::UnitZ(), Vector3d::UnitX(), 2 * kPi, 128);
  circle.pop_back();
  add(out, "circle", "tube", tube(circle, 0.006, true), material(kColorGuide));
  const Vector3d q(c, s, 0), minus_q(-c, -s, 0);
  YAML::Node q_arrow = add(out, "q", "arrow", arrow(Vector3d::Zero(), q, 0.014), material(kColorVRot));
  dashed(out, "cos", q, Vector3d(c, 0, 0), 6, 0.005, kColorGuide);
  dashed(out, "sin", q, Vector3d(0, s, 0), 6, 0.005, kColorGuide);
  YAML::Node pts;
  pts["points"] = points_node({q, minus_q});
  pts["radius"] = 0.035;
  add(out, "points", "points", pts, material(kColorVRot));
  YAML::Node arc;
  arc["axis"] = vec(Vector3d::UnitZ());
  arc["from"] = vec(Vector3d::UnitX());
  arc["angle_rad"] = theta / 2.0;
  arc["radius"] = 0.32;
  arc["tube_radius"] = 0.006;
  YAML::Node arc_object = add(out, "half_angle", "arc", arc, material(kColorAngle));
  if (labels) {
    q_arrow["label"] = label_node(L("q").dx(10).dy(6).align_("bottom_left").size_(22));
    arc_object["label"] = label_node(L("θ/2").anchor_("middle").dx(6).align_("left").size_(20));
    add_world_label(out, L(fmt::format("cos θ/2 = {}", fixed(c, 3))).at_(Vector3d(c / 2, 0, 0)).dy(-10).align_("top").color_("#444444"));
    add_world_label(out, L(fmt::format("sin θ/2 = {}", fixed(s, 3))).at_(Vector3d(0, s / 2, 0)).dx(-10).align_("right").color_("#444444"));
    // Below the point and to the left, off the circle's line (which runs on to the lower right).
    add_world_label(out, L("−q: same rotation").at_(minus_q).dx(-8).dy(-8).align_("top_right").color_("#444444"));
  }
}

// ---- camera_card -------------------------------------------------------------------------------

void expand_camera_card(const Value& value, Output& out) {
  const Map map(value, "camera_card",
                {"position", "orientation", "fov_y_deg", "intrinsics", "width", "height", "depth", "world_axes", "world_axes_at", "labels"});
  math::Pose pose;
  if (auto p = map.find("position")) pose.translation = p->as_vec3("position");
  if (auto o = map.find("orientation")) pose.rotation = parse_orientation(*o, pose.translation);
  const int width = map.has("width") ? map.get("width").as_int("width") : 640;
  const int height = map.has("height") ? map.get("height").as_int("height") : 480;
  if (width < 1 || height < 1) value.fail(fmt::format("image size {}x{} must be positive", width, height));
  camera::Intrinsics k;
  if (map.has("fov_y_deg") && map.has("intrinsics")) value.fail("camera_card has both fov_y_deg and intrinsics; expected one");
  if (auto in = map.find("intrinsics")) {
    const Map km(*in, "intrinsics", {"fx", "fy", "cx", "cy"});
    k = {positive(km.require("fx"), "fx"), positive(km.require("fy"), "fy"), km.require("cx").as_double("cx"),
         km.require("cy").as_double("cy")};
  } else {
    double fov = 45.0;
    if (auto f = map.find("fov_y_deg")) {
      fov = f->as_double("fov_y_deg");
      if (!(fov > 0.0 && fov < 180.0)) f->fail(fmt::format("fov_y_deg {} is outside (0, 180)", fov));
    }
    k = camera::intrinsics_from_fov_y(fov * kDegToRad, width, height);
  }
  const double depth = map.has("depth") ? positive(map.get("depth"), "depth") : 1.0;
  const bool labels = flag(map, "labels", true);
  const CameraCard card = camera_card(pose, k, width, height, depth);

  YAML::Node frustum;
  YAML::Node kn;
  kn["fx"] = k.fx;
  kn["fy"] = k.fy;
  kn["cx"] = k.cx;
  kn["cy"] = k.cy;
  frustum["intrinsics"] = kn;
  frustum["width"] = width;
  frustum["height"] = height;
  frustum["depth"] = depth;
  frustum["line"] = 0.008 * depth;
  YAML::Node f = add(out, "frustum", "frustum", frustum, material("#555555"));
  f["position"] = vec(pose.translation);
  f["orientation"] = orientation_node(pose.rotation);
  // The image plane, faint, so the corners read as an image.
  YAML::Node plane;
  YAML::Node size(YAML::NodeType::Sequence);
  size.push_back((card.corners[1] - card.corners[0]).norm());
  size.push_back((card.corners[3] - card.corners[0]).norm());
  plane["size"] = size;
  YAML::Node p = add(out, "image", "plane", plane, material("#9ecae1", 0.25));
  p["position"] = vec(card.principal_point + 0.5 * (card.corners[2] - card.corners[0]) -
                      0.5 * (card.corners[2] - card.corners[0]));
  // plane is in XZ facing +Y; the image plane is spanned by GL x and GL y, facing GL z:
  // turn +Y to +Z (x stays x, z becomes −y), then into the camera.
  p["position"] = vec(0.25 * (card.corners[0] + card.corners[1] + card.corners[2] + card.corners[3]));
  p["orientation"] = orientation_node(pose.rotation * math::from_axis_angle(Vector3d::UnitX(), kPi / 2));

  const double axis_len = 0.55 * depth, shaft = 0.012 * depth;
  const char* names_gl[3] = {"x_{GL} = x_{CV}", "y_{GL}", "z_{GL}"};
  const char* names_cv[3] = {"", "y_{CV}", "z_{CV}"};
  for (int i = 0; i < 3; ++i) {
    YAML::Node gl = add(out, fmt::format("gl{}", i), "arrow",
                        arrow(card.centre, card.centre + axis_len * card.gl_axes[static_cast<std::size_t>(i)], shaft),
                        material(kAxisColor[i]));
    // Names beyond the heads, along the axes as seen (clear of the heads whichever way they point).
    const Vector3d gl_tip = card.centre + axis_len * card.gl_axes[static_cast<std::size_t>(i)];
    if (labels) gl["label"] = label_node(beyond(out, L(names_gl[i]).color_(kAxisColor[i]), gl_tip, card.gl_axes[static_cast<std::size_t>(i)], 8.0, 0.12 * depth));
    if (i == 0) continue;  // OpenCV x is OpenGL x
    // OpenCV axes: the same colours, thinner and longer, pointing the other way for y and z.
    YAML::Node cv = add(out, fmt::format("cv{}", i), "arrow",
                        arrow(card.centre, card.centre + 1.25 * axis_len * card.cv_axes[static_cast<std::size_t>(i)], 0.6 * shaft),
                        material(kAxisColor[i]));
    const Vector3d cv_tip = card.centre + 1.25 * axis_len * card.cv_axes[static_cast<std::size_t>(i)];
    if (labels) cv["label"] = label_node(beyond(out, L(names_cv[i]).color_(kAxisColor[i]), cv_tip, card.cv_axes[static_cast<std::size_t>(i)], 8.0, 0.12 * depth));
  }
  if (labels) {
    const char* aligns[4] = {"bottom_right", "bottom_left", "top_left", "top_right"};
    const double ox[4] = {-6, 6, 6, -6}, oy[4] = {6, 6, -6, -6};
    for (std::size_t i = 0; i < 4; ++i) {
      LabelArgs corner = L(fmt::format("({}, {})", fixed(card.corner_pixels[i].x(), 0), fixed(card.corner_pixels[i].y(), 0))).at_(card.corners[i]).dx(ox[i]).dy(oy[i]).align_(aligns[i]).size_(16).color_("#333333");
      // Seen: outward from the image's middle, so it sits off the image plane.
      if (const auto s = screen_dir(out, card.corners[i], card.corners[i] - card.principal_point)) corner = outward(corner, *s, 6.0);
      add_world_label(out, corner);
    }
  }
  // u and v along the image from its top-left corner.
  const Vector3d c0 = card.corners[0];
  const double image_w = (card.corners[1] - c0).norm(), image_h = (card.corners[3] - c0).norm();
  YAML::Node ua = add(out, "u", "arrow", arrow(c0, c0 + 0.35 * image_w * card.cv_axes[0], 0.6 * shaft), material("#333333"));
  YAML::Node va = add(out, "v", "arrow", arrow(c0, c0 + 0.35 * image_h * card.cv_axes[1], 0.6 * shaft), material("#333333"));
  if (labels) {
    // Beside the arrows, off the image (they run along its top and left edges).
    ua["label"] = label_node(beside(out, L("u").size_(18), c0, c0 + 0.35 * image_w * card.cv_axes[0], -card.cv_axes[1], 6.0, 0.05 * depth));
    va["label"] = label_node(beside(out, L("v").size_(18), c0, c0 + 0.35 * image_h * card.cv_axes[1], -card.cv_axes[0], 6.0, 0.05 * depth));
  }
  if (flag(map, "world_axes", true)) {
    YAML::Node triad;
    triad["length"] = 0.6 * depth;
    triad["labels"] = YAML::Load("[x_w, y_w, z_w]");
    YAML::Node world = add(out, "world", "triad", triad, [] {
      YAML::Node m;
      m["color"] = "#ffffff";
      return m;
    }());
    if (auto at = map.find("world_axes_at")) world["position"] = vec(at->as_vec3("world_axes_at"));
  }
}

/// The scene camera's pose when `camera:` gives a position and an orientation (no target,
/// orbit or keyframes); nullopt otherwise, or when they do not parse (the scene parser reports
/// that where it is).
std::optional<math::Pose> fixed_camera(const YAML::Node& root, const std::string& file_name) {
  const YAML::Node camera = root["camera"];
  if (!camera || !camera.IsMap() || !camera["position"] || !camera["orientation"] || camera["keyframes"] || camera["from_model"] ||
      camera["target"] || camera["orbit"] || camera["trajectory"]) {
    return std::nullopt;
  }
  try {
    math::Pose pose;
    pose.translation = Value(camera["position"], &file_name).as_vec3("position");
    pose.rotation = parse_orientation(Value(camera["orientation"], &file_name), pose.translation);
    return pose;
  } catch (const InputError&) {
    return std::nullopt;
  }
}

}  // namespace

void expand_diagrams(YAML::Node& root, const std::string& file_name) {
  if (!root.IsMap() || !root["diagrams"]) return;
  const Value diagrams(root["diagrams"], &file_name);
  const std::vector<Value> items = diagrams.as_sequence("diagrams");
  const std::optional<math::Pose> view = fixed_camera(root, file_name);
  std::vector<Output> outputs;
  for (std::size_t i = 0; i < items.size(); ++i) {
    const Value& item = items[i];
    if (!item.is_map() || item.node().size() != 1) {
      item.fail(fmt::format("a diagrams entry is a mapping with one key, the element ({}); got {}",
                            kDiagramElementKeys, item.describe()));
    }
    const auto entry = item.node().begin();
    const std::string key = entry->first.as<std::string>();
    const Value element(entry->second, &file_name, entry->first.Mark());
    Output out;
    out.prefix = fmt::format("{}{}", key, i);
    out.view = view;
    if (key == "rodrigues") expand_rodrigues(element, out);
    else if (key == "gimbal") expand_gimbal(element, out);
    else if (key == "interpolation") expand_interpolation(element, out);
    else if (key == "composition") expand_composition(element, out);
    else if (key == "axis_angle") expand_axis_angle(element, out);
    else if (key == "quaternion_circle") expand_quaternion_circle(element, out);
    else if (key == "camera_card") expand_camera_card(element, out);
    else {
      const Value key_value(entry->first, &file_name);
      key_value.fail(fmt::format("unknown diagram element '{}'{}", key,
                                 suggestion(key, {"rodrigues", "gimbal", "interpolation", "composition",
                                                  "axis_angle", "quaternion_circle", "camera_card"})));
    }
    outputs.push_back(std::move(out));
  }
  root.remove("diagrams");
  YAML::Node objects = root["objects"];
  // Another type is the parser's to report (at its own location); leave it alone.
  if (objects && !objects.IsSequence()) return;
  if (!objects) {
    root["objects"] = YAML::Node(YAML::NodeType::Sequence);
    objects = root["objects"];
  }
  YAML::Node labels = root["labels"];
  for (const Output& out : outputs) {
    for (const auto& o : out.objects) objects.push_back(o);
    if (out.labels.size() > 0 && (!labels || labels.IsSequence())) {
      if (!labels) {
        root["labels"] = YAML::Node(YAML::NodeType::Sequence);
        labels = root["labels"];
      }
      for (const auto& l : out.labels) labels.push_back(l);
    }
  }
}

}  // namespace quatcam::scene::detail
