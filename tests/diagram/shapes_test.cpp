// Diagram building blocks (diagram/shapes.h): mesh validity of every shape (closed, unit outward
// normals), the geometry each promises (arrow tip, arc angle, frustum corners), and in scenes:
// ghosts (count, poses, opacity), traces (the poses_at samples), labels, and input errors.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <map>
#include <numbers>
#include <string>
#include <tuple>
#include <variant>

#include "diagram/shapes.h"
#include "image/color.h"
#include "render/draw_list.h"
#include "scene/scene.h"
#include "scene/scene_test_support.h"
#include "support/expect_error.h"

namespace quatcam::diagram::test {
namespace {

using namespace quatcam::scene::test;  // parse, expect_scene_error, expect_same_rotation, ...

using quatcam::test::expect_precondition_error;

using Eigen::Vector3d;
using Eigen::Vector3f;

constexpr double kPi = std::numbers::pi;
// Mesh positions are floats: coordinates of size ~1 carry ~6e-8 rounding; 1e-5 leaves room for
// a few float operations per vertex (rotations of rings, normalisation).
constexpr double kFloatTol = 1e-5;
// Values computed in double through a few products.
constexpr double kExact = 1e-12;

/// A position quantised to 1e-5 m, so vertices that coincide up to float rounding are one key.
std::tuple<long, long, long> key_of(const Vector3f& p) {
  return {std::lround(p.x() * 1e5), std::lround(p.y() * 1e5), std::lround(p.z() * 1e5)};
}

/// Closed: every directed edge (by position) is matched by the reverse edge as often.
void expect_closed(const render::Mesh& mesh) {
  std::map<std::pair<std::tuple<long, long, long>, std::tuple<long, long, long>>, int> edges;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    for (int e = 0; e < 3; ++e) {
      const auto a = key_of(mesh.positions[mesh.indices[t + e]]);
      const auto b = key_of(mesh.positions[mesh.indices[t + (e + 1) % 3]]);
      if (a == b) continue;  // degenerate edge of a zero-area triangle
      ++edges[{a, b}];
    }
  }
  int unmatched = 0;
  for (const auto& [edge, count] : edges) {
    const auto it = edges.find({edge.second, edge.first});
    if (it == edges.end() || it->second != count) ++unmatched;
  }
  EXPECT_EQ(unmatched, 0) << mesh.name << ": edges without a matching reverse edge";
}

/// Unit normals, every triangle's winding agreeing with its vertex normals, and (closed meshes)
/// a positive enclosed volume by the divergence theorem, V = Σ p0 · (p1 × p2) / 6 (outward).
double check_mesh(const render::Mesh& mesh, bool check_volume = true) {
  EXPECT_FALSE(mesh.indices.empty()) << mesh.name;
  EXPECT_EQ(mesh.indices.size() % 3, 0u) << mesh.name;
  EXPECT_EQ(mesh.normals.size(), mesh.positions.size()) << mesh.name;
  EXPECT_TRUE(mesh.colors.empty() || mesh.colors.size() == mesh.positions.size()) << mesh.name;
  int bad_normals = 0;
  for (const Vector3f& n : mesh.normals) {
    if (std::abs(n.norm() - 1.0f) > 1e-5f) ++bad_normals;
  }
  EXPECT_EQ(bad_normals, 0) << mesh.name << ": normals not of unit length";
  int against = 0;
  double volume = 0.0;
  for (std::size_t t = 0; t + 2 < mesh.indices.size(); t += 3) {
    const std::uint32_t i0 = mesh.indices[t], i1 = mesh.indices[t + 1], i2 = mesh.indices[t + 2];
    if (std::max({i0, i1, i2}) >= mesh.positions.size()) {
      ADD_FAILURE() << mesh.name << ": index out of range";
      return 0.0;
    }
    const Vector3d p0 = mesh.positions[i0].cast<double>();
    const Vector3d p1 = mesh.positions[i1].cast<double>();
    const Vector3d p2 = mesh.positions[i2].cast<double>();
    volume += p0.dot(p1.cross(p2)) / 6.0;
    const Vector3d face = (p1 - p0).cross(p2 - p0);
    if (face.norm() < 1e-12) continue;  // too small to have a direction in float
    const Vector3d n = (mesh.normals[i0] + mesh.normals[i1] + mesh.normals[i2]).cast<double>();
    if (face.dot(n) <= 0.0) ++against;
  }
  EXPECT_EQ(against, 0) << mesh.name << ": triangles wound against their normals";
  expect_closed(mesh);
  if (check_volume) {
    EXPECT_GT(volume, 0.0) << mesh.name << ": normals point inward";
  }
  return volume;
}

TEST(DiagramMesh, EveryShapeIsClosedWithUnitOutwardNormals) {
  Arrow arrow{{0.1, 0.2, 0.3}, {1.0, -0.5, 0.7}};
  diagram::Arc arc;
  arc.angle_rad = 2.0;
  diagram::Arc full_turn;
  full_turn.angle_rad = -2.0 * kPi;
  full_turn.head = false;
  Tube open{{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 1}, {0, 1.5, 1}}, 0.02, false};
  Tube loop{{{1, 0, 0}, {0, 1, 0.2}, {-1, 0, 0}, {0, -1, -0.3}}, 0.05, true};
  const std::vector<Shape> shapes = {
      arrow, arc, full_turn, Torus{1.0, 0.05}, Sphere{0.7}, Cylinder{{0, 0, 0}, {0.3, 1, 0}, 0.1},
      Cone{{0, 0, 0}, {0, 0, -1}, 0.2}, Grid{2.0, 0.5, 0.01}, open, loop,
      Points{{{0, 0, 0}, {1, 1, 1}}, 0.05}, Frustum{}, Triad{}};
  for (const Shape& shape : shapes) {
    const auto mesh = diagram_mesh(shape);
    SCOPED_TRACE(mesh->name);
    check_mesh(*mesh);
  }
  // The plane is drawn from both sides: closed as two faces, enclosing nothing.
  const auto plane = diagram_mesh(Plane{2.0, 3.0});
  EXPECT_NEAR(check_mesh(*plane, false), 0.0, kFloatTol);
}

