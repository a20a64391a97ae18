// Rotations: axis–angle, rotation vectors, Rodrigues, matrices (180° turns included), the 24
// Euler sequences against SciPy's semantics, gimbal lock, the IMU reading of the course, angular
// distance and look-at.
// Eigen's coeffs(), compared below, is the storage order (x, y, z, w).

#include "math/rotation.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "math/math_test_support.h"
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
constexpr double kOneConversion = 1e-14;  // one conversion of values of size 1: a few roundings
constexpr double kRoundTrip = 1e-12;      // two conversions in double, trigonometry included
constexpr double kNearSingular = 1e-9;    // the bound next to singular points

double deg(double rad) { return rad * 180.0 / kPi; }

// ---- axis–angle, rotation vector, Rodrigues ---------------------------------------------------

TEST(AxisAngle, QuarterTurnAboutZ) {
  const double h = std::numbers::sqrt2 / 2.0;
  test::expect_same_quaternion(from_axis_angle(Eigen::Vector3d::UnitZ(), kPi / 2),
                               from_wxyz(h, 0, 0, h), kOneConversion);
  // The axis need not be unit length.
  test::expect_same_quaternion(from_axis_angle(Eigen::Vector3d(0, 0, 7.5), kPi / 2),
                               from_wxyz(h, 0, 0, h), kOneConversion);
  test::expect_same_quaternion(from_axis_angle(Eigen::Vector3d(0, 0, 1e-300), kPi / 2),
                               from_wxyz(h, 0, 0, h), kOneConversion);
}

TEST(AxisAngle, ZeroOrNonFiniteAxisIsAPrecondition) {
  try {
    from_axis_angle(Eigen::Vector3d::Zero(), 1.0);
    FAIL() << "expected PreconditionError";
  } catch (const PreconditionError& e) {
    EXPECT_THAT(e.what(), HasSubstr("precondition of from_axis_angle failed: axis is zero"));
  }
  expect_precondition_error(
      [&] { (void)from_axis_angle(Eigen::Vector3d(std::nan(""), 0, 1), 1.0); }, "from_axis_angle",
      "axis (nan, 0, 1) is not finite");
  expect_precondition_error([&] { (void)from_axis_angle(Eigen::Vector3d::UnitX(), std::nan("")); },
                            "from_axis_angle", "angle_rad is not finite");
}

TEST(AxisAngle, RoundTripsWithAngleInZeroToPi) {
  Random random(kSeed);
  WorstCase axis_error("to_axis_angle(from_axis_angle(u, t)) = (u, t), t in [0, pi)", kRoundTrip);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Vector3d u = random.unit_vector();
    const double angle = random.uniform(1e-3, kPi - 1e-3);
    const Eigen::Quaterniond q = from_axis_angle(u, angle);
    for (const Eigen::Quaterniond& same : {q, scale(-1.0, q)}) {  // q and −q alike
      const AxisAngle aa = to_axis_angle(same);
      axis_error.check((aa.unit_axis - u).norm(), n);
      axis_error.check(std::abs(aa.angle_rad - angle), n);
    }
    // A negative angle about u is the positive angle about −u.
    const AxisAngle neg = to_axis_angle(from_axis_angle(u, -angle));
    axis_error.check((neg.unit_axis + u).norm() + std::abs(neg.angle_rad - angle), n);
  }
  const AxisAngle identity = to_axis_angle(Eigen::Quaterniond::Identity());
  EXPECT_EQ(identity.angle_rad, 0.0);
  EXPECT_EQ(identity.unit_axis, Eigen::Vector3d::UnitX());
  // 180° and tiny angles stay accurate (atan2, not acos).
  const AxisAngle half = to_axis_angle(from_axis_angle(Eigen::Vector3d(1, 2, 2), kPi));
  EXPECT_NEAR(half.angle_rad, kPi, kOneConversion);
  EXPECT_NEAR((half.unit_axis - Eigen::Vector3d(1, 2, 2) / 3.0).norm(), 0.0, kOneConversion);
  EXPECT_DOUBLE_EQ(to_axis_angle(from_axis_angle(Eigen::Vector3d::UnitY(), 1e-12)).angle_rad, 1e-12);
}

TEST(RotationVector, RoundTrips) {
  Random random(kSeed);
  WorstCase worst("to_rotation_vector(from_rotation_vector(r)) = r, |r| < pi", kRoundTrip);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Vector3d r = random.unit_vector() * random.uniform(0.0, kPi - 1e-3);
    worst.check((to_rotation_vector(from_rotation_vector(r)) - r).norm(), n);
  }
  EXPECT_EQ(from_rotation_vector(Eigen::Vector3d::Zero()).coeffs(), Eigen::Quaterniond::Identity().coeffs());
}

TEST(Rodrigues, FormulaEqualsSandwichEqualsMatrixForm) {
  Random random(kSeed);
  WorstCase worst("Rodrigues v_rot = S_q(v) = R(u, t) v = to_rotation_matrix(q) v", kRoundTrip);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Vector3d u = random.unit_vector(), v = random.vector(10.0);
    const double angle = random.uniform(-2 * kPi, 2 * kPi);
    const Eigen::Quaterniond q = from_axis_angle(u, angle);
    const Eigen::Vector3d by_formula = rodrigues_rotate(u, angle, v);
    const double size = std::max(1.0, v.norm());
    worst.check((by_formula - rotate(q, v)).norm() / size, n);
    worst.check((by_formula - sandwich(q, pure(v)).vec()).norm() / size, n);
    worst.check((by_formula - rodrigues_matrix(u, angle) * v).norm() / size, n);
    worst.check((rodrigues_matrix(u, angle) - to_rotation_matrix(q)).norm(), n);
  }
  expect_precondition_error(
      [&] { (void)rodrigues_rotate(Eigen::Vector3d(0, 0, 2), 1.0, Eigen::Vector3d::UnitX()); },
      "rodrigues_rotate", "unit_axis = (0, 0, 2) is not of unit length");
  expect_precondition_error([&] { (void)rodrigues_matrix(Eigen::Vector3d::Zero(), 1.0); },
                            "rodrigues_matrix", "unit_axis = (0, 0, 0) is not of unit length");
}

