#pragma once
// Building blocks of figures: diagram shapes with their mesh generators, text labels
// anchored at 3D points, traces (paths of body points over time) and ghosts (one object drawn
// at several poses with fading opacity).
//
// Every shape lives in its object's frame, sizes in metres. Meshes are closed (every edge is
// shared by a front and a back triangle, counting vertices by position), with unit outward
// normals and counter-clockwise front faces, and enough segments to look smooth at 4x the
// usual resolution (48 around a tube or shaft, 96 along a full turn of an arc, ring or sphere; 16 to 24
// for the small bars of frustums and the balls of points). The plane is the
// one open shape: a double-sided quad (two faces with opposite normals), closed in that sense.
//
// Scene syntax (docs/scene-files.md "Diagram primitives"): an object gives exactly one of `model`,
// `primitive` or one shape key below; placement, motion, parent and material work as for any
// object (material.opacity < 1 makes it translucent).
//   arrow:   {from: [x,y,z], to: [x,y,z]} | {origin: [..], vector: [..]}, shaft_radius,
//            head_radius, head_length
//   arc:     {axis: [..], from: [..], angle_deg | angle_rad, radius, tube_radius, head,
//            head_radius, head_length}
//   torus:   {radius, tube_radius}                     in the XZ plane, about +Y (a gimbal ring)
//   sphere:  {radius}
//   cylinder:{from, to, radius}      cone: {base, apex, radius}
//   plane:   {size: [sx, sz]}                          in the XZ plane, facing +Y and -Y
//   grid:    {size, step, line}                        lines in the XZ plane, centred
//   tube:    {points: [[..], ..], radius, closed}      polyline: the same with a thin radius
//   points:  {points: [[..], ..], radius}              a small sphere at each point
//   frustum: {fov_y_deg | intrinsics, width, height, depth, line}   in the OpenGL camera frame
//   triad:   {length, shaft_radius, labels: [x, y, z] | false}
//   trace:   {object: NAME | camera: true, body_point, from, to, samples, radius, closed}
// plus `label:` (one or a list) and `ghost:` on any object, and `labels:` at the top level.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "base/error.h"
#include "math/pose.h"
#include "render/draw_list.h"

