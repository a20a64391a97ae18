// Quaternion algebra: construction and storage order, text, unit checks, the theorems of the
// course as properties over seeded random quaternions, the matrices of multiplication, and
// exp / log / pow with their edge cases.
// Eigen's coeffs(), compared below, is the storage order (x, y, z, w).

#include "math/quaternion.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <numbers>

#include "math/math_test_support.h"
#include "support/expect_error.h"

namespace quatcam::math {
namespace {

using quatcam::test::expect_input_error;
using quatcam::test::expect_precondition_error;

using test::kSamples;
using test::kSeed;
using test::Random;
using test::WorstCase;
using ::testing::HasSubstr;
using ::testing::Not;

// Random test quaternions have parts in [−2, 2): products reach ~16 and the rounding of one
// product is ~16 · 2⁻⁵³ ≈ 2e-15. Relative errors are used where sizes vary.
constexpr double kOneOperation = 1e-14;   // a few roundings of one product or sum, relative
constexpr double kFewOperations = 1e-12;  // a chain of products, exp/log, matrix products
constexpr double kNearSingular = 1e-9;    // the bound near singular points

double relative(double error, double size) { return error / std::max(size, 1.0); }

// ---- construction, order, text ------------------------------------------------------------

TEST(QuaternionConstruction, FromWxyzAndXyzwNameTheirOrder) {
  const Eigen::Quaterniond a = from_wxyz(1.0, 2.0, 3.0, 4.0);
  const Eigen::Quaterniond b = from_xyzw(2.0, 3.0, 4.0, 1.0);
  EXPECT_EQ(a.w(), 1.0);
  EXPECT_EQ(a.x(), 2.0);
  EXPECT_EQ(a.y(), 3.0);
  EXPECT_EQ(a.z(), 4.0);
  EXPECT_EQ(a.coeffs(), b.coeffs());
  // Eigen stores coeffs() as (x, y, z, w).
  EXPECT_EQ(a.coeffs(), Eigen::Vector4d(2.0, 3.0, 4.0, 1.0));
  EXPECT_EQ(to_wxyz_vector(a), Eigen::Vector4d(1.0, 2.0, 3.0, 4.0));
  EXPECT_EQ(from_wxyz_vector(to_wxyz_vector(a)).coeffs(), a.coeffs());
}

TEST(QuaternionConstruction, NothingIsNormalised) {
  const Eigen::Quaterniond q = from_wxyz(2.0, 0.0, 0.0, 0.0);
  EXPECT_EQ(q.w(), 2.0);
  EXPECT_EQ(from_xyzw(0.0, 0.0, 0.0, 0.0).coeffs(), Eigen::Vector4d::Zero());
}

TEST(QuaternionText, PrintsWxyzWithOrderSpelledOut) {
  const double h = std::numbers::sqrt2 / 2.0;
  EXPECT_EQ(to_string_wxyz(from_wxyz(h, 0.0, 0.0, h)), "wxyz(0.70710678, 0, 0, 0.70710678)");
  EXPECT_EQ(to_string_xyzw(from_wxyz(h, 0.0, 0.0, h)), "xyzw(0, 0, 0.70710678, 0.70710678)");
  EXPECT_EQ(to_string_wxyz(from_wxyz(-0.0, -1.0, 1e-9, 2.5)), "wxyz(0, -1, 1e-9, 2.5)");
  EXPECT_EQ(to_string_wxyz(from_wxyz(std::nan(""), std::numeric_limits<double>::infinity(), 0, 0)),
            "wxyz(nan, inf, 0, 0)");
}

// ---- unit length and normalisation ------------------------------------------------------------

TEST(QuaternionUnit, NormalizedWithinAcceptsTheConventionsBound) {
  const SourceLoc loc{"scene.yaml", 3, 7};
  const Eigen::Quaterniond q = from_wxyz(1.0 + 0.9e-6, 0.0, 0.0, 0.0);
  const Eigen::Quaterniond n = normalized_within(q, kUnitTolerance, loc);
  EXPECT_EQ(n.w(), 1.0);  // 1.0000009 / 1.0000009 is exactly 1
  // The IMU reading of the course has norm 1 − 1.07e-8: accepted and normalised.
  const Eigen::Quaterniond imu =
      from_xyzw(-0.628151834011, 0.0210457909852, -0.0200814530253, -0.777546823025);
  EXPECT_NEAR(norm(normalized_within(imu, kUnitTolerance, loc)), 1.0, 1e-15);  // one division
}

TEST(QuaternionUnit, NormalizedWithinRejectsFartherOffNamingValueAndNorm) {
  const SourceLoc loc{"scene.yaml", 3, 7};
  try {
    normalized_within(from_wxyz(0.7071, 0.0, 0.0, 0.7071), kUnitTolerance, loc);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().line, 3);
    EXPECT_EQ(e.loc().column, 7);
    EXPECT_THAT(e.what(), HasSubstr("scene.yaml:3:7: "));
    EXPECT_THAT(e.message(), HasSubstr("wxyz(0.7071, 0, 0, 0.7071)"));
    EXPECT_THAT(e.message(), HasSubstr("norm 0.99999040"));
    EXPECT_THAT(e.message(), HasSubstr("expected a unit quaternion (norm within 1e-6 of 1)"));
  }
}

TEST(QuaternionUnit, InputToleranceNormalisesUpTo1em3ExactlyToUnit) {
  const SourceLoc loc{"groundtruth.txt", 1, 37};
  // 1 + 0.999e-3 and 1 − 0.999e-3: inside the input rule's bound (1e-3 itself is not a double).
  for (const double n : {1.0 + 0.999e-3, 1.0 - 0.999e-3}) {
    NormalisationReport report;
    const Eigen::Quaterniond q = normalized_within(from_wxyz(n, 0.0, 0.0, 0.0), kInputUnitTolerance, loc, &report);
    EXPECT_NEAR(q.w(), 1.0, 1e-15);  // unit to one rounding of x · (1 / x)
    EXPECT_EQ(report.quaternions, 1);
    EXPECT_NEAR(report.largest_correction, 0.999e-3, 1e-15);
    EXPECT_EQ(to_string(report.largest_at), "groundtruth.txt:1:37");
  }
  // TUM RGB-D's first ground-truth line prints 4 decimals: |q| = 0.99995728…, normalised.
  const Eigen::Quaterniond tum = from_xyzw(0.6574, 0.6126, -0.2949, -0.3248);
  EXPECT_NEAR(norm(normalized_within(tum, kInputUnitTolerance, loc)), 1.0, 1e-15);
}

TEST(QuaternionUnit, InputToleranceRefuses1point1em3NamingValueNormAndRemedy) {
  const SourceLoc loc{"scene.yaml", 3, 7};
  expect_input_error([&] { (void)normalized_within(from_wxyz(1.0011, 0, 0, 0), kInputUnitTolerance, loc); }, loc,
                     "quaternion wxyz(1.0011, 0, 0, 0) has norm 1.001");
  expect_input_error([&] { (void)normalized_within(from_wxyz(1.0011, 0, 0, 0), kInputUnitTolerance, loc); }, loc,
                     "; expected a unit quaternion (norm within 0.001 of 1): normalise it");
  // NaN is never reported as a norm (in particular not as "norm 0").
  try {
    (void)normalized_within(from_wxyz(std::nan(""), 0, 0, 0), kInputUnitTolerance, loc);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.message(), Not(HasSubstr("norm")));
  }
}