TEST(Rodrigues, CrossMatrixIsTheCrossProduct) {
  const Eigen::Vector3d a(1, -2, 3), b(0.5, 4, -1);
  EXPECT_EQ(cross_matrix(a) * b, a.cross(b));  // exact: small integers and halves
  EXPECT_EQ(cross_matrix(a).transpose(), -cross_matrix(a));
}

// ---- rotation matrices ---------------------------------------------------------------------------

TEST(RotationMatrix, MatchesEigenAndRotatesLikeTheQuaternion) {
  Random random(kSeed);
  WorstCase eigen("to_rotation_matrix(q) = Eigen's toRotationMatrix, R v = S_q(v)", kOneConversion);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond q = random.unit_quaternion();
    const Eigen::Matrix3d r = to_rotation_matrix(q);
    eigen.check((r - q.toRotationMatrix()).cwiseAbs().maxCoeff(), n);
    const Eigen::Vector3d v = random.vector();
    eigen.check((r * v - rotate(q, v)).norm(), n);
    eigen.check((r.transpose() * r - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), n);
    eigen.check(std::abs(r.determinant() - 1.0), n);
    EXPECT_EQ(to_rotation_matrix(scale(-1.0, q)), r);  // q and −q: the very same matrix
  }
}

TEST(RotationMatrix, RoundTripsEverywhereIncludingHalfTurns) {
  Random random(kSeed);
  WorstCase worst("from_rotation_matrix(to_rotation_matrix(q)) = +-q", kRoundTrip);
  WorstCase near_half("same, angles within 1e-4..1e-12 of 180 degrees", kRoundTrip);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond q = random.unit_quaternion();
    const Eigen::Quaterniond back = from_rotation_matrix(to_rotation_matrix(q));
    worst.check(test::rotation_error(back, q), n);
    EXPECT_GE(back.w(), 0.0);
    // Near and at 180°: where the trace method alone would divide by ~0.
    const double off = std::pow(10.0, -random.uniform(4.0, 12.0));
    const Eigen::Quaterniond h = from_axis_angle(random.unit_vector(), kPi - off);
    near_half.check(test::rotation_error(from_rotation_matrix(to_rotation_matrix(h)), h), n);
    const Eigen::Quaterniond exact_half = from_scalar_vector(0.0, random.unit_vector());
    near_half.check(test::rotation_error(from_rotation_matrix(to_rotation_matrix(exact_half)), exact_half), n);
  }
}

TEST(RotationMatrix, HalfTurnsAboutTheAxesAreExact) {
  // diag(1, −1, −1) is the 180° turn about x: q = ±i, exactly.
  EXPECT_EQ(from_rotation_matrix(Eigen::Vector3d(1, -1, -1).asDiagonal()).coeffs(),
            from_wxyz(0, 1, 0, 0).coeffs());
  EXPECT_EQ(from_rotation_matrix(Eigen::Vector3d(-1, 1, -1).asDiagonal()).coeffs(),
            from_wxyz(0, 0, 1, 0).coeffs());
  EXPECT_EQ(from_rotation_matrix(Eigen::Vector3d(-1, -1, 1).asDiagonal()).coeffs(),
            from_wxyz(0, 0, 0, 1).coeffs());
  EXPECT_EQ(from_rotation_matrix(Eigen::Matrix3d::Identity()).coeffs(),
            Eigen::Quaterniond::Identity().coeffs());
}

TEST(RotationMatrix, TheMatricesOfIJK) {
  // S_i, S_j, S_k: the half turns about x, y, z.
  EXPECT_EQ(to_rotation_matrix(from_wxyz(0, 1, 0, 0)), Eigen::Matrix3d(Eigen::Vector3d(1, -1, -1).asDiagonal()));
  EXPECT_EQ(to_rotation_matrix(from_wxyz(0, 0, 1, 0)), Eigen::Matrix3d(Eigen::Vector3d(-1, 1, -1).asDiagonal()));
  EXPECT_EQ(to_rotation_matrix(from_wxyz(0, 0, 0, 1)), Eigen::Matrix3d(Eigen::Vector3d(-1, -1, 1).asDiagonal()));
}

TEST(RotationMatrix, IsRotationMatrixChecksOrthonormalityAndDeterminant) {
  EXPECT_TRUE(is_rotation_matrix(Eigen::Matrix3d::Identity()));
  EXPECT_TRUE(is_rotation_matrix(Eigen::Matrix3d::Identity() * (1.0 + 4e-7)));  // gram off 8e-7
  EXPECT_FALSE(is_rotation_matrix(Eigen::Matrix3d::Identity() * (1.0 + 1e-5)));
  EXPECT_FALSE(is_rotation_matrix(Eigen::Matrix3d(Eigen::Vector3d(1, 1, -1).asDiagonal())));  // reflection
  Eigen::Matrix3d nan_matrix = Eigen::Matrix3d::Identity();
  nan_matrix(1, 2) = std::nan("");
  EXPECT_FALSE(is_rotation_matrix(nan_matrix));
  EXPECT_TRUE(is_rotation_matrix(Eigen::Matrix3d::Identity() * (1.0 + 1e-5), 1e-4));
  try {
    from_rotation_matrix(Eigen::Vector3d(1, 1, -1).asDiagonal());
    FAIL() << "expected PreconditionError";
  } catch (const PreconditionError& e) {
    EXPECT_THAT(e.what(), HasSubstr("precondition of from_rotation_matrix failed: the matrix is not a rotation"));
  }
}

// ---- Euler angles ---------------------------------------------------------------------------------

std::vector<std::string> all_sequences() {
  std::vector<std::string> names;
  for (const char* base : {"XYZ", "xyz"}) {
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)
        for (int c = 0; c < 3; ++c)
          if (a != b && b != c) names.push_back({base[a], base[b], base[c]});
  }
  return names;
}

