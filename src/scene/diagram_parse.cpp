#include "scene/detail/diagram_parse.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "document/values.h"
#include "image/color.h"
#include "scene/scene.h"
#include "text/font.h"

namespace quatcam::scene::detail {
namespace {

using Eigen::Vector3d;

constexpr double kPi = std::numbers::pi;
/// Points closer than this are the same point (1 nm: far below any drawn size).
constexpr double kSamePoint = 1e-9;
/// Most ghosts, trace samples, grid lines a side and points (a guard against typos like 1e6).
constexpr int kMaxGhosts = 1000;
constexpr int kMaxTraceSamples = 100000;
constexpr double kMaxGridLines = 1000.0;

constexpr std::string_view kShapeKeys[] = {
    "arrow", "arc", "torus", "sphere", "cylinder", "cone", "plane", "grid",
    "tube", "polyline", "points", "frustum", "triad", "trace"};

std::string vec_text(const Vector3d& v) { return fmt::format("[{}, {}, {}]", v.x(), v.y(), v.z()); }

float unit_interval(const document::Value& v, std::string_view what) {
  const double x = v.as_double(what);
  if (x < 0.0 || x > 1.0) v.fail(fmt::format("{} must be within 0…1, got {}", what, x));
  return static_cast<float>(x);
}

Vector3d unit_direction(const document::Value& v, std::string_view what) {
  const Vector3d d = v.as_vec3(what);
  if (d.norm() <= kSamePoint) v.fail(fmt::format("{} must not be zero; expected a direction", what));
  return d.normalized();
}

/// Angle from `angle_deg` or `angle_rad` (exactly one).
double angle_rad(const document::Map& map, std::string_view what) {
  if (map.has("angle_deg") && map.has("angle_rad")) {
    map.get("angle_rad").fail(fmt::format("{} has both angle_deg and angle_rad; expected one of them", what));
  }
  if (auto v = map.find("angle_deg")) return v->as_double("angle_deg") * kPi / 180.0;
  if (auto v = map.find("angle_rad")) return v->as_double("angle_rad");
  map.self().fail(fmt::format("{} needs 'angle_deg' or 'angle_rad'", what));
}

std::vector<Vector3d> point_list(const document::Value& v, std::string_view what, std::size_t at_least) {
  std::vector<Vector3d> points;
  for (const document::Value& item : v.as_sequence(what)) points.push_back(item.as_vec3("a point"));
  if (points.size() < at_least) {
    v.fail(fmt::format("{} needs at least {} points, got {}", what, at_least, points.size()));
  }
  return points;
}

/// Consecutive points must be apart (the tube's direction between them is defined).
void check_apart(const document::Value& v, const std::vector<Vector3d>& points, bool closed) {
  const std::size_t n = points.size();
  const std::size_t segments = closed ? n : n - 1;
  for (std::size_t i = 0; i < segments; ++i) {
    const std::size_t j = (i + 1) % n;
    if ((points[j] - points[i]).norm() <= kSamePoint) {
      const auto items = v.as_sequence("points");
      items[j].fail(fmt::format("point {} {} coincides with point {}; expected consecutive points apart",
                                j + 1, vec_text(points[j]), i + 1));
    }
  }
}

diagram::Arrow parse_arrow(const document::Value& value) {
  const document::Map map(value, "arrow", {"from", "to", "origin", "vector", "shaft_radius", "head_radius", "head_length"});
  diagram::Arrow a;
  if (map.has("from") && map.has("origin")) map.get("origin").fail("arrow has both from and origin; expected one of them");
  if (map.has("to") == map.has("vector")) {
    if (map.has("to")) map.get("vector").fail("arrow has both to and vector; expected one of them");
    value.fail("arrow needs 'to' (with 'from') or 'vector' (with 'origin')");
  }
  if (auto v = map.find("from")) a.from = v->as_vec3("from");
  if (auto v = map.find("origin")) a.from = v->as_vec3("origin");
  const document::Value end = map.has("to") ? map.get("to") : map.get("vector");
  a.to = map.has("to") ? end.as_vec3("to") : Vector3d(a.from + end.as_vec3("vector"));
  const double length = (a.to - a.from).norm();
  if (length <= kSamePoint) {
    end.fail(fmt::format("arrow has zero length (from {} to {}); expected distinct points", vec_text(a.from), vec_text(a.to)));
  }
  a.shaft_radius = document::positive_or(map, "shaft_radius", diagram::kDefaultShaftRadius);
  a.head_radius = document::positive_or(map, "head_radius", diagram::kDefaultHeadRadiusFactor * a.shaft_radius);
  a.head_length = std::min(diagram::kDefaultHeadLengthFactor * a.shaft_radius, diagram::kMaxDefaultHeadShare * length);
  if (auto v = map.find("head_length")) {
    a.head_length = document::positive(*v, "head_length");
    if (a.head_length > length) v->fail(fmt::format("head_length {} exceeds the arrow's length {}", a.head_length, length));
  }
  return a;
}

diagram::Arc parse_arc(const document::Value& value) {
  const document::Map map(value, "arc", {"axis", "from", "angle_deg", "angle_rad", "radius", "tube_radius",
                               "head", "head_radius", "head_length"});
  diagram::Arc arc;
  arc.axis = unit_direction(map.require("axis"), "axis");
  const document::Value from = map.require("from");
  const Vector3d f = from.as_vec3("from");
  const Vector3d perp = f - f.dot(arc.axis) * arc.axis;
  if (perp.norm() <= 1e-9 * std::max(1.0, f.norm())) {
    from.fail(fmt::format("from {} is parallel to the axis (or zero); expected a direction off the axis", vec_text(f)));
  }
  arc.from = perp.normalized();
  arc.angle_rad = angle_rad(map, "arc");
  if (arc.angle_rad == 0.0 || std::abs(arc.angle_rad) > 2.0 * kPi + 1e-9) {
    const document::Value v = map.has("angle_deg") ? map.get("angle_deg") : map.get("angle_rad");
    v.fail(fmt::format("arc angle must be non-zero and at most one full turn (360°), got {}°", arc.angle_rad * 180.0 / kPi));
  }
  arc.radius = document::positive_or(map, "radius", arc.radius);
  arc.tube_radius = document::positive_or(map, "tube_radius", arc.tube_radius);
  if (arc.tube_radius >= arc.radius) {
    map.has("tube_radius") ? map.get("tube_radius").fail(fmt::format("tube_radius {} must be less than the radius {}", arc.tube_radius, arc.radius))
                           : map.get("radius").fail(fmt::format("radius {} must exceed the tube_radius {}", arc.radius, arc.tube_radius));
  }
  if (auto v = map.find("head")) arc.head = v->as_bool("head");
  arc.head_radius = document::positive_or(map, "head_radius", diagram::kDefaultHeadRadiusFactor * arc.tube_radius);
  const double arc_length = std::abs(arc.angle_rad) * arc.radius;
  arc.head_length = std::min(diagram::kDefaultHeadLengthFactor * arc.tube_radius, diagram::kMaxDefaultHeadShare * arc_length);
  if (auto v = map.find("head_length")) {
    arc.head_length = document::positive(*v, "head_length");
    if (arc.head_length >= arc_length) v->fail(fmt::format("head_length {} must be shorter than the arc ({} m along it)", arc.head_length, arc_length));
  }
  return arc;
}

diagram::Torus parse_torus(const document::Value& value) {
  const document::Map map(value, "torus", {"radius", "tube_radius"});
  diagram::Torus t;
  t.radius = document::positive_or(map, "radius", t.radius);
  t.tube_radius = document::positive_or(map, "tube_radius", t.tube_radius);
  if (t.tube_radius >= t.radius) {
    const document::Value v = map.has("tube_radius") ? map.get("tube_radius") : map.get("radius");
    v.fail(fmt::format("tube_radius {} must be less than the radius {}", t.tube_radius, t.radius));
  }
  return t;
}

diagram::Cylinder parse_cylinder(const document::Value& value) {
  const document::Map map(value, "cylinder", {"from", "to", "radius"});
  diagram::Cylinder c;
  if (auto v = map.find("from")) c.from = v->as_vec3("from");
  const document::Value to = map.require("to");
  c.to = to.as_vec3("to");
  if ((c.to - c.from).norm() <= kSamePoint) to.fail(fmt::format("cylinder has zero length (from {} to {}); expected distinct points", vec_text(c.from), vec_text(c.to)));
  c.radius = document::positive_or(map, "radius", c.radius);
  return c;
}

diagram::Cone parse_cone(const document::Value& value) {
  const document::Map map(value, "cone", {"base", "apex", "radius"});
  diagram::Cone c;
  if (auto v = map.find("base")) c.base = v->as_vec3("base");
  const document::Value apex = map.require("apex");
  c.apex = apex.as_vec3("apex");
  if ((c.apex - c.base).norm() <= kSamePoint) apex.fail(fmt::format("cone has zero height (apex {} at its base); expected distinct points", vec_text(c.apex)));
  c.radius = document::positive_or(map, "radius", c.radius);
  return c;
}

diagram::Plane parse_plane(const document::Value& value) {
  const document::Map map(value, "plane", {"size"});
  diagram::Plane p;
  if (auto v = map.find("size")) {
    if (v->is_sequence()) {
      const auto s = v->as_doubles(2, "size");
      if (!(s[0] > 0.0 && s[1] > 0.0)) v->fail(fmt::format("size must be positive, got [{}, {}]", s[0], s[1]));
      p.size_x = s[0];
      p.size_z = s[1];
    } else {
      p.size_x = p.size_z = document::positive(*v, "size");
    }
  }
  return p;
}

diagram::Grid parse_grid(const document::Value& value) {
  const document::Map map(value, "grid", {"size", "step", "line"});
  diagram::Grid g;
  g.size = document::positive_or(map, "size", g.size);
  g.step = document::positive_or(map, "step", g.step);
  g.line = document::positive_or(map, "line", g.line);
  const double lines = g.size / g.step;
  const document::Value where = map.has("step") ? map.get("step") : map.has("size") ? map.get("size") : value;
  if (std::abs(lines - std::round(lines)) > 1e-9 * std::max(1.0, lines)) {
    where.fail(fmt::format("grid size {} is not a whole number of steps {}; expected size = k step", g.size, g.step));
  }
  if (lines > kMaxGridLines) where.fail(fmt::format("grid of {} steps a side; at most {}", lines, kMaxGridLines));
  return g;
}

diagram::Tube parse_tube(const document::Value& value, bool polyline) {
  const document::Map map(value, polyline ? "polyline" : "tube", {"points", "radius", "closed"});
  diagram::Tube t;
  t.radius = polyline ? 0.004 : 0.01;
  if (auto v = map.find("closed")) t.closed = v->as_bool("closed");
  const document::Value points = map.require("points");
  t.points = point_list(points, "points", t.closed ? 3 : 2);
  check_apart(points, t.points, t.closed);
  t.radius = document::positive_or(map, "radius", t.radius);
  return t;
}

diagram::Points parse_points(const document::Value& value) {
  const document::Map map(value, "points", {"points", "radius"});
  diagram::Points p;
  p.points = point_list(map.require("points"), "points", 1);
  p.radius = document::positive_or(map, "radius", p.radius);
  return p;
}

int pixels(const document::Value& v, std::string_view what) {
  const int n = v.as_int(what);
  if (n < 1 || n > render::kMaxImageSide) v.fail(fmt::format("{} must be within 1…{} pixels, got {}", what, render::kMaxImageSide, n));
  return n;
}

diagram::Frustum parse_frustum(const document::Value& value, const RenderSettings& render) {
  const document::Map map(value, "frustum", {"fov_y_deg", "intrinsics", "width", "height", "depth", "line"});
  diagram::Frustum f;
  f.width = map.has("width") ? pixels(map.get("width"), "width") : render.width;
  f.height = map.has("height") ? pixels(map.get("height"), "height") : render.height;
  if (map.has("fov_y_deg") && map.has("intrinsics")) {
    map.get("intrinsics").fail("frustum has both fov_y_deg and intrinsics; expected one of them");
  }
  if (auto v = map.find("intrinsics")) {
    const document::Map k(*v, "intrinsics", {"fx", "fy", "cx", "cy"});
    f.intrinsics.fx = document::positive(k.require("fx"), "fx");
    f.intrinsics.fy = document::positive(k.require("fy"), "fy");
    f.intrinsics.cx = k.require("cx").as_double("cx");
    f.intrinsics.cy = k.require("cy").as_double("cy");
  } else {
    double fov = kDefaultFovYDeg;
    if (auto fv = map.find("fov_y_deg")) {
      fov = fv->as_double("fov_y_deg");
      if (!(fov > 0.0 && fov < 180.0)) fv->fail(fmt::format("fov_y_deg must be between 0 and 180 (exclusive), got {}", fov));
    }
    f.intrinsics = camera::intrinsics_from_fov_y(fov * kPi / 180.0, f.width, f.height);
  }
  f.depth = document::positive_or(map, "depth", f.depth);
  f.line = document::positive_or(map, "line", f.line);
  return f;
}

diagram::Triad parse_triad(const document::Value& value) {
  const document::Map map(value, "triad", {"length", "shaft_radius", "labels"});
  diagram::Triad t;
  t.length = document::positive_or(map, "length", t.length);
  t.shaft_radius = document::positive_or(map, "shaft_radius", t.shaft_radius);
  if (diagram::kDefaultHeadLengthFactor * t.shaft_radius > t.length) {
    const document::Value v = map.has("shaft_radius") ? map.get("shaft_radius") : map.get("length");
    v.fail(fmt::format("triad length {} is too short for shaft_radius {} (the heads are {} long)", t.length,
                       t.shaft_radius, diagram::kDefaultHeadLengthFactor * t.shaft_radius));
  }
  if (auto v = map.find("labels")) {
    if (v->is_scalar() && (v->node().Scalar() == "false" || v->node().Scalar() == "true")) {
      t.show_labels = v->as_bool("labels");
    } else {
      const auto items = v->as_sequence("labels");
      if (items.size() != 3) v->fail(fmt::format("labels must be three texts [x, y, z] or false, got {} entries", items.size()));
      for (std::size_t i = 0; i < 3; ++i) t.labels[i] = items[i].as_string("a label");
    }
  }
  return t;
}

diagram::Trace parse_trace(const document::Value& value) {
  const document::Map map(value, "trace", {"object", "camera", "body_point", "from", "to", "samples", "radius", "closed"});
  diagram::Trace t;
  t.loc = value.loc();
  if (map.has("object") == map.has("camera")) {
    if (map.has("object")) map.get("camera").fail("trace has both object and camera; expected one of them");
    value.fail("trace needs 'object: NAME' or 'camera: true'");
  }
  if (auto v = map.find("camera")) {
    if (!v->as_bool("camera")) v->fail("camera: false traces nothing; expected camera: true or object: NAME");
    t.object_name.clear();  // the scene camera
  } else {
    t.object_name = map.get("object").as_string("object");
    t.loc = map.get("object").loc();
  }
  if (auto v = map.find("body_point")) t.body_point = v->as_vec3("body_point");
  if (auto v = map.find("from")) t.from_s = v->as_double("from");
  if (auto v = map.find("to")) t.to_s = v->as_double("to");
  if (t.from_s && t.to_s && !(*t.to_s > *t.from_s)) {
    map.get("to").fail(fmt::format("trace to ({} s) must be after from ({} s)", *t.to_s, *t.from_s));
  }
  if (auto v = map.find("samples")) {
    t.samples = v->as_int("samples");
    if (t.samples < 2 || t.samples > kMaxTraceSamples) v->fail(fmt::format("samples must be within 2…{}, got {}", kMaxTraceSamples, t.samples));
  }
  t.radius = document::positive_or(map, "radius", t.radius);
  if (auto v = map.find("closed")) t.closed = v->as_bool("closed");
  return t;
}

std::optional<diagram::Anchor> anchor_named(std::string_view name) {
  if (name == "origin") return diagram::Anchor::origin;
  if (name == "start") return diagram::Anchor::start;
  if (name == "middle") return diagram::Anchor::middle;
  if (name == "end") return diagram::Anchor::end;
  return std::nullopt;
}

std::optional<render::Label::Align> align_named(std::string_view name) {
  using A = render::Label::Align;
  static const std::pair<std::string_view, A> kNames[] = {
      {"center", A::center}, {"left", A::left}, {"right", A::right}, {"top", A::top},
      {"bottom", A::bottom}, {"top_left", A::top_left}, {"top_right", A::top_right},
      {"bottom_left", A::bottom_left}, {"bottom_right", A::bottom_right}};
  for (const auto& [n, a] : kNames) {
    if (n == name) return a;
  }
  return std::nullopt;
}

const Eigen::Vector3f kLabelColor = Eigen::Vector3f::Zero();  // black text with a white halo

diagram::LabelSpec parse_label(const document::Value& value, bool world) {
  diagram::LabelSpec label;
  label.loc = value.loc();
  label.color = kLabelColor;
  if (!world && value.is_scalar()) {
    label.text = value.as_string("label");
    return label;
  }
  const document::Map map(value, "label", {"text", "at", "size", "color", "outline", "outline_color", "offset", "align"});
  label.text = map.require("text").as_string("text");
  if (world) {
    label.at = map.require("at").as_vec3("at");
    label.at_given = true;
  } else if (auto v = map.find("at")) {
    label.at_given = true;
    if (v->is_sequence()) {
      label.at = v->as_vec3("at");
    } else {
      const std::string name = v->as_string("at");
      const auto anchor = anchor_named(name);
      if (!anchor) v->fail(fmt::format("unknown anchor '{}'{}", document::quote_excerpt(name), document::suggestion(name, {"origin", "start", "middle", "end"})));
      label.at = *anchor;
    }
  }
  if (auto v = map.find("size")) label.size_px = static_cast<float>(document::positive(*v, "size"));
  if (auto v = map.find("color")) label.color = document::parse_color(*v, "color");
  if (auto v = map.find("outline_color")) label.outline_color = document::parse_color(*v, "outline_color");
  if (auto v = map.find("outline")) {
    const double o = v->as_double("outline");
    if (o < 0.0) v->fail(fmt::format("outline must not be negative, got {}", o));
    label.outline_px = static_cast<float>(o);
  }
  if (auto v = map.find("offset")) {
    const auto o = v->as_doubles(2, "offset");
    label.offset_px = Eigen::Vector2f(static_cast<float>(o[0]), static_cast<float>(o[1]));
  }
  if (auto v = map.find("align")) {
    const std::string name = v->as_string("align");
    const auto align = align_named(name);
    if (!align) {
      v->fail(fmt::format("unknown align '{}'{}", document::quote_excerpt(name),
                          document::suggestion(name, {"center", "left", "right", "top", "bottom", "top_left",
                                            "top_right", "bottom_left", "bottom_right"})));
    }
    label.align = *align;
  }
  return label;
}

math::Pose parse_pose(const document::Value& value) {
  const document::Map map(value, "ghost pose", {"position", "orientation"});
  math::Pose pose;
  if (auto v = map.find("position")) pose.translation = v->as_vec3("position");
  if (auto v = map.find("orientation")) pose.rotation = document::parse_orientation(*v, pose.translation);
  return pose;
}

std::size_t object_named(const Scene& scene, const std::string& name, const SourceLoc& loc) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].name == name) return i;
  }
  std::string names;
  for (const ObjectSpec& o : scene.objects) names += (names.empty() ? "" : ", ") + o.name;
  throw InputError(loc, fmt::format("trace object '{}' names no object (objects: {}); for the scene "
                                    "camera write camera: true", name, names.empty() ? "none" : names));
}