TEST(NormalisationReport, CountsCorrectionsBeyondRoundingAndKeepsTheLargest) {
  NormalisationReport report;
  EXPECT_TRUE(report.empty());
  EXPECT_EQ(to_string(report), "");
  report.note_quaternion(2e-16, {"a.txt", 1, 1});  // rounding: applied, not counted
  EXPECT_TRUE(report.empty());
  report.note_quaternion(4.3e-5, {"a.txt", 2, 5});
  report.note_quaternion(1e-5, {"a.txt", 3, 5});
  NormalisationReport other;
  other.note_matrix(2e-4, {"b.yaml", 7, 3});
  report.merge(other);
  EXPECT_EQ(report.quaternions, 2);
  EXPECT_EQ(report.matrices, 1);
  EXPECT_EQ(to_string(report), "normalised 2 quaternions and 1 rotation matrix; largest correction 0.0002 at b.yaml:7:3");
  NormalisationReport one;
  one.note_quaternion(4.3e-5, {"groundtruth.txt", 1, 37});
  EXPECT_EQ(to_string(one), "normalised 1 quaternion; largest correction 4.3e-5 at groundtruth.txt:1:37");
}

TEST(QuaternionUnit, NormalizedWithinRejectsZeroNanAndInfinity) {
  const SourceLoc loc{"scene.yaml", 1, 2};
  try {
    normalized_within(from_wxyz(0, 0, 0, 0), kUnitTolerance, loc);
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("scene.yaml:1:2: quaternion wxyz(0, 0, 0, 0) is zero"));
  }
  expect_input_error(
      [&] { (void)normalized_within(from_wxyz(std::nan(""), 0, 0, 0), kUnitTolerance, loc); }, loc,
      "quaternion wxyz(nan, 0, 0, 0) has a NaN or infinite part; expected a unit quaternion");
  expect_input_error(
      [&] {
        (void)normalized_within(from_wxyz(std::numeric_limits<double>::infinity(), 0, 0, 0),
                                kUnitTolerance, loc);
      },
      loc, "quaternion wxyz(inf, 0, 0, 0) has a NaN or infinite part; expected a unit quaternion");
}

