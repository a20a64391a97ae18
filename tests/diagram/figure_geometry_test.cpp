// The geometry of the teaching figures equals the math it illustrates, and follows its parameters.

#include "diagram/figure_geometry.h"

#include "diagram/shapes.h"
#include "document/yaml_reader.h"
#include "figure/figure_file.h"
#include "scene/detail/diagram_elements.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <random>
#include <vector>

#include <fmt/format.h>

#include "math/interpolation.h"
#include "math/quaternion.h"
#include "math/rotation.h"
#include "scene/scene_test_support.h"
#include "support/expect_error.h"

namespace quatcam::diagram {
namespace {

using namespace quatcam::scene::test;  // parse, expect_scene_error, expect_same_rotation, ...

using quatcam::test::expect_precondition_error;


constexpr double kTol = 1e-12;  // a few products and sums in double on values of order 1
constexpr double kDeg = std::numbers::pi / 180.0;
constexpr unsigned kSeed = 20261213;

math::EulerSequence seq(const char* name) { return *math::parse_euler_sequence(name); }

TEST(RodriguesFigure, PartsAreTheDecompositionOfRodriguesFormula) {
  std::mt19937 rng(kSeed);
  std::uniform_real_distribution<double> coord(-2.0, 2.0), angle(-3.0, 3.0);
  for (int i = 0; i < 1000; ++i) {
    SCOPED_TRACE(testing::Message() << "seed " << kSeed << " sample " << i);
    const Eigen::Vector3d axis(coord(rng), coord(rng), coord(rng));
    const Eigen::Vector3d v(coord(rng), coord(rng), coord(rng));
    const double theta = angle(rng);
    const RodriguesFigure f = rodrigues_figure(axis, v, theta);
    const Eigen::Vector3d u = axis.normalized();
    EXPECT_LE((f.unit_axis - u).norm(), kTol);
    EXPECT_LE((f.v_rot - math::rotate(math::from_axis_angle(u, theta), v)).norm(), kTol);
    EXPECT_LE((f.v_parallel + f.v_perp - v).norm(), kTol);
    EXPECT_NEAR(f.v_perp.dot(u), 0.0, kTol);
    EXPECT_NEAR(f.u_cross_v.norm(), f.v_perp.norm(), kTol);
    EXPECT_NEAR(f.circle_radius, f.v_perp.norm(), kTol);
    // v_rot = v∥ + v⊥ cos θ + (u × v) sin θ
    EXPECT_LE((f.v_parallel + f.v_perp * std::cos(theta) + f.u_cross_v * std::sin(theta) - f.v_rot).norm(),
              kTol);
    EXPECT_LE((f.v_parallel + f.v_perp_rot - f.v_rot).norm(), kTol);
    // The tip stays on the swept circle.
    EXPECT_NEAR((f.v_rot - f.v_parallel).norm(), f.circle_radius, kTol);
  }
}

TEST(RodriguesFigure, ChangingTheAngleMovesVRotAlongTheCircle) {
  const Eigen::Vector3d axis(0, 0, 1), v(1, 0, 0.6);
  const RodriguesFigure a = rodrigues_figure(axis, v, 70 * kDeg);
  const RodriguesFigure b = rodrigues_figure(axis, v, 120 * kDeg);
  EXPECT_GT((a.v_rot - b.v_rot).norm(), 0.5);
  EXPECT_NEAR(a.v_rot.x(), std::cos(70 * kDeg), kTol);
  EXPECT_NEAR(a.v_rot.y(), std::sin(70 * kDeg), kTol);
  EXPECT_NEAR(a.v_rot.z(), 0.6, kTol);
  EXPECT_LE((a.v_parallel - b.v_parallel).norm(), kTol);  // the centre does not move
}

TEST(RodriguesFigure, VAlongTheAxisIsAPreconditionError) {
  expect_precondition_error([&] { (void)rodrigues_figure({0, 0, 2}, {0, 0, 1}, 1.0); },
                            "rodrigues_figure", "v [0, 0, 1] is parallel to the axis");
  expect_precondition_error([&] { (void)rodrigues_figure({0, 0, 0}, {1, 0, 0}, 1.0); },
                            "rodrigues_figure", "axis [0, 0, 0] is zero or not finite");
  expect_precondition_error([&] { (void)rodrigues_figure({0, 0, 1}, {1, 0, 0}, std::nan("")); },
                            "rodrigues_figure", "v or the angle is not finite");
}

TEST(ArcPoints, StartAndEndAreTheTurnedVector) {
  const Eigen::Vector3d c(0, 0, 0.6), u(0, 0, 1), start(1, 0, 0);
  const std::vector<Eigen::Vector3d> arc = arc_points(c, u, start, 90 * kDeg, 8);
  ASSERT_EQ(arc.size(), 9u);
  EXPECT_LE((arc.front() - Eigen::Vector3d(1, 0, 0.6)).norm(), kTol);
  EXPECT_LE((arc.back() - Eigen::Vector3d(0, 1, 0.6)).norm(), kTol);
  for (const Eigen::Vector3d& p : arc) EXPECT_NEAR((p - c).norm(), 1.0, kTol);
  expect_precondition_error([&] { (void)arc_points(c, u, start, 1.0, 0); }, "arc_points",
                            "segments 0 < 1");
}

TEST(GimbalFigure, RingsComposeToTheEulerAttitude) {
  const Eigen::Vector3d angles(30 * kDeg, 40 * kDeg, 20 * kDeg);
  const GimbalFigure g = gimbal_figure(seq("ZYX"), angles);
  expect_same_rotation(g.attitude, math::from_euler(seq("ZYX"), angles), kTol);
  expect_same_rotation(g.rings[2].world_from_ring, g.attitude, kTol);
  EXPECT_EQ(g.rings[0].pivot_axis, 2);
  EXPECT_EQ(g.rings[1].pivot_axis, 1);
  EXPECT_EQ(g.rings[2].pivot_axis, 0);
  // The outer (yaw) ring turns about the fixed world z; the middle about the yawed y.
  EXPECT_LE((g.rings[0].pivot_world - Eigen::Vector3d::UnitZ()).norm(), kTol);
  EXPECT_LE((g.rings[1].pivot_world -
             math::rotate(math::from_axis_angle(Eigen::Vector3d::UnitZ(), 30 * kDeg), Eigen::Vector3d::UnitY()))
                .norm(),
            kTol);
  EXPECT_FALSE(g.locked);
  EXPECT_GT(g.outer_inner_angle_rad, 0.5);
  // Each ring's plane contains its pivot.
  for (const GimbalRing& r : g.rings) EXPECT_NEAR(r.pivot_world.dot(r.normal_world), 0.0, kTol);
}

TEST(GimbalFigure, PitchNinetyAlignsOuterAndInnerAxes) {
  const GimbalFigure g = gimbal_figure(seq("ZYX"), Eigen::Vector3d(30 * kDeg, 90 * kDeg, 20 * kDeg));
  EXPECT_TRUE(g.locked);
  EXPECT_NEAR(std::abs(g.rings[0].pivot_world.dot(g.rings[2].pivot_world)), 1.0, kTol);
  // The classic picture: outer and middle rings coplanar (parallel normals).
  EXPECT_NEAR(std::abs(g.rings[0].normal_world.dot(g.rings[1].normal_world)), 1.0, kTol);
  // ... and math::to_euler reports the same attitude as degenerate.
  EXPECT_TRUE(math::to_euler(g.attitude.normalized(), seq("ZYX")).gimbal_lock);
}

TEST(GimbalFigure, ExtrinsicSequenceIsTheReversedIntrinsicOne) {
  const Eigen::Vector3d angles(10 * kDeg, 50 * kDeg, -35 * kDeg);
  const GimbalFigure e = gimbal_figure(seq("xyz"), angles);
  const GimbalFigure i = gimbal_figure(seq("ZYX"), Eigen::Vector3d(angles[2], angles[1], angles[0]));
  expect_same_rotation(e.attitude, i.attitude, kTol);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_EQ(e.rings[k].pivot_axis, i.rings[k].pivot_axis);
    EXPECT_LE((e.rings[k].pivot_world - i.rings[k].pivot_world).norm(), kTol);
  }
}

TEST(InterpolateOrientation, EndsAreTheKeysAndMethodsDiffer) {
  const Eigen::Vector3d from(0, 0, 0), to(150 * kDeg, 60 * kDeg, 120 * kDeg);
  const math::EulerSequence zyx = seq("ZYX");
  const Eigen::Quaterniond q0 = math::from_euler(zyx, from), q1 = math::from_euler(zyx, to);
  for (auto m : {InterpolationMethod::slerp, InterpolationMethod::nlerp, InterpolationMethod::euler}) {
    expect_same_rotation(interpolate_orientation(m, zyx, from, to, 0.0), q0, kTol);
    expect_same_rotation(interpolate_orientation(m, zyx, from, to, 1.0), q1, kTol);
  }
  const auto at = [&](InterpolationMethod m, double t) { return interpolate_orientation(m, zyx, from, to, t); };
  expect_same_rotation(at(InterpolationMethod::slerp, 0.3), math::slerp(q0, q1.normalized(), 0.3), kTol);
  // nlerp is on slerp's path but not at the same speed; Euler interpolation leaves the path.
  EXPECT_GT(math::angular_distance(at(InterpolationMethod::nlerp, 0.25), at(InterpolationMethod::slerp, 0.25)),
            1e-3);
  EXPECT_GT(math::angular_distance(at(InterpolationMethod::euler, 0.5), at(InterpolationMethod::slerp, 0.5)),
            0.1);
  // On the same great circle: nlerp(t) equals slerp(s) for some s.
  const Eigen::Quaterniond n = at(InterpolationMethod::nlerp, 0.25);
  double best = 1.0;
  for (int k = 0; k <= 10000; ++k) best = std::min(best, math::angular_distance(n, at(InterpolationMethod::slerp, k / 10000.0)));
  EXPECT_LT(best, 1e-3);
}

TEST(SpherePath, IsTheRotatedBodyAxis) {
  const std::vector<Eigen::Quaterniond> qs = {Eigen::Quaterniond::Identity(),
                                              math::from_axis_angle(Eigen::Vector3d::UnitZ(), 90 * kDeg)};
  const std::vector<Eigen::Vector3d> path = sphere_path(qs, Eigen::Vector3d::UnitX());
  ASSERT_EQ(path.size(), 2u);
  EXPECT_LE((path[1] - Eigen::Vector3d::UnitY()).norm(), kTol);
  expect_precondition_error([&] { (void)sphere_path(qs, Eigen::Vector3d(2, 0, 0)); }, "sphere_path",
                            "body axis [2, 0, 0] is not unit length");
}

TEST(AxisAngleFigure, PartsAreCosAndSinOfTheHalfAngle) {
  const AxisAngleFigure f = axis_angle_figure({1, 1, 0}, 100 * kDeg);
  EXPECT_NEAR(f.w, std::cos(50 * kDeg), kTol);
  EXPECT_LE((f.vector_part - std::sin(50 * kDeg) * Eigen::Vector3d(1, 1, 0).normalized()).norm(), kTol);
  EXPECT_NEAR(math::norm(f.q), 1.0, kTol);
  expect_precondition_error([&] { (void)axis_angle_figure({0, 0, 0}, 1.0); },
                            "from_axis_angle", "axis is zero");
}

TEST(CameraCard, CornersProjectBackToTheirPixels) {
  math::Pose pose;
  pose.translation = Eigen::Vector3d(1, 2, 3);
  pose.rotation = math::look_at(pose.translation, Eigen::Vector3d(0, 0, 0), Eigen::Vector3d::UnitY());
  const camera::Intrinsics k{500, 480, 320, 230};
  const CameraCard card = camera_card(pose, k, 640, 480, 2.0);
  // OpenCV axes are OpenGL's turned 180° about x.
  EXPECT_LE((card.cv_axes[1] + card.gl_axes[1]).norm(), kTol);
  EXPECT_LE((card.cv_axes[2] + card.gl_axes[2]).norm(), kTol);
  for (std::size_t i = 0; i < 4; ++i) {
    // world -> OpenCV camera -> pixel
    const Eigen::Vector3d d = card.corners[i] - card.centre;
    const Eigen::Vector3d p(d.dot(card.cv_axes[0]), d.dot(card.cv_axes[1]), d.dot(card.cv_axes[2]));
    EXPECT_NEAR(p.z(), 2.0, kTol);
    EXPECT_NEAR(k.fx * p.x() / p.z() + k.cx, card.corner_pixels[i].x(), 1e-9);
    EXPECT_NEAR(k.fy * p.y() / p.z() + k.cy, card.corner_pixels[i].y(), 1e-9);
  }
  EXPECT_EQ(card.corner_pixels[2], Eigen::Vector2d(639, 479));
  // (0, 0) is top left: up (OpenGL +y) and left (−x) of the principal point.
  const Eigen::Vector3d d0 = card.corners[0] - card.principal_point;
  EXPECT_GT(d0.dot(card.gl_axes[1]), 0.0);
  EXPECT_LT(d0.dot(card.gl_axes[0]), 0.0);
  expect_precondition_error([&] { (void)camera_card(pose, k, 640, 480, 0.0); }, "camera_card",
                            "depth 0: expected positive values");
}

TEST(Figures, CardViewFramesTheWholeCardCentred) {
  figure::CardCamera camera;
  camera.world_from_camera.translation = Eigen::Vector3d(4, -2, 1.5);
  camera.world_from_camera.rotation = math::from_euler(seq("ZYX"), Eigen::Vector3d(40, -20, 10) * kDeg);
  camera.intrinsics = {500, 500, 319.5, 239.5};
  const Eigen::Vector3d axes_at(3, -1, 1);
  const double aspect = 1024.0 / 768.0;
  const figure::CardView view = figure::card_view(camera, 1.0, axes_at, figure::kCardFovYDeg, aspect);
  const CameraCard card = camera_card(camera.world_from_camera, camera.intrinsics, 640, 480, 1.0);
  // The viewer's frame, as the scene's look_at with up = the camera's up builds it.
  const Eigen::Vector3d back = (view.eye - view.target).normalized();
  const Eigen::Vector3d right = card.gl_axes[1].cross(back).normalized(), up = back.cross(right);
  const double tan_y = std::tan(0.5 * figure::kCardFovYDeg * kDeg), tan_x = aspect * tan_y;
  std::vector<Eigen::Vector3d> points{card.centre, axes_at};
  for (const Eigen::Vector3d& c : card.corners) points.push_back(c);
  for (int i = 0; i < 3; ++i) {
    points.push_back(card.centre + 0.55 * card.gl_axes[static_cast<std::size_t>(i)]);
    points.push_back(card.centre + 1.25 * 0.55 * card.cv_axes[static_cast<std::size_t>(i)]);
    points.push_back(axes_at + 0.6 * Eigen::Vector3d::Unit(i));
  }
  double lo_x = 1e9, hi_x = -1e9, lo_y = 1e9, hi_y = -1e9;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d d = p - view.eye;
    const double depth = -d.dot(back);
    ASSERT_GT(depth, 0.0);
    const double x = d.dot(right) / (depth * tan_x), y = d.dot(up) / (depth * tan_y);
    lo_x = std::min(lo_x, x);
    hi_x = std::max(hi_x, x);
    lo_y = std::min(lo_y, y);
    hi_y = std::max(hi_y, y);
  }
  // Everything inside the fill share; it reaches it on one side; centred both ways.
  EXPECT_LE(std::max({-lo_x, hi_x, -lo_y, hi_y}), figure::kCardFill + 0.01);
  EXPECT_GE(std::max({-lo_x, hi_x, -lo_y, hi_y}), figure::kCardFill - 0.05);
  EXPECT_NEAR(lo_x + hi_x, 0.0, 0.02);
  EXPECT_NEAR(lo_y + hi_y, 0.0, 0.02);
}

}  // namespace
}  // namespace quatcam::diagram