/// render.duration, else the time of the last key of any motion, else 0.
double scene_end_s(const Scene& scene) {
  if (scene.render.duration_s) return *scene.render.duration_s;
  double end = 0.0;
  if (scene.camera.motion.last_key_s) end = std::max(end, *scene.camera.motion.last_key_s);
  for (const ObjectSpec& o : scene.objects) {
    if (o.motion.last_key_s) end = std::max(end, *o.motion.last_key_s);
  }
  return end;
}

Eigen::Affine3d placed(const math::Pose& pose, const Vector3d& scale) {
  return pose.isometry() * Eigen::Scaling(scale);
}

}  // namespace

std::optional<std::string> diagram_key(const document::Map& object) {
  std::optional<std::string> found;
  for (const std::string& key : object.keys()) {
    if (std::find(std::begin(kShapeKeys), std::end(kShapeKeys), key) == std::end(kShapeKeys)) continue;
    if (found) object.get(key).fail(fmt::format("object has both {} and {}; expected one shape", *found, key));
    found = key;
  }
  return found;
}

diagram::DiagramSource parse_diagram(const document::Value& value, const std::string& key, const RenderSettings& render) {
  diagram::DiagramSource d;
  d.kind = key;
  if (key == "arrow") d.shape = parse_arrow(value);
  else if (key == "arc") d.shape = parse_arc(value);
  else if (key == "torus") d.shape = parse_torus(value);
  else if (key == "sphere") {
    const document::Map map(value, "sphere", {"radius"});
    d.shape = diagram::Sphere{document::positive_or(map, "radius", 1.0)};
  } else if (key == "cylinder") d.shape = parse_cylinder(value);
  else if (key == "cone") d.shape = parse_cone(value);
  else if (key == "plane") d.shape = parse_plane(value);
  else if (key == "grid") d.shape = parse_grid(value);
  else if (key == "tube" || key == "polyline") d.shape = parse_tube(value, key == "polyline");
  else if (key == "points") d.shape = parse_points(value);
  else if (key == "frustum") d.shape = parse_frustum(value, render);
  else if (key == "triad") d.shape = parse_triad(value);
  else if (key == "trace") {
    d.trace = parse_trace(value);
    return d;  // the tube is built by finish_diagrams
  } else {
    throw PreconditionError("parse_diagram", fmt::format("unknown shape key '{}'", key));
  }
  d.mesh = diagram::diagram_mesh(d.shape);
  return d;
}