EulerSequence seq(const std::string& name) {
  const auto parsed = parse_euler_sequence(name);
  if (!parsed) throw std::runtime_error("bad sequence in test: " + name);
  return *parsed;
}

TEST(EulerSequenceName, ParsesSciPyNames) {
  const auto zyx = parse_euler_sequence("ZYX");
  ASSERT_TRUE(zyx.has_value());
  EXPECT_TRUE(zyx->intrinsic);
  EXPECT_EQ(zyx->axes, (std::array<int, 3>{2, 1, 0}));
  const auto xyz = parse_euler_sequence("xyz");
  ASSERT_TRUE(xyz.has_value());
  EXPECT_FALSE(xyz->intrinsic);
  EXPECT_EQ(xyz->axes, (std::array<int, 3>{0, 1, 2}));
  const auto zxz = parse_euler_sequence("ZXZ");
  ASSERT_TRUE(zxz.has_value());
  EXPECT_TRUE(is_proper_euler(*zxz));
  EXPECT_FALSE(is_proper_euler(*zyx));
  EXPECT_EQ(all_sequences().size(), 24u);
  for (const std::string& name : all_sequences()) EXPECT_EQ(to_string(seq(name)), name);
}

TEST(EulerSequenceName, RejectsEverythingElse) {
  for (const char* bad : {"", "ZY", "ZYXZ", "ZyX", "zYx", "ZZY", "ZYY", "xxz", "ABC", "XYW", "zy ",
                          "123"}) {
    EXPECT_FALSE(parse_euler_sequence(bad).has_value()) << "'" << bad << "'";
  }
}

struct EulerReference {
  const char* sequence;
  std::array<double, 3> angles_rad;
  std::array<double, 9> matrix;  // rows
};