// ---- `diagrams:` in a scene: the expansion uses the math, errors have locations --------------

namespace quatcam::diagram {
namespace {

using namespace quatcam::scene::test;  // parse, expect_scene_error, expect_same_rotation, ...

const scene::ObjectSpec& object_named(const scene::Scene& s, const std::string& name) {
  for (const scene::ObjectSpec& o : s.objects) {
    if (o.name == name) return o;
  }
  ADD_FAILURE() << "no object " << name;
  return s.objects.front();
}

Eigen::Vector3d arrow_tip(const scene::Scene& s, const std::string& name) {
  const auto& d = std::get<DiagramSource>(object_named(s, name).source);
  return std::get<Arrow>(d.shape).to;
}

std::string rodrigues_scene(double angle_deg) {
  return fmt::format("diagrams:\n  - rodrigues: {{axis: [0, 0, 2], v: [1, 0, 0.6], angle_deg: {}}}\n", angle_deg);
}

TEST(Diagrams, RodriguesArrowsAreTheMath) {
  for (double angle_deg : {70.0, 130.0}) {
    const scene::Scene s = parse(rodrigues_scene(angle_deg));
    const Eigen::Vector3d v(1, 0, 0.6);
    const Eigen::Vector3d v_rot = math::rotate(math::from_axis_angle(Eigen::Vector3d::UnitZ(), angle_deg * kDeg), v);
    EXPECT_LE((arrow_tip(s, "rodrigues0.v_rot") - v_rot).norm(), 1e-9) << angle_deg;
    EXPECT_LE((arrow_tip(s, "rodrigues0.v") - v).norm(), 1e-9);
    EXPECT_LE((arrow_tip(s, "rodrigues0.v_parallel") - Eigen::Vector3d(0, 0, 0.6)).norm(), 1e-9);
    const auto& arc = std::get<diagram::Arc>(std::get<DiagramSource>(object_named(s, "rodrigues0.theta").source).shape);
    EXPECT_NEAR(arc.angle_rad, angle_deg * kDeg, 1e-12);
  }
}

const LabelSpec& label_of(const scene::Scene& s, const std::string& name) {
  const scene::ObjectSpec& o = object_named(s, name);
  if (o.labels.empty()) {
    ADD_FAILURE() << name << " has no label";
    static const LabelSpec none;
    return none;
  }
  return o.labels.front();
}

TEST(Diagrams, RodriguesLabelsSitBeyondTheHeadsAsSeen) {
  // Seen from −y: screen x is world x, screen y is world z. v = (1, 0, 0.6) ends on the right
  // of the circle, v_rot at 180° on its left, u points up.
  const std::string camera =
      "camera: {position: [0, -6, 0.5], orientation: {look_at: [0, 0, 0.5], up: [0, 0, 1]}}\n";
  const scene::Scene s = parse(camera + rodrigues_scene(180.0));
  const LabelSpec& u = label_of(s, "rodrigues0.u");
  EXPECT_GT(u.offset_px.y(), 0.0f);
  EXPECT_NEAR(u.offset_px.x(), 0.0f, 1e-3f);
  EXPECT_EQ(u.align, render::Label::Align::bottom);  // above the head
  const LabelSpec& v = label_of(s, "rodrigues0.v");
  EXPECT_GT(v.offset_px.x(), 0.0f);  // right of the head (v and the circle's normal point right)
  const LabelSpec& v_rot = label_of(s, "rodrigues0.v_rot");
  EXPECT_LT(v_rot.offset_px.x(), 0.0f);  // left of the head: θ = 180° sends v to the left
  ASSERT_TRUE(std::holds_alternative<Eigen::Vector3d>(v_rot.at));
  EXPECT_LE((std::get<Eigen::Vector3d>(v_rot.at) - arrow_tip(s, "rodrigues0.v_rot")).norm(), 1e-9);
  // v∥ beside the middle of its segment, off the axis sideways.
  const LabelSpec& v_parallel = label_of(s, "rodrigues0.v_parallel");
  ASSERT_TRUE(std::holds_alternative<Eigen::Vector3d>(v_parallel.at));
  EXPECT_LE((std::get<Eigen::Vector3d>(v_parallel.at) - Eigen::Vector3d(0, 0, 0.3)).norm(), 1e-9);
  EXPECT_GT(std::abs(v_parallel.offset_px.x()), 5.0f);
  // Without a fixed camera the labels sit beyond the tips in 3D, centred.
  const scene::Scene plain = parse(rodrigues_scene(70.0));
  const LabelSpec& u_plain = label_of(plain, "rodrigues0.u");
  ASSERT_TRUE(std::holds_alternative<Eigen::Vector3d>(u_plain.at));
  EXPECT_GT(std::get<Eigen::Vector3d>(u_plain.at).z(), arrow_tip(plain, "rodrigues0.u").z());
  EXPECT_EQ(u_plain.align, render::Label::Align::center);
}

TEST(Diagrams, GimbalRingsFollowTheAngles) {
  const scene::Scene a = parse("diagrams: [{gimbal: {angles_deg: [30, 40, 20]}}]");
  const scene::Scene b = parse("diagrams: [{gimbal: {angles_deg: [30, 90, 20]}}]");
  const GimbalFigure g = gimbal_figure(seq("ZYX"), Eigen::Vector3d(30, 90, 20) * kDeg);
  expect_same_rotation(object_named(b, "gimbal0.ring2").parent_from_object.rotation,
                       g.rings[2].world_from_ring * math::from_axis_angle(Eigen::Vector3d::UnitX(), std::numbers::pi / 2),
                       1e-9);
  EXPECT_GT(math::angular_distance(object_named(a, "gimbal0.ring2").parent_from_object.rotation,
                                   object_named(b, "gimbal0.ring2").parent_from_object.rotation),
            0.1);
  // Only the locked one says so.
  const auto said = [](const scene::Scene& s) {
    for (const LabelSpec& l : s.labels) {
      if (l.text.find("gimbal lock") != std::string::npos) return true;
    }
    return false;
  };
  EXPECT_TRUE(said(b));
  EXPECT_FALSE(said(a));
}

TEST(Diagrams, ErrorsNameTheValue) {
  expect_scene_error("diagrams:\n  - rodrigues: {axis: [0, 0, 1], v: [0, 0, 2], angle_deg: 30}\n", 2, 37,
                           "parallel to the axis");
  expect_scene_error("diagrams:\n  - rodrigez: {}\n", 2, 5, "did you mean 'rodrigues'");
  expect_scene_error("diagrams:\n  - gimbal: {order: ZZY, angles_deg: [1, 2, 3]}\n", 2, 21,
                           "not an Euler sequence");
  expect_scene_error("diagrams:\n  - interpolation: {from_deg: [0, 0, 0], to_deg: [1, 2, 3], methods: [slurp]}\n",
                           2, 71, "unknown method 'slurp'");
}

TEST(Diagrams, ExpansionBuildsObjectsAndLabelsWithoutWritingYaml) {
  const std::string file = "scene.yaml";
  YAML::Node root = YAML::Load("diagrams: [{quaternion_circle: {angle_deg: 90}}]\nrender: {width: 64}\n");
  scene::detail::ExpandedDiagrams expanded = scene::detail::expand_diagrams(root, file);
  // The key is taken out; nothing is written into the document.
  EXPECT_FALSE(root["diagrams"]);
  EXPECT_FALSE(root["objects"]);
  EXPECT_FALSE(root["labels"]);
  ASSERT_FALSE(expanded.objects.empty());
  EXPECT_EQ(expanded.objects.front().name, "quaternion_circle0.w_axis");
  EXPECT_EQ(expanded.objects.back().name, "quaternion_circle0.half_angle");
  EXPECT_EQ(expanded.labels.size(), 3u);  // cos, sin and −q
  auto& source = std::get<DiagramSource>(expanded.objects.front().source);
  EXPECT_EQ(source.kind, "arrow");
  EXPECT_EQ(source.mesh, nullptr);  // built as the object joins the scene
  scene::detail::build_diagram_mesh(expanded.objects.front());
  EXPECT_NE(source.mesh, nullptr);
}

TEST(Diagrams, ObjectsAndLabelsFollowTheUsersOwn) {
  const scene::Scene s = parse(
      "objects: [{name: ball, sphere: {radius: 0.2}}]\n"
      "labels: [{text: mine, at: [0, 0, 1]}]\n"
      "diagrams: [{axis_angle: {axis: [0, 0, 1], angle_deg: 40}}]\n");
  ASSERT_GE(s.objects.size(), 2u);
  EXPECT_EQ(s.objects[0].name, "ball");
  EXPECT_EQ(s.objects[1].name, "axis_angle0.sphere");
  ASSERT_EQ(s.labels.size(), 4u);
  EXPECT_EQ(s.labels[0].text, "mine");
  EXPECT_EQ(s.labels[1].text, "q = (cos θ/2, sin θ/2 u)");
  // The same material the parser reads from {color: '#6a3d9a', roughness: 0.6}.
  const scene::ObjectSpec& u = object_named(s, "axis_angle0.u");
  ASSERT_TRUE(u.material.base_color && u.material.roughness);
  EXPECT_EQ(*u.material.base_color, image::srgb_to_linear(Eigen::Vector3f(0x6a, 0x3d, 0x9a) / 255.0f));
  EXPECT_EQ(*u.material.roughness, 0.6f);
  EXPECT_FALSE(u.material.opacity);
  for (const scene::ObjectSpec& o : s.objects) {
    if (const auto* d = std::get_if<DiagramSource>(&o.source)) {
      EXPECT_NE(d->mesh, nullptr) << o.name;
    }
  }
}

TEST(Diagrams, DegenerateGeneratedShapesAreRefusedWithTheParsersMessages) {
  // The values are computed, not written: the file is named without a line (0, 0).
  expect_scene_error("diagrams:\n  - rodrigues: {axis: [0, 0, 1], v: [1, 0, 0.6], angle_deg: 0}\n", 0, 0,
                           "arc angle must be non-zero and at most one full turn (360°), got 0°");
  expect_scene_error("diagrams:\n  - interpolation: {from_deg: [10, 20, 30], to_deg: [10, 20, 30]}\n", 0, 0,
                           "coincides with point 1; expected consecutive points apart");
  expect_scene_error("diagrams:\n  - camera_card: {depth: 0.1}\n", 0, 0,
                           "triad length 0.06 is too short for shaft_radius 0.012");
  expect_scene_error("diagrams:\n  - camera_card: {width: 100000, height: 10}\n", 0, 0,
                           "width must be within 1…16384 pixels, got 100000");
  expect_scene_error("diagrams:\n  - composition: {rotations: [{w: 1, x: 0, y: 0, z: 0}, {w: 1, x: 0, y: 0, z: 0}], "
                           "spacing: 1.85}\n", 0, 0, "head_length 0.128 exceeds the arrow's length");
  expect_scene_error("objects: [{name: gimbal0.ring0, primitive: cube}]\ndiagrams: [{gimbal: {angles_deg: [1, 2, 3]}}]\n",
                           0, 0, "duplicate object name 'gimbal0.ring0'");
  // Errors of the document itself come first, as when the objects were parsed after the user's.
  expect_scene_error("render: {width: 0}\ndiagrams:\n  - rodrigues: {axis: [0, 0, 1], v: [1, 0, 0.6], angle_deg: 0}\n",
                           1, 17, "width must be a positive number of pixels");
}

}  // namespace
}  // namespace quatcam::diagram