std::vector<diagram::LabelSpec> parse_object_labels(const document::Value& value) {
  std::vector<diagram::LabelSpec> labels;
  if (value.is_sequence()) {
    for (const document::Value& item : value.as_sequence("label")) labels.push_back(parse_label(item, false));
  } else {
    labels.push_back(parse_label(value, false));
  }
  return labels;
}

void check_label_anchors(const std::vector<diagram::LabelSpec>& labels, const diagram::Shape* shape) {
  const bool has_ends = shape && (std::holds_alternative<diagram::Arrow>(*shape) || std::holds_alternative<diagram::Arc>(*shape) ||
                                  std::holds_alternative<diagram::Tube>(*shape) || std::holds_alternative<diagram::Cylinder>(*shape) ||
                                  std::holds_alternative<diagram::Cone>(*shape));
  for (const diagram::LabelSpec& label : labels) {
    const auto* anchor = std::get_if<diagram::Anchor>(&label.at);
    if (!label.at_given || !anchor || *anchor == diagram::Anchor::origin || has_ends) continue;
    throw InputError(label.loc, "this object has no start, middle or end to anchor a label at (only arrows, arcs, "
                                "tubes, polylines, traces, cylinders and cones have them); expected at: origin or "
                                "a point [x, y, z]");
  }
}