// Computed independently by composing the elementary rotation matrices
// R_x(a) = [[1,0,0],[0,c,−s],[0,s,c]], R_y(a) = [[c,0,s],[0,1,0],[−s,0,c]], R_z(a) = [[c,−s,0],[s,c,0],[0,0,1]]
// as SciPy defines them: intrinsic "ABC" with angles (a, b, c) is R_A(a) R_B(b) R_C(c), extrinsic
// "abc" is R_c(c) R_b(b) R_a(a). The angles lie in SciPy's output ranges (first and third in
// [−π, π], second in [−π/2, π/2] for Tait–Bryan, [0, π] for proper Euler), so as_euler must return
// them unchanged.
const EulerReference kEulerReferences[] = {
    {"XYX", {-2.0, 2.6, 0.4}, {-0.8568887533689473, 0.20074568967254985, 0.47480820593972867, -0.46874407092236636, -0.6867184386155242, -0.5556048794247441, 0.21452426511921452, -0.6986551038555068, 0.6825396585779555}},
    {"XYX", {1.3, 0.35, -2.9}, {0.9393727128473789, -0.08203807042266203, -0.33293942596076265, 0.3304019891353087, -0.04317597018720004, 0.9428522477959234, -0.09172476183227253, -0.9956935224253095, -0.01345278659209756}},
    {"xyx", {-2.0, 2.6, 0.4}, {-0.8568887533689473, -0.46874407092236636, -0.21452426511921452, 0.20074568967254985, -0.6867184386155241, 0.6986551038555068, -0.47480820593972867, 0.5556048794247441, 0.6825396585779555}},
    {"xyx", {1.3, 0.35, -2.9}, {0.9393727128473789, 0.3304019891353087, 0.09172476183227253, -0.08203807042266203, -0.04317597018720004, 0.9956935224253095, 0.33293942596076265, -0.9428522477959234, -0.01345278659209756}},
    {"XYZ", {2.5, -1.2, -0.7}, {0.27714649751343473, 0.23343727454160576, -0.9320390859672263, 0.08948235091753726, -0.9720926940889274, -0.21686102225434992, -0.9566518320634245, -0.02329877579440387, -0.29030060154291043}},
    {"XYZ", {-0.4, 0.9, 3.0}, {-0.6153892043999987, -0.08772160373244996, 0.7833269096274834, 0.431969294012874, -0.8687959622963733, 0.24206632340649498, 0.6593168101436181, 0.4873381743062261, 0.57254069525748}},
    {"xyz", {2.5, -1.2, -0.7}, {0.27714649751343473, -0.9427394233882379, 0.18555915096175846, -0.23343727454160576, -0.2534041763989127, -0.9387722632450193, 0.9320390859672263, 0.21686102225434992, -0.29030060154291043}},
    {"xyz", {-0.4, 0.9, 3.0}, {-0.6153892043999987, 0.17200902421824107, -0.7692262493541319, 0.08772160373244996, -0.9548909836520348, -0.2837042995420695, -0.7833269096274834, -0.24206632340649498, 0.57254069525748}},
    {"XZX", {-2.0, 2.6, 0.4}, {-0.8568887533689473, -0.47480820593972867, 0.20074568967254985, -0.21452426511921452, 0.6825396585779555, 0.6986551038555068, -0.46874407092236636, 0.5556048794247441, -0.6867184386155242}},
    {"XZX", {1.3, 0.35, -2.9}, {0.9393727128473789, 0.33293942596076265, -0.08203807042266203, 0.09172476183227253, -0.01345278659209756, 0.9956935224253095, 0.3304019891353087, -0.9428522477959234, -0.04317597018720004}},
    {"xzx", {-2.0, 2.6, 0.4}, {-0.8568887533689473, 0.21452426511921452, -0.46874407092236636, 0.47480820593972867, 0.6825396585779555, -0.5556048794247441, 0.20074568967254985, -0.6986551038555068, -0.6867184386155241}},
    {"xzx", {1.3, 0.35, -2.9}, {0.9393727128473789, -0.09172476183227253, 0.3304019891353087, -0.33293942596076265, -0.01345278659209756, 0.9428522477959234, -0.08203807042266203, -0.9956935224253095, -0.04317597018720004}},
    {"XZY", {2.5, -1.2, -0.7}, {0.27714649751343473, 0.9320390859672263, -0.23343727454160576, 0.18555915096175846, -0.29030060154291043, -0.9387722632450193, -0.9427394233882378, 0.21686102225434992, -0.2534041763989127}},
    {"XZY", {-0.4, 0.9, 3.0}, {-0.6153892043999987, -0.7833269096274834, 0.08772160373244996, -0.7692262493541319, 0.57254069525748, -0.2837042995420695, 0.17200902421824107, -0.24206632340649498, -0.9548909836520348}},
    {"xzy", {2.5, -1.2, -0.7}, {0.27714649751343473, -0.9566518320634245, 0.0894823509175372, -0.9320390859672263, -0.29030060154291043, -0.21686102225434992, 0.23343727454160576, -0.023298775794403814, -0.9720926940889274}},
    {"xzy", {-0.4, 0.9, 3.0}, {-0.6153892043999987, 0.6593168101436181, 0.431969294012874, 0.7833269096274834, 0.57254069525748, 0.24206632340649498, -0.08772160373244996, 0.4873381743062261, -0.8687959622963733}},
    {"YXY", {-2.0, 2.6, 0.4}, {-0.6867184386155242, -0.46874407092236636, 0.5556048794247441, 0.20074568967254985, -0.8568887533689473, -0.47480820593972867, 0.6986551038555068, -0.21452426511921452, 0.6825396585779555}},
    {"YXY", {1.3, 0.35, -2.9}, {-0.04317597018720004, 0.3304019891353087, -0.9428522477959234, -0.08203807042266203, 0.9393727128473789, 0.33293942596076265, 0.9956935224253095, 0.09172476183227253, -0.01345278659209756}},
    {"yxy", {-2.0, 2.6, 0.4}, {-0.6867184386155241, 0.20074568967254985, -0.6986551038555068, -0.46874407092236636, -0.8568887533689473, 0.21452426511921452, -0.5556048794247441, 0.47480820593972867, 0.6825396585779555}},
    {"yxy", {1.3, 0.35, -2.9}, {-0.04317597018720004, -0.08203807042266203, -0.9956935224253095, 0.3304019891353087, 0.9393727128473789, -0.09172476183227253, 0.9428522477959234, -0.33293942596076265, -0.01345278659209756}},
    {"YXZ", {2.5, -1.2, -0.7}, {-0.2534041763989127, -0.9427394233882378, 0.21686102225434992, -0.23343727454160576, 0.27714649751343473, 0.9320390859672263, -0.9387722632450193, 0.18555915096175846, -0.29030060154291043}},
    {"YXZ", {-0.4, 0.9, 3.0}, {-0.9548909836520348, 0.17200902421824107, -0.24206632340649498, 0.08772160373244996, -0.6153892043999987, -0.7833269096274834, -0.2837042995420695, -0.7692262493541319, 0.57254069525748}},
    {"yxz", {2.5, -1.2, -0.7}, {-0.9720926940889274, 0.23343727454160576, -0.023298775794403814, 0.0894823509175372, 0.27714649751343473, -0.9566518320634245, -0.21686102225434992, -0.9320390859672263, -0.29030060154291043}},
    {"yxz", {-0.4, 0.9, 3.0}, {-0.8687959622963733, -0.08772160373244996, 0.4873381743062261, 0.431969294012874, -0.6153892043999987, 0.6593168101436181, 0.24206632340649498, 0.7833269096274834, 0.57254069525748}},
    {"YZX", {2.5, -1.2, -0.7}, {-0.29030060154291043, -0.9566518320634245, -0.02329877579440387, -0.9320390859672263, 0.27714649751343473, 0.23343727454160576, -0.21686102225434992, 0.08948235091753726, -0.9720926940889274}},
    {"YZX", {-0.4, 0.9, 3.0}, {0.57254069525748, 0.6593168101436181, 0.4873381743062261, 0.7833269096274834, -0.6153892043999987, -0.08772160373244996, 0.24206632340649498, 0.431969294012874, -0.8687959622963733}},
    {"yzx", {2.5, -1.2, -0.7}, {-0.29030060154291043, 0.9320390859672263, 0.21686102225434992, 0.18555915096175846, 0.27714649751343473, -0.9427394233882379, -0.9387722632450193, -0.23343727454160576, -0.2534041763989127}},
    {"yzx", {-0.4, 0.9, 3.0}, {0.57254069525748, -0.7833269096274834, -0.24206632340649498, -0.7692262493541319, -0.6153892043999987, 0.17200902421824107, -0.2837042995420695, 0.08772160373244996, -0.9548909836520348}},
    {"YZY", {-2.0, 2.6, 0.4}, {0.6825396585779555, 0.21452426511921452, -0.6986551038555068, 0.47480820593972867, -0.8568887533689473, 0.20074568967254985, -0.5556048794247441, -0.46874407092236636, -0.6867184386155242}},
    {"YZY", {1.3, 0.35, -2.9}, {-0.01345278659209756, -0.09172476183227253, -0.9956935224253095, -0.33293942596076265, 0.9393727128473789, -0.08203807042266203, 0.9428522477959234, 0.3304019891353087, -0.04317597018720004}},
    {"yzy", {-2.0, 2.6, 0.4}, {0.6825396585779555, -0.47480820593972867, 0.5556048794247441, -0.21452426511921452, -0.8568887533689473, -0.46874407092236636, 0.6986551038555068, 0.20074568967254985, -0.6867184386155241}},
    {"yzy", {1.3, 0.35, -2.9}, {-0.01345278659209756, 0.33293942596076265, -0.9428522477959234, 0.09172476183227253, 0.9393727128473789, 0.3304019891353087, 0.9956935224253095, -0.08203807042266203, -0.04317597018720004}},
    {"ZXY", {2.5, -1.2, -0.7}, {-0.9720926940889274, -0.21686102225434992, 0.08948235091753726, -0.02329877579440387, -0.29030060154291043, -0.9566518320634245, 0.23343727454160576, -0.9320390859672263, 0.27714649751343473}},
    {"ZXY", {-0.4, 0.9, 3.0}, {-0.8687959622963733, 0.24206632340649498, 0.431969294012874, 0.4873381743062261, 0.57254069525748, 0.6593168101436181, -0.08772160373244996, 0.7833269096274834, -0.6153892043999987}},
    {"zxy", {2.5, -1.2, -0.7}, {-0.2534041763989127, -0.9387722632450193, -0.23343727454160576, 0.21686102225434992, -0.29030060154291043, 0.9320390859672263, -0.9427394233882379, 0.18555915096175846, 0.27714649751343473}},
    {"zxy", {-0.4, 0.9, 3.0}, {-0.9548909836520348, -0.2837042995420695, 0.08772160373244996, -0.24206632340649498, 0.57254069525748, -0.7833269096274834, 0.17200902421824107, -0.7692262493541319, -0.6153892043999987}},
    {"ZXZ", {-2.0, 2.6, 0.4}, {-0.6867184386155242, -0.5556048794247441, -0.46874407092236636, -0.6986551038555068, 0.6825396585779555, 0.21452426511921452, 0.20074568967254985, 0.47480820593972867, -0.8568887533689473}},
    {"ZXZ", {1.3, 0.35, -2.9}, {-0.04317597018720004, 0.9428522477959234, 0.3304019891353087, -0.9956935224253095, -0.01345278659209756, -0.09172476183227253, -0.08203807042266203, -0.33293942596076265, 0.9393727128473789}},
    {"zxz", {-2.0, 2.6, 0.4}, {-0.6867184386155241, 0.6986551038555068, 0.20074568967254985, 0.5556048794247441, 0.6825396585779555, -0.47480820593972867, -0.46874407092236636, -0.21452426511921452, -0.8568887533689473}},
    {"zxz", {1.3, 0.35, -2.9}, {-0.04317597018720004, 0.9956935224253095, -0.08203807042266203, -0.9428522477959234, -0.01345278659209756, 0.33293942596076265, 0.3304019891353087, 0.09172476183227253, 0.9393727128473789}},
    {"ZYX", {2.5, -1.2, -0.7}, {-0.29030060154291043, -0.9387722632450193, 0.18555915096175846, 0.21686102225434992, -0.2534041763989127, -0.9427394233882378, 0.9320390859672263, -0.23343727454160576, 0.27714649751343473}},
    {"ZYX", {-0.4, 0.9, 3.0}, {0.57254069525748, -0.2837042995420695, -0.7692262493541319, -0.24206632340649498, -0.9548909836520348, 0.17200902421824107, -0.7833269096274834, 0.08772160373244996, -0.6153892043999987}},
    {"zyx", {2.5, -1.2, -0.7}, {-0.29030060154291043, -0.21686102225434992, -0.9320390859672263, -0.023298775794403814, -0.9720926940889274, 0.23343727454160576, -0.9566518320634245, 0.0894823509175372, 0.27714649751343473}},
    {"zyx", {-0.4, 0.9, 3.0}, {0.57254069525748, 0.24206632340649498, 0.7833269096274834, 0.4873381743062261, -0.8687959622963733, -0.08772160373244996, 0.6593168101436181, 0.431969294012874, -0.6153892043999987}},
    {"ZYZ", {-2.0, 2.6, 0.4}, {0.6825396585779555, 0.6986551038555068, -0.21452426511921452, 0.5556048794247441, -0.6867184386155242, -0.46874407092236636, -0.47480820593972867, 0.20074568967254985, -0.8568887533689473}},
    {"ZYZ", {1.3, 0.35, -2.9}, {-0.01345278659209756, 0.9956935224253095, 0.09172476183227253, -0.9428522477959234, -0.04317597018720004, 0.3304019891353087, 0.33293942596076265, -0.08203807042266203, 0.9393727128473789}},
    {"zyz", {-2.0, 2.6, 0.4}, {0.6825396585779555, -0.5556048794247441, 0.47480820593972867, -0.6986551038555068, -0.6867184386155241, 0.20074568967254985, 0.21452426511921452, -0.46874407092236636, -0.8568887533689473}},
    {"zyz", {1.3, 0.35, -2.9}, {-0.01345278659209756, 0.9428522477959234, -0.33293942596076265, -0.9956935224253095, -0.04317597018720004, -0.08203807042266203, -0.09172476183227253, 0.3304019891353087, 0.9393727128473789}},
};

