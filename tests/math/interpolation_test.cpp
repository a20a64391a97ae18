// Interpolation: slerp (ends exact, unit norm, constant speed, shorter arc, stable for nearly
// equal and nearly opposite pairs, the same as Eigen's), nlerp and Shoemake's squad.
// Eigen's coeffs(), compared below, is the storage order (x, y, z, w).

#include "math/interpolation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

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
constexpr double kOneSlerp = 1e-14;    // one slerp of unit quaternions: a few roundings, trig included
constexpr double kFewSlerps = 1e-12;   // chains: pow, products, squad's three slerps
constexpr double kFiniteDifference = 1e-6;  // centred differences with h = 1e-5: O(h²) + 1e-16/h

TEST(Slerp, IsExactAtTheEnds) {
  for (const auto& [a, b] : test::random_unit_pairs(kSeed, kSamples)) {
    EXPECT_EQ(slerp(a, b, 0.0).coeffs(), a.coeffs());
    const Eigen::Vector4d b_near = dot(a, b) < 0 ? Eigen::Vector4d(-b.coeffs()) : Eigen::Vector4d(b.coeffs());
    EXPECT_EQ(slerp(a, b, 1.0).coeffs(), b_near);
    EXPECT_EQ(slerp(a, b, 1.0, Arc::long_way).coeffs(), b.coeffs());
  }
}

TEST(Slerp, IsTheDefiningFormulaAndMatchesEigen) {
  Random random(kSeed);
  WorstCase formula("slerp(a, b, t) = a (conj(a) b')^t", kFewSlerps);
  WorstCase eigen("slerp(a, b, t) = Eigen's a.slerp(t, b)", kOneSlerp);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond a = random.unit_quaternion(), b = random.unit_quaternion();
    const double t = random.uniform();
    const Eigen::Quaterniond b_near = dot(a, b) < 0 ? scale(-1.0, b) : b;
    formula.check(test::quaternion_error(slerp(a, b, t), multiply(a, pow(multiply(conjugate(a), b_near), t))), n);
    formula.check(test::quaternion_error(slerp(a, b, t, Arc::long_way),
                                         multiply(a, pow(multiply(conjugate(a), b), t))), n);
    eigen.check(test::quaternion_error(slerp(a, b, t), a.slerp(t, b)), n);
  }
}

TEST(Slerp, KeepsUnitNormAndConstantAngularSpeed) {
  Random random(kSeed);
  WorstCase unit("|slerp(a, b, t)| = 1", kOneSlerp);
  WorstCase speed("angle(slerp(t1), slerp(t2)) = |t1 - t2| angle(a, b)", kFewSlerps);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond a = random.unit_quaternion(), b = random.unit_quaternion();
    const double t1 = random.uniform(), t2 = random.uniform();
    const Eigen::Quaterniond p1 = slerp(a, b, t1), p2 = slerp(a, b, t2);
    unit.check(std::abs(norm(p1) - 1.0), n);
    unit.check(std::abs(norm(slerp(a, b, t1, Arc::long_way)) - 1.0), n);
    speed.check(std::abs(angular_distance(p1, p2) - std::abs(t1 - t2) * angular_distance(a, b)), n);
  }
}

TEST(Slerp, TakesTheShorterArcUnlessToldOtherwise) {
  Random random(kSeed);
  WorstCase shorter("angle(a, slerp(a, b, t)) = t angle(a, b) <= t pi", kFewSlerps);
  WorstCase longer("long way: <a|slerp> = cos(t acos<a|b>), turning beyond 180 degrees", kFewSlerps);
  int long_turns = 0;
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond a = random.unit_quaternion(), b = random.unit_quaternion();
    const double t = random.uniform();
    shorter.check(std::abs(angular_distance(a, slerp(a, b, t)) - t * angular_distance(a, b)), n);
    // Same rotations, other sign of b: the shortest path does not change.
    test::expect_same_rotation(slerp(a, b, t), slerp(a, scale(-1.0, b), t), kOneSlerp);
    // Arc::long_way: the great circle through a and b as given.
    const double theta = std::atan2((b.coeffs() - dot(a, b) * a.coeffs()).norm(), dot(a, b));
    longer.check(std::abs(dot(a, slerp(a, b, t, Arc::long_way)) - std::cos(t * theta)), n);
    if (dot(a, b) < 0) {
      ++long_turns;
      // The long way's midpoint turns by half of 2π − angle(a, b) from a.
      const double expected = std::abs(kPi - angular_distance(a, b) / 2.0);
      longer.check(std::abs(angular_distance(a, slerp(a, b, 0.5, Arc::long_way)) - expected), n);
    }
  }
  EXPECT_GT(long_turns, kSamples / 3);
}