TEST(QuaternionUnit, IsUnitUsesTheBoundAndRejectsNan) {
  EXPECT_TRUE(is_unit(from_wxyz(1.0 - 1e-7, 0, 0, 0)));
  EXPECT_FALSE(is_unit(from_wxyz(1.0 - 1e-5, 0, 0, 0)));
  EXPECT_TRUE(is_unit(from_wxyz(1.0 - 1e-5, 0, 0, 0), 1e-4));
  EXPECT_FALSE(is_unit(from_wxyz(std::nan(""), 0, 0, 0)));
}

TEST(QuaternionUnit, RequireUnitThrowsPreconditionErrorWithFunctionValueAndNorm) {
  EXPECT_NO_THROW(require_unit(from_wxyz(1.0 + 0.9e-6, 0, 0, 0), "f", "q"));
  try {
    require_unit(from_wxyz(2.0, 0.0, 0.0, 0.0), "slerp", "a");
    FAIL() << "expected PreconditionError";
  } catch (const PreconditionError& e) {
    EXPECT_THAT(e.what(), HasSubstr("precondition of slerp failed: a = wxyz(2, 0, 0, 0) has norm 2"));
    EXPECT_THAT(e.what(), HasSubstr("quaternion.cpp"));
  }
  expect_precondition_error([&] { (void)require_unit(from_wxyz(std::nan(""), 0, 0, 0), "f", "q"); },
                            "f", "q = wxyz(nan, 0, 0, 0)");
}

TEST(QuaternionUnit, NormalizedAndInverseRejectZero) {
  try {
    normalized(from_wxyz(0, 0, 0, 0));
    FAIL() << "expected PreconditionError";
  } catch (const PreconditionError& e) {
    EXPECT_THAT(e.what(), HasSubstr("precondition of normalized failed: q = wxyz(0, 0, 0, 0) is zero"));
  }
  expect_precondition_error([&] { (void)inverse(from_wxyz(0, 0, 0, 0)); }, "inverse",
                            "q = wxyz(0, 0, 0, 0) is zero");
  expect_precondition_error([&] { (void)inverse(from_wxyz(std::nan(""), 0, 0, 0)); }, "inverse",
                            "q = wxyz(nan, 0, 0, 0) has a NaN or infinite part");
  // Far outside the range where |q|² is representable, the inverse is still right.
  const Eigen::Quaterniond tiny = from_wxyz(1e-200, 0, 0, 0);
  EXPECT_DOUBLE_EQ(inverse(tiny).w(), 1e200);
}

// ---- the algebra: Hamilton's table and the theorems of the course ---------------------------

TEST(QuaternionAlgebra, HamiltonsTable) {
  const Eigen::Quaterniond one = from_wxyz(1, 0, 0, 0), i = from_wxyz(0, 1, 0, 0),
                           j = from_wxyz(0, 0, 1, 0), k = from_wxyz(0, 0, 0, 1);
  const Eigen::Quaterniond minus_one = from_wxyz(-1, 0, 0, 0);
  // Exact: every part is 0 or ±1.
  EXPECT_EQ(multiply(i, i).coeffs(), minus_one.coeffs());
  EXPECT_EQ(multiply(j, j).coeffs(), minus_one.coeffs());
  EXPECT_EQ(multiply(k, k).coeffs(), minus_one.coeffs());
  EXPECT_EQ(multiply(multiply(i, j), k).coeffs(), minus_one.coeffs());
  EXPECT_EQ(multiply(i, j).coeffs(), k.coeffs());
  EXPECT_EQ(multiply(j, k).coeffs(), i.coeffs());
  EXPECT_EQ(multiply(k, i).coeffs(), j.coeffs());
  EXPECT_EQ(multiply(j, i).coeffs(), scale(-1, k).coeffs());
  EXPECT_EQ(multiply(one, i).coeffs(), i.coeffs());
}

