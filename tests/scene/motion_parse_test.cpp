// Keyframed motion in the scene file: keyframes of cameras and objects with every interpolation,
// easing and long_way, look_at on keys, targets, orbits, parents, the timeline and the frame
// sequence, and every input error with file:line:column. Expected values are closed forms
// computed here (Eigen's AngleAxis, Hermite polynomials, the orbit's circle), not the code under
// test.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <string>

#include "anim/timeline.h"
#include "base/error.h"
#include "math/pose.h"
#include "scene/pose_sequence.h"
#include "scene/scene.h"
#include "scene/scene_test_support.h"

namespace quatcam::scene::test {
namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kDeg = kPi / 180.0;
// Values typed in the scene carried through a few products, a slerp or a normalisation in double.
constexpr double kExact = 1e-12;
// Screw motion goes through dual-quaternion log/exp (sin, cos, atan2 of the half angle): a few
// dozen roundings in double.
constexpr double kScrew = 1e-10;
// An orbit is evaluated in closed form (anim/orbit.h; before, Catmull-Rom through keys, off the
// circle by up to 1.4e-6 r): on the circle and at θ(t) to a few roundings of sin and cos.
constexpr double kOrbitRadial = 1e-12;      // relative to the radius
constexpr double kOrbitAlongPath = 1e-12;   // relative to the radius

Eigen::Quaterniond about(const Eigen::Vector3d& axis, double deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kDeg, axis.normalized()));
}
Eigen::Quaterniond about_y(double deg) { return about(Eigen::Vector3d::UnitY(), deg); }

/// A camera-to-world orientation's view direction (local −Z in world).
Eigen::Vector3d view_of(const Eigen::Quaterniond& q) { return q * Eigen::Vector3d(0, 0, -1); }