void check_label_texts(const Scene& scene) {
  auto check = [](const diagram::LabelSpec& label) {
    if (!(label.size_px > 0.0f)) return;  // the size's own check reports it
    try {
      text::measure_markup(text::default_font(), label.text, label.size_px);
    } catch (const InputError& e) {
      throw InputError(label.loc, fmt::format("label '{}': {}", document::quote_excerpt(label.text), e.message()));
    }
  };
  for (const ObjectSpec& object : scene.objects)
    for (const diagram::LabelSpec& label : object.labels) check(label);
  for (const diagram::LabelSpec& label : scene.labels) check(label);
}

std::vector<diagram::LabelSpec> parse_world_labels(const document::Value& value) {
  std::vector<diagram::LabelSpec> labels;
  for (const document::Value& item : value.as_sequence("labels")) labels.push_back(parse_label(item, true));
  return labels;
}

diagram::Ghost parse_ghost(const document::Value& value) {
  const document::Map map(value, "ghost", {"count", "from", "to", "times", "poses", "opacity"});
  diagram::Ghost g;
  g.loc = value.loc();
  const int forms = int{map.has("count") || map.has("from") || map.has("to")} + int{map.has("times")} + int{map.has("poses")};
  if (forms != 1) {
    value.fail(forms == 0 ? "ghost needs count (with from, to), times or poses"
                          : "ghost has more than one of count/from/to, times and poses; expected one form");
  }
  if (map.has("count") || map.has("from") || map.has("to")) {
    const document::Value count_value = map.require("count");
    const int count = count_value.as_int("count");
    if (count < 1 || count > kMaxGhosts) count_value.fail(fmt::format("count must be within 1…{}, got {}", kMaxGhosts, count));
    const double from = map.require("from").as_double("from");
    const document::Value to_value = map.require("to");
    const double to = to_value.as_double("to");
    if (!(to >= from)) to_value.fail(fmt::format("ghost to ({} s) must not be before from ({} s)", to, from));
    if (count > 1 && !(to > from)) to_value.fail(fmt::format("ghost of {} poses needs to after from, got both {} s", count, to));
    for (int k = 0; k < count; ++k) {
      g.times_s.push_back(count == 1 ? to : from + (to - from) * k / (count - 1));
    }
  } else if (auto v = map.find("times")) {
    for (const document::Value& item : v->as_sequence("times")) g.times_s.push_back(item.as_double("a time"));
    if (g.times_s.empty() || g.times_s.size() > static_cast<std::size_t>(kMaxGhosts)) {
      v->fail(fmt::format("times must list 1…{} times, got {}", kMaxGhosts, g.times_s.size()));
    }
  } else {
    const document::Value poses = map.get("poses");
    for (const document::Value& item : poses.as_sequence("poses")) g.poses.push_back(parse_pose(item));
    if (g.poses.empty() || g.poses.size() > static_cast<std::size_t>(kMaxGhosts)) {
      poses.fail(fmt::format("poses must list 1…{} poses, got {}", kMaxGhosts, g.poses.size()));
    }
  }
  if (auto v = map.find("opacity")) {
    const auto items = v->as_sequence("opacity");
    if (items.size() != 2) v->fail(fmt::format("opacity must be [first, last], got {} entries", items.size()));
    g.opacity_first = unit_interval(items[0], "opacity");
    g.opacity_last = unit_interval(items[1], "opacity");
  }
  return g;
}