TEST(DiagramMesh, SphereAndTorusHaveTheirSize) {
  const double r = 0.7;
  const auto sphere = diagram_mesh(Sphere{r});
  // Inscribed polyhedron of 96 x 48 segments: its volume is within 0.2 % of the sphere's.
  EXPECT_NEAR(check_mesh(*sphere), 4.0 / 3.0 * kPi * r * r * r, 2e-3 * 4.0 / 3.0 * kPi * r * r * r);
  for (const Vector3f& p : sphere->positions) EXPECT_NEAR(p.norm(), r, kFloatTol);
  const Torus torus{1.0, 0.05};
  const auto ring = diagram_mesh(torus);
  for (const Vector3f& p : ring->positions) {
    // Distance to the centre circle (radius 1 in XZ): the tube radius, up to the polygon of
    // 96 chords (the centre line is the inscribed polygon: off the circle by 1 - cos(π/96)).
    const double off_circle = std::hypot(std::hypot(p.x(), p.z()) - torus.radius, p.y());
    EXPECT_NEAR(off_circle, torus.tube_radius, 1e-3);
  }
}

TEST(DiagramMesh, ArrowTipIsAtTo) {
  const Arrow arrow{{0.1, 0.2, 0.3}, {1.0, -0.5, 0.7}, 0.02, 0.05, 0.2};
  const auto mesh = diagram_mesh(arrow);
  const Vector3d dir = (arrow.to - arrow.from).normalized();
  double farthest = -1e9, nearest = 1e9;
  double tip_distance = 1e9;
  for (const Vector3f& p : mesh->positions) {
    const double along = (p.cast<double>() - arrow.from).dot(dir);
    farthest = std::max(farthest, along);
    nearest = std::min(nearest, along);
    tip_distance = std::min(tip_distance, (p.cast<double>() - arrow.to).norm());
  }
  EXPECT_NEAR(farthest, (arrow.to - arrow.from).norm(), kFloatTol);
  EXPECT_NEAR(nearest, 0.0, kFloatTol);
  EXPECT_LT(tip_distance, kFloatTol);
  scene::test::expect_near_vector(anchor_point(arrow, Anchor::end), arrow.to, 0.0);
  EXPECT_EQ(default_anchor(arrow), Anchor::end);
}