/// Cubic Hermite on [0, 1] with tangents already scaled by the segment's duration.
Eigen::Vector3d hermite(const Eigen::Vector3d& p0, const Eigen::Vector3d& m0, const Eigen::Vector3d& p1,
                        const Eigen::Vector3d& m1, double u) {
  const double u2 = u * u, u3 = u2 * u;
  return (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 + (u3 - u2) * m1;
}

/// a_from_c = a_from_b * b_from_c by the closed form (rotation q_ab q_bc, translation R_ab t_bc + t_ab).
math::Pose compose(const math::Pose& ab, const math::Pose& bc) {
  return math::Pose{ab.rotation * bc.rotation, ab.rotation * bc.translation + ab.translation};
}

/// Expects `q` to look from `eye` towards `point` (−Z along point − eye).
void expect_looks_at(const Eigen::Quaterniond& q, const Eigen::Vector3d& eye, const Eigen::Vector3d& point,
                     double tolerance, std::source_location where = std::source_location::current()) {
  expect_near_vector(view_of(q), (point - eye).normalized(), tolerance, where);
}

// ---- keyframes: position, orientation, scale -------------------------------------------------------

TEST(MotionKeys, LinearPositionIsExactAtKeysAndLinearBetweenForCameraAndObject) {
  const Scene scene = parse(R"(
camera:
  keyframes:
    - {t: 0, position: [0, 1, 5]}
    - {t: 2, position: [4, 1, 1]}
objects:
  - primitive: cube
    keyframes:
      - {t: 1, position: [1, 0, 0]}
      - {t: 3, position: [1, 4, -2]}
)");
  ASSERT_TRUE(is_animated(scene));
  EXPECT_EQ(poses_at(scene, 0.0).world_from_camera.translation, Eigen::Vector3d(0, 1, 5));
  EXPECT_EQ(poses_at(scene, 2.0).world_from_camera.translation, Eigen::Vector3d(4, 1, 1));
  expect_near_vector(poses_at(scene, 1.0).world_from_camera.translation, Eigen::Vector3d(2, 1, 3), kExact);
  expect_near_vector(poses_at(scene, 0.5).world_from_camera.translation, Eigen::Vector3d(1, 1, 4), kExact);
  // Clamped outside the keys.
  EXPECT_EQ(poses_at(scene, 5.0).world_from_camera.translation, Eigen::Vector3d(4, 1, 1));
  EXPECT_EQ(poses_at(scene, 0.0).world_from_object[0].translation, Eigen::Vector3d(1, 0, 0));
  EXPECT_EQ(poses_at(scene, 3.0).world_from_object[0].translation, Eigen::Vector3d(1, 4, -2));
  expect_near_vector(poses_at(scene, 2.0).world_from_object[0].translation, Eigen::Vector3d(1, 2, -1), kExact);
}

TEST(MotionKeys, CubicPositionIsCatmullRomThroughUnevenKeys) {
  const Scene scene = parse(R"(
camera:
  interpolation: {position: cubic}
  keyframes:
    - {t: 0, position: [0, 0, 0]}
    - {t: 1, position: [1, 2, 0]}
    - {t: 3, position: [3, 0, 1]}
)");
  const Eigen::Vector3d p0(0, 0, 0), p1(1, 2, 0), p2(3, 0, 1);
  // Tangents (per second): one-sided at the ends, (p_{i+1} − p_{i−1}) / (t_{i+1} − t_{i−1}) inside.
  const Eigen::Vector3d m0 = (p1 - p0) / 1.0, m1 = (p2 - p0) / 3.0, m2 = (p2 - p1) / 2.0;
  auto at = [&](double t) { return poses_at(scene, t).world_from_camera.translation; };
  EXPECT_EQ(at(0.0), p0);
  EXPECT_EQ(at(1.0), p1);
  EXPECT_EQ(at(3.0), p2);
  expect_near_vector(at(0.5), hermite(p0, m0 * 1.0, p1, m1 * 1.0, 0.5), kExact);
  expect_near_vector(at(0.25), hermite(p0, m0 * 1.0, p1, m1 * 1.0, 0.25), kExact);
  expect_near_vector(at(2.0), hermite(p1, m1 * 2.0, p2, m2 * 2.0, 0.5), kExact);
  expect_near_vector(at(2.5), hermite(p1, m1 * 2.0, p2, m2 * 2.0, 0.75), kExact);
  // Not the straight line: the cubic bends away from the chord midpoint.
  EXPECT_GT((at(2.0) - (p1 + p2) / 2).norm(), 0.1);
}

TEST(MotionKeys, SlerpMidpointOfAQuarterTurnIsAnEighthTurn) {
  const Scene scene = parse(R"(
camera:
  keyframes:
    - {t: 0, orientation: {w: 1, x: 0, y: 0, z: 0}}
    - {t: 1, orientation: {axis: [0, 1, 0], angle_deg: 90}}
objects:
  - primitive: sphere
    interpolation: slerp
    keyframes:
      - {t: 0, orientation: {axis: [0, 1, 0], angle_deg: 0}}
      - {t: 2, orientation: {axis: [0, 1, 0], angle_deg: 90}}
)");
  expect_same_rotation(poses_at(scene, 0.0).world_from_camera.rotation, about_y(0), kExact);
  expect_same_rotation(poses_at(scene, 1.0).world_from_camera.rotation, about_y(90), kExact);
  expect_same_rotation(poses_at(scene, 0.5).world_from_camera.rotation, about_y(45), kExact);
  expect_same_rotation(poses_at(scene, 0.25).world_from_camera.rotation, about_y(22.5), kExact);
  expect_same_rotation(poses_at(scene, 1.0).world_from_object[0].rotation, about_y(45), kExact);
  expect_same_rotation(poses_at(scene, 1.5).world_from_object[0].rotation, about_y(67.5), kExact);
}

TEST(MotionKeys, SlerpTakesTheShorterArcAcrossASignFlip) {
  // The second key is given as −q of 90° about y: still the quarter turn, not three quarters.
  const Scene scene = parse(R"(
camera:
  keyframes:
    - {t: 0, orientation: {w: 1, x: 0, y: 0, z: 0}}
    - {t: 1, orientation: {w: -0.70710678118654752, x: 0, y: -0.70710678118654752, z: 0}}
)");
  expect_same_rotation(poses_at(scene, 0.5).world_from_camera.rotation, about_y(45), kExact);
}

TEST(MotionKeys, SquadThroughEvenlySpacedCoaxialKeysTurnsUniformly) {
  // Keys 0°, 90°, 180° about y at t = 0, 1, 2: the inner control point equals its key (the logs to
  // both neighbours cancel), so squad reduces to slerp on each segment.
  const Scene scene = parse(R"(
camera:
  interpolation: squad
  keyframes:
    - {t: 0, orientation: {axis: [0, 1, 0], angle_deg: 0}}
    - {t: 1, orientation: {axis: [0, 1, 0], angle_deg: 90}}
    - {t: 2, orientation: {axis: [0, 1, 0], angle_deg: 180}}
)");
  auto at = [&](double t) { return poses_at(scene, t).world_from_camera.rotation; };
  expect_same_rotation(at(0.0), about_y(0), kExact);
  expect_same_rotation(at(1.0), about_y(90), kExact);
  expect_same_rotation(at(2.0), about_y(180), kExact);
  expect_same_rotation(at(0.5), about_y(45), kExact);
  expect_same_rotation(at(1.25), about_y(112.5), kExact);
  expect_same_rotation(at(1.75), about_y(157.5), kExact);
}

TEST(MotionKeys, NlerpIsTheNormalisedLinearCombination) {
  const Scene scene = parse(R"(
camera:
  interpolation: nlerp
  keyframes:
    - {t: 0, orientation: {w: 1, x: 0, y: 0, z: 0}}
    - {t: 1, orientation: {axis: [0, 1, 0], angle_deg: 90}}
)");
  const Eigen::Quaterniond a = about_y(0), b = about_y(90);
  const Eigen::Quaterniond expected(Eigen::Vector4d(0.75 * a.coeffs() + 0.25 * b.coeffs()).normalized());
  expect_same_rotation(poses_at(scene, 0.25).world_from_camera.rotation, expected, kExact);
  // Not slerp: nlerp runs faster in the middle of the arc.
  EXPECT_GT(rotation_difference(expected, about_y(22.5)), 1e-3);
}

TEST(MotionKeys, StepOrientationHoldsTheEarlierKeyUntilTheNext) {
  const Scene scene = parse(R"(
camera:
  interpolation: {orientation: step}
  keyframes:
    - {t: 0, orientation: {axis: [0, 1, 0], angle_deg: 10}}
    - {t: 1, orientation: {axis: [0, 1, 0], angle_deg: 80}}
)");
  expect_same_rotation(poses_at(scene, 0.0).world_from_camera.rotation, about_y(10), kExact);
  expect_same_rotation(poses_at(scene, 0.999).world_from_camera.rotation, about_y(10), kExact);
  expect_same_rotation(poses_at(scene, 1.0).world_from_camera.rotation, about_y(80), kExact);
}

TEST(MotionKeys, ComponentwiseKeepsTheKeysSignsAndGoesTheLongWay) {
  // The second key is −q of 90° about y. Componentwise does not pick a hemisphere: the chord from
  // (1, 0, 0, 0) to −q passes the rotation of 225° about y at its middle.
  const Scene scene = parse(R"(
camera:
  interpolation: componentwise
  keyframes:
    - {t: 0, orientation: {w: 1, x: 0, y: 0, z: 0}}
    - {t: 1, orientation: {w: -0.70710678118654752, x: 0, y: -0.70710678118654752, z: 0}}
)");
  const double c = std::sqrt(0.5);
  const Eigen::Vector4d chord_mid = 0.5 * Eigen::Vector4d(0, 0, 0, 1) + 0.5 * Eigen::Vector4d(0, -c, 0, -c);  // xyzw
  const Eigen::Quaterniond expected(Eigen::Vector4d(chord_mid.normalized()));
  expect_same_rotation(poses_at(scene, 0.5).world_from_camera.rotation, expected, kExact);
  expect_same_rotation(expected, about_y(225), kExact);
}

TEST(MotionKeys, EulerIsLinearInTheAnglesOfItsOrder) {
  // Intrinsic ZYX: q = q_Z(a) q_Y(b) q_X(c). Keys (0, 0, 0) and (90°, 30°, 60°): the midpoint is
  // (45°, 15°, 30°), which is not the slerp midpoint.
  const Scene scene = parse(R"(
camera:
  interpolation: euler
  euler_order: ZYX
  keyframes:
    - {t: 0, orientation: {euler_deg: [0, 0, 0], order: ZYX}}
    - {t: 2, orientation: {euler_deg: [90, 30, 60], order: ZYX}}
)");
  auto zyx = [](double a, double b, double c) {
    return about(Eigen::Vector3d::UnitZ(), a) * about(Eigen::Vector3d::UnitY(), b) * about(Eigen::Vector3d::UnitX(), c);
  };
  expect_same_rotation(poses_at(scene, 2.0).world_from_camera.rotation, zyx(90, 30, 60), kExact);
  expect_same_rotation(poses_at(scene, 1.0).world_from_camera.rotation, zyx(45, 15, 30), kExact);
  expect_same_rotation(poses_at(scene, 0.5).world_from_camera.rotation, zyx(22.5, 7.5, 15), kExact);
  EXPECT_GT(rotation_difference(zyx(45, 15, 30), Eigen::Quaterniond::Identity().slerp(0.5, zyx(90, 30, 60))), 1e-3);
}

TEST(MotionKeys, ScaleKeysInterpolateLinearlyAndAcceptAScalar) {
  const Scene scene = parse(R"(
objects:
  - primitive: cube
    keyframes:
      - {t: 0, scale: 1}
      - {t: 1, scale: [2, 3, 4]}
)");
  EXPECT_EQ(poses_at(scene, 0.0).scale[0], Eigen::Vector3d(1, 1, 1));
  EXPECT_EQ(poses_at(scene, 1.0).scale[0], Eigen::Vector3d(2, 3, 4));
  expect_near_vector(poses_at(scene, 0.5).scale[0], Eigen::Vector3d(1.5, 2, 2.5), kExact);
}

TEST(MotionKeys, LookAtOnAKeyUsesTheKeysPositionOrElseThePositionTrack) {
  // The camera has no rest position (origin = the target): each key's look_at must be taken from
  // the key's own position, and the middle key (no position) from the track at t = 1: (2.5, 0, 2.5).
  const Scene scene = parse(R"(
camera:
  keyframes:
    - {t: 0, position: [0, 0, 5], orientation: {look_at: [0, 0, 0]}}
    - {t: 1, orientation: {look_at: [0, 0, 0]}}
    - {t: 2, position: [5, 0, 0], orientation: {look_at: [0, 0, 0]}}
)");
  expect_near_vector(view_of(poses_at(scene, 0.0).world_from_camera.rotation), Eigen::Vector3d(0, 0, -1), kExact);
  expect_near_vector(view_of(poses_at(scene, 1.0).world_from_camera.rotation),
                     Eigen::Vector3d(-1, 0, -1).normalized(), kExact);
  expect_near_vector(view_of(poses_at(scene, 2.0).world_from_camera.rotation), Eigen::Vector3d(-1, 0, 0), kExact);
  expect_near_vector(poses_at(scene, 1.0).world_from_camera.translation, Eigen::Vector3d(2.5, 0, 2.5), kExact);
}

TEST(MotionKeys, EaseOnAKeyShapesTheSegmentEndingThere) {
  // u' = u² (in), 1 − (1 − u)² (out), 3u² − 2u³ (in_out); position 0 → 2 along x over 1 s.
  const Scene scene = parse(R"(
objects:
  - primitive: cube
    keyframes:
      - {t: 0, position: [0, 0, 0]}
      - {t: 1, position: [2, 0, 0], ease: in}
  - primitive: cube
    keyframes:
      - {t: 0, position: [0, 0, 0]}
      - {t: 1, position: [2, 0, 0], ease: out}
  - primitive: cube
    keyframes:
      - {t: 0, position: [0, 0, 0], ease: out}
      - {t: 1, position: [2, 0, 0], ease: in_out}
      - {t: 2, position: [4, 0, 0]}
  - primitive: cube
    keyframes:
      - {t: 0, orientation: {axis: [0, 1, 0], angle_deg: 0}}
      - {t: 1, orientation: {axis: [0, 1, 0], angle_deg: 90}, ease: in}
)");
  const ScenePoses half = poses_at(scene, 0.5);
  EXPECT_NEAR(half.world_from_object[0].translation.x(), 2 * 0.25, kExact);
  EXPECT_NEAR(half.world_from_object[1].translation.x(), 2 * 0.75, kExact);
  const double u = 0.25, in_out = 3 * u * u - 2 * u * u * u;
  EXPECT_NEAR(poses_at(scene, 0.25).world_from_object[2].translation.x(), 2 * in_out, kExact);
  // The first key's ease shapes nothing (no segment ends there); the last segment is plain.
  EXPECT_NEAR(poses_at(scene, 1.5).world_from_object[2].translation.x(), 3.0, kExact);
  expect_same_rotation(half.world_from_object[3].rotation, about_y(90 * 0.25), kExact);
}

TEST(MotionKeys, LongWayTakesTheOtherArc) {
  // 0° → 90° about y the long way: −270°, its middle at −135° (= 225°).
  const Scene scene = parse(R"(
camera:
  keyframes:
    - {t: 0, orientation: {axis: [0, 1, 0], angle_deg: 0}}
    - {t: 1, orientation: {axis: [0, 1, 0], angle_deg: 90}, long_way: true}
)");
  expect_same_rotation(poses_at(scene, 0.5).world_from_camera.rotation, about_y(-135), kExact);
  expect_same_rotation(poses_at(scene, 1.0).world_from_camera.rotation, about_y(90), kExact);
}

TEST(MotionKeys, InterpolationStepStepsEveryChannel) {
  const Scene scene = parse(R"(
objects:
  - primitive: cube
    interpolation: step
    keyframes:
      - {t: 0, position: [0, 0, 0], orientation: {axis: [0, 1, 0], angle_deg: 0}, scale: 1}
      - {t: 1, position: [2, 0, 0], orientation: {axis: [0, 1, 0], angle_deg: 90}, scale: 2}
)");
  const ScenePoses before = poses_at(scene, 0.9);
  EXPECT_EQ(before.world_from_object[0].translation, Eigen::Vector3d(0, 0, 0));
  expect_same_rotation(before.world_from_object[0].rotation, about_y(0), kExact);
  EXPECT_EQ(before.scale[0], Eigen::Vector3d(1, 1, 1));
  const ScenePoses at_key = poses_at(scene, 1.0);
  EXPECT_EQ(at_key.world_from_object[0].translation, Eigen::Vector3d(2, 0, 0));
  expect_same_rotation(at_key.world_from_object[0].rotation, about_y(90), kExact);
  EXPECT_EQ(at_key.scale[0], Eigen::Vector3d(2, 2, 2));
}

TEST(MotionKeys, ScrewMovesAlongAHelix) {
  // From (1, 0, 0) unturned to a quarter turn about the y axis through the origin and 2 up:
  // halfway is an eighth turn and 1 up, on the cylinder of radius 1 (not the chord midpoint).
  const Scene scene = parse(R"(
camera:
  interpolation: screw
  keyframes:
    - {t: 0, position: [1, 0, 0], orientation: {w: 1, x: 0, y: 0, z: 0}}
    - {t: 2, position: [0, 2, -1], orientation: {axis: [0, 1, 0], angle_deg: 90}}
)");
  const math::Pose mid = poses_at(scene, 1.0).world_from_camera;
  expect_same_rotation(mid.rotation, about_y(45), kScrew);
  expect_near_vector(mid.translation, Eigen::Vector3d(std::cos(kPi / 4), 1, -std::sin(kPi / 4)), kScrew);
  const math::Pose quarter = poses_at(scene, 0.5).world_from_camera;
  expect_same_rotation(quarter.rotation, about_y(22.5), kScrew);
  expect_near_vector(quarter.translation, Eigen::Vector3d(std::cos(kPi / 8), 0.5, -std::sin(kPi / 8)), kScrew);
  expect_near_vector(poses_at(scene, 2.0).world_from_camera.translation, Eigen::Vector3d(0, 2, -1), kScrew);
}

TEST(MotionKeys, ConstantSpeedRetimesThePathByArcLength) {
  // Length 1 + 2 = 3 over 2 s: 1.5 m/s, so the middle key (1 m along) is passed at t = 2/3 s.
  const Scene scene = parse(R"(
camera:
  constant_speed: true
  keyframes:
    - {t: 0, position: [0, 0, 0]}
    - {t: 1, position: [1, 0, 0]}
    - {t: 2, position: [3, 0, 0]}
)");
  for (const double t : {0.0, 0.5, 2.0 / 3.0, 1.0, 1.5, 2.0}) {
    expect_near_vector(poses_at(scene, t).world_from_camera.translation, Eigen::Vector3d(1.5 * t, 0, 0), kExact);
  }
}

// ---- targets and orbits ------------------------------------------------------------------------

TEST(MotionTarget, CameraKeepsLookingAtAPointWithTheGivenUp) {
  const Scene scene = parse(R"(
camera:
  keyframes:
    - {t: 0, position: [0, 5, 0.001]}
    - {t: 1, position: [0, 5, -0.001]}
  target: [0, 0, 0]
  up: [0, 0, -1]
)");
  for (const double t : {0.0, 0.3, 1.0}) {
    const math::Pose cam = poses_at(scene, t).world_from_camera;
    expect_looks_at(cam.rotation, cam.translation, Eigen::Vector3d::Zero(), kExact);
    // +Y in the image as close to up as possible: nearly straight down the view, +Y ≈ (0, 0, −1).
    EXPECT_GT((cam.rotation * Eigen::Vector3d::UnitY()).dot(Eigen::Vector3d(0, 0, -1)), 0.999);
    EXPECT_NEAR((cam.rotation * Eigen::Vector3d::UnitX()).dot(Eigen::Vector3d(0, 0, -1)), 0.0, kExact);
  }
}

TEST(MotionTarget, CameraFollowsAMovingObjectByName) {
  const Scene scene = parse(R"(
camera:
  keyframes:
    - {t: 0, position: [0, 1, 5]}
    - {t: 2, position: [5, 1, 0]}
  target: ball
objects:
  - name: ball
    primitive: sphere
    keyframes:
      - {t: 0, position: [0, 0, 0]}
      - {t: 2, position: [1, 0, -1]}
)");
  EXPECT_TRUE(is_animated(scene));
  for (const double t : {0.0, 0.5, 1.0, 1.7, 2.0}) {
    const ScenePoses p = poses_at(scene, t);
    const Eigen::Vector3d ball = Eigen::Vector3d(1, 0, -1) * (t / 2);
    const Eigen::Vector3d cam = Eigen::Vector3d(0, 1, 5) + Eigen::Vector3d(5, 0, -5) * (t / 2);
    expect_near_vector(p.world_from_object[0].translation, ball, kExact);
    expect_near_vector(p.world_from_camera.translation, cam, kExact);
    expect_looks_at(p.world_from_camera.rotation, cam, ball, kExact);
    // Default up +Y: the image's x axis stays horizontal.
    EXPECT_NEAR((p.world_from_camera.rotation * Eigen::Vector3d::UnitX()).y(), 0.0, kExact);
  }
}

TEST(MotionTarget, ObjectTargetsAnotherObject) {
  const Scene scene = parse(R"(
objects:
  - name: watcher
    primitive: cone
    position: [0, 0, 0]
    target: runner
  - name: runner
    primitive: cube
    keyframes:
      - {t: 0, position: [0, 0, -5]}
      - {t: 1, position: [5, 1, 0]}
)");
  for (const double t : {0.0, 0.3, 1.0}) {
    const ScenePoses p = poses_at(scene, t);
    const Eigen::Vector3d runner = Eigen::Vector3d(0, 0, -5) + Eigen::Vector3d(5, 1, 5) * t;
    expect_looks_at(p.world_from_object[0].rotation, Eigen::Vector3d::Zero(), runner, kExact);
  }
}

/// The documented orbit: θ = start_deg + 360° turns (t − start) / (end − start),
/// p = centre + (r sin θ, height, r cos θ).
Eigen::Vector3d orbit_point(const Eigen::Vector3d& centre, double r, double height, double theta_deg) {
  return centre + Eigen::Vector3d(r * std::sin(theta_deg * kDeg), height, r * std::cos(theta_deg * kDeg));
}

constexpr const char* kOrbitScene = R"(
camera:
  orbit: {center: [1, 0, 2], radius: 3, height: 0.5, turns: 1.5, start_deg: 30, start: 1, end: 4}
)";

