#include "diagram/shapes.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "diagram/detail/mesh_builder.h"
#include "image/color.h"

namespace quatcam::diagram {
namespace {

using Eigen::Vector3d;
using Eigen::Vector3f;
using Eigen::Vector4f;

constexpr double kPi = std::numbers::pi;
/// Points closer than this are the same point (1 nm: far below any drawn size).
constexpr double kSamePoint = 1e-9;

/// A unit vector perpendicular to the unit vector n.
Vector3d perpendicular(const Vector3d& n) {
  const Vector3d helper = std::abs(n.x()) < 0.9 ? Vector3d::UnitX() : Vector3d::UnitY();
  return n.cross(helper).normalized();
}

/// The shared mesh builder in world-size doubles; `color` is set for triads.
struct Builder : diagram::detail::MeshBuilder {
  /// Appends a vertex at `p` with normal n/|n| (normalised in double); returns its index. Hides
  /// MeshBuilder's float vertex().
  std::uint32_t vertex(const Vector3d& p, const Vector3d& n) {
    return add(p.cast<float>(), n.normalized().cast<float>());
  }

  /// A flat disc (fan) at `centre` facing `normal`, through the ring points given
  /// counter-clockwise about `normal` when `ccw`, else clockwise.
  void fan(const Vector3d& centre, const Vector3d& normal, const std::vector<Vector3d>& ring, bool ccw) {
    const std::uint32_t c = vertex(centre, normal);
    const auto first = static_cast<std::uint32_t>(mesh->positions.size());
    for (const Vector3d& p : ring) vertex(p, normal);
    const auto n = static_cast<std::uint32_t>(ring.size());
    for (std::uint32_t i = 0; i < n; ++i) {
      const std::uint32_t a = first + i;
      const std::uint32_t b = first + (i + 1) % n;
      if (ccw) triangle(c, a, b); else triangle(c, b, a);
    }
  }

  /// A tube of `radius` through `points` (see Tube), `segments` around.
  void tube(const std::vector<Vector3d>& points, double radius, bool closed, int segments) {
    const std::size_t n = points.size();
    if (n < 2 || (closed && n < 3)) throw PreconditionError("tube", fmt::format("{} points", n));
    if (!(radius > 0.0)) throw PreconditionError("tube", fmt::format("radius {}", radius));
    const std::size_t n_segments = closed ? n : n - 1;
    std::vector<Vector3d> tangent(n_segments);
    for (std::size_t i = 0; i < n_segments; ++i) {
      const Vector3d d = points[(i + 1) % n] - points[i];
      if (d.norm() <= kSamePoint) throw PreconditionError("tube", fmt::format("points {} and {} coincide", i, (i + 1) % n));
      tangent[i] = d.normalized();
    }
    // The plane of ring i: bisector of the segments meeting there (the segment itself at ends).
    std::vector<Vector3d> normal(n);
    for (std::size_t i = 0; i < n; ++i) {
      const bool has_before = closed || i > 0;
      const bool has_after = closed || i + 1 < n;
      const Vector3d before = has_before ? tangent[(i + n_segments - 1) % n_segments] : tangent[i];
      const Vector3d after = has_after ? tangent[i % n_segments] : before;
      const Vector3d sum = before + after;
      normal[i] = sum.norm() > 1e-6 ? sum.normalized() : after;  // a U-turn: the new direction
    }
    // Parallel transport of the ring's first axis: project the previous one onto the new plane.
    std::vector<Vector3d> u(n);
    u[0] = perpendicular(normal[0]);
    for (std::size_t i = 1; i < n; ++i) {
      Vector3d p = u[i - 1] - u[i - 1].dot(normal[i]) * normal[i];
      u[i] = p.norm() > 1e-9 ? p.normalized() : perpendicular(normal[i]);
    }
    std::vector<double> twist(n, 0.0);
    if (closed) {
      // Transport once more back to ring 0 and spread the mismatch (the holonomy) along the loop.
      Vector3d back = u[n - 1] - u[n - 1].dot(normal[0]) * normal[0];
      back.normalize();
      const double mismatch = std::atan2(back.cross(u[0]).dot(normal[0]), back.dot(u[0]));
      for (std::size_t i = 0; i < n; ++i) twist[i] = mismatch * static_cast<double>(i) / static_cast<double>(n);
    }
    auto ring_point = [&](std::size_t i, int s) {
      const double a = 2.0 * kPi * s / segments + twist[i];
      const Vector3d v = normal[i].cross(u[i]);
      return Vector3d(std::cos(a) * u[i] + std::sin(a) * v);
    };
    const auto first = static_cast<std::uint32_t>(mesh->positions.size());
    const auto seg = static_cast<std::uint32_t>(segments);
    for (std::size_t i = 0; i < n; ++i) {
      for (int s = 0; s < segments; ++s) {
        const Vector3d radial = ring_point(i, s);
        vertex(points[i] + radius * radial, radial);
      }
    }
    for (std::size_t i = 0; i < n_segments; ++i) {
      const auto r0 = first + static_cast<std::uint32_t>(i) * seg;
      const auto r1 = first + static_cast<std::uint32_t>((i + 1) % n) * seg;
      for (std::uint32_t s = 0; s < seg; ++s) {
        const std::uint32_t s1 = (s + 1) % seg;
        // Rings run counter-clockwise about the direction of travel: this order faces outward.
        quad(r0 + s, r0 + s1, r1 + s1, r1 + s);
      }
    }
    if (!closed) {
      std::vector<Vector3d> start, end;
      for (int s = 0; s < segments; ++s) {
        start.push_back(points[0] + radius * ring_point(0, s));
        end.push_back(points[n - 1] + radius * ring_point(n - 1, s));
      }
      fan(points[0], -normal[0], start, false);
      fan(points[n - 1], normal[n - 1], end, true);
    }
  }