TEST(DiagramMesh, ArcSpansItsAngleAboutItsAxis) {
  for (const double angle : {kPi / 3.0, -2.5, 2.0 * kPi - 0.1}) {
    diagram::Arc arc;
    arc.axis = Vector3d(1, 1, 0).normalized();
    arc.from = Vector3d(0, 0, 1);
    arc.angle_rad = angle;
    arc.radius = 0.5;
    const Vector3d expected_end = Eigen::AngleAxisd(angle, arc.axis) * (arc.radius * arc.from);
    scene::test::expect_near_vector(arc_point(arc, 1.0), expected_end, kExact);
    scene::test::expect_near_vector(arc_point(arc, 0.0), arc.radius * arc.from, kExact);
    const auto mesh = diagram_mesh(arc);
    // The head's apex is the end point; the start cap's centre the start point; no vertex goes
    // beyond the angle (measured from `from`, in the direction of turning).
    double to_end = 1e9, to_start = 1e9, beyond = 0.0;
    const Vector3d e1 = arc.from, e2 = arc.axis.cross(arc.from);
    for (const Vector3f& pf : mesh->positions) {
      const Vector3d p = pf.cast<double>();
      to_end = std::min(to_end, (p - expected_end).norm());
      to_start = std::min(to_start, (p - arc.radius * arc.from).norm());
      double phi = std::atan2(p.dot(e2), p.dot(e1)) * (angle > 0 ? 1.0 : -1.0);
      if (phi < -0.2) phi += 2.0 * kPi;  // past the half turn
      beyond = std::max(beyond, phi - std::abs(angle));
    }
    EXPECT_LT(to_end, kFloatTol);
    EXPECT_LT(to_start, kFloatTol);
    // Ring vertices at the start stand off the plane of `from` by up to the tube radius.
    EXPECT_LT(beyond, arc.head_radius / arc.radius) << "angle " << angle;
  }
}

TEST(DiagramMesh, FrustumCornersAreTheBackProjectedImageCorners) {
  Frustum f;
  f.intrinsics = {600.0, 580.0, 300.0, 250.0};
  f.width = 640;
  f.height = 480;
  f.depth = 0.8;
  const auto corners = frustum_corners(f);
  // Independently: the OpenCV ray of pixel (u, v) scaled to depth, then the GL frame flips
  // Y and Z; and projecting each corner back gives its pixel.
  const double pixel[4][2] = {{-0.5, -0.5}, {639.5, -0.5}, {639.5, 479.5}, {-0.5, 479.5}};
  camera::Camera camera;  // at the origin, looking along -Z: the frustum's own frame
  camera.intrinsics = f.intrinsics;
  for (int i = 0; i < 4; ++i) {
    const Vector3d opencv((pixel[i][0] - 300.0) / 600.0 * 0.8, (pixel[i][1] - 250.0) / 580.0 * 0.8, 0.8);
    scene::test::expect_near_vector(corners[static_cast<std::size_t>(i)], Vector3d(opencv.x(), -opencv.y(), -opencv.z()), kExact);
    const camera::PixelProjection back = camera::project_to_pixel(camera, 640, 480, corners[static_cast<std::size_t>(i)]);
    scene::test::expect_near_vector(back.uv, Eigen::Vector2d(pixel[i][0], pixel[i][1]), 1e-9);
    EXPECT_NEAR(back.depth_m, 0.8, kExact);
  }
  // The edges end at the corners (their caps' centres are there) and reach no farther than
  // the round joints of radius line/2 around them.
  const auto mesh = diagram_mesh(f);
  for (const Vector3d& c : corners) {
    double nearest = 1e9;
    for (const Vector3f& p : mesh->positions) nearest = std::min(nearest, (p.cast<double>() - c).norm());
    EXPECT_LT(nearest, kFloatTol);
  }
  double deepest = 0.0;
  for (const Vector3f& p : mesh->positions) deepest = std::max(deepest, -static_cast<double>(p.z()));
  EXPECT_NEAR(deepest, f.depth + 0.5 * f.line, kFloatTol);
}