TEST(MotionOrbit, MoreThanOneTurnStaysOnTheCircleAndLooksAtTheCentre) {
  const Scene scene = parse(kOrbitScene);
  const Eigen::Vector3d centre(1, 0, 2);
  const double r = 3, height = 0.5;
  auto theta = [](double t) { return 30.0 + 360.0 * 1.5 * (t - 1.0) / 3.0; };
  // Away from the first and last 5° (the first key segment lasts 3 s / 108).
  for (const double t : {1.1, 1.5, 2.0, 2.345, 2.9, 3.3, 3.7, 3.9}) {
    SCOPED_TRACE(testing::Message() << "t = " << t);
    const math::Pose cam = poses_at(scene, t).world_from_camera;
    const Eigen::Vector3d offset = cam.translation - centre;
    EXPECT_NEAR(std::hypot(offset.x(), offset.z()), r, kOrbitRadial * r);
    EXPECT_NEAR(offset.y(), height, kExact);
    expect_near_vector(cam.translation, orbit_point(centre, r, height, theta(t)), kOrbitAlongPath * r);
    expect_looks_at(cam.rotation, cam.translation, centre, kExact);
  }
  // Exactly on the circle at its start and its end (570° = 210°), clamped outside.
  expect_near_vector(poses_at(scene, 1.0).world_from_camera.translation, orbit_point(centre, r, height, 30), kExact);
  expect_near_vector(poses_at(scene, 4.0).world_from_camera.translation, orbit_point(centre, r, height, 570), kExact);
  expect_near_vector(poses_at(scene, 0.0).world_from_camera.translation, orbit_point(centre, r, height, 30), kExact);
  // More than one turn: t = 3 is θ = 390°, back at the start's point after a full turn.
  expect_near_vector(poses_at(scene, 3.0).world_from_camera.translation, orbit_point(centre, r, height, 390),
                     kOrbitAlongPath * r);
  // Timeline: the orbit's end is the last key.
  EXPECT_EQ(timeline(scene).frame_count, 4 * 24);
}

