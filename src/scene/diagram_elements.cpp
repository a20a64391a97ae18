// `diagrams:` of a scene file: figure-level elements expanded into diagram objects and labels.
// Every coordinate written here comes from diagram/figure_geometry.h (the math module); the element's
// own parameters are the only numbers a figure file holds. The objects are built as the scene
// parser would build them from the equivalent `objects:` entries (same defaults, the same
// normalisation of axes and orientations), so a figure looks the same either way.

#include "scene/detail/diagram_elements.h"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <optional>
#include <string>
#include <vector>

#include "diagram/figure_geometry.h"
#include "document/values.h"
#include "document/yaml_reader.h"
#include "image/color.h"
#include "math/quaternion.h"
#include "math/rotation.h"

namespace quatcam::scene::detail {
namespace {

using Eigen::Quaterniond;
using Eigen::Vector3d;
using Align = render::Label::Align;

constexpr double kPi = std::numbers::pi;
constexpr double kDegToRad = kPi / 180.0;
/// Points closer than this are the same point (the scene parser's bound for tube points).
constexpr double kSamePoint = 1e-9;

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

/// `#rrggbb` (sRGB) as the scene parser reads a colour: each byte / 255, then linear.
Eigen::Vector3f linear_color(const std::string& hex) {
  const unsigned long rgb = std::stoul(hex.substr(1), nullptr, 16);
  Eigen::Vector3f srgb;
  for (int c = 0; c < 3; ++c) srgb[c] = static_cast<float>((rgb >> (16 - 8 * c)) & 0xffu) / 255.0f;
  return image::srgb_to_linear(srgb);
}

/// The look of a generated part: the colour, roughness 0.6 and, below 1, an opacity.
MaterialOverride material(const std::string& color, double opacity = 1.0) {
  MaterialOverride m;
  m.base_color = linear_color(color);
  m.roughness = static_cast<float>(0.6);
  if (opacity < 1.0) m.opacity = static_cast<float>(opacity);
  return m;
}

/// A triad's material: white (its colours are vertex colours), no roughness of its own.
MaterialOverride white(double opacity = 1.0) {
  MaterialOverride m;
  m.base_color = linear_color("#ffffff");
  if (opacity < 1.0) m.opacity = static_cast<float>(opacity);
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
/// Built as L("text").anchor_(Anchor::middle).dx(8)...
struct LabelArgs {
  explicit LabelArgs(std::string t) : text(std::move(t)) {}
  LabelArgs& at_(const Vector3d& p) { at = p; return *this; }
  LabelArgs& anchor_(diagram::Anchor a) { anchor = a; return *this; }
  LabelArgs& dx(double x) { offset_x = x; return *this; }
  LabelArgs& dy(double y) { offset_y = y; return *this; }
  LabelArgs& align_(Align a) { align = a; return *this; }
  LabelArgs& size_(double s) { size = s; return *this; }
  LabelArgs& color_(const char* c) { color = c; return *this; }
  std::string text;
  std::optional<Vector3d> at;   ///< object frame (world for world labels)
  std::optional<diagram::Anchor> anchor; ///< a named anchor (start, middle, end) instead of `at`
  double offset_x = 0.0, offset_y = 0.0;
  std::optional<Align> align;   ///< nullopt: the default (center)
  double size = 0.0;            ///< 0: the default
  const char* color = nullptr;  ///< nullptr: the default (black)
};
using L = LabelArgs;

/// The label as the scene parser reads the same `label:`: the defaults of LabelSpec for what
/// `a` leaves out, offsets and size in float, the colour linear.
diagram::LabelSpec label_spec(const LabelArgs& a, const SourceLoc& loc) {
  diagram::LabelSpec label;
  label.loc = loc;
  label.text = a.text;
  if (a.at) label.at = *a.at;
  else if (a.anchor) label.at = *a.anchor;
  label.at_given = a.at || a.anchor;
  if (a.offset_x != 0.0 || a.offset_y != 0.0) {
    label.offset_px = Eigen::Vector2f(static_cast<float>(a.offset_x), static_cast<float>(a.offset_y));
  }
  if (a.align) label.align = *a.align;
  if (a.size > 0.0) label.size_px = static_cast<float>(a.size);
  if (a.color) label.color = linear_color(a.color);
  return label;
}

/// The generated objects and world labels of one element.
struct Output {
  std::vector<ObjectSpec> objects;
  std::vector<diagram::LabelSpec> labels;
  std::string prefix;  ///< "rodrigues0" for the first element
  /// The scene camera's world_from_camera (OpenGL frame) when the file gives a fixed position
  /// and orientation: labels are then placed clear of the geometry as it lands on screen.
  std::optional<math::Pose> view;
  /// Where generated things are: the file, no line (their values are computed, not written).
  SourceLoc loc;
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
  static constexpr Align kAlign[8] = {Align::left,  Align::bottom_left, Align::bottom, Align::bottom_right,
                                      Align::right, Align::top_right,   Align::top,    Align::top_left};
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

/// Appends an object `prefix.part` made of `source`. The reference lasts until the next one.
ObjectSpec& add_object(Output& out, const std::string& part, decltype(ObjectSpec::source) source, MaterialOverride mat) {
  ObjectSpec o;
  o.name = fmt::format("{}.{}", out.prefix, part);
  o.source = std::move(source);
  o.material = std::move(mat);
  o.loc = out.loc;
  out.objects.push_back(std::move(o));
  return out.objects.back();
}

/// Appends a diagram object drawn as `shape` (written under the key `kind`); its mesh is built
/// when it joins the scene (build_diagram_mesh).
ObjectSpec& add(Output& out, const std::string& part, const char* kind, diagram::Shape shape, MaterialOverride mat) {
  return add_object(out, part, diagram::DiagramSource{std::move(shape), nullptr, std::nullopt, kind}, std::move(mat));
}

/// The unit quaternion an `orientation: {wxyz: [...]}` of q gives the parser.
Quaterniond unit(const Quaterniond& q, const Output& out) {
  return math::normalized_within(q, math::kUnitTolerance, out.loc);
}

/// Its label, when labels are shown.
void labelled(ObjectSpec& object, bool labels, const LabelArgs& a) {
  if (labels) object.labels = {label_spec(a, object.loc)};
}

/// An arrow with its head sized from the shaft: radius 2.8, length 8 shaft radii.
diagram::Arrow arrow(const Vector3d& from, const Vector3d& to, double shaft_radius) {
  return diagram::Arrow{from, to, shaft_radius, 2.8 * shaft_radius, 8.0 * shaft_radius};
}

/// An arc as the parser reads {axis, from, angle_rad, radius, tube_radius[, head_radius,
/// head_length]}: the axis normalised, `from` projected off it and normalised, and a head of
/// the parser's default size where head_radius or head_length is 0.
diagram::Arc arc(const Vector3d& axis, const Vector3d& from, double angle_rad, double radius, double tube_radius,
        double head_radius = 0.0, double head_length = 0.0) {
  diagram::Arc a;
  a.axis = axis.normalized();
  const Vector3d perp = from - from.dot(a.axis) * a.axis;
  a.from = perp.normalized();
  a.angle_rad = angle_rad;
  a.radius = radius;
  a.tube_radius = tube_radius;
  a.head_radius = head_radius > 0.0 ? head_radius : diagram::kDefaultHeadRadiusFactor * tube_radius;
  const double arc_length = std::abs(angle_rad) * radius;
  a.head_length = head_length > 0.0 ? head_length
                                    : std::min(diagram::kDefaultHeadLengthFactor * tube_radius, diagram::kMaxDefaultHeadShare * arc_length);
  return a;
}

/// A triad of `length`; its axis labels, or none for an empty `labels`.
diagram::Triad triad(double length, double shaft_radius, std::vector<std::string> labels) {
  diagram::Triad t;
  t.length = length;
  t.shaft_radius = shaft_radius;
  t.show_labels = !labels.empty();
  for (std::size_t i = 0; i < labels.size() && i < 3; ++i) t.labels[i] = labels[i];
  return t;
}

/// A dashed segment a–b: `dashes` short tubes, each 60 % of its share.
void dashed(Output& out, const std::string& part, const Vector3d& a, const Vector3d& b, int dashes,
            double radius, const char* color) {
  for (int i = 0; i < dashes; ++i) {
    const double s0 = static_cast<double>(i) / dashes, s1 = (i + 0.6) / dashes;
    add(out, fmt::format("{}{}", part, i), "tube", diagram::Tube{{a + s0 * (b - a), a + s1 * (b - a)}, radius, false},
        material(color));
  }
}

void add_world_label(Output& out, const LabelArgs& a) { out.labels.push_back(label_spec(a, out.loc)); }

/// An angle in degrees or radians: `angle_deg` or `angle_rad` (exactly one).
double angle_of(const document::Map& map, const char* deg_key, const char* rad_key, const char* what) {
  const bool deg = map.has(deg_key), rad = map.has(rad_key);
  if (deg == rad) {
    map.self().fail(fmt::format("{} needs exactly one of {} and {}", what, deg_key, rad_key));
  }
  return deg ? map.get(deg_key).as_double(deg_key) * kDegToRad : map.get(rad_key).as_double(rad_key);
}

Vector3d nonzero_vec3(const document::Value& v, const char* what) {
  const Vector3d x = v.as_vec3(what);
  if (x.norm() == 0.0) v.fail(fmt::format("{} must not be zero", what));
  return x;
}

bool flag(const document::Map& map, const char* key, bool fallback) {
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

// ---- rodrigues ---------------------------------------------------------------------------------

/// A `rodrigues:` entry, checked, with the figure the math makes of it and its line sizes.
struct RodriguesInput {
  diagram::RodriguesFigure f;
  bool labels = true;
  double len = 1.0;    ///< |v|: every size is a share of it
  double shaft = 0.0;  ///< the radius of the main arrows' shafts
};

RodriguesInput read_rodrigues(const document::Value& value) {
  const document::Map map(value, "rodrigues", {"axis", "v", "angle_deg", "angle_rad", "labels"});
  const document::Value axis_value = map.require("axis");
  const Vector3d axis = nonzero_vec3(axis_value, "axis");
  const document::Value v_value = map.require("v");
  const Vector3d v = v_value.as_vec3("v");
  const double theta = angle_of(map, "angle_deg", "angle_rad", "rodrigues");
  const Vector3d u = axis.normalized();
  if ((v - u.dot(v) * u).norm() <= 1e-9 * v.norm() || v.norm() == 0.0) {
    v_value.fail("v is zero or parallel to the axis: it does not turn, and there is no circle to draw");
  }
  const bool labels = flag(map, "labels", true);
  return RodriguesInput{diagram::rodrigues_figure(axis, v, theta), labels, v.norm(), 0.012 * v.norm()};
}

// Labels sit clear of the geometry on screen: an arrow's name beyond its head along the
// arrow as seen, a part's name beside the middle of its segment, away from the rest.
constexpr double kRodriguesGap = 9.0;

/// The axis u, the circle the tip of v sweeps, and the vectors v, v∥, v⊥, u × v, v_rot.
void add_rodrigues_vectors(Output& out, const RodriguesInput& in) {
  const diagram::RodriguesFigure& f = in.f;
  const double len = in.len, shaft = in.shaft, reach = 0.12 * len;
  constexpr double kGap = kRodriguesGap;
  // The axis, through the origin, a little beyond the circle's centre.
  const double axis_len = std::max(1.3 * len, std::abs(f.unit_axis.dot(f.v)) + 0.45 * len);
  const Vector3d axis_tip = axis_len * f.unit_axis;
  labelled(add(out, "u", "arrow", arrow(Vector3d::Zero(), axis_tip, shaft), material(kAxisColorU)), in.labels,
           beyond(out, L("u"), axis_tip, f.unit_axis, kGap, reach));
  // The circle the tip of v sweeps, centred at v∥ in the plane perpendicular to u.
  std::vector<Vector3d> circle = diagram::arc_points(f.v_parallel, f.unit_axis, f.v_perp, 2.0 * kPi, 96);
  circle.pop_back();  // the last point is the first again; the tube is closed
  add(out, "circle", "tube", diagram::Tube{circle, 0.4 * shaft, true}, material(kColorGuide));
  // The middle of the turn (v⊥ turned by θ/2): the wedge between v and v_rot.
  const Vector3d half_turn = math::rodrigues_rotate(f.unit_axis, 0.5 * f.angle_rad, f.v_perp).normalized();
  // v∥ along u, v⊥ from the centre to the tip of v, u × v from the centre.
  const double thin = 0.75 * shaft;
  if (f.v_parallel.norm() > 0.05 * len) {
    // Beside the axis segment, on the side away from the wedge of v and v_rot.
    labelled(add(out, "v_parallel", "arrow", arrow(Vector3d::Zero(), f.v_parallel, thin), material(kColorParallel)),
             in.labels, beside(out, L("v_{∥}"), Vector3d::Zero(), f.v_parallel, -half_turn, kGap, reach));
  }
  // Beside v⊥, on the side away from the θ arc (which turns towards u × v).
  labelled(add(out, "v_perp", "arrow", arrow(f.v_parallel, f.v, thin), material(kColorPerp)), in.labels,
           beside(out, L("v_{⊥}"), f.v_parallel, f.v, -f.u_cross_v, kGap, reach));
  const Vector3d cross_tip = f.v_parallel + f.u_cross_v;
  labelled(add(out, "u_cross_v", "arrow", arrow(f.v_parallel, cross_tip, thin), material(kColorCross)), in.labels,
           beyond_on_circle(out, L("u × v"), cross_tip, f.u_cross_v, f.u_cross_v, f.unit_axis.cross(f.u_cross_v), kGap, reach));
  // v⊥ turned by θ: the rotated perpendicular part, dashed.
  dashed(out, "v_perp_rot", f.v_parallel, f.v_rot, 7, 0.35 * shaft, kColorGuide);
  // v and v_rot from the origin.
  labelled(add(out, "v", "arrow", arrow(Vector3d::Zero(), f.v, shaft), material(kColorV)), in.labels,
           beyond_on_circle(out, L("v"), f.v, f.v, f.v_perp, f.u_cross_v, kGap, reach));
  labelled(add(out, "v_rot", "arrow", arrow(Vector3d::Zero(), f.v_rot, shaft), material(kColorVRot)), in.labels,
           beyond_on_circle(out, L("v_{rot}"), f.v_rot, f.v_rot, f.v_perp_rot, f.unit_axis.cross(f.v_perp_rot), kGap, reach));
}

/// Where along the θ arc its label goes (a fraction of θ): outside the arc, where it is
/// farthest on screen from the axis line (the axis crosses the arc's middle when the wedge
/// faces the viewer); its middle without a view.
double theta_label_turn(const Output& out, const diagram::RodriguesFigure& f) {
  double label_turn = 0.5;
  const auto axis_dir = screen_dir(out, f.v_parallel, f.unit_axis);
  if (!axis_dir) return label_turn;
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
  return label_turn;
}

/// θ: from v⊥ to the turned v⊥ about u, at the circle's centre.
void add_rodrigues_angle(Output& out, const RodriguesInput& in) {
  const diagram::RodriguesFigure& f = in.f;
  const double shaft = in.shaft;
  const double arc_radius = 0.42 * f.circle_radius;
  const Vector3d label_dir =
      math::rodrigues_rotate(f.unit_axis, theta_label_turn(out, f) * f.angle_rad, f.v_perp).normalized();
  ObjectSpec& theta = add(out, "theta", "arc",
                          arc(f.unit_axis, f.v_perp.normalized(), f.angle_rad, arc_radius, 0.5 * shaft, 1.6 * shaft, 4.5 * shaft),
                          material(kColorAngle));
  theta.parent_from_object.translation = f.v_parallel;
  labelled(theta, in.labels, beyond(out, L("θ").size_(22), f.v_parallel + arc_radius * label_dir, label_dir, 5.0,
                                    0.25 * f.circle_radius, f.v_parallel));
}

void expand_rodrigues(const document::Value& value, Output& out) {
  const RodriguesInput in = read_rodrigues(value);
  add_rodrigues_vectors(out, in);
  add_rodrigues_angle(out, in);
}

// ---- gimbal ------------------------------------------------------------------------------------

/// The orientation taking a torus (in the XZ plane, about +Y) to the plane normal to local axis n.
Quaterniond torus_to_axis(int n) {
  if (n == 0) return math::from_axis_angle(Vector3d::UnitZ(), -kPi / 2);  // +Y -> +X
  if (n == 2) return math::from_axis_angle(Vector3d::UnitX(), kPi / 2);   // +Y -> +Z
  return Quaterniond::Identity();
}

/// A `gimbal:` entry, checked, and the rings the math makes of it.
struct GimbalInput {
  diagram::GimbalFigure g;
  double radius = 1.0;
  std::vector<std::string> names;  ///< empty: the axis letters
  bool labels = true;
  bool body = true;
  std::array<double, 3> ring_radius{};  ///< outer, middle, inner
};

GimbalInput read_gimbal(const document::Value& value) {
  const document::Map map(value, "gimbal", {"order", "angles_deg", "angles_rad", "radius", "names", "body", "labels"});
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
  GimbalInput in;
  in.radius = map.has("radius") ? document::positive(map.get("radius"), "radius") : 1.0;
  if (auto n = map.find("names")) {
    const std::vector<document::Value> items = n->as_sequence("names");
    if (items.size() != 3) n->fail(fmt::format("names has {} entries; expected 3 (outer, middle, inner ring)", items.size()));
    for (const document::Value& item : items) in.names.push_back(item.as_string("name"));
  }
  in.labels = flag(map, "labels", true);
  in.g = diagram::gimbal_figure(*seq, angles);
  in.body = flag(map, "body", true);
  in.ring_radius = {in.radius, 0.82 * in.radius, 0.64 * in.radius};
  return in;
}

/// Ring i, the pins it turns on (out to its carrier; the mount for the outer ring) and its
/// pivot axis through the centre, thin, in the ring's colour, with its name and angle.
void add_gimbal_ring(Output& out, const GimbalInput& in, std::size_t i) {
  constexpr const char* kLetters = "XYZ";
  const diagram::GimbalRing& ring = in.g.rings[i];
  const double radius = in.radius;
  const char* color = kAxisColor[ring.pivot_axis];
  ObjectSpec& torus = add(out, fmt::format("ring{}", i), "torus", diagram::Torus{in.ring_radius[i], 0.028 * radius}, material(color));
  torus.parent_from_object.rotation = unit(ring.world_from_ring * torus_to_axis(ring.normal_axis), out);
  if (i > 0) {
    for (int s : {-1, 1}) {
      add(out, fmt::format("pin{}{}", i, s > 0 ? "+" : "-"), "cylinder",
          diagram::Cylinder{s * in.ring_radius[i] * ring.pivot_world, s * in.ring_radius[i - 1] * ring.pivot_world, 0.022 * radius},
          material("#555555"));
    }
  }
  const double reach = in.ring_radius[i] + (0.55 - 0.12 * static_cast<double>(i)) * radius;
  ObjectSpec& axis = add(out, fmt::format("axis{}", i), "arrow",
                         arrow(-0.25 * radius * ring.pivot_world, reach * ring.pivot_world, 0.011 * radius), material(color));
  const std::string name = in.names.empty() ? std::string(1, kLetters[ring.pivot_axis]) : in.names[i];
  const double angle_deg = ring.angle_rad / kDegToRad;
  LabelArgs label = L(fmt::format("{} {}°", name, fixed(angle_deg, 0))).dx(8).dy(8 + 14.0 * static_cast<double>(i)).align_(Align::bottom_left).color_(color);
  // Seen from a fixed camera: beyond the arrow's head along the axis as it lands on screen.
  const Vector3d tip = reach * ring.pivot_world;
  if (const auto s = screen_dir(out, tip, ring.pivot_world)) label = outward(label.at_(tip), *s, 8.0);
  labelled(axis, in.labels, label);
}

void expand_gimbal(const document::Value& value, Output& out) {
  const GimbalInput in = read_gimbal(value);
  const double radius = in.radius;
  // The fixed mount of the outer ring: two stubs along its pivot beyond the ring.
  const Vector3d& outer = in.g.rings[0].pivot_world;
  for (int s : {-1, 1}) {
    add(out, fmt::format("mount{}", s > 0 ? "+" : "-"), "cylinder",
        diagram::Cylinder{s * in.ring_radius[0] * outer, s * 1.22 * radius * outer, 0.035 * radius}, material("#555555"));
  }
  for (std::size_t i = 0; i < 3; ++i) add_gimbal_ring(out, in, i);
  if (in.body) {
    // A flat body on the inner ring, nose along its local x: the attitude the angles give.
    ObjectSpec& body = add_object(out, "body", Primitive::cube, material(kColorBody));
    body.scale = Vector3d(0.62, 0.34, 0.07) * radius;
    body.parent_from_object.rotation = unit(in.g.attitude.normalized(), out);
    add(out, "nose", "arrow",
        arrow(Vector3d::Zero(), 0.5 * radius * math::rotate(in.g.attitude.normalized(), Vector3d::UnitX()), 0.014 * radius),
        material("#444444"));
  }
  if (in.labels && in.g.locked) {
    // Said by the math, not typed: the outer and inner pivots are parallel here.
    add_world_label(out, L("outer ∥ inner axis: gimbal lock").at_(-1.1 * radius * outer).dy(-30).align_(Align::top).color_("#b00020"));
  }
}

// ---- interpolation -----------------------------------------------------------------------------

/// An `interpolation:` entry, checked.
struct InterpolationInput {
  Vector3d from = Vector3d::Zero(), to = Vector3d::Zero();  ///< Euler angles, radians
  math::EulerSequence seq;
  std::vector<int> methods;  ///< indices into kMethodName: 0 slerp, 1 nlerp, 2 euler
  int ghosts = 6;
  Vector3d body_axis = Vector3d::UnitX();
  double radius = 1.0;
  bool labels = true;
};

std::vector<int> read_methods(const document::Map& map) {
  auto m = map.find("methods");
  if (!m) return {0, 1, 2};
  std::vector<int> methods;
  const std::vector<document::Value> items = m->is_sequence() ? m->as_sequence("methods") : std::vector<document::Value>{*m};
  for (const document::Value& item : items) {
    const std::string name = item.as_string("method");
    if (name == "slerp") methods.push_back(0);
    else if (name == "nlerp") methods.push_back(1);
    else if (name == "euler") methods.push_back(2);
    else item.fail(fmt::format("unknown method '{}'{}", document::quote_excerpt(name), document::suggestion(name, {"slerp", "nlerp", "euler"})));
  }
  return methods;
}

InterpolationInput read_interpolation(const document::Value& value) {
  const document::Map map(value, "interpolation",
                {"from_deg", "to_deg", "order", "methods", "ghosts", "body_axis", "radius", "labels"});
  InterpolationInput in;
  in.from = map.require("from_deg").as_vec3("from_deg") * kDegToRad;
  in.to = map.require("to_deg").as_vec3("to_deg") * kDegToRad;
  const std::string order = map.has("order") ? map.get("order").as_string("order") : "ZYX";
  const auto seq = math::parse_euler_sequence(order);
  if (!seq) map.get("order").fail(fmt::format("'{}' is not an Euler sequence (e.g. ZYX, xyz)", order));
  in.seq = *seq;
  in.methods = read_methods(map);
  if (auto v = map.find("ghosts")) {
    in.ghosts = v->as_int("ghosts");
    if (in.ghosts < 0 || in.ghosts > 50) v->fail(fmt::format("ghosts {} is outside 0…50", in.ghosts));
  }
  if (auto v = map.find("body_axis")) in.body_axis = nonzero_vec3(*v, "body_axis").normalized();
  in.radius = map.has("radius") ? document::positive(map.get("radius"), "radius") : 1.0;
  in.labels = flag(map, "labels", true);
  return in;
}

/// The body itself, ghosted at the steps of one method: a flat box, and its body axis at each
/// step, opaque (drawn before the translucent sphere, so none is hidden behind its surface),
/// from pale to the method's full colour.
void add_ghosted_body(Output& out, const InterpolationInput& in, int m, const std::vector<Quaterniond>& at_steps) {
  const double radius = in.radius;
  diagram::Ghost ghost;
  ghost.loc = out.loc;
  for (const Quaterniond& q : at_steps) ghost.poses.push_back(math::Pose{unit(q, out), Vector3d::Zero()});
  ghost.opacity_first = static_cast<float>(0.35);
  ghost.opacity_last = 1.0f;
  ObjectSpec& body = add_object(out, "body", Primitive::cube, material(kColorBody));
  // Longest along the body axis, so the axis reads as the body's nose.
  const Vector3d dims = 0.2 * radius * Vector3d::Ones() + 0.42 * radius * in.body_axis.cwiseAbs();
  body.scale = Vector3d(dims.x(), dims.y() * 0.9, dims.z() * 0.6);
  body.ghost = std::move(ghost);
  for (std::size_t k = 0; k < at_steps.size(); ++k) {
    const double share = 0.3 + 0.7 * static_cast<double>(k) / static_cast<double>(at_steps.size() - 1);
    add(out, fmt::format("body_axis{}", k), "arrow",
        arrow(Vector3d::Zero(), radius * math::rotate(at_steps[k], in.body_axis), 0.016 * radius),
        material(towards_white(kMethodColor[m], share)));
  }
}

/// One method's path of the body axis over the sphere, and where it puts the body at equal
/// steps of t (k / (ghosts - 1)); the body itself too when it is the only method.
void add_method(Output& out, const InterpolationInput& in, int m) {
  constexpr int kSamples = 96;
  const double radius = in.radius;
  const auto method = static_cast<diagram::InterpolationMethod>(m);
  const std::string name = std::array{"slerp", "nlerp", "euler"}[static_cast<std::size_t>(m)];
  std::vector<Quaterniond> path_q;
  for (int k = 0; k <= kSamples; ++k) {
    path_q.push_back(diagram::interpolate_orientation(method, in.seq, in.from, in.to, static_cast<double>(k) / kSamples));
  }
  std::vector<Vector3d> path = diagram::sphere_path(path_q, in.body_axis);
  for (Vector3d& p : path) p *= 1.004 * radius;  // just outside the translucent sphere
  ObjectSpec& path_object = add(out, name + "_path", "tube", diagram::Tube{path, 0.012 * radius, false}, material(kMethodColor[m]));
  labelled(path_object, in.labels && in.methods.size() > 1,
           L(kMethodName[m]).anchor_(diagram::Anchor::middle).dx(10).dy(-20.0 * m).align_(Align::left).color_(kMethodColor[m]));
  if (in.ghosts < 2) return;
  std::vector<Quaterniond> at_steps;
  for (int k = 0; k < in.ghosts; ++k) {
    at_steps.push_back(diagram::interpolate_orientation(method, in.seq, in.from, in.to, static_cast<double>(k) / (in.ghosts - 1)));
  }
  std::vector<Vector3d> marks = diagram::sphere_path(at_steps, in.body_axis);
  for (Vector3d& p : marks) p *= radius;
  add(out, name + "_steps", "points", diagram::Points{marks, 0.035 * radius}, material(kMethodColor[m]));
  if (in.methods.size() == 1) add_ghosted_body(out, in, m, at_steps);
}

void expand_interpolation(const document::Value& value, Output& out) {
  const InterpolationInput in = read_interpolation(value);
  add(out, "sphere", "sphere", diagram::Sphere{in.radius}, material(kColorSphere, 0.18));
  for (int m : in.methods) add_method(out, in, m);
  if (in.labels) {
    const Quaterniond q0 = math::from_euler(in.seq, in.from).normalized(), q1 = math::from_euler(in.seq, in.to).normalized();
    add_world_label(out, L("q_0").at_(in.radius * math::rotate(q0, in.body_axis)).dx(-10).dy(10).align_(Align::bottom_right));
    add_world_label(out, L("q_1").at_(in.radius * math::rotate(q1, in.body_axis)).dx(10).dy(10).align_(Align::bottom_left));
  }
}

// ---- composition -------------------------------------------------------------------------------

void add_body(Output& out, const std::string& part, const Vector3d& at, const Quaterniond& q, double opacity) {
  ObjectSpec& body = add_object(out, part, Primitive::cube, material(kColorBody, opacity));
  body.scale = Vector3d(0.9, 0.5, 0.18);
  body.parent_from_object = math::Pose{unit(q, out), at};
  ObjectSpec& axes = add(out, part + "_axes", "triad", triad(0.75, 0.018, {"x", "y", "z"}), white());
  axes.parent_from_object = math::Pose{unit(q, out), at};
}

void expand_composition(const document::Value& value, Output& out) {
  const document::Map map(value, "composition", {"rotations", "names", "spacing", "labels"});
  const document::Value rotations_value = map.require("rotations");
  const std::vector<document::Value> items = rotations_value.as_sequence("rotations");
  if (items.size() != 2) {
    rotations_value.fail(fmt::format("rotations has {} entries; expected 2 (applied in that order)", items.size()));
  }
  const Quaterniond first = document::parse_orientation(items[0], Vector3d::Zero());
  const Quaterniond second = document::parse_orientation(items[1], Vector3d::Zero());
  std::array<std::string, 2> names{"q_1", "q_2"};
  if (auto n = map.find("names")) {
    const std::vector<document::Value> name_items = n->as_sequence("names");
    if (name_items.size() != 2) n->fail("names needs 2 entries, one per rotation");
    names = {name_items[0].as_string("name"), name_items[1].as_string("name")};
  }
  const double spacing = map.has("spacing") ? document::positive(map.get("spacing"), "spacing") : 2.6;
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
      add_world_label(out, L(captions[i]).at_(at + Vector3d(0, -1.05, 0)).align_(Align::top));
    }
    if (i > 0) {
      const Vector3d a = at + Vector3d(-spacing + 0.9, 1.0, 0), b = at + Vector3d(-0.9, 1.0, 0);
      labelled(add(out, fmt::format("step{}", i), "arrow", arrow(a, b, 0.016), material("#555555")), labels,
               L(names[i - 1]).anchor_(diagram::Anchor::middle).dy(8).align_(Align::bottom).size_(20));
    }
  }
  if (labels) {
    add_world_label(out, L(fmt::format("= wxyz({}, {}, {}, {})", fixed(both.w(), 3), fixed(both.x(), 3),
                                              fixed(both.y(), 3), fixed(both.z(), 3))).at_(Vector3d(spacing, -1.05, 0)).dy(-24).align_(Align::top).color_("#555555"));
  }
}

// ---- axis_angle and quaternion_circle -----------------------------------------------------------

void expand_axis_angle(const document::Value& value, Output& out) {
  const document::Map map(value, "axis_angle", {"axis", "angle_deg", "angle_rad", "labels", "text_at"});
  const Vector3d axis = nonzero_vec3(map.require("axis"), "axis");
  const double theta = angle_of(map, "angle_deg", "angle_rad", "axis_angle");
  const bool labels = flag(map, "labels", true);
  const Vector3d text_at = map.has("text_at") ? map.get("text_at").as_vec3("text_at") : Vector3d(0, -1.25, 0);
  const diagram::AxisAngleFigure f = diagram::axis_angle_figure(axis, theta);
  add(out, "sphere", "sphere", diagram::Sphere{1.0}, material(kColorSphere, 0.2));
  labelled(add(out, "u", "arrow", arrow(Vector3d::Zero(), 1.3 * f.unit_axis, 0.014), material(kAxisColorU)), labels,
           L("u").dx(10).align_(Align::left).size_(20));
  // The body frame before (faint) and after the turn.
  add(out, "before", "triad", triad(0.8, diagram::kDefaultShaftRadius, {}), white(0.3));
  ObjectSpec& after = add(out, "after", "triad", triad(0.8, diagram::kDefaultShaftRadius, {"x'", "y'", "z'"}), white());
  after.parent_from_object.rotation = unit(f.q, out);
  // θ about u, around the axis part-way up.
  Vector3d e = f.unit_axis.cross(Vector3d::UnitY());
  if (e.norm() < 0.3) e = f.unit_axis.cross(Vector3d::UnitX());
  ObjectSpec& arc_object = add(out, "theta", "arc", arc(f.unit_axis, e.normalized(), theta, 0.28, 0.007), material(kColorAngle));
  arc_object.parent_from_object.translation = 0.95 * f.unit_axis;
  labelled(arc_object, labels, L("θ").anchor_(diagram::Anchor::middle).size_(22));
  if (labels) {
    add_world_label(out, L("q = (cos θ/2, sin θ/2 u)").at_(text_at).align_(Align::top).size_(20));
    add_world_label(out, L(fmt::format("θ = {}°,  u = {}", fixed(theta / kDegToRad, 0), vec_text(f.unit_axis, 3))).at_(text_at).dy(-28).align_(Align::top).color_("#444444"));
    add_world_label(out, L(fmt::format("q = ({}, {})", fixed(f.w, 3), vec_text(f.vector_part, 3))).at_(text_at).dy(-52).align_(Align::top).color_("#444444"));
  }
}

void expand_quaternion_circle(const document::Value& value, Output& out) {
  const document::Map map(value, "quaternion_circle", {"angle_deg", "angle_rad", "labels"});
  const double theta = angle_of(map, "angle_deg", "angle_rad", "quaternion_circle");
  const bool labels = flag(map, "labels", true);
  // The plane of (w, |v|): q = cos(θ/2) + sin(θ/2) u lies on the unit circle at angle θ/2.
  const diagram::AxisAngleFigure f = diagram::axis_angle_figure(Vector3d::UnitZ(), theta);
  const double c = f.w, s = f.vector_part.z();
  const double shaft = 0.01;
  labelled(add(out, "w_axis", "arrow", arrow(Vector3d(-1.3, 0, 0), Vector3d(1.35, 0, 0), shaft), material("#444444")), labels,
           L("w").dx(8).align_(Align::left).size_(20));
  labelled(add(out, "v_axis", "arrow", arrow(Vector3d(0, -1.3, 0), Vector3d(0, 1.35, 0), shaft), material("#444444")), labels,
           L("sin(θ/2) along u").dy(8).align_(Align::bottom).size_(18));
  std::vector<Vector3d> circle = diagram::arc_points(Vector3d::Zero(), Vector3d::UnitZ(), Vector3d::UnitX(), 2 * kPi, 128);
  circle.pop_back();
  add(out, "circle", "tube", diagram::Tube{circle, 0.006, true}, material(kColorGuide));
  const Vector3d q(c, s, 0), minus_q(-c, -s, 0);
  labelled(add(out, "q", "arrow", arrow(Vector3d::Zero(), q, 0.014), material(kColorVRot)), labels,
           L("q").dx(10).dy(6).align_(Align::bottom_left).size_(22));
  dashed(out, "cos", q, Vector3d(c, 0, 0), 6, 0.005, kColorGuide);
  dashed(out, "sin", q, Vector3d(0, s, 0), 6, 0.005, kColorGuide);
  add(out, "points", "points", diagram::Points{{q, minus_q}, 0.035}, material(kColorVRot));
  labelled(add(out, "half_angle", "arc", arc(Vector3d::UnitZ(), Vector3d::UnitX(), theta / 2.0, 0.32, 0.006), material(kColorAngle)),
           labels, L("θ/2").anchor_(diagram::Anchor::middle).dx(6).align_(Align::left).size_(20));
  if (labels) {
    add_world_label(out, L(fmt::format("cos θ/2 = {}", fixed(c, 3))).at_(Vector3d(c / 2, 0, 0)).dy(-10).align_(Align::top).color_("#444444"));
    add_world_label(out, L(fmt::format("sin θ/2 = {}", fixed(s, 3))).at_(Vector3d(0, s / 2, 0)).dx(-10).align_(Align::right).color_("#444444"));
    // Below the point and to the left, off the circle's line (which runs on to the lower right).
    add_world_label(out, L("−q: same rotation").at_(minus_q).dx(-8).dy(-8).align_(Align::top_right).color_("#444444"));
  }
}

// ---- camera_card -------------------------------------------------------------------------------

/// A `camera_card:` entry, checked, and the card the math makes of it.
struct CameraCardInput {
  math::Pose pose;
  camera::Intrinsics k;
  int width = 640, height = 480;
  double depth = 1.0;
  bool labels = true;
  bool world_axes = true;
  std::optional<Vector3d> world_axes_at;
  diagram::CameraCard card;
};

camera::Intrinsics read_card_intrinsics(const document::Map& map, const document::Value& value, int width, int height) {
  if (map.has("fov_y_deg") && map.has("intrinsics")) value.fail("camera_card has both fov_y_deg and intrinsics; expected one");
  if (auto in = map.find("intrinsics")) {
    const document::Map km(*in, "intrinsics", {"fx", "fy", "cx", "cy"});
    return {document::positive(km.require("fx"), "fx"), document::positive(km.require("fy"), "fy"), km.require("cx").as_double("cx"),
            km.require("cy").as_double("cy")};
  }
  double fov = 45.0;
  if (auto f = map.find("fov_y_deg")) {
    fov = f->as_double("fov_y_deg");
    if (!(fov > 0.0 && fov < 180.0)) f->fail(fmt::format("fov_y_deg {} is outside (0, 180)", fov));
  }
  return camera::intrinsics_from_fov_y(fov * kDegToRad, width, height);
}

CameraCardInput read_camera_card(const document::Value& value) {
  const document::Map map(value, "camera_card",
                {"position", "orientation", "fov_y_deg", "intrinsics", "width", "height", "depth", "world_axes", "world_axes_at", "labels"});
  CameraCardInput in;
  if (auto p = map.find("position")) in.pose.translation = p->as_vec3("position");
  if (auto o = map.find("orientation")) in.pose.rotation = document::parse_orientation(*o, in.pose.translation);
  in.width = map.has("width") ? map.get("width").as_int("width") : 640;
  in.height = map.has("height") ? map.get("height").as_int("height") : 480;
  if (in.width < 1 || in.height < 1) value.fail(fmt::format("image size {}x{} must be positive", in.width, in.height));
  in.k = read_card_intrinsics(map, value, in.width, in.height);
  in.depth = map.has("depth") ? document::positive(map.get("depth"), "depth") : 1.0;
  in.labels = flag(map, "labels", true);
  in.card = diagram::camera_card(in.pose, in.k, in.width, in.height, in.depth);
  in.world_axes = flag(map, "world_axes", true);
  if (in.world_axes) {
    if (auto at = map.find("world_axes_at")) in.world_axes_at = at->as_vec3("world_axes_at");
  }
  return in;
}

/// The frustum at the camera's pose, and the image plane, faint, so the corners read as an image.
void add_card_frame(Output& out, const CameraCardInput& in) {
  const diagram::CameraCard& card = in.card;
  ObjectSpec& frustum = add(out, "frustum", "frustum", diagram::Frustum{in.k, in.width, in.height, in.depth, 0.008 * in.depth},
                            material("#555555"));
  frustum.parent_from_object = math::Pose{unit(in.pose.rotation, out), in.pose.translation};
  ObjectSpec& image = add(out, "image", "plane",
                          diagram::Plane{(card.corners[1] - card.corners[0]).norm(), (card.corners[3] - card.corners[0]).norm()},
                          material("#9ecae1", 0.25));
  // plane is in XZ facing +Y; the image plane is spanned by GL x and GL y, facing GL z:
  // turn +Y to +Z (x stays x, z becomes −y), then into the camera.
  image.parent_from_object = math::Pose{
      unit(in.pose.rotation * math::from_axis_angle(Vector3d::UnitX(), kPi / 2), out),
      0.25 * (card.corners[0] + card.corners[1] + card.corners[2] + card.corners[3])};
}

/// The OpenGL axes at the card's centre, and the OpenCV ones: the same colours, thinner and
/// longer, pointing the other way for y and z (OpenCV x is OpenGL x). Names beyond the heads,
/// along the axes as seen (clear of the heads whichever way they point).
void add_card_axes(Output& out, const CameraCardInput& in) {
  const diagram::CameraCard& card = in.card;
  const double axis_len = 0.55 * in.depth, shaft = 0.012 * in.depth;
  const char* names_gl[3] = {"x_{GL} = x_{CV}", "y_{GL}", "z_{GL}"};
  const char* names_cv[3] = {"", "y_{CV}", "z_{CV}"};
  for (std::size_t i = 0; i < 3; ++i) {
    const Vector3d gl_tip = card.centre + axis_len * card.gl_axes[i];
    labelled(add(out, fmt::format("gl{}", i), "arrow", arrow(card.centre, gl_tip, shaft), material(kAxisColor[i])),
             in.labels, beyond(out, L(names_gl[i]).color_(kAxisColor[i]), gl_tip, card.gl_axes[i], 8.0, 0.12 * in.depth));
    if (i == 0) continue;
    const Vector3d cv_tip = card.centre + 1.25 * axis_len * card.cv_axes[i];
    labelled(add(out, fmt::format("cv{}", i), "arrow", arrow(card.centre, cv_tip, 0.6 * shaft), material(kAxisColor[i])),
             in.labels, beyond(out, L(names_cv[i]).color_(kAxisColor[i]), cv_tip, card.cv_axes[i], 8.0, 0.12 * in.depth));
  }
}

/// The corners' pixel coordinates, outward from the image's middle when seen, off the image plane.
void add_corner_labels(Output& out, const diagram::CameraCard& card) {
  constexpr Align kAligns[4] = {Align::bottom_right, Align::bottom_left, Align::top_left, Align::top_right};
  const double ox[4] = {-6, 6, 6, -6}, oy[4] = {6, 6, -6, -6};
  for (std::size_t i = 0; i < 4; ++i) {
    LabelArgs corner = L(fmt::format("({}, {})", fixed(card.corner_pixels[i].x(), 0), fixed(card.corner_pixels[i].y(), 0))).at_(card.corners[i]).dx(ox[i]).dy(oy[i]).align_(kAligns[i]).size_(16).color_("#333333");
    if (const auto s = screen_dir(out, card.corners[i], card.corners[i] - card.principal_point)) corner = outward(corner, *s, 6.0);
    add_world_label(out, corner);
  }
}

void add_camera_card(Output& out, const CameraCardInput& in) {
  const diagram::CameraCard& card = in.card;
  add_card_frame(out, in);
  add_card_axes(out, in);
  if (in.labels) add_corner_labels(out, card);
  // u and v along the image from its top-left corner; their names beside the arrows, off the
  // image (they run along its top and left edges).
  const Vector3d c0 = card.corners[0];
  const double image_w = (card.corners[1] - c0).norm(), image_h = (card.corners[3] - c0).norm();
  const double shaft = 0.012 * in.depth;
  const Vector3d u_tip = c0 + 0.35 * image_w * card.cv_axes[0], v_tip = c0 + 0.35 * image_h * card.cv_axes[1];
  labelled(add(out, "u", "arrow", arrow(c0, u_tip, 0.6 * shaft), material("#333333")), in.labels,
           beside(out, L("u").size_(18), c0, u_tip, -card.cv_axes[1], 6.0, 0.05 * in.depth));
  labelled(add(out, "v", "arrow", arrow(c0, v_tip, 0.6 * shaft), material("#333333")), in.labels,
           beside(out, L("v").size_(18), c0, v_tip, -card.cv_axes[0], 6.0, 0.05 * in.depth));
  if (in.world_axes) {
    ObjectSpec& world = add(out, "world", "triad", triad(0.6 * in.depth, diagram::kDefaultShaftRadius, {"x_w", "y_w", "z_w"}), white());
    if (in.world_axes_at) world.parent_from_object.translation = *in.world_axes_at;
  }
}

void expand_camera_card(const document::Value& value, Output& out) { add_camera_card(out, read_camera_card(value)); }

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
    pose.translation = document::Value(camera["position"], &file_name).as_vec3("position");
    pose.rotation = document::parse_orientation(document::Value(camera["orientation"], &file_name), pose.translation);
    return pose;
  } catch (const InputError&) {
    return std::nullopt;
  }
}

/// Expands entry `i` of `diagrams:` (a mapping with one key, the element) into `out`.
void expand_entry(const document::Value& item, std::size_t i, const std::string& file_name, Output& out) {
  if (!item.is_map() || item.node().size() != 1) {
    item.fail(fmt::format("a diagrams entry is a mapping with one key, the element ({}); got {}",
                          kDiagramElementKeys, item.describe()));
  }
  const auto entry = item.node().begin();
  const std::string key = entry->first.as<std::string>();
  const document::Value element(entry->second, &file_name, entry->first.Mark());
  out.prefix = fmt::format("{}{}", key, i);
  if (key == "rodrigues") expand_rodrigues(element, out);
  else if (key == "gimbal") expand_gimbal(element, out);
  else if (key == "interpolation") expand_interpolation(element, out);
  else if (key == "composition") expand_composition(element, out);
  else if (key == "axis_angle") expand_axis_angle(element, out);
  else if (key == "quaternion_circle") expand_quaternion_circle(element, out);
  else if (key == "camera_card") expand_camera_card(element, out);
  else {
    const document::Value key_value(entry->first, &file_name);
    key_value.fail(fmt::format("unknown diagram element '{}'{}", document::quote_excerpt(key),
                               document::suggestion(key, {"rodrigues", "gimbal", "interpolation", "composition",
                                                "axis_angle", "quaternion_circle", "camera_card"})));
  }
}

std::string point_text(const Vector3d& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }

// The refusals of the scene parser (scene/diagram_parse.cpp) that computed values can meet,
// with its messages: the checks it makes of a written shape, for the shapes written here.
void check_arrow(const diagram::Arrow& a, const SourceLoc& loc) {
  const double length = (a.to - a.from).norm();
  if (length <= kSamePoint) {
    throw InputError(loc, fmt::format("arrow has zero length (from {} to {}); expected distinct points",
                                      point_text(a.from), point_text(a.to)));
  }
  if (a.head_length > length) {
    throw InputError(loc, fmt::format("head_length {} exceeds the arrow's length {}", a.head_length, length));
  }
}

void check_arc(const diagram::Arc& a, const SourceLoc& loc) {
  if (a.angle_rad == 0.0 || std::abs(a.angle_rad) > 2.0 * kPi + 1e-9) {
    throw InputError(loc, fmt::format("arc angle must be non-zero and at most one full turn (360°), got {}°",
                                      a.angle_rad * 180.0 / kPi));
  }
  if (a.tube_radius >= a.radius) {
    throw InputError(loc, fmt::format("tube_radius {} must be less than the radius {}", a.tube_radius, a.radius));
  }
  const double arc_length = std::abs(a.angle_rad) * a.radius;
  if (a.head_length >= arc_length) {
    throw InputError(loc, fmt::format("head_length {} must be shorter than the arc ({} m along it)", a.head_length, arc_length));
  }
}

void check_tube(const diagram::Tube& t, const SourceLoc& loc) {
  const std::size_t n = t.points.size();
  for (std::size_t i = 0; i < (t.closed ? n : n - 1); ++i) {
    const std::size_t j = (i + 1) % n;
    if ((t.points[j] - t.points[i]).norm() <= kSamePoint) {
      throw InputError(loc, fmt::format("point {} {} coincides with point {}; expected consecutive points apart",
                                        j + 1, point_text(t.points[j]), i + 1));
    }
  }
}

void check_frustum(const diagram::Frustum& f, const SourceLoc& loc) {
  for (const auto& [what, n] : {std::pair{"width", f.width}, std::pair{"height", f.height}}) {
    if (n < 1 || n > render::kMaxImageSide) {
      throw InputError(loc, fmt::format("{} must be within 1…{} pixels, got {}", what, render::kMaxImageSide, n));
    }
  }
}

void check_triad(const diagram::Triad& t, const SourceLoc& loc) {
  if (diagram::kDefaultHeadLengthFactor * t.shaft_radius > t.length) {
    throw InputError(loc, fmt::format("triad length {} is too short for shaft_radius {} (the heads are {} long)",
                                      t.length, t.shaft_radius, diagram::kDefaultHeadLengthFactor * t.shaft_radius));
  }
}

}  // namespace