TEST(Slerp, StableForNearlyEqualAndNearlyOppositeQuaternions) {
  Random random(kSeed);
  WorstCase equal("slerp(a, a turned by e, t) = a turned by t e, e in 1e-15..1e-3", kOneSlerp);
  WorstCase opposite("slerp(a, -(a turned by e), t): the same, via the sign flip", kOneSlerp);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond a = random.unit_quaternion();
    const Eigen::Vector3d u = random.unit_vector();
    const double e = std::pow(10.0, -random.uniform(3.0, 15.0));
    const double t = random.uniform();
    const Eigen::Quaterniond b = multiply(a, from_axis_angle(u, e));
    const Eigen::Quaterniond expected = multiply(a, from_axis_angle(u, t * e));
    equal.check(test::quaternion_error(slerp(a, b, t), expected), n);
    opposite.check(test::rotation_error(slerp(a, scale(-1.0, b), t), expected), n);
    equal.check(test::quaternion_error(slerp(a, a, t), a), n, "slerp(a, a, t) = a");
  }
}

TEST(Slerp, PreconditionsAreChecked) {
  const Eigen::Quaterniond one = Eigen::Quaterniond::Identity();
  try {
    slerp(from_wxyz(1.1, 0, 0, 0), one, 0.5);
    FAIL() << "expected PreconditionError";
  } catch (const PreconditionError& e) {
    EXPECT_THAT(e.what(), HasSubstr("precondition of slerp failed: a = wxyz(1.1, 0, 0, 0) has norm 1.1"));
  }
  expect_precondition_error([&] { (void)slerp(one, from_wxyz(0, 0, 0, 0), 0.5); }, "slerp",
                            "b = wxyz(0, 0, 0, 0) has norm 0");
  expect_precondition_error([&] { (void)slerp(one, one, std::nan("")); }, "slerp",
                            "t = nan is not finite");
  try {
    slerp(one, from_wxyz(-1, 0, 0, 0), 0.5, Arc::long_way);
    FAIL() << "expected PreconditionError";
  } catch (const PreconditionError& e) {
    EXPECT_THAT(e.what(), HasSubstr("has no defined arc"));
  }
  // The shorter arc from q to −q is no arc at all: q itself.
  EXPECT_EQ(slerp(one, from_wxyz(-1, 0, 0, 0), 0.5).coeffs(), one.coeffs());
}

TEST(Nlerp, FollowsSlerpsPathWithUnitNorm) {
  Random random(kSeed);
  WorstCase worst("nlerp: unit, on the great circle of a and b', between them", kOneSlerp);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond a = random.unit_quaternion(), b = random.unit_quaternion();
    const double t = random.uniform();
    const Eigen::Quaterniond p = nlerp(a, b, t);
    worst.check(std::abs(norm(p) - 1.0), n);
    // Same rotation angle split: the angles from a and to b add up to the whole.
    const Eigen::Quaterniond b_near = dot(a, b) < 0 ? scale(-1.0, b) : b;
    worst.check(std::abs(angular_distance(a, p) + angular_distance(p, b_near) - angular_distance(a, b)), n);
    EXPECT_EQ(nlerp(a, b, 0.0).coeffs(), a.coeffs());
    EXPECT_EQ(nlerp(a, b, 1.0).coeffs(), b_near.coeffs());
  }
  expect_precondition_error(
      [&] {
        (void)nlerp(Eigen::Quaterniond::Identity(), from_wxyz(-1, 0, 0, 0), 0.5, Arc::long_way);
      },
      "nlerp",
      "the weighted sum of a = wxyz(1, 0, 0, 0) and b = wxyz(-1, 0, 0, 0) is zero at t = 0.5");
}

// ---- squad ----------------------------------------------------------------------------------

std::vector<Eigen::Quaterniond> random_path(Random& random, int count) {
  // A wandering path: each key a turn of up to ~1 rad from the previous one, signs random.
  std::vector<Eigen::Quaterniond> keys{random.unit_quaternion()};
  for (int i = 1; i < count; ++i) {
    Eigen::Quaterniond next = multiply(from_axis_angle(random.unit_vector(), random.uniform(0.1, 1.0)), keys.back());
    keys.push_back(random.uniform() < 0.5 ? scale(-1.0, next) : next);
  }
  return keys;
}