TEST(MotionOrbit, StaysOnTheCircleInItsFirstAndLastFiveDegrees) {
  const Scene scene = parse(kOrbitScene);
  const Eigen::Vector3d centre(1, 0, 2);
  const double r = 3;
  const double segment_s = 3.0 / 108.0;  // one 5° key step
  for (const double t : {1.0 + 0.5 * segment_s, 4.0 - 0.5 * segment_s}) {
    SCOPED_TRACE(testing::Message() << "t = " << t);
    const Eigen::Vector3d offset = poses_at(scene, t).world_from_camera.translation - centre;
    EXPECT_NEAR(std::hypot(offset.x(), offset.z()), r, kOrbitRadial * r);
  }
}

TEST(MotionOrbit, EndsAtRenderDurationWithoutAnEnd) {
  const Scene scene = parse(R"(
render: {duration: 2}
camera:
  orbit: {radius: 2}
)");
  // One turn over 2 s from θ = 0: t = 0.5 is a key at 90°, t = 1 at 180°.
  expect_near_vector(poses_at(scene, 0.5).world_from_camera.translation, Eigen::Vector3d(2, 0, 0), kExact);
  expect_near_vector(poses_at(scene, 1.0).world_from_camera.translation, Eigen::Vector3d(0, 0, -2), kExact);
  expect_near_vector(poses_at(scene, 2.0).world_from_camera.translation, Eigen::Vector3d(0, 0, 2), kExact);
  expect_looks_at(poses_at(scene, 0.5).world_from_camera.rotation, Eigen::Vector3d(2, 0, 0), Eigen::Vector3d::Zero(),
                  kExact);
}