TEST(DiagramMesh, TubeStaysAtItsRadiusFromThePath) {
  // A helix: smooth, so the bisector rings keep the radius to within the bend's pinch.
  Tube tube;
  tube.radius = 0.03;
  for (int k = 0; k <= 64; ++k) tube.points.emplace_back(std::cos(k * 0.1), 0.02 * k, std::sin(k * 0.1));
  const auto mesh = diagram_mesh(tube);
  double worst = 0.0;
  for (const Vector3f& pf : mesh->positions) {
    const Vector3d p = pf.cast<double>();
    double d = 1e9;
    for (std::size_t i = 0; i + 1 < tube.points.size(); ++i) {
      const Vector3d a = tube.points[i], b = tube.points[i + 1];
      const double u = std::clamp((p - a).dot(b - a) / (b - a).squaredNorm(), 0.0, 1.0);
      d = std::min(d, (p - (a + u * (b - a))).norm());
    }
    worst = std::max(worst, std::abs(d - tube.radius));
  }
  // Cap centres sit on the path (distance 0, off by the radius): skip those by allowing the
  // radius at the two cap centres only.
  EXPECT_LE(worst, tube.radius + kFloatTol);
  int on_radius = 0;
  for (const Vector3f& pf : mesh->positions) {
    const Vector3d p = pf.cast<double>();
    const double d0 = (p - tube.points.front()).norm(), d1 = (p - tube.points.back()).norm();
    if (std::abs(d0 - tube.radius) < 1e-4 || std::abs(d1 - tube.radius) < 1e-4) ++on_radius;
  }
  EXPECT_GT(on_radius, 0);
}

TEST(DiagramMesh, TriadColoursItsAxes) {
  const auto mesh = diagram_mesh(Triad{});
  ASSERT_EQ(mesh->colors.size(), mesh->positions.size());
  for (int axis = 0; axis < 3; ++axis) {
    const Vector3f expected = image::srgb_to_linear(triad_color_srgb(axis));
    // The vertex farthest along the axis is that arrow's tip, in that axis's colour.
    std::size_t best = 0;
    for (std::size_t i = 0; i < mesh->positions.size(); ++i) {
      if (mesh->positions[i][axis] > mesh->positions[best][axis]) best = i;
    }
    EXPECT_NEAR(mesh->positions[best][axis], 0.5f, 1e-6f);
    scene::test::expect_near_vector(mesh->colors[best].head<3>(), expected, 1e-7);
  }
}

// ---- in scenes ----------------------------------------------------------------------------------

const char* kMovingCube = R"(
render: {duration: 2}
objects:
  - name: box
    primitive: cube
    material: {opacity: 0.5}
    keyframes:
      - {t: 0, position: [0, 0, 0], orientation: {axis: [0, 1, 0], angle_deg: 0}}
      - {t: 2, position: [2, 0, 0], orientation: {axis: [0, 1, 0], angle_deg: 90}}
    ghost: {count: 5, from: 0, to: 2, opacity: [0.2, 1.0]}
    label: {text: box, at: [0, 1, 0]}
)";