  /// A capped cone from the centre of its base to its apex.
  void cone(const Vector3d& base, const Vector3d& apex, double radius, int segments) {
    const Vector3d axis_vec = apex - base;
    const double height = axis_vec.norm();
    if (!(height > kSamePoint) || !(radius > 0.0)) throw PreconditionError("cone", fmt::format("height {}, radius {}", height, radius));
    const Vector3d axis = axis_vec / height;
    const Vector3d e1 = perpendicular(axis);
    const Vector3d e2 = axis.cross(e1);
    auto radial = [&](double a) { return Vector3d(std::cos(a) * e1 + std::sin(a) * e2); };
    // Side normal: radial height + axis radius, normalised (perpendicular to the slant line).
    auto side_normal = [&](double a) { return Vector3d(height * radial(a) + radius * axis); };
    std::vector<Vector3d> ring;
    for (int s = 0; s < segments; ++s) {
      const double a0 = 2.0 * kPi * s / segments;
      const double a1 = 2.0 * kPi * (s + 1) / segments;
      const auto p0 = vertex(base + radius * radial(a0), side_normal(a0));
      const auto p1 = vertex(base + radius * radial(a1), side_normal(a1));
      // One apex vertex per face with the face's mid normal, so the tip shades smoothly.
      const auto tip = vertex(apex, side_normal(0.5 * (a0 + a1)));
      triangle(p0, p1, tip);
      ring.push_back(base + radius * radial(a0));
    }
    fan(base, -axis, ring, false);
  }