TEST(QuaternionAlgebra, SumDifferenceScaleAreComponentwise) {
  const Eigen::Quaterniond a = from_wxyz(1, 2, 3, 4), b = from_wxyz(0.5, -1, 2, 8);
  EXPECT_EQ(to_wxyz_vector(add(a, b)), Eigen::Vector4d(1.5, 1, 5, 12));
  EXPECT_EQ(to_wxyz_vector(subtract(a, b)), Eigen::Vector4d(0.5, 3, 1, -4));
  EXPECT_EQ(to_wxyz_vector(scale(2, a)), Eigen::Vector4d(2, 4, 6, 8));
  EXPECT_EQ(dot(a, b), 0.5 - 2 + 6 + 32);
  EXPECT_EQ(squared_norm(a), 30.0);
  EXPECT_EQ(to_wxyz_vector(conjugate(a)), Eigen::Vector4d(1, -2, -3, -4));
  EXPECT_EQ(real_part(a), 1.0);
  EXPECT_EQ(vector_part(a), Eigen::Vector3d(2, 3, 4));
}

TEST(QuaternionAlgebra, ProductMatchesFormulaAndEigen) {
  Random random(kSeed);
  WorstCase worst("q1 q2 = (s1 s2 - v1.v2, s1 v2 + s2 v1 + v1 x v2) = Eigen's q1 * q2",
                  kOneOperation);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond a = random.quaternion(), b = random.quaternion();
    const Eigen::Quaterniond p = multiply(a, b);
    const double s = a.w() * b.w() - a.vec().dot(b.vec());
    const Eigen::Vector3d v = a.w() * b.vec() + b.w() * a.vec() + a.vec().cross(b.vec());
    const double size = norm(a) * norm(b);
    worst.check(relative(test::quaternion_error(p, from_scalar_vector(s, v)), size), n);
    worst.check(relative(test::quaternion_error(p, a * b), size), n);
  }
}

TEST(QuaternionAlgebra, NormIsMultiplicative) {
  Random random(kSeed);
  WorstCase worst("|q1 q2| = |q1| |q2| (relative)", kOneOperation);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond a = random.quaternion(), b = random.quaternion();
    const double expected = norm(a) * norm(b);
    worst.check(std::abs(norm(multiply(a, b)) - expected) / expected, n);
  }
}

TEST(QuaternionAlgebra, ConjugateOfProductReversesOrder) {
  Random random(kSeed);
  WorstCase worst("conj(q1 q2) = conj(q2) conj(q1)", kOneOperation);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond a = random.quaternion(), b = random.quaternion();
    const Eigen::Quaterniond left = conjugate(multiply(a, b));
    const Eigen::Quaterniond right = multiply(conjugate(b), conjugate(a));
    worst.check(relative(test::quaternion_error(left, right), norm(a) * norm(b)), n);
  }
}

TEST(QuaternionAlgebra, DotProductIsRealPartOfProductWithConjugate) {
  Random random(kSeed);
  WorstCase worst("<q1|q2> = Re(q1 conj(q2))", kOneOperation);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond a = random.quaternion(), b = random.quaternion();
    worst.check(relative(std::abs(dot(a, b) - multiply(a, conjugate(b)).w()), norm(a) * norm(b)), n);
  }
}

TEST(QuaternionAlgebra, InverseIsTwoSided) {
  Random random(kSeed);
  WorstCase worst("q q^-1 = q^-1 q = 1", kOneOperation);
  const Eigen::Quaterniond one = Eigen::Quaterniond::Identity();
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond q = random.quaternion();
    if (norm(q) < 0.1) continue;  // keep the condition number |q|·|q⁻¹| = 1 but the sizes sane
    const Eigen::Quaterniond inv = inverse(q);
    worst.check(test::quaternion_error(multiply(q, inv), one), n);
    worst.check(test::quaternion_error(multiply(inv, q), one), n);
  }
  // For a unit q the inverse is the conjugate.
  const Eigen::Quaterniond u = random.unit_quaternion();
  test::expect_same_quaternion(inverse(u), conjugate(u), kOneOperation);
}