void finish_diagrams(Scene& scene) {
  // Traces first: they build meshes only, and ghosts may show a trace object.
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    auto* d = std::get_if<diagram::DiagramSource>(&scene.objects[i].source);
    if (!d || !d->trace) continue;
    diagram::Trace& t = *d->trace;
    if (!t.object_name.empty()) {
      t.object = object_named(scene, t.object_name, t.loc);
      if (*t.object == i) throw InputError(t.loc, fmt::format("trace '{}' cannot trace itself", scene.objects[i].name));
    }
    const double from = t.from_s.value_or(0.0);
    const double to = t.to_s ? *t.to_s : scene_end_s(scene);
    if (!(to > from)) {
      throw InputError(t.loc, fmt::format("trace from {} s to {} s is empty; give to after from (the scene ends "
                                          "at {} s)", from, to, scene_end_s(scene)));
    }
    diagram::Tube tube;
    tube.radius = t.radius;
    tube.closed = t.closed;
    for (int k = 0; k < t.samples; ++k) {
      const double t_s = from + (to - from) * k / (t.samples - 1);
      const ScenePoses poses = poses_at(scene, t_s);
      const Vector3d p = t.object ? Vector3d(poses.world_from_object[*t.object] * poses.scale[*t.object].cwiseProduct(t.body_point))
                                  : Vector3d(poses.world_from_camera * t.body_point);
      if (tube.points.empty() || (p - tube.points.back()).norm() > kSamePoint) tube.points.push_back(p);
    }
    if (tube.closed && tube.points.size() > 2 && (tube.points.back() - tube.points.front()).norm() <= kSamePoint) {
      tube.points.pop_back();  // the loop comes back to its start: that point is already there
    }
    if (tube.points.size() < (tube.closed ? 3u : 2u)) {
      throw InputError(t.loc, fmt::format("trace of {} does not move between {} s and {} s; nothing to draw",
                                          t.object_name.empty() ? "the camera" : "'" + t.object_name + "'", from, to));
    }
    d->shape = std::move(tube);
    d->mesh = diagram::diagram_mesh(d->shape);
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    ObjectSpec& object = scene.objects[i];
    if (!object.ghost) continue;
    const diagram::Ghost& g = *object.ghost;
    object.ghost_poses.clear();
    const std::size_t n = g.poses.empty() ? g.times_s.size() : g.poses.size();
    for (std::size_t k = 0; k < n; ++k) {
      diagram::GhostPose ghost;
      if (g.poses.empty()) {
        const ScenePoses poses = poses_at(scene, g.times_s[k]);
        ghost.world_from_object = placed(poses.world_from_object[i], poses.scale[i]);
      } else {
        ghost.world_from_object = placed(g.poses[k], object.scale);
      }
      ghost.opacity = diagram::ghost_opacity(g, k, n);
      object.ghost_poses.push_back(ghost);
    }
  }
}

