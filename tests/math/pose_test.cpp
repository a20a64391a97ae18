// Rigid motions: Pose composition and inverse, its isometry and 4×4 matrix, unit dual
// quaternions, screws and screw-linear interpolation (ScLERP) along helices.
// Eigen's coeffs(), compared below, is the storage order (x, y, z, w).

#include "math/pose.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "math/dual_quaternion.h"
#include "math/interpolation.h"
#include "math/math_test_support.h"
#include "math/rotation.h"
#include "support/expect_error.h"

namespace quatcam::math {
namespace {

using quatcam::test::expect_precondition_error;

using test::kSamples;
using test::kSeed;
using test::Random;
using test::WorstCase;
using ::testing::HasSubstr;

constexpr double kPi = std::numbers::pi;
// Translations up to ~17 (parts up to 10) and ~50 after composing: a relative rounding of a few
// 1e-16 is a few 1e-14 absolute; 1e-12 leaves a margin of 20.
constexpr double kComposition = 1e-12;
constexpr double kChain = 1e-12;  // screw decompositions, powers and chains of compositions

Pose random_pose(Random& random) { return Pose{random.unit_quaternion(), random.vector(10.0)}; }

double pose_error(const Pose& a, const Pose& b) {
  return test::rotation_error(a.rotation, b.rotation) + (a.translation - b.translation).norm();
}

TEST(Pose, DefaultIsIdentity) {
  const Pose identity;
  EXPECT_EQ(identity.rotation.coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(identity.translation, Eigen::Vector3d::Zero());
  EXPECT_EQ(identity.matrix(), Eigen::Matrix4d::Identity());
}

TEST(Pose, AppliesRotationThenTranslation) {
  const double h = std::numbers::sqrt2 / 2.0;
  const Pose world_from_camera{from_wxyz(h, 0, 0, h), {1, 2, 3}};  // 90° about z, then shift
  const Eigen::Vector3d p = world_from_camera * Eigen::Vector3d(1, 0, 0);
  EXPECT_NEAR((p - Eigen::Vector3d(1, 3, 3)).norm(), 0.0, 1e-15);  // rounding of h
}

TEST(Pose, CompositionReadsRightToLeft) {
  Random random(kSeed);
  WorstCase worst("(a_from_b * b_from_c) * p = a_from_b * (b_from_c * p)", kComposition);
  for (int n = 0; n < kSamples; ++n) {
    const Pose a_from_b = random_pose(random), b_from_c = random_pose(random);
    const Eigen::Vector3d p_c = random.vector(10.0);
    const Pose a_from_c = a_from_b * b_from_c;
    worst.check((a_from_c * p_c - a_from_b * (b_from_c * p_c)).norm(), n);
  }
}

TEST(Pose, InverseUndoesTheMotion) {
  Random random(kSeed);
  WorstCase worst("P^-1 (P p) = p and P P^-1 = identity", kComposition);
  for (int n = 0; n < kSamples; ++n) {
    const Pose a_from_b = random_pose(random);
    const Eigen::Vector3d p = random.vector(10.0);
    worst.check((a_from_b.inverse() * (a_from_b * p) - p).norm(), n);
    worst.check(pose_error(a_from_b * a_from_b.inverse(), Pose{}), n);
  }
}

TEST(Pose, IsometryAndMatrixAgreeWithTheMotion) {
  Random random(kSeed);
  WorstCase worst("isometry() * p = matrix() [p; 1] = P * p", kComposition);
  for (int n = 0; n < kSamples; ++n) {
    const Pose pose = random_pose(random);
    const Eigen::Vector3d p = random.vector(10.0);
    worst.check((pose.isometry() * p - pose * p).norm(), n);
    const Eigen::Vector4d h = pose.matrix() * p.homogeneous();
    worst.check((h.head<3>() - pose * p).norm() + std::abs(h[3] - 1.0), n);
    worst.check((pose.inverse().matrix() - pose.matrix().inverse()).norm(), n);
  }
}

TEST(Pose, NonUnitRotationIsAPrecondition) {
  const Pose bad{from_wxyz(2, 0, 0, 0), Eigen::Vector3d::Zero()};
  expect_precondition_error([&] { (void)bad.isometry(); }, "Pose::isometry",
                            "rotation = wxyz(2, 0, 0, 0) has norm 2");
  expect_precondition_error([&] { (void)bad.inverse(); }, "Pose::inverse",
                            "rotation = wxyz(2, 0, 0, 0) has norm 2");
  expect_precondition_error([&] { (void)(bad * Eigen::Vector3d::UnitX()); }, "Pose::operator*",
                            "rotation = wxyz(2, 0, 0, 0) has norm 2");
  expect_precondition_error([&] { (void)(Pose{} * bad); }, "operator*(Pose, Pose)",
                            "b_from_c.rotation = wxyz(2, 0, 0, 0) has norm 2");
  expect_precondition_error([&] { (void)(bad * Pose{}); }, "operator*(Pose, Pose)",
                            "a_from_b.rotation = wxyz(2, 0, 0, 0) has norm 2");
}

// ---- dual quaternions -------------------------------------------------------------------------

TEST(DualQuaternion, RoundTripsPosesAndIsUnit) {
  Random random(kSeed);
  WorstCase worst("to_pose(to_dual_quaternion(P)) = P; transform_point = P * p", kComposition);
  for (int n = 0; n < kSamples; ++n) {
    const Pose pose = random_pose(random);
    const DualQuaternion dq = to_dual_quaternion(pose);
    EXPECT_TRUE(is_unit(dq));
    worst.check(pose_error(to_pose(dq), pose), n);
    const Eigen::Vector3d p = random.vector(10.0);
    worst.check((transform_point(dq, p) - pose * p).norm(), n);
  }
}

TEST(DualQuaternion, ProductComposesAndConjugateInverts) {
  Random random(kSeed);
  WorstCase worst("dq(A) dq(B) = dq(A * B); conj(dq) = dq(P^-1)", kComposition);
  for (int n = 0; n < kSamples; ++n) {
    const Pose a = random_pose(random), b = random_pose(random);
    const DualQuaternion product = multiply(to_dual_quaternion(a), to_dual_quaternion(b));
    const DualQuaternion expected = to_dual_quaternion(a * b);
    worst.check(test::quaternion_error(product.real, expected.real) +
                    test::quaternion_error(product.dual, expected.dual), n);
    worst.check(pose_error(to_pose(conjugate(to_dual_quaternion(a))), a.inverse()), n);
  }
}

TEST(DualQuaternion, NonUnitIsAPrecondition) {
  DualQuaternion dq;
  dq.dual = from_wxyz(1, 0, 0, 0);  // ⟨r|d⟩ = 1: not a rigid motion
  EXPECT_FALSE(is_unit(dq));
  try {
    to_pose(dq);
    FAIL() << "expected PreconditionError";
  } catch (const PreconditionError& e) {
    EXPECT_THAT(e.what(), HasSubstr("precondition of to_pose failed: dual quaternion real = wxyz(1, 0, 0, 0)"));
  }
}

// ---- screws and ScLERP ----------------------------------------------------------------------------

TEST(Screw, RebuildsTheMotion) {
  Random random(kSeed);
  WorstCase worst("P = turn about the line (point, axis) and slide along it", kChain);
  for (int n = 0; n < kSamples; ++n) {
    const Pose motion = random_pose(random);
    const ScrewMotion screw = to_screw(motion);
    EXPECT_GE(screw.angle_rad, 0.0);
    EXPECT_LE(screw.angle_rad, kPi);
    const Eigen::Quaterniond r = from_axis_angle(screw.unit_axis, screw.angle_rad);
    // p ↦ c + R (p − c) + slide u
    const Eigen::Vector3d t = screw.point - rotate(r, screw.point) + screw.slide * screw.unit_axis;
    worst.check(pose_error(Pose{r, t}, motion), n);
    worst.check(std::abs(screw.point.dot(screw.unit_axis)), n);  // the point nearest the origin
  }
  const ScrewMotion slide = to_screw(Pose{Eigen::Quaterniond::Identity(), {0, 3, 4}});
  EXPECT_EQ(slide.angle_rad, 0.0);
  EXPECT_EQ(slide.slide, 5.0);
  EXPECT_EQ(slide.unit_axis, Eigen::Vector3d(0, 0.6, 0.8));
}

TEST(Screw, PowersAddUp) {
  Random random(kSeed);
  WorstCase worst("power(m, s) power(m, t) = power(m, s + t); power(m, 1) = m", kChain);
  for (int n = 0; n < kSamples; ++n) {
    const Pose m = random_pose(random);
    const double s = random.uniform(-1, 1), t = random.uniform(-1, 1);
    worst.check(pose_error(screw_power(m, s) * screw_power(m, t), screw_power(m, s + t)), n);
    worst.check(pose_error(screw_power(m, 1.0), m), n);
    worst.check(pose_error(screw_power(m, 0.0), Pose{}), n);
  }
  // Ten tenths make the whole.
  const Pose m = random_pose(random);
  Pose walked;
  for (int i = 0; i < 10; ++i) walked = walked * screw_power(m, 0.1);
  EXPECT_LE(pose_error(walked, m), kChain);
}

TEST(Screw, SmallTurnsStayAccurate) {
  Random random(kSeed);
  WorstCase worst("screw_power for turns of 1e-12..1e-3 rad: no cot(theta/2) blow-up", kChain);
  for (int n = 0; n < kSamples; ++n) {
    const double angle = std::pow(10.0, -random.uniform(3.0, 12.0));
    const Pose m{from_axis_angle(random.unit_vector(), angle), random.vector(10.0)};
    const double t = random.uniform();
    const Pose part = screw_power(m, t);
    worst.check(pose_error(part * screw_power(m, 1.0 - t), m), n);
    // Close to the pure slide t·translation: the turn bends the path by at most θ |translation|.
    EXPECT_LE((part.translation - t * m.translation).norm(), angle * m.translation.norm() + 1e-14);
  }
}

TEST(Sclerp, IsExactAtTheEndsAndSlerpsTheRotation) {
  Random random(kSeed);
  WorstCase worst("sclerp rotation = slerp of the rotations; ends exact", kChain);
  for (int n = 0; n < kSamples; ++n) {
    const Pose a = random_pose(random), b = random_pose(random);
    EXPECT_EQ(sclerp(a, b, 0.0).translation, a.translation);
    EXPECT_EQ(sclerp(a, b, 1.0).translation, b.translation);
    const double t = random.uniform();
    worst.check(test::rotation_error(sclerp(a, b, t).rotation, slerp(a.rotation, b.rotation, t)), n);
    // Dual-quaternion form: the same motion.
    const DualQuaternion dq = sclerp(to_dual_quaternion(a), to_dual_quaternion(b), t);
    worst.check(pose_error(to_pose(dq), sclerp(a, b, t)), n);
  }
}

TEST(Sclerp, MovesPointsAlongAHelix) {
  // The screw: turn θ about the z-parallel line through c = (1, 2, 0) while sliding h along z.
  // A point p then follows c + R_z(tθ)(p − c) + t h z: a helix coupling turning and travelling.
  Random random(kSeed);
  WorstCase worst("sclerp(identity, screw, t) * p = c + R_z(t theta)(p - c) + t h z", kChain);
  const Eigen::Vector3d c(1, 2, 0);
  for (int n = 0; n < kSamples; ++n) {
    const double theta = random.uniform(0.0, kPi - 1e-3), h = random.uniform(-5, 5);
    const Eigen::Quaterniond r = from_axis_angle(Eigen::Vector3d::UnitZ(), theta);
    const Pose screw{r, c - rotate(r, c) + h * Eigen::Vector3d::UnitZ()};
    const double t = random.uniform();
    const Eigen::Vector3d p = random.vector(10.0);
    const Eigen::Quaterniond rt = from_axis_angle(Eigen::Vector3d::UnitZ(), t * theta);
    const Eigen::Vector3d expected = c + rotate(rt, p - c) + t * h * Eigen::Vector3d::UnitZ();
    worst.check((sclerp(Pose{}, screw, t) * p - expected).norm(), n);
    // Seen from any start pose a, the same relative helix.
    const Pose a = random_pose(random);
    worst.check((sclerp(a, a * screw, t) * p - a * expected).norm(), n);
  }
}

TEST(Sclerp, PureTranslationIsLinear) {
  const Pose a{Eigen::Quaterniond::Identity(), {0, 0, 0}}, b{Eigen::Quaterniond::Identity(), {2, 4, -6}};
  const Pose mid = sclerp(a, b, 0.25);
  EXPECT_EQ(mid.translation, Eigen::Vector3d(0.5, 1, -1.5));  // exact: multiples of 1/4
  expect_precondition_error([&] { (void)sclerp(a, b, std::nan("")); }, "sclerp",
                            "t = nan is not finite");
}

}  // namespace
}  // namespace quatcam::math