TEST(MotionOrbit, DefaultEndIsRenderDurationAlsoWithALaterStart) {
  // detail::parse_motion: render.duration is "an orbit's default end" (a time, like `end`).
  const Scene scene = parse(R"(
render: {duration: 4}
camera:
  orbit: {radius: 2, start: 1}
)");
  // One turn from t = 1 to t = 4: θ = 180° at t = 2.5 (a key), back at θ = 360° at t = 4.
  expect_near_vector(poses_at(scene, 2.5).world_from_camera.translation, Eigen::Vector3d(0, 0, -2),
                     kOrbitAlongPath * 2);
  expect_near_vector(poses_at(scene, 4.0).world_from_camera.translation, Eigen::Vector3d(0, 0, 2), kExact);
}

// ---- parents -----------------------------------------------------------------------------------

TEST(MotionParent, ChildrenFollowTheirParentsThroughAChainOfThree) {
  // hand (listed first: names resolve after all objects) -> arm -> base.
  const Scene scene = parse(R"(
objects:
  - name: hand
    primitive: sphere
    parent: arm
    keyframes:
      - {t: 0, position: [0, 1, 0]}
      - {t: 1, position: [0, 3, 0]}
  - name: arm
    primitive: cylinder
    parent: base
    position: [1, 0, 0]
    orientation: {axis: [0, 0, 1], angle_deg: 30}
  - name: base
    primitive: cube
    keyframes:
      - {t: 0, position: [0, 0, 0], orientation: {axis: [0, 1, 0], angle_deg: 0}}
      - {t: 1, position: [2, 0, 0], orientation: {axis: [0, 1, 0], angle_deg: 90}}
)");
  for (const double t : {0.0, 0.5, 1.0}) {
    SCOPED_TRACE(testing::Message() << "t = " << t);
    const ScenePoses p = poses_at(scene, t);
    const math::Pose base{about_y(90 * t), Eigen::Vector3d(2 * t, 0, 0)};
    const math::Pose arm = compose(base, math::Pose{about(Eigen::Vector3d::UnitZ(), 30), Eigen::Vector3d(1, 0, 0)});
    const math::Pose hand = compose(arm, math::Pose{Eigen::Quaterniond::Identity(), Eigen::Vector3d(0, 1 + 2 * t, 0)});
    expect_near_vector(p.world_from_object[2].translation, base.translation, kExact);
    expect_same_rotation(p.world_from_object[2].rotation, base.rotation, kExact);
    expect_near_vector(p.world_from_object[1].translation, arm.translation, kExact);
    expect_same_rotation(p.world_from_object[1].rotation, arm.rotation, kExact);
    expect_near_vector(p.world_from_object[0].translation, hand.translation, kExact);
    expect_same_rotation(p.world_from_object[0].rotation, hand.rotation, kExact);
  }
}

TEST(MotionParent, ChildFollowsTheOrientationItsParentTakesFromATarget) {
  // The turret at the origin looks at +X; the barrel 2 m along the turret's −Z is then at (2, 0, 0)
  // and looks the same way ("its pose is relative to the parent's" — the parent's pose at t).
  const Scene scene = parse(R"(
objects:
  - name: turret
    primitive: cube
    target: [5, 0, 0]
  - name: barrel
    primitive: cylinder
    parent: turret
    position: [0, 0, -2]
)");
  const ScenePoses p = poses_at(scene, 0.0);
  expect_looks_at(p.world_from_object[0].rotation, Eigen::Vector3d::Zero(), Eigen::Vector3d(5, 0, 0), kExact);
  expect_near_vector(p.world_from_object[1].translation, Eigen::Vector3d(2, 0, 0), kExact);
  expect_same_rotation(p.world_from_object[1].rotation, p.world_from_object[0].rotation, kExact);
}

TEST(MotionParentError, UnknownParentListsTheObjects) {
  expect_scene_error_at(R"(
objects:
  - {name: ay, primitive: cube, parent: nope}
  - {name: bee, primitive: cube}
)",
                        "nope", "parent 'nope' names no object (objects: ay, bee)");
}