TEST(QuaternionAlgebra, ProductIsNotCommutativeUnlessVectorPartsAreParallel) {
  Random random(kSeed);
  WorstCase parallel("q1 q2 = q2 q1 for parallel vector parts", kOneOperation);
  int noncommuting = 0;
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond a = random.quaternion(), b = random.quaternion();
    // q1 q2 − q2 q1 = 2 (0, v1 × v2): zero exactly when the vector parts are parallel.
    const Eigen::Quaterniond commutator = subtract(multiply(a, b), multiply(b, a));
    const Eigen::Vector3d expected = 2.0 * a.vec().cross(b.vec());
    parallel.check(relative(std::abs(commutator.w()) + (commutator.vec() - expected).norm(),
                            norm(a) * norm(b)),
                   n, "commutator formula");
    if (expected.norm() > 1e-3) ++noncommuting;
    // b' = (s, λ v1): a vector part parallel to a's; they commute.
    const Eigen::Quaterniond c = from_scalar_vector(b.w(), b.x() * a.vec());
    parallel.check(relative(test::quaternion_error(multiply(a, c), multiply(c, a)),
                            norm(a) * norm(c)),
                   n);
  }
  EXPECT_GT(noncommuting, kSamples * 9 / 10);
}

TEST(QuaternionAlgebra, ProductIsAssociative) {
  Random random(kSeed);
  WorstCase worst("(q1 q2) q3 = q1 (q2 q3)", kFewOperations);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond a = random.quaternion(), b = random.quaternion(), c = random.quaternion();
    worst.check(relative(test::quaternion_error(multiply(multiply(a, b), c), multiply(a, multiply(b, c))),
                         norm(a) * norm(b) * norm(c)),
                n);
  }
}

// ---- the matrices of left and right multiplication -------------------------------------------

TEST(QuaternionMatrices, OfOneIsIdentity) {
  EXPECT_EQ(left_matrix(Eigen::Quaterniond::Identity()), Eigen::Matrix4d::Identity());
  EXPECT_EQ(right_matrix(Eigen::Quaterniond::Identity()), Eigen::Matrix4d::Identity());
}

TEST(QuaternionMatrices, OfIJKAsInTheCourse) {
  // On (w, x, y, z) columns: i·1 = i, i·i = −1, i·j = k, i·k = −j.
  Eigen::Matrix4d mi, mj, mk;
  mi << 0, -1, 0, 0,  //
      1, 0, 0, 0,     //
      0, 0, 0, -1,    //
      0, 0, 1, 0;
  mj << 0, 0, -1, 0,  //
      0, 0, 0, 1,     //
      1, 0, 0, 0,     //
      0, -1, 0, 0;
  mk << 0, 0, 0, -1,  //
      0, 0, -1, 0,    //
      0, 1, 0, 0,     //
      1, 0, 0, 0;
  EXPECT_EQ(left_matrix(from_wxyz(0, 1, 0, 0)), mi);
  EXPECT_EQ(left_matrix(from_wxyz(0, 0, 1, 0)), mj);
  EXPECT_EQ(left_matrix(from_wxyz(0, 0, 0, 1)), mk);
  // M(i)² = M(j)² = M(k)² = M(i)M(j)M(k) = −I, as i² = j² = k² = ijk = −1.
  EXPECT_EQ(mi * mi, -Eigen::Matrix4d::Identity());
  EXPECT_EQ(mj * mj, -Eigen::Matrix4d::Identity());
  EXPECT_EQ(mk * mk, -Eigen::Matrix4d::Identity());
  EXPECT_EQ(mi * mj * mk, -Eigen::Matrix4d::Identity());
  // Right multiplication by i: 1·i = i, i·i = −1, j·i = −k, k·i = j.
  Eigen::Matrix4d ri;
  ri << 0, -1, 0, 0,  //
      1, 0, 0, 0,     //
      0, 0, 0, 1,     //
      0, 0, -1, 0;
  EXPECT_EQ(right_matrix(from_wxyz(0, 1, 0, 0)), ri);
}