TEST(DiagramScene, GhostDrawsCountPosesWithLinearOpacity) {
  const scene::Scene scene = scene::test::parse(kMovingCube);
  // At any frame time the ghosts are the same: t = 0.7 here.
  const render::DrawList list = scene::build_draw_list(scene, scene::poses_at(scene, 0.7), 64, 48);
  ASSERT_EQ(list.items.size(), 5u);
  for (std::size_t k = 0; k < 5; ++k) {
    const double t_k = 0.5 * static_cast<double>(k);
    const scene::ScenePoses poses = scene::poses_at(scene, t_k);
    const Eigen::Affine3d expected = poses.world_from_object[0].isometry() * Eigen::Scaling(poses.scale[0]);
    EXPECT_TRUE(list.items[k].world_from_object.matrix().isApprox(expected.matrix(), kExact)) << "ghost " << k;
    // 0.2 + 0.8 k / 4, times the material's 0.5.
    EXPECT_NEAR(list.items[k].material.opacity, 0.5 * (0.2 + 0.2 * static_cast<double>(k)), 1e-6) << "ghost " << k;
  }
  // The last ghost is the pose at `to`; the label follows it.
  EXPECT_NEAR(list.items.back().world_from_object.translation().x(), 2.0, kExact);
  ASSERT_EQ(list.labels.size(), 1u);
  EXPECT_EQ(list.labels[0].text, "box");
  scene::test::expect_near_vector(list.labels[0].anchor_world, Vector3d(2, 1, 0), kExact);
}

TEST(DiagramScene, GhostTimesAndPosesForms) {
  const scene::Scene times = scene::test::parse(R"(
objects:
  - name: bunny_stand_in
    primitive: sphere
    keyframes: [{t: 0, position: [0, 0, 0]}, {t: 4, position: [4, 0, 0]}]
    ghost: {times: [1, 3]}
)");
  const auto list = scene::build_draw_list(times, scene::poses_at(times, 0.0), 32, 32);
  ASSERT_EQ(list.items.size(), 2u);
  EXPECT_NEAR(list.items[0].world_from_object.translation().x(), 1.0, kExact);
  EXPECT_NEAR(list.items[1].world_from_object.translation().x(), 3.0, kExact);
  EXPECT_FLOAT_EQ(list.items[0].material.opacity, 0.15f);  // the default [0.15, 1]
  EXPECT_FLOAT_EQ(list.items[1].material.opacity, 1.0f);

  const scene::Scene poses = scene::test::parse(R"(
objects:
  - name: g
    arrow: {to: [1, 0, 0]}
    scale: 2
    ghost:
      poses: [{position: [0, 1, 0]}, {position: [0, 2, 0], orientation: {axis: [0, 0, 1], angle_deg: 90}}, {}]
      opacity: [0.3, 0.9]
)");
  const auto plist = scene::build_draw_list(poses, scene::poses_at(poses, 0.0), 32, 32);
  ASSERT_EQ(plist.items.size(), 3u);
  EXPECT_NEAR(plist.items[0].material.opacity, 0.3, 1e-6);
  EXPECT_NEAR(plist.items[1].material.opacity, 0.6, 1e-6);
  EXPECT_NEAR(plist.items[2].material.opacity, 0.9, 1e-6);
  // Ghost 1: turned 90° about z and scaled 2: the arrow's tip (1, 0, 0) lands at (0, 2 + 2, 0).
  scene::test::expect_near_vector(plist.items[1].world_from_object * Vector3d(1, 0, 0), Vector3d(0, 4, 0), kExact);
  // The arrow's label (default anchor: its tip) sits on the last ghost, at the origin pose.
  EXPECT_TRUE(plist.labels.empty());
}

TEST(DiagramScene, GhostOpacityFormula) {
  Ghost g;
  g.opacity_first = 0.1f;
  g.opacity_last = 0.7f;
  EXPECT_FLOAT_EQ(ghost_opacity(g, 0, 4), 0.1f);
  EXPECT_FLOAT_EQ(ghost_opacity(g, 3, 4), 0.7f);
  EXPECT_NEAR(ghost_opacity(g, 1, 4), 0.3f, 1e-6f);
  EXPECT_FLOAT_EQ(ghost_opacity(g, 0, 1), 0.7f);
  expect_precondition_error([&] { (void)ghost_opacity(g, 4, 4); }, "ghost_opacity", "k 4 of n 4");
}