Eigen::Matrix3d rows(const std::array<double, 9>& m) {
  Eigen::Matrix3d r;
  r << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
  return r;
}

TEST(Euler, FromEulerMatchesComposedAxisRotationsForAll24Sequences) {
  WorstCase worst("to_rotation_matrix(from_euler(seq, angles)) = composed axis matrices", kOneConversion);
  int n = 0;
  for (const EulerReference& ref : kEulerReferences) {
    const Eigen::Vector3d angles(ref.angles_rad[0], ref.angles_rad[1], ref.angles_rad[2]);
    const Eigen::Matrix3d r = to_rotation_matrix(from_euler(seq(ref.sequence), angles));
    worst.check((r - rows(ref.matrix)).cwiseAbs().maxCoeff(), n++, ref.sequence);
  }
}

TEST(Euler, ToEulerReturnsSciPysAnglesForAll24Sequences) {
  WorstCase worst("to_euler(from_rotation_matrix(M)) = SciPy's as_euler angles", kRoundTrip);
  int n = 0;
  for (const EulerReference& ref : kEulerReferences) {
    const EulerAngles e = to_euler(from_rotation_matrix(rows(ref.matrix)), seq(ref.sequence));
    EXPECT_FALSE(e.gimbal_lock) << ref.sequence;
    const Eigen::Vector3d expected(ref.angles_rad[0], ref.angles_rad[1], ref.angles_rad[2]);
    worst.check((e.angles_rad - expected).cwiseAbs().maxCoeff(), n++, ref.sequence);
  }
}