render::Label to_render_label(const diagram::LabelSpec& label, const Vector3d& anchor_world) {
  render::Label out;
  out.anchor_world = anchor_world;
  out.text = label.text;
  out.size_px = label.size_px;
  out.color = label.color;
  out.outline_color = label.outline_color;
  out.outline_px = label.outline_px;
  out.offset_px = label.offset_px;
  out.align = label.align;
  return out;
}

void append_object_labels(const ObjectSpec& object, const Eigen::Affine3d& world_from_object,
                          std::vector<render::Label>& out) {
  const auto* d = std::get_if<diagram::DiagramSource>(&object.source);
  for (const diagram::LabelSpec& label : object.labels) {
    Vector3d local = Vector3d::Zero();
    if (const auto* p = std::get_if<Vector3d>(&label.at)) {
      local = *p;
    } else if (d) {
      local = diagram::anchor_point(d->shape, label.at_given ? std::get<diagram::Anchor>(label.at) : diagram::default_anchor(d->shape));
    }
    out.push_back(to_render_label(label, world_from_object * local));
  }
  if (d) {
    if (const auto* t = std::get_if<diagram::Triad>(&d->shape); t && t->show_labels) {
      for (int axis = 0; axis < 3; ++axis) {
        diagram::LabelSpec label;
        label.text = t->labels[static_cast<std::size_t>(axis)];
        // The axis colour, darkened a little so thin strokes stay readable on white.
        label.color = 0.8f * image::srgb_to_linear(diagram::triad_color_srgb(axis));
        out.push_back(to_render_label(label, world_from_object * (1.15 * t->length * Vector3d::Unit(axis))));
      }
    }
  }
}

}  // namespace quatcam::scene::detail