TEST(QuaternionMatrices, RepresentMultiplication) {
  Random random(kSeed);
  WorstCase product("M(q1 q2) = M(q1) M(q2); right(q1 q2) = right(q2) right(q1)", kOneOperation);
  WorstCase action("M(q) p = q p and right(q) p = p q; M(conj q) = M(q)^T", kOneOperation);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond a = random.quaternion(), b = random.quaternion(), p = random.quaternion();
    const double size = norm(a) * norm(b);
    product.check(relative((left_matrix(multiply(a, b)) - left_matrix(a) * left_matrix(b)).norm(), size), n);
    product.check(relative((right_matrix(multiply(a, b)) - right_matrix(b) * right_matrix(a)).norm(), size), n);
    const double psize = norm(a) * norm(p);
    action.check(relative((left_matrix(a) * to_wxyz_vector(p) - to_wxyz_vector(multiply(a, p))).norm(), psize), n);
    action.check(relative((right_matrix(a) * to_wxyz_vector(p) - to_wxyz_vector(multiply(p, a))).norm(), psize), n);
    EXPECT_EQ(left_matrix(conjugate(a)), left_matrix(a).transpose());
    // Left and right multiplications commute: (a p) b = a (p b).
    product.check(relative((left_matrix(a) * right_matrix(b) - right_matrix(b) * left_matrix(a)).norm(), size), n);
  }
}

// ---- rotation of vectors: S_q(p) = q p q̄ -------------------------------------------------------

TEST(QuaternionRotation, RotateMatchesSandwichAndEigen) {
  Random random(kSeed);
  WorstCase worst("rotate(q, v) = Im(q (0, v) conj(q)) = Eigen's q * v", kOneOperation);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond q = random.unit_quaternion();
    const Eigen::Vector3d v = random.vector(10.0);
    const Eigen::Vector3d r = rotate(q, v);
    const double size = v.norm();
    worst.check(relative((r - sandwich(q, pure(v)).vec()).norm(), size), n);
    worst.check(relative((r - q * v).norm(), size), n);
  }
}

TEST(QuaternionRotation, SandwichIsLinearKeepsNormsScalarsAndPureQuaternions) {
  Random random(kSeed);
  WorstCase linear("S_q(a p + b r) = a S_q(p) + b S_q(r)", kOneOperation);
  WorstCase norms("|S_q(p)| = |p|", kOneOperation);
  WorstCase scalars("S_q(s) = s and Re(S_q(p)) = 0 for pure p", kOneOperation);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond q = random.unit_quaternion();
    const Eigen::Quaterniond p = random.quaternion(), r = random.quaternion();
    const double a = random.uniform(-3, 3), b = random.uniform(-3, 3);
    const Eigen::Quaterniond lhs = sandwich(q, add(scale(a, p), scale(b, r)));
    const Eigen::Quaterniond rhs = add(scale(a, sandwich(q, p)), scale(b, sandwich(q, r)));
    linear.check(relative(test::quaternion_error(lhs, rhs), 3 * (norm(p) + norm(r))), n);
    norms.check(relative(std::abs(norm(sandwich(q, p)) - norm(p)), norm(p)), n);
    const double s = random.uniform(-5, 5);
    scalars.check(test::quaternion_error(sandwich(q, from_wxyz(s, 0, 0, 0)), from_wxyz(s, 0, 0, 0)), n);
    scalars.check(std::abs(sandwich(q, pure(p.vec())).w()) / std::max(1.0, p.vec().norm()), n);
    // Re(S_q(p)) = Re(p) for every p: the scalar part is carried through.
    scalars.check(relative(std::abs(sandwich(q, p).w() - p.w()), norm(p)), n);
  }
}

TEST(QuaternionRotation, CompositionIsTheProductInReverseOrder) {
  Random random(kSeed);
  WorstCase worst("S_q2(S_q1(v)) = S_{q2 q1}(v): q1 then q2 is q2 q1", kFewOperations);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond q1 = random.unit_quaternion(), q2 = random.unit_quaternion();
    const Eigen::Vector3d v = random.vector(10.0);
    worst.check(relative((rotate(q2, rotate(q1, v)) - rotate(multiply(q2, q1), v)).norm(), v.norm()), n);
  }
}

TEST(QuaternionRotation, QuarterTurnAboutZIsCounterClockwise) {
  const double h = std::numbers::sqrt2 / 2.0;
  const Eigen::Vector3d r = rotate(from_wxyz(h, 0, 0, h), Eigen::Vector3d::UnitX());
  EXPECT_NEAR((r - Eigen::Vector3d::UnitY()).norm(), 0.0, 1e-15);  // rounding of h
  // q and −q rotate alike.
  EXPECT_NEAR((rotate(from_wxyz(-h, 0, 0, -h), Eigen::Vector3d::UnitX()) - r).norm(), 0.0, 1e-15);
}