TEST(Euler, SciPyDocumentationExample) {
  // SciPy: Rotation.from_euler('zyx', [45, 60, 30], degrees=True).as_quat() (x, y, z, w)
  //   = [0.39190384, 0.36042341, 0.43967974, 0.72331741]
  const Eigen::Quaterniond q = from_euler(seq("zyx"), Eigen::Vector3d(kPi / 4, kPi / 3, kPi / 6));
  test::expect_same_quaternion(q, from_xyzw(0.39190384, 0.36042341, 0.43967974, 0.72331741), 1e-8);  // 8 printed digits
  // Intrinsic ZYX is extrinsic xyz with the angles reversed.
  test::expect_same_quaternion(from_euler(seq("XYZ"), Eigen::Vector3d(kPi / 6, kPi / 3, kPi / 4)), q,
                               kOneConversion);
}

TEST(Euler, RoundTripsForEverySequenceAwayFromGimbalLock) {
  Random random(kSeed);
  for (const std::string& name : all_sequences()) {
    const EulerSequence s = seq(name);
    WorstCase angles("Euler " + name + ": to_euler(from_euler(angles)) = angles", kRoundTrip);
    WorstCase rotation("Euler " + name + ": from_euler(to_euler(q)) = +-q", kRoundTrip);
    for (int n = 0; n < kSamples / 10; ++n) {
      // Middle angle at least 1e-3 away from the singular values; first and third in (−π, π).
      const double middle = is_proper_euler(s) ? random.uniform(1e-3, kPi - 1e-3)
                                               : random.uniform(-kPi / 2 + 1e-3, kPi / 2 - 1e-3);
      const Eigen::Vector3d a(random.uniform(-kPi, kPi), middle, random.uniform(-kPi, kPi));
      const EulerAngles e = to_euler(from_euler(s, a), s);
      EXPECT_FALSE(e.gimbal_lock);
      angles.check((e.angles_rad - a).cwiseAbs().maxCoeff(), n);
      const Eigen::Quaterniond q = random.unit_quaternion();
      rotation.check(test::rotation_error(from_euler(s, to_euler(q, s).angles_rad), q), n);
    }
  }
}

TEST(Euler, RoundTripsNextToGimbalLock) {
  // Middle angle 1e-6..1e-3 from the singular value (outside SciPy's 1e-7 lock threshold): the
  // first and third angles are then ill-conditioned, error ~ 1e-16 / distance, hence kNearSingular;
  // the rotation itself stays exact to rounding.
  Random random(kSeed);
  for (const std::string& name : all_sequences()) {
    const EulerSequence s = seq(name);
    WorstCase angles("Euler " + name + " next to gimbal lock: angles round-trip", kNearSingular);
    WorstCase rotation("Euler " + name + " next to gimbal lock: rotation round-trips", kRoundTrip);
    for (int n = 0; n < kSamples / 10; ++n) {
      const double gap = std::pow(10.0, -random.uniform(3.0, 6.0));
      const double singular = is_proper_euler(s) ? (n % 2 == 0 ? 0.0 : kPi) : (n % 2 == 0 ? kPi / 2 : -kPi / 2);
      const double middle = singular + ((singular > 0.0) ? -gap : gap);
      const Eigen::Vector3d a(random.uniform(-kPi, kPi), middle, random.uniform(-kPi, kPi));
      const Eigen::Quaterniond q = from_euler(s, a);
      const EulerAngles e = to_euler(q, s);
      EXPECT_FALSE(e.gimbal_lock) << name << " gap " << gap;
      angles.check((e.angles_rad - a).cwiseAbs().maxCoeff(), n);
      rotation.check(test::rotation_error(from_euler(s, e.angles_rad), q), n);
    }
  }
}

TEST(Euler, GimbalLockGivesAValidTripleAndTheFlag) {
  Random random(kSeed);
  for (const std::string& name : all_sequences()) {
    const EulerSequence s = seq(name);
    const std::array<double, 2> singular =
        is_proper_euler(s) ? std::array<double, 2>{0.0, kPi} : std::array<double, 2>{kPi / 2, -kPi / 2};
    WorstCase worst("Euler " + name + " at gimbal lock: from_euler(to_euler(q)) = +-q", kRoundTrip);
    for (int n = 0; n < 200; ++n) {
      const double middle = singular[static_cast<std::size_t>(n % 2)];
      const Eigen::Vector3d a(random.uniform(-kPi, kPi), middle, random.uniform(-kPi, kPi));
      const Eigen::Quaterniond q = from_euler(s, a);
      const EulerAngles e = to_euler(q, s);
      EXPECT_TRUE(e.gimbal_lock) << name;
      EXPECT_EQ(e.angles_rad[2], 0.0) << name;  // SciPy: the third angle is set to zero
      EXPECT_NEAR(e.angles_rad[1], middle, 1e-7) << name;
      for (int k = 0; k < 3; ++k) {
        EXPECT_GE(e.angles_rad[k], -kPi);
        EXPECT_LE(e.angles_rad[k], kPi);
      }
      worst.check(test::rotation_error(from_euler(s, e.angles_rad), q), n);
    }
  }
}