namespace quatcam::diagram {

/// Segments around every tube, shaft and head (smooth at 4x resolution).
inline constexpr int kDiagramRoundSegments = 48;
/// Segments per full turn along arcs, rings and spheres.
inline constexpr int kDiagramTurnSegments = 96;

/// Default line sizes in metres, chosen for figures framed around a unit sphere.
inline constexpr double kDefaultShaftRadius = 0.012;
inline constexpr double kDefaultHeadRadiusFactor = 2.8;   ///< head_radius = factor * shaft_radius
inline constexpr double kDefaultHeadLengthFactor = 8.0;   ///< head_length = factor * shaft_radius
inline constexpr double kMaxDefaultHeadShare = 0.4;       ///< default head at most 40% of a length

/// The triad's axis colours, sRGB: x red #d62728, y green #2ca02c, z blue #1f77b4 (readable on
/// white and on dark grey, and told apart by most colour-blind readers by lightness too).
Eigen::Vector3f triad_color_srgb(int axis);

/// `arrow:` a straight arrow from `from` to `to`: a capped cylinder shaft from `from` to
/// to - head_length d (d the unit direction) and a capped cone head whose apex is exactly `to`.
/// The parser refuses |to - from| <= 1e-9 m and head_length > |to - from|.
struct Arrow {
  Eigen::Vector3d from{0.0, 0.0, 0.0};
  Eigen::Vector3d to{0.0, 0.0, 1.0};
  double shaft_radius = kDefaultShaftRadius;
  double head_radius = kDefaultHeadRadiusFactor * kDefaultShaftRadius;
  double head_length = kDefaultHeadLengthFactor * kDefaultShaftRadius;
  friend bool operator==(const Arrow&, const Arrow&) = default;
};

/// `arc:` an angle θ about an axis through the object's origin: the circle of `radius` in the
/// plane perpendicular to the unit `axis`, from the unit direction `from` (perpendicular to
/// axis; the parser projects the given vector onto that plane and refuses one parallel to the
/// axis) turning by angle_rad with the right-hand rule (counter-clockwise seen from the axis
/// tip; negative turns the other way): p(φ) = radius (cos φ e1 + sin φ (axis × e1)), e1 = from,
/// φ in [0, angle_rad]. With `head`, a cone whose apex is p(angle_rad) points along the
/// direction of travel there, and the tube stops at its base. 0 < |angle_rad| <= 2π.
struct Arc {
  Eigen::Vector3d axis{0.0, 0.0, 1.0};  ///< unit
  Eigen::Vector3d from{1.0, 0.0, 0.0};  ///< unit, perpendicular to axis
  double angle_rad = 1.0;
  double radius = 0.3;
  double tube_radius = 0.6 * kDefaultShaftRadius;
  bool head = true;
  double head_radius = 0.6 * kDefaultHeadRadiusFactor * kDefaultShaftRadius;
  double head_length = 0.6 * kDefaultHeadLengthFactor * kDefaultShaftRadius;
  friend bool operator==(const Arc&, const Arc&) = default;
};
/// The point of an arc at the fraction u in [0, 1] of its angle (u = 1: the head's apex).
Eigen::Vector3d arc_point(const Arc& arc, double u);

/// `torus:` a ring of centre-line `radius` in the XZ plane about +Y, tube of `tube_radius`
/// (< radius). A gimbal ring; orient it with the object's orientation.
struct Torus {
  double radius = 1.0;
  double tube_radius = 0.02;
  friend bool operator==(const Torus&, const Torus&) = default;
};

/// `sphere:` centred on the origin (the `primitive: sphere` has diameter 1; this has a radius).
struct Sphere {
  double radius = 1.0;
  friend bool operator==(const Sphere&, const Sphere&) = default;
};

/// `cylinder:` capped, from the centre of one cap to the other's.
struct Cylinder {
  Eigen::Vector3d from{0.0, 0.0, 0.0};
  Eigen::Vector3d to{0.0, 1.0, 0.0};
  double radius = 0.05;
  friend bool operator==(const Cylinder&, const Cylinder&) = default;
};

/// `cone:` capped at the base, apex a point.
struct Cone {
  Eigen::Vector3d base{0.0, 0.0, 0.0};
  Eigen::Vector3d apex{0.0, 1.0, 0.0};
  double radius = 0.1;
  friend bool operator==(const Cone&, const Cone&) = default;
};

/// `plane:` a rectangle size_x by size_z in the XZ plane centred on the origin, drawn from both
/// sides (two faces, normals +Y and -Y).
struct Plane {
  double size_x = 2.0;
  double size_z = 2.0;
  friend bool operator==(const Plane&, const Plane&) = default;
};

/// `grid:` lines along X and along Z in the XZ plane (y = 0) at -size/2 + k step for
/// k = 0 … round(size / step) (the parser requires size / step to be a whole number within
/// 1e-9 and at most 1000 lines a side), each a bar `line` wide and `line` high, size long.
struct Grid {
  double size = 4.0;
  double step = 0.5;
  double line = 0.006;
  friend bool operator==(const Grid&, const Grid&) = default;
};

/// `tube:` a tube of `radius` along the polyline through `points` (at least 2, consecutive
/// points apart). The cross-section rings are carried along by parallel transport (no twist),
/// each in the plane that bisects its two segments; open tubes are capped at both ends, a
/// closed one joins its last point to its first (with the transport's twist spread along it).
/// `polyline:` is the same shape with a thin default radius.
struct Tube {
  std::vector<Eigen::Vector3d> points;
  double radius = 0.01;
  bool closed = false;
  friend bool operator==(const Tube&, const Tube&) = default;
};

/// `points:` a sphere of `radius` at each point.
struct Points {
  std::vector<Eigen::Vector3d> points;
  double radius = 0.02;
  friend bool operator==(const Points&, const Points&) = default;
};

/// `frustum:` a camera's view pyramid in its OpenGL camera frame (the object frame: looks along
/// -Z, +Y up, +X right), so an object's pose is a camera pose. Edges (bars `line` thick): apex
/// to the four corners, the rectangle of the corners, and a small "up" triangle above the top
/// edge. The corners are the image corners (-0.5, -0.5), (width - 0.5, -0.5),
/// (width - 0.5, height - 0.5), (-0.5, height - 0.5) (OpenCV pixels) back-projected to the
/// plane `depth` metres in front: X = (u - cx) depth / fx, Y = -(v - cy) depth / fy, Z = -depth.
struct Frustum {
  camera::Intrinsics intrinsics{500.0, 500.0, 319.5, 239.5};
  int width = 640;
  int height = 480;
  double depth = 0.5;
  double line = 0.006;
  friend bool operator==(const Frustum& a, const Frustum& b) {
    return a.intrinsics.fx == b.intrinsics.fx && a.intrinsics.fy == b.intrinsics.fy &&
           a.intrinsics.cx == b.intrinsics.cx && a.intrinsics.cy == b.intrinsics.cy &&
           a.width == b.width && a.height == b.height && a.depth == b.depth && a.line == b.line;
  }
};
/// The four corners of a frustum in the OpenGL camera frame, in the order above: top-left,
/// top-right, bottom-right, bottom-left of the image.
std::array<Eigen::Vector3d, 4> frustum_corners(const Frustum& frustum);

/// `triad:` a coordinate frame: arrows of `length` along the object's +X, +Y, +Z (red, green,
/// blue vertex colours, so keep material colour white), a small grey ball at the origin, and
/// labels at 1.15 length along each axis unless `labels: false`.
struct Triad {
  double length = 0.5;
  double shaft_radius = kDefaultShaftRadius;
  std::array<std::string, 3> labels{"x", "y", "z"};
  bool show_labels = true;
  friend bool operator==(const Triad&, const Triad&) = default;
};

/// `trace:` the world path of `body_point` (in the traced thing's frame) between from_s and
/// to_s, sampled at `samples` times t_k = from + k (to - from) / (samples - 1) with poses_at:
/// p_k = world_from_object(t_k) * (scale(t_k) ∘ body_point) for an object, or
/// world_from_camera(t_k) * body_point for the scene camera. Drawn as a Tube in WORLD
/// coordinates (the trace object takes no placement of its own). Consecutive samples closer
/// than 1e-9 m are merged; a path that never moves is an input error at the trace.
struct Trace {
  std::optional<std::size_t> object;  ///< index into Scene::objects; nullopt: the scene camera
  std::string object_name;            ///< as written; empty for the scene camera
  Eigen::Vector3d body_point{0.0, 0.0, 0.0};
  std::optional<double> from_s;  ///< default 0
  std::optional<double> to_s;    ///< default: the end of the scene's timeline
  int samples = 128;
  double radius = 0.01;
  bool closed = false;
  SourceLoc loc;
};

/// One of the shapes above. A trace becomes a Tube once the scene is loaded.
using Shape = std::variant<Arrow, Arc, Torus, Sphere, Cylinder, Cone, Plane, Grid, Tube, Points,
                           Frustum, Triad>;

/// The mesh of a shape (in its object frame). Throws PreconditionError for sizes the parser
/// refuses (non-positive radii, fewer than 2 tube points, coincident consecutive points, …).
std::shared_ptr<const render::Mesh> diagram_mesh(const Shape& shape);

/// Named points of a shape for labels, in its object frame:
///   start:  arrow from, arc p(0), tube first point, cylinder from, cone base, else origin;
///   middle: arrow midpoint, arc p(1/2) pushed out by 0.15 radius, tube middle point (by
///           index), cylinder/cone midpoint, else origin;
///   end:    arrow to (its tip), arc p(1), tube last point, cylinder to, cone apex, else origin.
enum class Anchor { origin, start, middle, end };
Eigen::Vector3d anchor_point(const Shape& shape, Anchor anchor);
/// The default anchor of an object's label: end for an arrow (its tip), middle for an arc,
/// origin for the rest.
Anchor default_anchor(const Shape& shape);

/// `label:` of an object, or an entry of the top-level `labels:`. The anchor is in the object's
/// frame (a point or a named Anchor; origin for a model or primitive) and follows the object's
/// pose (scale included); top-level labels are in world coordinates.
struct LabelSpec {
  std::string text;
  std::variant<Eigen::Vector3d, Anchor> at = Anchor::origin;
  bool at_given = false;  ///< false: default_anchor of the object's shape
  float size_px = 18.0f;
  Eigen::Vector3f color{0.0f, 0.0f, 0.0f};          ///< linear RGB
  Eigen::Vector3f outline_color{1.0f, 1.0f, 1.0f};  ///< linear RGB
  float outline_px = 2.0f;
  Eigen::Vector2f offset_px{0.0f, 0.0f};  ///< +x right, +y up
  render::Label::Align align = render::Label::Align::center;
  SourceLoc loc;
};

/// `ghost:` draw the object at several poses with opacity fading linearly from opacity_first
/// (first pose) to opacity_last (last pose): opacity_k = first + (last - first) k / (n - 1)
/// (n = 1: opacity_last), times the material's opacity. The poses are either sampled from the
/// object's own motion (with parents and targets) at `times` (given, or `count` times evenly
/// from `from` to `to`: the last ghost is the object's pose at `to`), or given as `poses`
/// (world placements, scale the object's rest scale). Ghosts do not move with the frame time:
/// an object with a ghost is drawn only as its ghosts. Labels of the object follow its
/// last ghost.
struct Ghost {
  std::vector<double> times_s;     ///< sampled poses (empty when poses are given)
  std::vector<math::Pose> poses;   ///< given world poses
  float opacity_first = 0.15f;
  float opacity_last = 1.0f;
  SourceLoc loc;
};
/// opacity_k of the formula above, k in [0, n).
float ghost_opacity(const Ghost& ghost, std::size_t k, std::size_t n);

/// A ghost's pose once the scene is loaded.
struct GhostPose {
  Eigen::Affine3d world_from_object = Eigen::Affine3d::Identity();  ///< scale included
  float opacity = 1.0f;
};

/// The diagram part of an object (ObjectSpec::source): its shape, the mesh built once when
/// the scene is loaded, and where a trace came from.
struct DiagramSource {
  Shape shape;
  std::shared_ptr<const render::Mesh> mesh;
  std::optional<Trace> trace;  ///< set: shape is the Tube of this trace
  std::string kind;            ///< the key that gave it ("arrow", "trace", "polyline", …)
  /// The same shape from the same key (a trace compares by the tube it became).
  friend bool operator==(const DiagramSource& a, const DiagramSource& b) {
    return a.kind == b.kind && a.shape == b.shape;
  }
};

}  // namespace quatcam::diagram