TEST(QuaternionRotation, RotateIsTheUncheckedPrimitiveAndItsCallersCheck) {
  // rotate() is the inner-loop primitive (documented unchecked); whoever hands it a quaternion
  // checks once: Pose, conversions, interpolation.
  const Eigen::Quaterniond two = from_wxyz(2, 0, 0, 0);
  EXPECT_NO_THROW(rotate(two, Eigen::Vector3d::UnitX()));
  expect_precondition_error([&] { (void)require_unit(two, "rotate", "unit_q"); }, "rotate",
                            "unit_q = wxyz(2, 0, 0, 0) has norm 2");
}

// ---- polar form, exp, log, pow ----------------------------------------------------------------

TEST(QuaternionPolar, RebuildsQ) {
  Random random(kSeed);
  WorstCase worst("q = |q| (cos t + u sin t)", kOneOperation);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond q = random.quaternion();
    const PolarForm p = polar_form(q);
    EXPECT_GE(p.angle_rad, 0.0);
    EXPECT_LE(p.angle_rad, std::numbers::pi);
    const Eigen::Quaterniond back = scale(p.norm, from_scalar_vector(std::cos(p.angle_rad),
                                                                     std::sin(p.angle_rad) * p.unit_axis));
    worst.check(relative(test::quaternion_error(back, q), norm(q)), n);
  }
  const PolarForm real = polar_form(from_wxyz(-3, 0, 0, 0));
  EXPECT_EQ(real.norm, 3.0);
  EXPECT_EQ(real.angle_rad, std::numbers::pi);
  EXPECT_EQ(real.unit_axis, Eigen::Vector3d::UnitX());
}

TEST(QuaternionExpLog, ExpOfLogIsIdentity) {
  Random random(kSeed);
  WorstCase worst("exp(log q) = q (relative)", kFewOperations);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond q = random.quaternion();
    worst.check(relative(test::quaternion_error(exp(log(q)), q), norm(q)), n);
    const Eigen::Quaterniond u = random.unit_quaternion();
    worst.check(test::quaternion_error(exp(log(u)), u), n);
  }
}

TEST(QuaternionExpLog, LogOfExpIsIdentityOnThePrincipalBranch) {
  Random random(kSeed);
  WorstCase worst("log(exp p) = p for |Im p| < pi", kFewOperations);
  for (int n = 0; n < kSamples; ++n) {
    // |Im p| up to 3 < π: inside the principal branch.
    const Eigen::Quaterniond p = from_scalar_vector(random.uniform(-2, 2), 3.0 * random.unit_vector() * random.uniform());
    worst.check(relative(test::quaternion_error(log(exp(p)), p), norm(p)), n);
  }
}