TEST(Euler, RollPitchYawAtPlusMinus90DegreesTurnRollAndYawAboutTheSameAxis) {
  // Intrinsic ZYX with (yaw, pitch, roll): R_z(ψ) R_y(±π/2) R_x(φ) = R_z(ψ ∓ φ) R_y(±π/2), since
  // R_y(π/2) carries x onto −z. At +90° only ψ − φ matters, at −90° only ψ + φ.
  const EulerSequence zyx = seq("ZYX");
  Random random(kSeed);
  WorstCase worst("RPY at pitch +-90: yaw and roll act about one axis", kOneConversion);
  for (int n = 0; n < 1000; ++n) {
    const double yaw = random.uniform(-1.5, 1.5), roll = random.uniform(-1.5, 1.5), d = random.uniform(-1, 1);
    const Eigen::Quaterniond up = from_euler(zyx, {yaw, kPi / 2, roll});
    worst.check(test::rotation_error(up, from_euler(zyx, {yaw + d, kPi / 2, roll + d})), n);
    worst.check(test::rotation_error(up, from_euler(zyx, {yaw - roll, kPi / 2, 0.0})), n);
    const Eigen::Quaterniond down = from_euler(zyx, {yaw, -kPi / 2, roll});
    worst.check(test::rotation_error(down, from_euler(zyx, {yaw + d, -kPi / 2, roll - d})), n);
    // The roll axis (body x) then lies on the world's ∓z: the yaw axis.
    worst.check((rotate(from_euler(zyx, {yaw, kPi / 2, 0.0}), Eigen::Vector3d::UnitX()) +
                 Eigen::Vector3d::UnitZ()).norm(), n);
  }
  const EulerAngles e = to_euler(from_euler(zyx, {0.7, kPi / 2, 0.2}), zyx);
  EXPECT_TRUE(e.gimbal_lock);
  EXPECT_NEAR(e.angles_rad[0], 0.5, kOneConversion);  // ψ − φ carried by yaw
  EXPECT_NEAR(e.angles_rad[1], kPi / 2, 1e-7);
  EXPECT_EQ(e.angles_rad[2], 0.0);
}

TEST(Euler, InvalidInputsArePreconditions) {
  const EulerSequence bad{{0, 0, 1}, true};
  expect_precondition_error(
      [&] { (void)from_euler(bad, Eigen::Vector3d::Zero()); }, "from_euler",
      "Euler sequence axes (0, 0, 1) are not three axes 0..2 without equal neighbours");
  expect_precondition_error(
      [&] { (void)to_euler(Eigen::Quaterniond::Identity(), bad); }, "to_euler",
      "Euler sequence axes (0, 0, 1) are not three axes 0..2 without equal neighbours");
  expect_precondition_error([&] { (void)to_euler(from_wxyz(2, 0, 0, 0), seq("ZYX")); }, "to_euler",
                            "unit_q = wxyz(2, 0, 0, 0) has norm 2");
  expect_precondition_error(
      [&] { (void)from_euler(seq("ZYX"), Eigen::Vector3d(std::nan(""), 0, 0)); }, "from_euler",
      "angles (nan, 0, 0) are not finite");
}

// ---- the IMU reading of the course -------------------------------------------------------------

TEST(ImuReading, EulerAnglesAxisAngleAndMatrix) {
  // sensor_msgs/Imu orientation in ROS order (x, y, z, w); its norm is 1 − 1.07e-8, inside the
  // conventions' bound, so it is normalised.
  const Eigen::Quaterniond raw =
      from_xyzw(-0.628151834011, 0.0210457909852, -0.0200814530253, -0.777546823025);
  const Eigen::Quaterniond q = normalized_within(raw, kUnitTolerance, {});
  // Expected values computed independently (plain Python: the matrix from q (0, e_i) q̄, the
  // angles from yaw = atan2(R10, R00), pitch = asin(−R20), roll = atan2(R21, R22)).
  const EulerAngles rpy = to_euler(q, seq("ZYX"));
  EXPECT_FALSE(rpy.gimbal_lock);
  EXPECT_NEAR(rpy.angles_rad[0], 0.004796716836277867, kRoundTrip);  // yaw   0.2748°
  EXPECT_NEAR(rpy.angles_rad[1], -0.0579890750001703, kRoundTrip);   // pitch −3.3225°
  EXPECT_NEAR(rpy.angles_rad[2], 1.3588958961345126, kRoundTrip);    // roll  77.8590°
  EXPECT_NEAR(deg(rpy.angles_rad[2]), 77.85899964615545, 1e-10);
  // The same turn as extrinsic xyz: (roll, pitch, yaw).
  const EulerAngles xyz = to_euler(q, seq("xyz"));
  EXPECT_NEAR((xyz.angles_rad - Eigen::Vector3d(rpy.angles_rad[2], rpy.angles_rad[1], rpy.angles_rad[0]))
                  .cwiseAbs().maxCoeff(), 0.0, kRoundTrip);
  // Axis–angle: w < 0, so the answer comes from −q: 77.93° about (0.99893, −0.03347, 0.03193).
  const AxisAngle aa = to_axis_angle(q);
  EXPECT_NEAR(aa.angle_rad, 1.36008233794703, kRoundTrip);
  EXPECT_NEAR(deg(aa.angle_rad), 77.92697775465055, 1e-10);
  EXPECT_NEAR((aa.unit_axis - Eigen::Vector3d(0.9989294404656274, -0.0334684372069098, 0.031934881899824914)).norm(),
              0.0, kRoundTrip);
  Eigen::Matrix3d expected;
  expected << 0.9983076198162532, -0.057668445645940855, -0.007499772902469261,  //
      0.004788635694242777, 0.21004400047370775, -0.9776802068330877,            //
      0.05795658016994507, 0.9759896865447824, 0.2099646793468427;
  EXPECT_NEAR((to_rotation_matrix(q) - expected).cwiseAbs().maxCoeff(), 0.0, kOneConversion);
  test::expect_same_rotation(from_rotation_matrix(expected), q, kRoundTrip);
}

// ---- angular distance -------------------------------------------------------------------------

TEST(AngularDistance, TreatsQAndMinusQAsEqualAndMatchesTheRelativeTurn) {
  Random random(kSeed);
  WorstCase worst("angular_distance(a, b) = angle of conj(a) b; symmetric", kRoundTrip);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond a = random.unit_quaternion(), b = random.unit_quaternion();
    const double d = angular_distance(a, b);
    EXPECT_GE(d, 0.0);
    EXPECT_LE(d, kPi);
    worst.check(std::abs(d - to_axis_angle(multiply(conjugate(a), b)).angle_rad), n);
    worst.check(std::abs(d - angular_distance(b, a)), n);
    worst.check(std::abs(d - angular_distance(a, scale(-1.0, b))), n);
    worst.check(angular_distance(a, scale(-1.0, a)), n);
    const Eigen::Quaterniond c = random.unit_quaternion();
    EXPECT_LE(angular_distance(a, c), d + angular_distance(b, c) + 1e-12);  // triangle inequality
  }
}