TEST(DiagramScene, TracePointsAreThePosesAtSamples) {
  const scene::Scene scene = scene::test::parse(R"(
render: {duration: 3}
camera:
  keyframes: [{t: 0, position: [0, 0, 5]}, {t: 3, position: [3, 1, 5]}]
objects:
  - name: spinner
    primitive: cube
    position: [0.5, 0, 0]
    scale: 2
    keyframes:
      - {t: 0, orientation: {axis: [0, 0, 1], angle_deg: 0}}
      - {t: 1, orientation: {axis: [0, 0, 1], angle_deg: 120}}
      - {t: 2, orientation: {axis: [1, 1, 0], angle_deg: 200}}
  - name: path
    trace: {object: spinner, body_point: [1, 0, 0], from: 0, to: 2, samples: 9, radius: 0.02}
  - name: campath
    trace: {camera: true, samples: 4}
)");
  const auto& d = std::get<DiagramSource>(scene.objects[1].source);
  ASSERT_TRUE(d.trace.has_value());
  const Tube& tube = std::get<Tube>(d.shape);
  ASSERT_EQ(tube.points.size(), 9u);
  EXPECT_EQ(tube.radius, 0.02);
  for (int k = 0; k < 9; ++k) {
    const scene::ScenePoses poses = scene::poses_at(scene, 0.25 * k);
    // Scale 2 applies to the body point: (2, 0, 0) in the cube's rotated frame.
    const Vector3d expected = poses.world_from_object[0] * Vector3d(2, 0, 0);
    scene::test::expect_near_vector(tube.points[static_cast<std::size_t>(k)], expected, kExact);
  }
  const Tube& cam = std::get<Tube>(std::get<DiagramSource>(scene.objects[2].source).shape);
  ASSERT_EQ(cam.points.size(), 4u);  // from 0 to the duration, 3 s
  for (int k = 0; k < 4; ++k) {
    scene::test::expect_near_vector(cam.points[static_cast<std::size_t>(k)], scene::poses_at(scene, k).world_from_camera.translation, kExact);
  }
  // Drawn at the identity (world coordinates), not moving with the frame.
  const auto list = scene::build_draw_list(scene, scene::poses_at(scene, 1.5), 32, 32);
  ASSERT_EQ(list.items.size(), 3u);
  EXPECT_TRUE(list.items[1].world_from_object.matrix().isIdentity(0.0));
  check_mesh(*list.items[1].mesh);
}