TEST(QuaternionExpLog, KnownValuesAndEdges) {
  constexpr double kTol = 1e-15;  // a few roundings of values of size 1
  // exp(iπ/2) = i, exp(0) = 1, exp(1) = e.
  test::expect_same_quaternion(exp(from_wxyz(0, std::numbers::pi / 2, 0, 0)), from_wxyz(0, 1, 0, 0), kTol);
  EXPECT_EQ(exp(from_wxyz(0, 0, 0, 0)).coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_DOUBLE_EQ(exp(from_wxyz(1, 0, 0, 0)).w(), std::numbers::e);
  // log 1 = 0 exactly; log(−1) = (0, π, 0, 0), a valid logarithm (exp of it is −1).
  EXPECT_EQ(log(Eigen::Quaterniond::Identity()).coeffs(), Eigen::Vector4d::Zero());
  test::expect_same_quaternion(log(from_wxyz(-1, 0, 0, 0)), from_wxyz(0, std::numbers::pi, 0, 0), kTol);
  test::expect_same_quaternion(exp(log(from_wxyz(-2, 0, 0, 0))), from_wxyz(-2, 0, 0, 0), 4 * kTol);
  // θ → 0: a tiny vector part keeps full relative precision (no 0/0, no sine divided).
  const Eigen::Quaterniond tiny = from_wxyz(1.0, 1e-300, 0, 0);
  EXPECT_DOUBLE_EQ(log(tiny).x(), 1e-300);
  EXPECT_DOUBLE_EQ(exp(from_wxyz(0, 1e-300, 0, 0)).x(), 1e-300);
  // θ → π: log of −1 + tiny i has angle π − 1e-12 about i.
  const Eigen::Quaterniond near_pi = normalized(from_wxyz(-1.0, 1e-12, 0, 0));
  EXPECT_NEAR(log(near_pi).x(), std::numbers::pi - 1e-12, 1e-15);
  test::expect_same_quaternion(exp(log(near_pi)), near_pi, kTol);
  expect_precondition_error([&] { (void)log(from_wxyz(0, 0, 0, 0)); }, "log",
                            "q = wxyz(0, 0, 0, 0) is zero");
}

TEST(QuaternionExpLog, ExactNearZeroAndPiAngles) {
  // q = (cos θ, sin θ u) with θ within 1e-12..1e-3 of 0 or of π: log must return θ u with no
  // division by a vanishing sine (an acos-based log would be off by ~1e-8 near the ends).
  Random random(kSeed);
  WorstCase worst("log((cos t, sin t u)) = (0, t u) and exp(log q) = q, t near 0 and pi", kNearSingular);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Vector3d u = random.unit_vector();
    const double gap = std::pow(10.0, -random.uniform(3.0, 12.0));
    const double theta = n % 2 == 0 ? gap : std::numbers::pi - gap;
    const Eigen::Quaterniond q = from_scalar_vector(std::cos(theta), std::sin(theta) * u);
    const Eigen::Quaterniond l = log(q);
    worst.check((l.vec() - theta * u).norm() / theta + std::abs(l.w()), n);
    worst.check(test::quaternion_error(exp(l), q), n);
    worst.check(test::quaternion_error(exp(pure(theta * u)), q), n);
  }
}

TEST(QuaternionPow, PowerLawForUnitQuaternions) {
  Random random(kSeed);
  WorstCase worst("(q^t)^s = q^(ts) for unit q, |t|, |s| <= 1", kFewOperations);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond q = random.unit_quaternion();
    const double t = random.uniform(-1, 1), s = random.uniform(-1, 1);
    worst.check(test::quaternion_error(pow(pow(q, t), s), pow(q, t * s)), n);
  }
}

TEST(QuaternionPow, AgreesWithExpOfScaledLogAndSpecialExponents) {
  Random random(kSeed);
  WorstCase worst("q^t = exp(t log q); q^0 = 1, q^1 = q, q^-1 = q^-1 (relative)", kFewOperations);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond q = random.quaternion();
    if (norm(q) < 0.1) continue;
    const double t = random.uniform(-2, 2);
    const double size = std::max(std::pow(norm(q), t), 1.0);
    worst.check(test::quaternion_error(pow(q, t), exp(scale(t, log(q)))) / size, n);
    worst.check(test::quaternion_error(pow(q, 0.0), Eigen::Quaterniond::Identity()), n);
    worst.check(relative(test::quaternion_error(pow(q, 1.0), q), norm(q)), n);
    worst.check(relative(test::quaternion_error(pow(q, -1.0), inverse(q)), 1.0 / norm(q)), n);
  }
  // Square root of the 180° turn −1: i (principal branch, x axis by convention); i² = −1.
  test::expect_same_quaternion(pow(from_wxyz(-1, 0, 0, 0), 0.5), from_wxyz(0, 1, 0, 0), 1e-15);
  EXPECT_EQ(pow(from_wxyz(0, 0, 0, 0), 2.0).coeffs(), Eigen::Vector4d::Zero());
  expect_precondition_error([&] { (void)pow(from_wxyz(0, 0, 0, 0), 0.0); }, "pow",
                            "0^t with t = 0 <= 0 is undefined");
  expect_precondition_error([&] { (void)pow(Eigen::Quaterniond::Identity(), std::nan("")); }, "pow",
                            "exponent t = nan is not finite");
}

TEST(QuaternionPow, HalfPowerOfRotationHalvesTheAngle) {
  Random random(kSeed);
  WorstCase worst("sqrt(q) sqrt(q) = q for unit q", kFewOperations);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond q = random.unit_quaternion();
    const Eigen::Quaterniond h = pow(q, 0.5);
    worst.check(test::quaternion_error(multiply(h, h), q), n);
  }
}

}  // namespace
}  // namespace quatcam::math