TEST(MotionParentError, ACycleIsAnError) {
  expect_scene_error_at(R"(
objects:
  - {parent: bee, name: ay, primitive: cube}
  - {name: bee, primitive: cube, parent: ay}
)",
                        "ay}", "'bee' depends on itself through its chain of parents and targets");
  expect_scene_error_at("objects:\n  - {parent: solo, name: solo, primitive: cube}\n", "solo",
                        "'solo' depends on itself");
  // A target closes a loop too: the turret looks at the barrel, which rides on the turret.
  expect_scene_error_at(R"(
objects:
  - {name: turret, primitive: cube, target: barrel}
  - {name: barrel, primitive: cube, parent: turret}
)",
                        "turret}", "depends on itself");
}

TEST(MotionTargetError, AnObjectCannotTargetItself) {
  expect_scene_error_at("objects:\n  - {target: selfie, name: selfie, primitive: cube}\n", "selfie",
                        "object 'selfie' cannot look at itself");
}

TEST(MotionTargetError, UnknownTargetNameListsTheObjects) {
  expect_scene_error_at(R"(
camera:
  target: nope
objects:
  - {name: ay, primitive: cube}
)",
                        "nope", "target 'nope' names no object (objects: ay)");
  expect_scene_error_at("camera:\n  target: nope\n", "nope", "target 'nope' names no object (objects: none)");
  expect_scene_error_at("objects:\n  - {name: ay, primitive: cube, target: nope}\n", "nope",
                        "target 'nope' names no object (objects: ay)");
}

// ---- timeline and frames -----------------------------------------------------------------------

TEST(MotionTimeline, DurationComesFromRenderDurationElseTheLastKey) {
  const Scene with_duration = parse(R"(
render: {fps: 10, duration: 2}
camera:
  keyframes: [{t: 0, position: [0, 0, 5]}, {t: 7, position: [0, 0, 6]}]
)");
  const anim::Timeline a = timeline(with_duration);
  EXPECT_EQ(a.fps, 10.0);
  EXPECT_EQ(a.start_s, 0.0);
  EXPECT_EQ(a.frame_count, 20);
  // The last key of any track: the object's at t = 3 beats the camera's at 1.5.
  const Scene from_keys = parse(R"(
camera:
  keyframes: [{t: 0, position: [0, 0, 5]}, {t: 1.5, position: [0, 0, 6]}]
objects:
  - primitive: cube
    keyframes: [{t: 0.5, scale: 1}, {t: 3, scale: 2}]
)");
  EXPECT_EQ(timeline(from_keys).frame_count, 3 * 24);
  // An orbit's end counts as a key, and beats a shorter keyframe track.
  const Scene orbit = parse(R"(
camera:
  orbit: {radius: 2, end: 4}
objects:
  - primitive: cube
    keyframes: [{t: 0, position: [0, 0, 0]}, {t: 2, position: [1, 0, 0]}]
)");
  EXPECT_EQ(timeline(orbit).frame_count, 4 * 24);
}

TEST(MotionTimeline, StaticSceneHasOneFrameAndFrameTimesAreIndexOverFps) {
  const Scene still = parse("objects:\n  - {primitive: cube, position: [1, 2, 3]}\n");
  EXPECT_FALSE(is_animated(still));
  EXPECT_EQ(timeline(still).frame_count, 1);
  EXPECT_EQ(anim::frame_time(timeline(still), 0), 0.0);
  const Scene moving = parse(R"(
render: {fps: 30}
camera:
  keyframes: [{t: 0, position: [0, 0, 5]}, {t: 1, position: [0, 0, 6]}]
)");
  const anim::Timeline tl = timeline(moving);
  ASSERT_EQ(tl.frame_count, 30);
  for (int i = 0; i < tl.frame_count; ++i) {
    EXPECT_EQ(anim::frame_time(tl, i), i / 30.0);  // the same one division in double
  }
}

TEST(MotionFrames, FileNamesArePaddedToFourDigitsOrMore) {
  EXPECT_EQ(frame_file_name(0, 1), "frame_0000.png");
  EXPECT_EQ(frame_file_name(42, 120), "frame_0042.png");
  EXPECT_EQ(frame_file_name(9999, 10000), "frame_9999.png");
  EXPECT_EQ(frame_file_name(0, 10001), "frame_00000.png");
  EXPECT_EQ(frame_file_name(10000, 10001), "frame_10000.png");
}

TEST(MotionFrames, PoseSequenceIsPosesAtTheFrameTimes) {
  const Scene scene = parse(R"(
render: {fps: 12, duration: 1.5}
camera:
  interpolation: {position: cubic, orientation: squad}
  keyframes:
    - {t: 0, position: [0, 1, 5], orientation: {look_at: [0, 0, 0]}}
    - {t: 0.7, position: [3, 2, 3], orientation: {look_at: [0, 0, 0]}}
    - {t: 1.5, position: [5, 1, 0], orientation: {look_at: [0, 0, 0]}}
objects:
  - name: spinner
    primitive: cube
    keyframes:
      - {t: 0, orientation: {axis: [0, 1, 0], angle_deg: 0}, scale: 1}
      - {t: 1, orientation: {axis: [1, 1, 0], angle_deg: 120}, scale: 2}
  - name: moon
    primitive: sphere
    parent: spinner
    position: [2, 0, 0]
)");
  const anim::Timeline tl = timeline(scene);
  ASSERT_EQ(tl.frame_count, 18);
  const poses::PoseSequence seq = pose_sequence(scene, tl, anim::FrameRange{3, 18}, 320, 240);
  ASSERT_EQ(seq.frames.size(), 15u);
  EXPECT_EQ(seq.fps, 12.0);
  EXPECT_EQ(seq.width, 320);
  for (std::size_t k = 0; k < seq.frames.size(); ++k) {
    const poses::FrameRecord& f = seq.frames[k];
    const int i = 3 + static_cast<int>(k);
    EXPECT_EQ(f.frame, i);
    EXPECT_EQ(f.t_s, anim::frame_time(tl, i));
    EXPECT_EQ(f.file, frame_file_name(i, 18));
    // The one function of time: bit for bit what poses_at gives.
    const ScenePoses p = poses_at(scene, f.t_s);
    EXPECT_EQ(f.world_from_camera.translation, p.world_from_camera.translation);
    EXPECT_EQ(f.world_from_camera.rotation.coeffs(), p.world_from_camera.rotation.coeffs());
    ASSERT_EQ(f.objects.size(), 2u);
    EXPECT_EQ(f.objects[0].name, "spinner");
    EXPECT_EQ(f.objects[1].name, "moon");
    for (std::size_t o = 0; o < 2; ++o) {
      EXPECT_EQ(f.objects[o].world_from_object.translation, p.world_from_object[o].translation);
      EXPECT_EQ(f.objects[o].world_from_object.rotation.coeffs(), p.world_from_object[o].rotation.coeffs());
      EXPECT_EQ(f.objects[o].scale, p.scale[o]);
    }
  }
  EXPECT_EQ(seq.frames.front().file, "frame_0003.png");
}