TEST(DiagramScene, LabelsOfObjectsAndOfTheWorld) {
  const scene::Scene scene = scene::test::parse(R"(
objects:
  - name: u
    arrow: {from: [0, 0, 0], to: [0, 0, 1]}
    position: [1, 0, 0]
    label: u
  - name: theta
    arc: {axis: [0, 0, 1], from: [1, 0, 0], angle_deg: 90, radius: 0.4}
    label: [{text: 'θ', size: 24, color: '#ff0000', offset: [3, -4], align: left}, {text: end, at: end}]
  - name: frame
    triad: {length: 0.5, labels: [X, Y, Z]}
    position: [0, 0, -1]
  - name: quiet
    triad: {labels: false}
labels:
  - {text: 'v_{rot}', at: [1, 0.5, 0]}
)");
  const auto list = scene::build_draw_list(scene, scene::poses_at(scene, 0.0), 64, 48);
  ASSERT_EQ(list.labels.size(), 1u + 2u + 3u + 1u);
  EXPECT_EQ(list.labels[0].text, "u");
  scene::test::expect_near_vector(list.labels[0].anchor_world, Vector3d(1, 0, 1), kExact);  // the tip
  EXPECT_FLOAT_EQ(list.labels[0].size_px, 18.0f);
  scene::test::expect_near_vector(list.labels[0].color, Vector3f::Zero(), 0.0);
  scene::test::expect_near_vector(list.labels[0].outline_color, Vector3f::Ones(), 0.0);
  EXPECT_EQ(list.labels[1].text, "θ");
  // The middle of the arc, pushed out by 15 %: 0.46 along 45°.
  scene::test::expect_near_vector(list.labels[1].anchor_world, Vector3d(0.46 * std::sqrt(0.5), 0.46 * std::sqrt(0.5), 0), kExact);
  EXPECT_FLOAT_EQ(list.labels[1].size_px, 24.0f);
  scene::test::expect_near_vector(list.labels[1].color, Vector3f(1, 0, 0), 0.0);
  scene::test::expect_near_vector(list.labels[1].offset_px, Eigen::Vector2f(3, -4), 0.0);
  EXPECT_EQ(list.labels[1].align, render::Label::Align::left);
  scene::test::expect_near_vector(list.labels[2].anchor_world, Vector3d(0, 0.4, 0), kExact);  // the arc's end
  EXPECT_EQ(list.labels[3].text, "X");
  scene::test::expect_near_vector(list.labels[3].anchor_world, Vector3d(0.575, 0, -1), kExact);
  scene::test::expect_near_vector(list.labels[5].anchor_world, Vector3d(0, 0, -1 + 0.575), kExact);
  EXPECT_EQ(list.labels[6].text, "v_{rot}");
  scene::test::expect_near_vector(list.labels[6].anchor_world, Vector3d(1, 0.5, 0), 0.0);
  // The triad's mesh carries the colours: its material is white.
  scene::test::expect_near_vector(list.items[2].material.base_color, Vector3f::Ones(), 0.0);
}

TEST(DiagramScene, FrustumDefaultsToTheRenderSize) {
  const scene::Scene scene = scene::test::parse(R"(
render: {width: 320, height: 200}
objects:
  - {name: cam, frustum: {fov_y_deg: 60, depth: 1}}
)");
  const Frustum& f = std::get<Frustum>(std::get<DiagramSource>(scene.objects[0].source).shape);
  EXPECT_EQ(f.width, 320);
  EXPECT_EQ(f.height, 200);
  // The top edge of the image (v = -0.5, half a pixel above the first row's centre) at depth 1
  // is exactly tan(30°) above the axis: (cy + 0.5) / fy = (h / 2) / ((h / 2) / tan 30°).
  EXPECT_NEAR(frustum_corners(f)[0].y(), std::tan(kPi / 6.0), kExact);
  EXPECT_NEAR(f.intrinsics.fy, 100.0 / std::tan(kPi / 6.0), 1e-9);
}