  /// A UV sphere with single pole vertices.
  void sphere(const Vector3d& centre, double radius, int segments, int rings) {
    if (!(radius > 0.0)) throw PreconditionError("sphere", fmt::format("radius {}", radius));
    const auto top = vertex(centre + radius * Vector3d::UnitY(), Vector3d::UnitY());
    const auto first = static_cast<std::uint32_t>(mesh->positions.size());
    for (int r = 1; r < rings; ++r) {
      const double polar = kPi * r / rings;
      for (int s = 0; s < segments; ++s) {
        const double a = 2.0 * kPi * s / segments;
        const Vector3d n(std::sin(polar) * std::cos(a), std::cos(polar), -std::sin(polar) * std::sin(a));
        vertex(centre + radius * n, n);
      }
    }
    const auto bottom = vertex(centre - radius * Vector3d::UnitY(), -Vector3d::UnitY());
    const auto seg = static_cast<std::uint32_t>(segments);
    auto at = [&](int r, std::uint32_t s) { return first + static_cast<std::uint32_t>(r - 1) * seg + s % seg; };
    for (std::uint32_t s = 0; s < seg; ++s) {
      // Angles run counter-clockwise seen from +Y (x = cos, z = -sin).
      triangle(top, at(1, s), at(1, s + 1));
      for (int r = 1; r + 1 < rings; ++r) quad(at(r, s), at(r + 1, s), at(r + 1, s + 1), at(r, s + 1));
      triangle(bottom, at(rings - 1, s + 1), at(rings - 1, s));
    }
  }

  /// An axis-aligned box.
  void box(const Vector3d& centre, const Vector3d& half) {
    const Vector3d normals[6] = {Vector3d::UnitX(), -Vector3d::UnitX(), Vector3d::UnitY(),
                                 -Vector3d::UnitY(), Vector3d::UnitZ(), -Vector3d::UnitZ()};
    for (const Vector3d& n : normals) {
      const Vector3d u = (std::abs(n.y()) > 0.5 ? Vector3d::UnitZ() : Vector3d::UnitY()).cross(n);
      const Vector3d v = n.cross(u);
      const Vector3d c = centre + n.cwiseProduct(half);
      const Vector3d hu = u.cwiseProduct(half), hv = v.cwiseProduct(half);
      quad(vertex(c - hu - hv, n), vertex(c + hu - hv, n), vertex(c + hu + hv, n), vertex(c - hu + hv, n));
    }
  }