// ---- input errors ------------------------------------------------------------------------------

TEST(MotionError, KeysOutOfOrderOrWithDuplicateTimes) {
  expect_scene_error_at(R"(
camera:
  keyframes:
    - {t: 1, position: [0, 0, 5]}
    - {t: 0.5, position: [0, 0, 6]}
)",
                        "0.5", "keyframes out of order: t = 0.5 after t = 1 (line 4)");
  expect_scene_error_at(R"(
camera:
  keyframes:
    - {t: 1.0, position: [0, 0, 5]}
    - {t: 1.00, position: [0, 0, 6]}
)",
                        "1.00", "duplicate keyframe time t = 1 (also at line 4)");
}

TEST(MotionError, AKeyWithoutAChannelAndAnEmptyList) {
  expect_scene_error_at(R"(
camera:
  keyframes:
    - {t: 0, position: [0, 0, 5]}
    - {t: 1, ease: in}
)",
                        "{t: 1", "keyframe at t = 1 has no position, orientation or scale");
  expect_scene_error_at("camera:\n  keyframes: []\n", "[]", "keyframes is empty");
}

TEST(MotionError, UnknownInterpolationOrEasingSuggestsTheNearest) {
  const std::string keys = "\n  keyframes: [{t: 0, position: [0, 0, 5]}, {t: 1, position: [0, 0, 6]}]\n";
  expect_scene_error_at("camera:\n  interpolation: slrep" + keys, "slrep",
                        "unknown interpolation 'slrep' (did you mean 'slerp'?)");
  expect_scene_error_at("camera:\n  interpolation: {position: cubc}" + keys, "cubc",
                        "unknown position interpolation 'cubc' (did you mean 'cubic'?)");
  expect_scene_error_at("camera:\n  interpolation: {orientation: screw}" + keys, "screw",
                        "unknown orientation interpolation 'screw'");
  expect_scene_error_at("camera:\n  keyframes: [{t: 0, position: [0, 0, 5], ease: inout}]\n", "inout",
                        "unknown easing 'inout' (did you mean 'in_out'?)");
}

TEST(MotionError, EulerInterpolationAndEulerOrderNeedEachOther) {
  const std::string keys = "\n  keyframes: [{t: 0, orientation: {w: 1, x: 0, y: 0, z: 0}}]\n";
  expect_scene_error_at("camera:\n  interpolation: euler" + keys, "euler",
                        "interpolation euler needs euler_order");
  expect_scene_error_at("camera:\n  euler_order: ZYX" + keys, "ZYX",
                        "euler_order applies only to interpolation: euler");
  expect_scene_error_at("camera:\n  interpolation: euler\n  euler_order: ZZY" + keys, "ZZY",
                        "Euler order 'ZZY' is not a sequence");
}

TEST(MotionError, LongWayNeedsAnOrientationOnItsKey) {
  expect_scene_error_at(R"(
camera:
  keyframes:
    - {t: 0, orientation: {w: 1, x: 0, y: 0, z: 0}}
    - {t: 1, position: [0, 0, 5], long_way: true}
)",
                        "true", "long_way applies to the orientation arriving at this key");
}

TEST(MotionError, AChannelGivenTwiceIsAnError) {
  expect_scene_error_at(R"(
camera:
  position: [9, 9, 9]
  keyframes: [{t: 0, position: [0, 0, 5]}]
)",
                        "[9, 9, 9]", "position is also given by keyframes");
  expect_scene_error_at(R"(
camera:
  orientation: {w: 1, x: 0, y: 0, z: 0}
  target: [0, 0, 0]
)",
                        "[0, 0, 0]", "target and orientation both set the orientation");
  expect_scene_error_at(R"(
camera:
  keyframes: [{t: 0, position: [0, 0, 5]}]
  orbit: {radius: 2, end: 3}
)",
                        "{radius", "orbit and keyframes with positions both move the position");
  expect_scene_error_at(R"(
camera:
  keyframes: [{t: 0, orientation: {w: 1, x: 0, y: 0, z: 0}}]
  target: [0, 0, 0]
)",
                        "[0, 0, 0]", "target and keyframes with orientations both set the orientation");
  // An orientation interpolation with a target would be ignored: an error at the interpolation.
  expect_scene_error_at(R"(
camera:
  keyframes: [{t: 0, position: [0, 0, 5]}, {t: 1, position: [1, 0, 5]}]
  target: [0, 0, 0]
  interpolation: squad
)",
                        "squad", "interpolation squad turns between orientation keys, but target sets the orientation");
  expect_scene_error_at(R"(
objects:
  - primitive: cube
    keyframes: [{t: 0, position: [0, 0, 5]}, {t: 1, position: [1, 0, 5]}]
    target: [0, 0, 0]
    interpolation: {position: cubic, orientation: nlerp}
)",
                        "nlerp", "interpolation nlerp turns between orientation keys");
  expect_scene_error_at(R"(
camera:
  orbit: {radius: 2, end: 3}
  interpolation: slerp
)",
                        "slerp", "the orbit looks at its centre");
  // A position interpolation beside a target is what it says.
  EXPECT_NO_THROW((void)parse("camera:\n  keyframes: [{t: 0, position: [0, 0, 5]}, {t: 1, position: [1, 0, 5]}]\n"
                              "  target: [0, 0, 0]\n  interpolation: {position: cubic}\n"));
}

TEST(MotionError, OrbitNeedsAnEndAndAPositiveRadius) {
  expect_scene_error_at("camera:\n  orbit: {radius: 2}\n", "{radius",
                        "orbit needs an end time (end: SECONDS) or render.duration");
  expect_scene_error_at("camera:\n  orbit: {radius: 0, end: 2}\n", "0,", "radius must be positive, got 0");
  expect_scene_error_at("camera:\n  orbit: {radius: -1.5, end: 2}\n", "-1.5", "radius must be positive, got -1.5");
}

TEST(MotionError, ScrewNeedsPositionAndOrientationOnEveryKey) {
  expect_scene_error_at(R"(
camera:
  interpolation: screw
  keyframes:
    - {t: 0, position: [0, 0, 5], orientation: {w: 1, x: 0, y: 0, z: 0}}
    - {t: 1, position: [0, 0, 6]}
)",
                        "{t: 1", "the key at t = 1 needs both position and orientation");
}