ExpandedDiagrams expand_diagrams(YAML::Node& root, const std::string& file_name,
                                 math::NormalisationReport* normalisations) {
  ExpandedDiagrams expanded;
  if (!root.IsMap() || !root["diagrams"]) return expanded;
  const document::Value diagrams(root["diagrams"], &file_name, normalisations);
  const std::vector<document::Value> items = diagrams.as_sequence("diagrams");
  const std::optional<math::Pose> view = fixed_camera(root, file_name);
  for (std::size_t i = 0; i < items.size(); ++i) {
    Output out;
    out.view = view;
    out.loc = SourceLoc{file_name, 0, 0};
    expand_entry(items[i], i, file_name, out);
    for (ObjectSpec& o : out.objects) expanded.objects.push_back(std::move(o));
    for (diagram::LabelSpec& l : out.labels) expanded.labels.push_back(std::move(l));
  }
  root.remove("diagrams");
  return expanded;
}

ExpandedDiagrams expand_camera_card(const CameraCardElement& element, const std::optional<math::Pose>& view,
                                    const std::string& file_name) {
  Output out;
  out.view = view;
  out.loc = SourceLoc{file_name, 0, 0};
  out.prefix = "camera_card0";
  CameraCardInput in;
  // Normalised as a written orientation is (so a card renders the same either way).
  in.pose = math::Pose{math::normalized_within(element.world_from_camera.rotation, 1e-6, out.loc),
                       element.world_from_camera.translation};
  in.k = element.intrinsics;
  in.width = element.width;
  in.height = element.height;
  in.depth = element.depth_m;
  in.world_axes_at = element.world_axes_at;
  in.card = diagram::camera_card(in.pose, in.k, in.width, in.height, in.depth);
  add_camera_card(out, in);
  return ExpandedDiagrams{std::move(out.objects), std::move(out.labels)};
}

void build_diagram_mesh(ObjectSpec& object) {
  auto* d = std::get_if<diagram::DiagramSource>(&object.source);
  if (!d) return;
  if (const auto* a = std::get_if<diagram::Arrow>(&d->shape)) check_arrow(*a, object.loc);
  if (const auto* a = std::get_if<diagram::Arc>(&d->shape)) check_arc(*a, object.loc);
  if (const auto* t = std::get_if<diagram::Tube>(&d->shape)) check_tube(*t, object.loc);
  if (const auto* f = std::get_if<diagram::Frustum>(&d->shape)) check_frustum(*f, object.loc);
  if (const auto* t = std::get_if<diagram::Triad>(&d->shape)) check_triad(*t, object.loc);
  d->mesh = diagram::diagram_mesh(d->shape);
}

}  // namespace quatcam::scene::detail