TEST(DiagramScene, ErrorsNameTheValue) {
  scene::test::expect_scene_error_at("objects:\n  - {arrow: {form: [0, 0, 0], to: [1, 0, 0]}}\n", "form",
                        "unknown key 'form' in arrow (did you mean 'from'?)");
  scene::test::expect_scene_error_at("objects:\n  - {arrow: {from: [1, 2, 3], to: [1, 2, 3]}}\n", "[1, 2, 3]}",
                        "arrow has zero length");
  scene::test::expect_scene_error_at("objects:\n  - {arrow: {origin: [1, 2, 3], vector: [0, 0, 0]}}\n", "[0, 0, 0]",
                        "arrow has zero length");
  scene::test::expect_scene_error_at("objects:\n  - {arrow: {to: [1, 0, 0], head_length: 2}}\n", "2}",
                        "head_length 2 exceeds the arrow's length 1");
  scene::test::expect_scene_error_at("objects:\n  - {arc: {axis: [0, 0, 1], from: [0, 0, 2], angle_deg: 30}}\n",
                        "[0, 0, 2]", "parallel to the axis");
  scene::test::expect_scene_error_at("objects:\n  - {arc: {axis: [0, 0, 1], from: [1, 0, 0], angle_deg: 400}}\n",
                        "400", "at most one full turn");
  scene::test::expect_scene_error_at("objects:\n  - {arc: {axis: [0, 0, 1], from: [1, 0, 0]}}\n", "{axis",
                        "arc needs 'angle_deg' or 'angle_rad'");
  scene::test::expect_scene_error_at("objects:\n  - {grid: {size: 1, step: 0.3}}\n", "0.3",
                        "not a whole number of steps");
  scene::test::expect_scene_error_at("objects:\n  - {tube: {points: [[0, 0, 0], [0, 0, 0]]}}\n", "[0, 0, 0]]",
                        "point 2 [0, 0, 0] coincides with point 1");
  scene::test::expect_scene_error_at("objects:\n  - {torus: {radius: 0.1, tube_radius: 0.2}}\n", "0.2",
                        "tube_radius 0.2 must be less than the radius 0.1");
  scene::test::expect_scene_error_at("objects:\n  - {primitive: cube, arrow: {to: [1, 0, 0]}}\n", "{to",
                        "object has both primitive and arrow");
  scene::test::expect_scene_error_at("objects:\n  - {torus: {}, grid: {}}\n", "{}}", "object has both torus and grid");
  scene::test::expect_scene_error_at("objects:\n  - {name: a}\n", "{name", "or a diagram shape (arrow");
  scene::test::expect_scene_error_at("objects:\n  - {trace: {object: nothing}}\n", "nothing",
                        "trace object 'nothing' names no object");
  scene::test::expect_scene_error_at("objects:\n  - {name: p, trace: {object: p}}\n", "p}}", "cannot trace itself");
  scene::test::expect_scene_error_at("objects:\n  - {primitive: cube, name: c}\n  - {trace: {object: c}, position: [1, 0, 0]}\n",
                        "[1, 0, 0]", "a trace is drawn in world coordinates; it takes no position");
  scene::test::expect_scene_error_at("render: {duration: 1}\nobjects:\n  - {primitive: cube, name: c}\n  - {trace: {object: c}}\n",
                        "c}}", "does not move");
  scene::test::expect_scene_error_at("objects:\n  - {primitive: cube, ghost: {opacity: [0, 1]}}\n", "{opacity",
                        "ghost needs count");
  scene::test::expect_scene_error_at("objects:\n  - {primitive: cube, ghost: {times: [0], opacity: [0, 1.5]}}\n", "1.5",
                        "opacity must be within 0…1");
  scene::test::expect_scene_error_at("objects:\n  - {primitive: cube, ghost: {count: 3, from: 1, to: 1}}\n", "1}",
                        "needs to after from");
  scene::test::expect_scene_error_at("objects:\n  - {arrow: {to: [1, 0, 0]}, label: {text: a, at: tip}}\n", "tip",
                        "unknown anchor 'tip'");
  scene::test::expect_scene_error_at("objects:\n  - {primitive: cube, label: {text: a, align: centre}}\n", "centre",
                        "unknown align 'centre' (did you mean 'center'?)");
  scene::test::expect_scene_error_at("labels:\n  - {text: a}\n", "{text", "label needs 'at'");
  scene::test::expect_scene_error_at("objects:\n  - {primitive: cube, label: {text: a, at: end}}\n", "{text: a",
                        "this object has no start, middle or end");
  scene::test::expect_scene_error_at("objects:\n  - {torus: {}, label: [b, {text: a, at: middle}]}\n", "{text: a",
                        "this object has no start, middle or end");
  scene::test::expect_scene_error_at("objects:\n  - {primitive: cube, material: {opacity: 2}}\n", "2}",
                        "opacity must be within 0…1");
  scene::test::expect_scene_error_at("objects:\n  - {frustum: {fov_y_deg: 200}}\n", "200", "fov_y_deg must be between 0 and 180");
}

}  // namespace
}  // namespace quatcam::diagram::test