TEST(MotionError, ConstantSpeedNeedsTwoPositionKeys) {
  expect_scene_error_at(R"(
camera:
  constant_speed: true
  keyframes: [{t: 0, position: [0, 0, 5]}, {t: 1, orientation: {w: 1, x: 0, y: 0, z: 0}}]
)",
                        "true", "constant_speed needs a path: at least two keys with positions");
}

TEST(MotionError, UpNeedsATarget) {
  expect_scene_error_at("camera:\n  position: [0, 0, 5]\n  up: [0, 0, 1]\n", "[0, 0, 1]", "up applies to target");
}

TEST(MotionError, ATargetThePathRunsIntoIsAnErrorAtTheTarget) {
  const std::string text = R"(
camera:
  keyframes:
    - {t: 0, position: [0, 0, 5]}
    - {t: 2, position: [0, 0, -5]}
  target: [0, 0, 0]
)";
  const Scene scene = parse(text);
  EXPECT_NO_THROW((void)poses_at(scene, 0.5));
  const TextPosition at = position_of(text, "[0, 0, 0]");
  expect_input_error([&] { (void)poses_at(scene, 1.0); }, at.line, at.column, "at t = 1 s the look-at target");
}

// Inputs that the anim tracks refuse with PreconditionError: a scene file that asks for them is
// bad input and must be reported as an InputError where it is written (STYLE.md "Errors").

TEST(MotionError, ConstantSpeedWithStepInterpolationIsAnInputError) {
  expect_scene_error_at(R"(
camera:
  interpolation: step
  constant_speed: true
  keyframes: [{t: 0, position: [0, 0, 5]}, {t: 1, position: [0, 0, 6]}]
)",
                        "true", "constant_speed");
}

TEST(MotionError, LongWayOnAStepComponentwiseOrEulerTrackIsAnInputError) {
  for (const char* interpolation : {"step", "componentwise", "euler\n  euler_order: ZYX"}) {
    SCOPED_TRACE(interpolation);
    expect_scene_error_at(std::string("camera:\n  interpolation: ") + interpolation + R"(
  keyframes:
    - {t: 0, orientation: {w: 1, x: 0, y: 0, z: 0}}
    - {t: 1, orientation: {axis: [0, 1, 0], angle_deg: 90}, long_way: true}
)",
                          "true", "long_way");
  }
}

TEST(MotionError, LongWayBetweenEqualRotationsIsAnInputError) {
  expect_scene_error_at(R"(
camera:
  keyframes:
    - {t: 0, orientation: {axis: [0, 1, 0], angle_deg: 30}}
    - {t: 1, orientation: {axis: [0, 1, 0], angle_deg: 30}, long_way: true}
)",
                        "{t: 1", "long_way: the key at t = 1 has the same orientation as the one before");
}

TEST(MotionError, ComponentwiseBetweenOppositeKeysIsAnInputError) {
  expect_scene_error_at(R"(
camera:
  interpolation: componentwise
  keyframes:
    - {t: 0, orientation: {w: 1, x: 0, y: 0, z: 0}}
    - {t: 1, orientation: {w: -1, x: 0, y: 0, z: 0}}
)",
                        "{t: 1", "passes through the zero quaternion");
}

TEST(MotionError, ComponentwiseBetweenNearlyOppositeKeysIsAnInputError) {
  // |a + b| = 1.5e-6: the chord's midpoint (a + b) / 2 is 7.5e-7 from zero, below the track's
  // 1e-6 (RotationTrack refuses a chord passing within 1e-6 of zero).
  expect_scene_error_at(R"(
camera:
  interpolation: componentwise
  keyframes:
    - {t: 0, orientation: {w: 1, x: 0, y: 0, z: 0}}
    - {t: 1, orientation: {w: -1, x: 0, y: -0.0000015, z: 0}}
)",
                        "{t: 1", "passes through the zero quaternion");
}

TEST(MotionError, ConstantSpeedWithScrewIsNotDroppedSilently) {
  // The screw track replaces the position track that constant_speed re-times; nothing may be
  // ignored quietly (STYLE.md "Errors"), so this must either re-time the helix or be refused.
  expect_scene_error_at(R"(
camera:
  interpolation: screw
  constant_speed: true
  keyframes:
    - {t: 0, position: [0, 0, 5], orientation: {w: 1, x: 0, y: 0, z: 0}}
    - {t: 1, position: [0, 0, 6], orientation: {axis: [0, 1, 0], angle_deg: 90}}
    - {t: 3, position: [0, 0, 7], orientation: {axis: [0, 1, 0], angle_deg: 100}}
)",
                        "true", "constant_speed");
}

TEST(MotionError, BsplineWithUnevenKeyTimesIsAnInputErrorAtTheInterpolation) {
  expect_scene_error_at(R"(
camera:
  interpolation: bspline
  keyframes:
    - {t: 0, position: [0, 0, 5]}
    - {t: 1, position: [0, 0, 6]}
    - {t: 3, position: [0, 0, 7]}
)",
                        "bspline", "expected evenly spaced key times, but the key at t = 3 comes 2 s after");
  expect_scene_error_at(R"(
camera:
  interpolation: {orientation: bspline}
  keyframes:
    - {t: 0, orientation: {w: 1, x: 0, y: 0, z: 0}}
    - {t: 0.5, orientation: {axis: [0, 1, 0], angle_deg: 90}}
    - {t: 0.75, orientation: {axis: [0, 1, 0], angle_deg: 100}}
)",
                        "{orientation", "uniform B-spline");
  expect_scene_error_at(R"(
camera:
  interpolation: bspline
  constant_speed: true
  keyframes:
    - {t: 0, position: [0, 0, 5]}
    - {t: 1, position: [0, 0, 6]}
)",
                        "true", "a bspline keeps the keys' times");
}

TEST(Motion, BsplineKeyTimesTypedInDecimalsCountAsEven) {
  // 0.1, 0.2, 0.3 are not evenly spaced in binary; their intervals differ by rounding only.
  const Scene scene = parse(R"(
camera:
  interpolation: bspline
  keyframes:
    - {t: 0.1, position: [0, 0, 5]}
    - {t: 0.2, position: [0, 0, 6]}
    - {t: 0.3, position: [0, 1, 7]}
)");
  EXPECT_TRUE(scene.camera.motion.position.has_value());
}

}  // namespace
}  // namespace quatcam::scene::test