TEST(AngularDistance, AccurateForNearlyEqualAndNearlyOppositeRotations) {
  Random random(kSeed);
  // The turned quaternion is itself rounded to ~1e-16 absolute, so the distance is checked to an
  // absolute bound here (acos of the dot product would be off by ~1e-8), and relatively below
  // where the reference q is exactly the identity.
  WorstCase tiny("angular_distance(q, q turned by 1e-10..1e-3) (absolute)", kOneConversion);
  WorstCase opposite("angular_distance for turns within 1e-10..1e-3 of 180 degrees", kRoundTrip);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond a = random.unit_quaternion();
    const double small = std::pow(10.0, -random.uniform(3.0, 10.0));
    const Eigen::Quaterniond b = multiply(a, from_axis_angle(random.unit_vector(), small));
    tiny.check(std::abs(angular_distance(a, b) - small), n);
    const Eigen::Quaterniond c = multiply(a, from_axis_angle(random.unit_vector(), kPi - small));
    opposite.check(std::abs(angular_distance(a, c) - (kPi - small)), n);
  }
  WorstCase relative("angular_distance(1, turn by 1e-300..1e-3) (relative)", kOneConversion);
  for (int n = 0; n < kSamples; ++n) {
    const double small = std::pow(10.0, -random.uniform(3.0, 300.0));
    const double d = angular_distance(Eigen::Quaterniond::Identity(),
                                      from_axis_angle(random.unit_vector(), small));
    relative.check(std::abs(d - small) / small, n);
  }
  expect_precondition_error(
      [&] { (void)angular_distance(from_wxyz(2, 0, 0, 0), Eigen::Quaterniond::Identity()); },
      "angular_distance", "unit_a = wxyz(2, 0, 0, 0) has norm 2");
}

// ---- look-at ------------------------------------------------------------------------------------

TEST(LookAt, LooksAlongMinusZWithUpAsCloseAsPossible) {
  // From +Z towards the origin with +Y up: the camera's own frame, the identity.
  test::expect_same_rotation(look_at({0, 0, 5}, {0, 0, 0}, {0, 1, 0}), Eigen::Quaterniond::Identity(),
                             kOneConversion);
  Random random(kSeed);
  WorstCase worst("look_at: -Z towards target, +Y in the plane of up, +X = f x up", kRoundTrip);
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Vector3d eye = random.vector(10), target = random.vector(10), up = random.vector();
    if (!look_at_defined(eye, target, up)) continue;
    const Eigen::Quaterniond q = look_at(eye, target, up);
    const Eigen::Vector3d f = (target - eye).normalized();
    worst.check((rotate(q, -Eigen::Vector3d::UnitZ()) - f).norm(), n);
    const Eigen::Vector3d y = rotate(q, Eigen::Vector3d::UnitY());
    // +Y is the unit part of up orthogonal to f: up = (up·f) f + |…| y.
    const Eigen::Vector3d up_perp = up - up.dot(f) * f;
    worst.check((y - up_perp.normalized()).norm(), n);
  }
}

TEST(LookAt, UndefinedCasesArePreconditions) {
  EXPECT_FALSE(look_at_defined({1, 2, 3}, {1, 2, 3}, {0, 1, 0}));
  EXPECT_FALSE(look_at_defined({0, 0, 0}, {0, 5, 0}, {0, 1, 0}));
  EXPECT_FALSE(look_at_defined({0, 0, 0}, {0, 0, -1}, {0, 0, 0}));
  EXPECT_TRUE(look_at_defined({0, 0, 0}, {0, 0, -1}, {0, 1, 0}));
  try {
    look_at({0, 0, 0}, {0, -3, 0}, {0, 1, 0});
    FAIL() << "expected PreconditionError";
  } catch (const PreconditionError& e) {
    EXPECT_THAT(e.what(), HasSubstr("precondition of look_at failed: eye (0, 0, 0), target (0, -3, 0), up (0, 1, 0)"));
  }
}

TEST(AngularVelocity, OmegaAndIntegrateUndoEachOtherInBothFrames) {
  Random random(kSeed);
  constexpr double kTol = 1e-12;  // one log and one exp in double
  for (int n = 0; n < kSamples; ++n) {
    const Eigen::Quaterniond q0 = random.unit_quaternion(), q1 = random.unit_quaternion();
    const double dt = random.uniform(0.01, 2.0);
    const AngularVelocity w = angular_velocity_between(q0, q1, dt);
    test::expect_same_rotation(integrate_angular_velocity(q0, w.body, dt, RateFrame::body), q1, kTol);
    test::expect_same_rotation(integrate_angular_velocity(q0, w.world, dt, RateFrame::world), q1, kTol);
    // ω_world = q0 ω_body q̄0, and the shorter arc: |ω| dt <= π.
    EXPECT_LE((rotate(q0, w.body) - w.world).norm(), kTol * std::max(1.0, w.world.norm()));
    EXPECT_LE(w.body.norm() * dt, std::numbers::pi + kTol);
  }
}

TEST(AngularVelocity, AQuarterTurnAboutZInOneSecond) {
  const Eigen::Quaterniond quarter = from_axis_angle(Eigen::Vector3d::UnitZ(), std::numbers::pi / 2.0);
  const AngularVelocity w = angular_velocity_between(Eigen::Quaterniond::Identity(), quarter, 1.0);
  EXPECT_NEAR(w.body.z(), std::numbers::pi / 2.0, 1e-15);
  // −q1 is the same rotation: the same (shorter) arc.
  EXPECT_NEAR(angular_velocity_between(Eigen::Quaterniond::Identity(), scale(-1.0, quarter), 1.0).body.z(),
              std::numbers::pi / 2.0, 1e-15);
  expect_precondition_error([&] { (void)angular_velocity_between(quarter, quarter, 0.0); }, "angular_velocity_between",
                            "dt_s = 0 is not positive and finite");
}

}  // namespace
}  // namespace quatcam::math