TEST(Squad, PassesThroughTheKeysWithUnitNorm) {
  Random random(kSeed);
  WorstCase keys("squad(k_i, s_i, s_i+1, k_i+1, 0 | 1) = k_i | k_i+1", kFewSlerps);
  WorstCase unit("|squad| = 1", kFewSlerps);
  for (int n = 0; n < kSamples / 10; ++n) {
    const std::vector<Eigen::Quaterniond> aligned = align_hemispheres(random_path(random, 5));
    const std::vector<Eigen::Quaterniond> s = squad_control_points(aligned);
    for (std::size_t i = 0; i + 1 < aligned.size(); ++i) {
      keys.check(test::quaternion_error(squad(aligned[i], s[i], s[i + 1], aligned[i + 1], 0.0), aligned[i]), n);
      keys.check(test::quaternion_error(squad(aligned[i], s[i], s[i + 1], aligned[i + 1], 1.0), aligned[i + 1]), n);
      unit.check(std::abs(norm(squad(aligned[i], s[i], s[i + 1], aligned[i + 1], random.uniform())) - 1.0), n);
    }
  }
}

TEST(Squad, ControlPointsFollowShoemakesFormula) {
  Random random(kSeed);
  WorstCase worst("log(conj(q_i) s_i) = -(log(conj(q_i) q_i+1) + log(conj(q_i) q_i-1)) / 4", kFewSlerps);
  for (int n = 0; n < kSamples; ++n) {
    const std::vector<Eigen::Quaterniond> k = align_hemispheres(random_path(random, 3));
    const Eigen::Quaterniond s = squad_control_point(k[0], k[1], k[2]);
    const Eigen::Quaterniond lhs = log(multiply(conjugate(k[1]), s));
    const Eigen::Quaterniond rhs =
        scale(-0.25, add(log(multiply(conjugate(k[1]), k[2])), log(multiply(conjugate(k[1]), k[0]))));
    worst.check(test::quaternion_error(lhs, rhs), n);
  }
}

TEST(Squad, ReducesToSlerpForEvenlySpacedKeysOnOneGreatCircle) {
  Random random(kSeed);
  WorstCase worst("squad = slerp when the keys are evenly spaced on one geodesic", kFewSlerps);
  for (int n = 0; n < kSamples / 10; ++n) {
    const Eigen::Quaterniond start = random.unit_quaternion();
    const Eigen::Quaterniond step = from_axis_angle(random.unit_vector(), random.uniform(0.1, 1.0));
    const Eigen::Quaterniond k0 = start, k1 = multiply(k0, step), k2 = multiply(k1, step), k3 = multiply(k2, step);
    const double t = random.uniform();
    worst.check(test::rotation_error(squad_segment(k0, k1, k2, k3, t), slerp(k1, k2, t)), n);
  }
}

TEST(Squad, TangentIsContinuousAcrossKeys) {
  Random random(kSeed);
  WorstCase worst("d/dt squad at the end of segment i = at the start of segment i+1", kFiniteDifference);
  constexpr double h = 1e-5;
  for (int n = 0; n < 200; ++n) {
    const std::vector<Eigen::Quaterniond> k = align_hemispheres(random_path(random, 4));
    const std::vector<Eigen::Quaterniond> s = squad_control_points(k);
    // One-sided differences of second order on each side of key 1... compared through key 2's
    // neighbourhood: segment 0 on [1 − 2h, 1] and segment 1 on [0, 2h].
    auto seg = [&](std::size_t i, double t) { return squad(k[i], s[i], s[i + 1], k[i + 1], t).coeffs(); };
    const Eigen::Vector4d left = (3.0 * seg(0, 1.0) - 4.0 * seg(0, 1.0 - h) + seg(0, 1.0 - 2 * h)) / (2 * h);
    const Eigen::Vector4d right = (-3.0 * seg(1, 0.0) + 4.0 * seg(1, h) - seg(1, 2 * h)) / (2 * h);
    worst.check((left - right).norm() / std::max(1.0, left.norm()), n);
  }
}

TEST(Squad, SegmentAlignsSignsOfItsInputs) {
  Random random(kSeed);
  WorstCase worst("squad_segment is blind to the signs of its keys", kFewSlerps);
  for (int n = 0; n < kSamples / 10; ++n) {
    const std::vector<Eigen::Quaterniond> k = random_path(random, 4);
    const double t = random.uniform();
    const Eigen::Quaterniond p = squad_segment(k[0], k[1], k[2], k[3], t);
    const Eigen::Quaterniond q = squad_segment(k[0], scale(-1.0, k[1]), k[2], scale(-1.0, k[3]), t);
    worst.check(test::rotation_error(p, q), n);
  }
  expect_precondition_error(
      [&] {
        (void)squad_segment(from_wxyz(2, 0, 0, 0), Eigen::Quaterniond::Identity(),
                            Eigen::Quaterniond::Identity(), Eigen::Quaterniond::Identity(), 0.5);
      },
      "align_hemispheres", "unit_keys[0] = wxyz(2, 0, 0, 0) has norm 2");
}

}  // namespace
}  // namespace quatcam::math