  /// A straight arrow (see Arrow).
  void arrow(const Arrow& a) {
    const Vector3d d = a.to - a.from;
    const double length = d.norm();
    if (!(length > kSamePoint) || a.head_length > length) {
      throw PreconditionError("arrow", fmt::format("length {}, head_length {}", length, a.head_length));
    }
    const Vector3d dir = d / length;
    const Vector3d neck = a.to - a.head_length * dir;
    if (length - a.head_length > kSamePoint) tube({a.from, neck}, a.shaft_radius, false, kDiagramRoundSegments);
    cone(neck, a.to, a.head_radius, kDiagramRoundSegments);
  }
};

Vector3d arc_point_at(const Arc& arc, double phi) {
  return arc.radius * (std::cos(phi) * arc.from + std::sin(phi) * arc.axis.cross(arc.from));
}

void build(Builder& b, const Arrow& a) { b.arrow(a); }

void build(Builder& b, const Arc& arc) {
  const double head_angle = arc.head ? std::copysign(arc.head_length / arc.radius, arc.angle_rad) : 0.0;
  const double end_angle = arc.angle_rad - head_angle;
  const int steps = std::max(8, static_cast<int>(std::ceil(std::abs(end_angle) / (2.0 * kPi) * kDiagramTurnSegments)));
  std::vector<Vector3d> points;
  for (int k = 0; k <= steps; ++k) points.push_back(arc_point_at(arc, end_angle * k / steps));
  b.tube(points, arc.tube_radius, false, kDiagramRoundSegments);
  if (arc.head) b.cone(points.back(), arc_point_at(arc, arc.angle_rad), arc.head_radius, kDiagramRoundSegments);
}

void build(Builder& b, const Torus& t) {
  std::vector<Vector3d> points;
  for (int k = 0; k < kDiagramTurnSegments; ++k) {
    const double a = 2.0 * kPi * k / kDiagramTurnSegments;
    points.emplace_back(t.radius * std::cos(a), 0.0, -t.radius * std::sin(a));
  }
  b.tube(points, t.tube_radius, true, kDiagramRoundSegments);
}

void build(Builder& b, const Sphere& s) {
  b.sphere(Vector3d::Zero(), s.radius, kDiagramTurnSegments, kDiagramTurnSegments / 2);
}

void build(Builder& b, const Cylinder& c) { b.tube({c.from, c.to}, c.radius, false, kDiagramTurnSegments); }

void build(Builder& b, const Cone& c) { b.cone(c.base, c.apex, c.radius, kDiagramTurnSegments); }

void build(Builder& b, const Plane& p) {
  const double x = 0.5 * p.size_x, z = 0.5 * p.size_z;
  for (const double side : {1.0, -1.0}) {
    const Vector3d n(0.0, side, 0.0);
    const auto p0 = b.vertex({-x, 0.0, z}, n);
    const auto p1 = b.vertex({x, 0.0, z}, n);
    const auto p2 = b.vertex({x, 0.0, -z}, n);
    const auto p3 = b.vertex({-x, 0.0, -z}, n);
    if (side > 0) b.quad(p0, p1, p2, p3); else b.quad(p0, p3, p2, p1);
  }
}

void build(Builder& b, const Grid& g) {
  const auto lines = static_cast<int>(std::lround(g.size / g.step));
  const double h = 0.5 * g.size, w = 0.5 * g.line;
  for (int k = 0; k <= lines; ++k) {
    const double c = -h + g.step * k;
    b.box({0.0, 0.0, c}, {h + w, w, w});  // along X
    b.box({c, 0.0, 0.0}, {w, w, h + w});  // along Z
  }
}

void build(Builder& b, const Tube& t) { b.tube(t.points, t.radius, t.closed, kDiagramRoundSegments); }

void build(Builder& b, const Points& p) {
  for (const Vector3d& point : p.points) b.sphere(point, p.radius, 24, 12);
}

void build(Builder& b, const Frustum& f) {
  const auto corners = frustum_corners(f);
  const double r = 0.5 * f.line;
  constexpr int kEdgeSegments = 16;
  const Vector3d apex = Vector3d::Zero();
  for (int i = 0; i < 4; ++i) {
    b.tube({apex, corners[i]}, r, false, kEdgeSegments);
    b.tube({corners[i], corners[(i + 1) % 4]}, r, false, kEdgeSegments);
    b.sphere(corners[i], r, kEdgeSegments, kEdgeSegments / 2);  // round joints
  }
  b.sphere(apex, r, kEdgeSegments, kEdgeSegments / 2);
  // "Up" triangle on the top edge (corners 0, 1): base its middle 40%, height 20% of the edge.
  const Vector3d b0 = corners[0] + 0.3 * (corners[1] - corners[0]);
  const Vector3d b1 = corners[0] + 0.7 * (corners[1] - corners[0]);
  const Vector3d tip = 0.5 * (corners[0] + corners[1]) + Vector3d(0.0, 0.2 * (corners[1] - corners[0]).norm(), 0.0);
  b.tube({b0, tip}, r, false, kEdgeSegments);
  b.tube({tip, b1}, r, false, kEdgeSegments);
  b.sphere(tip, r, kEdgeSegments, kEdgeSegments / 2);
}

void build(Builder& b, const Triad& t) {
  for (int axis = 0; axis < 3; ++axis) {
    const Vector3f c = image::srgb_to_linear(triad_color_srgb(axis));
    b.color = Vector4f(c.x(), c.y(), c.z(), 1.0f);
    Arrow a;
    a.from = Vector3d::Zero();
    a.to = t.length * Vector3d::Unit(axis);
    a.shaft_radius = t.shaft_radius;
    a.head_radius = kDefaultHeadRadiusFactor * t.shaft_radius;
    a.head_length = std::min(kDefaultHeadLengthFactor * t.shaft_radius, kMaxDefaultHeadShare * t.length);
    b.arrow(a);
  }
  const Vector3f grey = image::srgb_to_linear(Vector3f::Constant(0.45f));
  b.color = Vector4f(grey.x(), grey.y(), grey.z(), 1.0f);
  b.sphere(Vector3d::Zero(), 1.8 * t.shaft_radius, 32, 16);
}

const char* kind_name(const Shape& shape) {
  static constexpr const char* kNames[] = {"arrow", "arc", "torus", "sphere", "cylinder", "cone",
                                           "plane", "grid", "tube", "points", "frustum", "triad"};
  return kNames[shape.index()];
}

}  // namespace

Eigen::Vector3f triad_color_srgb(int axis) {
  switch (axis) {
    case 0: return Vector3f(0xd6, 0x27, 0x28) / 255.0f;
    case 1: return Vector3f(0x2c, 0xa0, 0x2c) / 255.0f;
    case 2: return Vector3f(0x1f, 0x77, 0xb4) / 255.0f;
    default: throw PreconditionError("triad_color_srgb", fmt::format("axis {}", axis));
  }
}

Eigen::Vector3d arc_point(const Arc& arc, double u) { return arc_point_at(arc, u * arc.angle_rad); }

std::array<Eigen::Vector3d, 4> frustum_corners(const Frustum& f) {
  const double w = f.width, h = f.height;
  const double uv[4][2] = {{-0.5, -0.5}, {w - 0.5, -0.5}, {w - 0.5, h - 0.5}, {-0.5, h - 0.5}};
  std::array<Vector3d, 4> corners;
  for (int i = 0; i < 4; ++i) {
    // OpenCV (X, Y, Z) = ((u - cx) d / fx, (v - cy) d / fy, d); the GL frame flips Y and Z.
    corners[static_cast<std::size_t>(i)] = Vector3d((uv[i][0] - f.intrinsics.cx) * f.depth / f.intrinsics.fx,
                                                    -(uv[i][1] - f.intrinsics.cy) * f.depth / f.intrinsics.fy,
                                                    -f.depth);
  }
  return corners;
}

std::shared_ptr<const render::Mesh> diagram_mesh(const Shape& shape) {
  Builder b;
  b.mesh->name = kind_name(shape);
  std::visit([&](const auto& s) { build(b, s); }, shape);
  return b.mesh;
}

Eigen::Vector3d anchor_point(const Shape& shape, Anchor anchor) {
  if (anchor == Anchor::origin) return Vector3d::Zero();
  const double u = anchor == Anchor::start ? 0.0 : anchor == Anchor::middle ? 0.5 : 1.0;
  // Exact at the ends (a + 1 (b - a) may round away from b).
  auto lerp = [u](const Vector3d& a, const Vector3d& b) { return u == 0.0 ? a : u == 1.0 ? b : Vector3d(0.5 * (a + b)); };
  if (const auto* a = std::get_if<Arrow>(&shape)) return lerp(a->from, a->to);
  if (const auto* c = std::get_if<Cylinder>(&shape)) return lerp(c->from, c->to);
  if (const auto* c = std::get_if<Cone>(&shape)) return lerp(c->base, c->apex);
  if (const auto* arc = std::get_if<Arc>(&shape)) {
    const Vector3d p = arc_point(*arc, u);
    return anchor == Anchor::middle ? Vector3d(1.15 * p) : p;
  }
  if (const auto* t = std::get_if<Tube>(&shape)) {
    const std::size_t n = t->points.size();
    if (n == 0) return Vector3d::Zero();
    return t->points[anchor == Anchor::start ? 0 : anchor == Anchor::middle ? n / 2 : n - 1];
  }
  return Vector3d::Zero();
}

Anchor default_anchor(const Shape& shape) {
  if (std::holds_alternative<Arrow>(shape)) return Anchor::end;
  if (std::holds_alternative<Arc>(shape)) return Anchor::middle;
  return Anchor::origin;
}

float ghost_opacity(const Ghost& ghost, std::size_t k, std::size_t n) {
  if (n == 0 || k >= n) throw PreconditionError("ghost_opacity", fmt::format("k {} of n {}", k, n));
  if (n == 1) return ghost.opacity_last;
  const float u = static_cast<float>(k) / static_cast<float>(n - 1);
  return ghost.opacity_first + (ghost.opacity_last - ghost.opacity_first) * u;
}

}  // namespace quatcam::diagram
