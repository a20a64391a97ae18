// Keyframe tracks (src/anim/track.h): position/scale, orientation and screw channels, checked
// against closed forms computed here (not by the code under test): polynomials, polylines,
// turns about one axis written as wxyz(cos(θ/2), 0, 0, sin(θ/2)), helices.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <functional>
#include <iostream>
#include <limits>
#include <numbers>
#include <source_location>
#include <string>
#include <vector>

#include "anim/track.h"
#include "base/error.h"
#include "math/interpolation.h"
#include "math/math_test_support.h"
#include "math/pose.h"
#include "math/quaternion.h"
#include "math/rotation.h"

namespace quatcam::anim {
namespace {

using math::test::expect_near_vector;
using math::test::expect_same_rotation;
using math::test::WorstCase;

constexpr double kPi = std::numbers::pi;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A few roundings of one interpolation of values of size ~1 in double.
constexpr double kRounding = 1e-14;
// Polynomials rebuilt from a handful of products and sums of values up to ~10.
constexpr double kPolynomial = 1e-12;
// One-sided second-order differences with step kStep: truncation ~ kStep² |f'''| / 3 (below
// 1e-7 even on the short, fast segments here, |f'''| up to ~1e3), rounding ~ 1e-16 · 10 / kStep
// = 1e-10.
constexpr double kStep = 1e-5;
constexpr double kDerivative = 1e-6;
// The promise for constant-speed paths: speed within 0.1 % of its mean.
constexpr double kSpeedTolerance = 1e-3;

double deg(double degrees) { return degrees * kPi / 180.0; }

/// The turn by angle_rad about +z, written out: wxyz(cos(θ/2), 0, 0, sin(θ/2)).
Eigen::Quaterniond about_z(double angle_rad) {
  return math::from_wxyz(std::cos(angle_rad / 2), 0.0, 0.0, std::sin(angle_rad / 2));
}
Eigen::Quaterniond about_y(double angle_rad) {
  return math::from_wxyz(std::cos(angle_rad / 2), 0.0, std::sin(angle_rad / 2), 0.0);
}
Eigen::Quaterniond about_x(double angle_rad) {
  return math::from_wxyz(std::cos(angle_rad / 2), std::sin(angle_rad / 2), 0.0, 0.0);
}

template <typename F>
void expect_precondition_error(F&& f, const std::string& function,
                               const std::vector<std::string>& details,
                               std::source_location where = std::source_location::current()) {
  const auto fail = [&](const std::string& message) {
    ADD_FAILURE_AT(where.file_name(), static_cast<int>(where.line())) << message;
  };
  try {
    f();
  } catch (const PreconditionError& e) {
    const std::string what = e.what();
    if (what.find("precondition of " + function + " failed") == std::string::npos) {
      fail(what + " does not name " + function);
    }
    for (const std::string& detail : details) {
      if (what.find(detail) == std::string::npos) fail(what + " lacks '" + detail + "'");
    }
    return;
  } catch (const std::exception& e) {
    fail(std::string("expected quatcam::PreconditionError, got: ") + e.what());
    return;
  }
  fail("expected quatcam::PreconditionError, nothing was thrown");
}

/// d/dt f at t from the right (+1) or the left (−1), second order: (±)(4 f(t ± h) − f(t ± 2h)
/// − 3 f(t)) / (2h).
Eigen::Vector3d one_sided_derivative(const std::function<Eigen::Vector3d(double)>& f, double t,
                                     int side) {
  const double h = side * kStep;
  return (4.0 * f(t + h) - f(t + 2.0 * h) - 3.0 * f(t)) / (2.0 * h);
}

/// Body-frame angular velocity (rad/s) of q(t) at t from one side: the derivative of the rotation
/// vector of conj(q(t)) q(t + s) at s = 0.
Eigen::Vector3d angular_velocity(const std::function<Eigen::Quaterniond(double)>& q, double t,
                                 int side) {
  const Eigen::Quaterniond q_bar = math::conjugate(q(t));
  return one_sided_derivative(
      [&](double s) { return math::to_rotation_vector(math::multiply(q_bar, q(s))); }, t, side);
}

// ---- easing ------------------------------------------------------------------------------------

TEST(Easing, CurvesMatchTheirFormulasAndAreExactAtTheEnds) {
  for (const Easing e : {Easing::none, Easing::in, Easing::out, Easing::in_out}) {
    EXPECT_EQ(ease(e, 0.0), 0.0);
    EXPECT_EQ(ease(e, 1.0), 1.0);
  }
  // Dyadic u: every value below is exactly representable, so EXPECT_EQ.
  EXPECT_EQ(ease(Easing::none, 0.25), 0.25);
  EXPECT_EQ(ease(Easing::in, 0.5), 0.25);  // u²
  EXPECT_EQ(ease(Easing::in, 0.25), 0.0625);
  EXPECT_EQ(ease(Easing::out, 0.5), 0.75);  // 1 − (1 − u)²
  EXPECT_EQ(ease(Easing::out, 0.25), 0.4375);
  EXPECT_EQ(ease(Easing::in_out, 0.5), 0.5);  // 3u² − 2u³
  EXPECT_EQ(ease(Easing::in_out, 0.25), 0.15625);
  EXPECT_EQ(ease(Easing::in_out, 0.75), 0.84375);
}

TEST(Easing, RejectsParameterOutsideTheUnitInterval) {
  expect_precondition_error([] { ease(Easing::in, -0.25); }, "ease", {"u = -0.25", "[0, 1]"});
  expect_precondition_error([] { ease(Easing::out, 1.5); }, "ease", {"u = 1.5"});
  expect_precondition_error([] { ease(Easing::none, kNan); }, "ease", {"u = nan"});
}

// ---- VectorTrack: linear, step, extrapolation, easing -----------------------------------------

std::vector<VectorKey> three_keys() {
  return {{0.0, {0, 0, 0}}, {1.0, {2, 4, -2}}, {3.0, {2, 0, 6}}};
}

TEST(VectorTrackLinear, PassesThroughKeysAndIsLinearBetweenThem) {
  const VectorTrack track(three_keys(), VectorInterpolation::linear);
  for (const VectorKey& key : track.keys()) EXPECT_EQ(track.at(key.t_s), key.value);
  expect_near_vector(track.at(0.25), {0.5, 1.0, -0.5}, kRounding);
  expect_near_vector(track.at(2.0), {2.0, 2.0, 2.0}, kRounding);  // halfway through [1, 3]
  expect_near_vector(track.at(2.5), {2.0, 1.0, 4.0}, kRounding);
}

TEST(VectorTrack, ClampsBeforeTheFirstAndAfterTheLastKey) {
  for (const auto interpolation :
       {VectorInterpolation::linear, VectorInterpolation::cubic, VectorInterpolation::step}) {
    const VectorTrack track(three_keys(), interpolation);
    EXPECT_EQ(track.at(-5.0), Eigen::Vector3d(0, 0, 0));
    EXPECT_EQ(track.at(-kInf), Eigen::Vector3d(0, 0, 0));
    EXPECT_EQ(track.at(3.0 + 1e-9), Eigen::Vector3d(2, 0, 6));
    EXPECT_EQ(track.at(kInf), Eigen::Vector3d(2, 0, 6));
  }
}

TEST(VectorTrack, OneKeyIsConstantAndHasNoLength) {
  for (const bool constant_speed : {false, true}) {
    const VectorTrack track({{2.0, {1, 2, 3}}}, VectorInterpolation::cubic, constant_speed);
    for (const double t : {-1.0, 2.0, 7.0}) EXPECT_EQ(track.at(t), Eigen::Vector3d(1, 2, 3));
    EXPECT_EQ(track.length(), 0.0);
  }
}

TEST(VectorTrackStep, HoldsTheEarlierKeyUntilTheNextKeysTime) {
  const VectorTrack track(three_keys(), VectorInterpolation::step);
  EXPECT_EQ(track.at(0.0), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(track.at(0.999), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(track.at(1.0), Eigen::Vector3d(2, 4, -2));
  EXPECT_EQ(track.at(2.999), Eigen::Vector3d(2, 4, -2));
  EXPECT_EQ(track.at(3.0), Eigen::Vector3d(2, 0, 6));
  // The sum of the jumps: |(2, 4, −2)| + |(0, −4, 8)| = √24 + √80.
  EXPECT_NEAR(track.length(), std::sqrt(24.0) + std::sqrt(80.0), kRounding);
}

TEST(VectorTrack, EasingShapesTheSegmentThatEndsAtTheEasedKey) {
  std::vector<VectorKey> keys = three_keys();
  keys[0].ease = Easing::out;  // no segment ends at the first key: no effect
  keys[2].ease = Easing::in;   // shapes [1, 3] only
  const VectorTrack track(keys, VectorInterpolation::linear);
  expect_near_vector(track.at(0.5), {1.0, 2.0, -1.0}, kRounding);  // [0, 1] stays linear
  // Halfway through [1, 3]: u = 0.5 eased in is 0.25 of the way from (2, 4, −2) to (2, 0, 6).
  expect_near_vector(track.at(2.0), {2.0, 3.0, 0.0}, kRounding);
  EXPECT_EQ(track.at(1.0), keys[1].value);  // exact at the segment's ends
  EXPECT_EQ(track.at(3.0), keys[2].value);
}

// ---- VectorTrack: cubic (Catmull-Rom in time) ----------------------------------------------

std::vector<VectorKey> uneven_curve_keys() {
  return {
      {0.0, {0, 0, 0}}, {0.2, {1, 2, 0}}, {2.5, {5, 3, 1}}, {3.0, {6, 0, 2}}, {6.0, {2, -3, 0}}};
}

TEST(VectorTrackCubic, PassesThroughEveryKeyExactly) {
  const VectorTrack track(uneven_curve_keys(), VectorInterpolation::cubic);
  for (const VectorKey& key : track.keys()) EXPECT_EQ(track.at(key.t_s), key.value);
}

TEST(VectorTrackCubic, ReproducesAQuadraticOnInnerSegmentsOfEvenlySpacedKeys) {
  // A cubic Hermite segment reproduces any cubic given its exact end derivatives. The central
  // difference (p(t+h) − p(t−h)) / 2h IS the derivative of a quadratic, but only when t is the
  // midpoint of its neighbours (even spacing), and the one-sided end tangents are not: so the
  // quadratic comes back exactly on the inner segments [1, 2] and [2, 3] of keys at 0, 1, 2, 3, 4.
  const auto p = [](double t) {
    return Eigen::Vector3d(t * t, 1.0 - 2.0 * t + 0.5 * t * t, 3.0 - t * t);
  };
  std::vector<VectorKey> keys;
  for (int i = 0; i <= 4; ++i) keys.push_back({double(i), p(double(i))});
  const VectorTrack track(keys, VectorInterpolation::cubic);
  for (double t = 1.0; t <= 3.0; t += 1.0 / 64) expect_near_vector(track.at(t), p(t), kPolynomial);
}

TEST(VectorTrackCubic, ReproducesAStraightLineTraversedUniformlyAtUnevenTimes) {
  // p(t) = a + b t: every chord slope, central or one-sided, is b, so each Hermite segment has
  // exact end derivatives and is the line itself, whatever the spacing.
  const Eigen::Vector3d a(1, -2, 0.5), b(0.3, 2, -1);
  std::vector<VectorKey> keys;
  for (const double t : {0.0, 0.3, 1.7, 2.0, 5.0}) keys.push_back({t, a + b * t});
  const VectorTrack track(keys, VectorInterpolation::cubic);
  for (double t = 0.0; t <= 5.0; t += 1.0 / 32)
    expect_near_vector(track.at(t), a + b * t, kPolynomial);
  EXPECT_NEAR(track.length(), 5.0 * b.norm(), kPolynomial);
}

TEST(VectorTrackCubic, TwoKeysGiveTheStraightSegment) {
  // Both one-sided tangents are the chord slope: the Hermite cubic is the line, uniformly.
  const VectorTrack track({{1.0, {0, 0, 0}}, {3.0, {4, -2, 2}}}, VectorInterpolation::cubic);
  expect_near_vector(track.at(1.5), {1, -0.5, 0.5}, kRounding);
  expect_near_vector(track.at(2.0), {2, -1, 1}, kRounding);
}

TEST(VectorTrackCubic, VelocityIsContinuousAtInnerKeysAndIsTheCentralChordSlope) {
  // Uneven times: at an inner key the velocity from both sides is (p_{i+1} − p_{i−1}) /
  // (t_{i+1} − t_{i−1}), the documented tangent, so the curve is C¹ there. For p = t² sampled at
  // 0, 1, 3 that slope at t = 1 is 9/3 = 3, not the quadratic's 2: why uneven keys do not
  // reproduce a quadratic.
  const std::vector<VectorKey> keys = uneven_curve_keys();
  const VectorTrack track(keys, VectorInterpolation::cubic);
  const auto f = [&](double t) { return track.at(t); };
  for (std::size_t i = 1; i + 1 < keys.size(); ++i) {
    const Eigen::Vector3d tangent =
        (keys[i + 1].value - keys[i - 1].value) / (keys[i + 1].t_s - keys[i - 1].t_s);
    expect_near_vector(one_sided_derivative(f, keys[i].t_s, -1), tangent, kDerivative);
    expect_near_vector(one_sided_derivative(f, keys[i].t_s, +1), tangent, kDerivative);
  }
  const VectorTrack square({{0.0, {0, 0, 0}}, {1.0, {1, 0, 0}}, {3.0, {9, 0, 0}}},
                           VectorInterpolation::cubic);
  const auto g = [&](double t) { return square.at(t); };
  expect_near_vector(one_sided_derivative(g, 1.0, -1), {3, 0, 0}, kDerivative);
  expect_near_vector(one_sided_derivative(g, 1.0, +1), {3, 0, 0}, kDerivative);
}

// ---- VectorTrack: length and constant speed --------------------------------------------------

std::vector<VectorKey> polyline_keys() {
  // Legs of 3, 4 and 12: length 19, at times that have nothing to do with the lengths.
  return {{0.0, {0, 0, 0}}, {5.0, {3, 0, 0}}, {6.0, {3, 4, 0}}, {10.0, {3, 4, 12}}};
}

TEST(VectorTrackLength, OfAPolylineIsTheSumOfItsLegs) {
  for (const bool constant_speed : {false, true}) {
    const VectorTrack track(polyline_keys(), VectorInterpolation::linear, constant_speed);
    EXPECT_NEAR(track.length(), 19.0, kRounding);
  }
}

TEST(VectorTrackConstantSpeed, TraversesAPolylineAtConstantSpeed) {
  const VectorTrack track(polyline_keys(), VectorInterpolation::linear, true);
  // 19 units in 10 s: 1.9 units/s whatever the key times. Corners at distances 3 and 7.
  expect_near_vector(track.at(10.0 * 3.0 / 19.0), {3, 0, 0}, kPolynomial);
  expect_near_vector(track.at(10.0 * 7.0 / 19.0), {3, 4, 0}, kPolynomial);
  expect_near_vector(track.at(5.0), {3, 4, 2.5}, kPolynomial);  // 9.5 along: 2.5 up the last leg
  expect_near_vector(track.at(1.0), {1.9, 0, 0}, kPolynomial);
  EXPECT_EQ(track.at(0.0), Eigen::Vector3d(0, 0, 0));
  EXPECT_EQ(track.at(10.0), Eigen::Vector3d(3, 4, 12));
  // Equal distances in equal times: at t the traveller is 1.9 t along the polyline, written out
  // leg by leg.
  const auto along = [](double d) -> Eigen::Vector3d {
    if (d <= 3.0) return {d, 0, 0};
    if (d <= 7.0) return {3, d - 3.0, 0};
    return {3, 4, d - 7.0};
  };
  for (int i = 0; i <= 100; ++i) {
    const double t = 0.1 * i;
    expect_near_vector(track.at(t), along(1.9 * t), kPolynomial);
  }
}

TEST(VectorTrackConstantSpeed, EasingReshapesOnlyTheEasedKeysShareOfThePath) {
  // Legs of 4 and 4 in 3 s: the first key's share is [0, 1.5] s, the second's [1.5, 3] s.
  std::vector<VectorKey> keys = {{0.0, {0, 0, 0}}, {1.0, {4, 0, 0}}, {3.0, {4, 4, 0}}};
  keys[2].ease = Easing::in;
  const VectorTrack track(keys, VectorInterpolation::linear, true);
  expect_near_vector(track.at(0.75), {2, 0, 0}, kPolynomial);  // uneased share: uniform
  expect_near_vector(track.at(1.5), {4, 0, 0}, kPolynomial);   // the share's boundary
  expect_near_vector(track.at(2.25), {4, 1, 0}, kPolynomial);  // v = 0.5 eased in: 0.25 of 4
}

TEST(VectorTrackConstantSpeed, CubicSpeedStaysWithinATenthOfAPercent) {
  const std::vector<VectorKey> keys = uneven_curve_keys();
  const VectorTrack raw(keys, VectorInterpolation::cubic);
  const VectorTrack track(keys, VectorInterpolation::cubic, true);
  const double t_first = keys.front().t_s, t_last = keys.back().t_s;
  const double mean_speed = track.length() / (t_last - t_first);
  EXPECT_NEAR(track.length(), raw.length(), kRounding);
  const auto speed = [](const VectorTrack& tr, double t) {
    constexpr double kDt = 1e-6;  // central difference; rounding ~1e-16 * 10 / 1e-6 = 1e-9
    return (tr.at(t + kDt) - tr.at(t - kDt)).norm() / (2.0 * kDt);
  };
  WorstCase worst("relative deviation of constant-speed cubic's speed from L/T", kSpeedTolerance);
  double raw_min = kInf, raw_max = 0.0;
  constexpr int kSamples = 20'000;
  for (int i = 1; i < kSamples; ++i) {
    const double t = t_first + (t_last - t_first) * i / kSamples;
    worst.check(std::abs(speed(track, t) / mean_speed - 1.0), i, "t = " + std::to_string(t));
    raw_min = std::min(raw_min, speed(raw, t));
    raw_max = std::max(raw_max, speed(raw, t));
  }
  // The raw curve's own speed varies by far more, so the re-timing is what keeps it constant.
  EXPECT_GT(raw_max / raw_min, 3.0);
}

TEST(VectorTrackConstantSpeed, QuarterCircleHasLengthPiROverTwoAndEqualAnglesInEqualTimes) {
  // 17 keys on a quarter circle of radius 2 at even times. The Catmull-Rom curve is close to the
  // circle but not on it: on the inner segments its radius is within 1e-5 of 2 (measured 2.2e-6);
  // the two end segments, with one-sided tangents, sag inside by up to 1e-3 (measured 7.2e-4),
  // which shortens the length by up to 1e-4 (measured 3.1e-5) and shifts the angle reached at
  // equal times by up to 1e-4 rad (measured 2.1e-5).
  constexpr double kRadius = 2.0;
  constexpr double kInnerSegments = 1e-5;
  constexpr double kEndSegments = 1e-3;
  constexpr double kLengthAndAngle = 1e-4;
  std::vector<VectorKey> keys;
  for (int k = 0; k <= 16; ++k) {
    const double angle = kPi / 2 * k / 16;
    keys.push_back({0.25 * k, {kRadius * std::cos(angle), kRadius * std::sin(angle), 0.0}});
  }
  const VectorTrack raw(keys, VectorInterpolation::cubic);
  for (int i = 0; i <= 400; ++i) {
    const double t = 4.0 * i / 400;
    const bool inner = t >= 0.25 && t <= 3.75;
    EXPECT_NEAR(raw.at(t).norm() / kRadius, 1.0, inner ? kInnerSegments : kEndSegments)
        << "t = " << t;
  }
  const VectorTrack track(keys, VectorInterpolation::cubic, true);
  EXPECT_NEAR(track.length() / (kPi * kRadius / 2), 1.0, kLengthAndAngle);
  for (int i = 0; i <= 40; ++i) {
    const Eigen::Vector3d p = track.at(4.0 * i / 40);
    EXPECT_NEAR(std::atan2(p.y(), p.x()), kPi / 2 * i / 40, kLengthAndAngle) << "i = " << i;
  }
}

// ---- RotationTrack: slerp, nlerp, step ----------------------------------------------------

std::vector<RotationKey> quarter_turn_keys() {
  return {{0.0, Eigen::Quaterniond::Identity()}, {2.0, about_z(deg(90))}};
}

TEST(RotationTrackSlerp, IsTheKeyAtKeyTimesAndTurnsUniformlyBetween) {
  const RotationTrack track(quarter_turn_keys(), OrientationInterpolation::slerp);
  EXPECT_EQ(track.at(0.0).coeffs(), Eigen::Quaterniond::Identity().coeffs());
  expect_same_rotation(track.at(2.0), about_z(deg(90)), 0.0);
  expect_same_rotation(track.at(1.0), about_z(deg(45)), kRounding);  // the midpoint: 45° about z
  expect_same_rotation(track.at(0.5), about_z(deg(22.5)), kRounding);
  expect_same_rotation(track.at(-1.0), Eigen::Quaterniond::Identity(), 0.0);  // clamped
  expect_same_rotation(track.at(kInf), about_z(deg(90)), 0.0);
}

TEST(RotationTrackSlerp, TakesTheShorterArcAcrossASignFlipOfTheKeys) {
  // 30° then −(90° about z), the same rotation as +90°: the turn is 60°, never the 300° the
  // negated key would suggest; also with the first key negated.
  for (const double first_sign : {1.0, -1.0}) {
    const RotationTrack track({{0.0, math::scale(first_sign, about_z(deg(30)))},
                               {1.0, math::scale(-1.0, about_z(deg(90)))}},
                              OrientationInterpolation::slerp);
    expect_same_rotation(track.at(0.5), about_z(deg(60)), kRounding);
    expect_same_rotation(track.at(0.25), about_z(deg(45)), kRounding);
  }
}

TEST(RotationTrackSlerp, GoesTheLongWayWhenTheKeyAsks) {
  // 0 → 90° about z the long way is 0 → −270°: the midpoint is −135° = 225° about z, the quarter
  // point −67.5°. Whatever the sign the key is given with.
  for (const double sign : {1.0, -1.0}) {
    std::vector<RotationKey> keys = quarter_turn_keys();
    keys[1].value = math::scale(sign, keys[1].value);
    keys[1].long_way = true;
    const RotationTrack track(keys, OrientationInterpolation::slerp);
    expect_same_rotation(track.at(1.0), about_z(deg(225)), kRounding);
    expect_same_rotation(track.at(0.5), about_z(deg(-67.5)), kRounding);
    expect_same_rotation(track.at(2.0), about_z(deg(90)), 0.0);
  }
}

TEST(RotationTrackSlerp, EasingShapesTheSegmentEndingAtTheEasedKey) {
  std::vector<RotationKey> keys = quarter_turn_keys();
  keys[1].ease = Easing::in_out;
  const RotationTrack track(keys, OrientationInterpolation::slerp);
  expect_same_rotation(track.at(0.5), about_z(deg(90 * 0.15625)), kRounding);  // in_out(¼)
  expect_same_rotation(track.at(1.0), about_z(deg(45)), kRounding);            // in_out(½) = ½
}

TEST(RotationTrackNlerp, FollowsTheArcAtTheSpeedOfTheNormalisedChord) {
  // nlerp at u of 0 → θ about z: the chord point (1 − u) (1, 0) + u (cos θ/2, sin θ/2) in the
  // (w, z) plane, i.e. the turn 2 atan2(u sin(θ/2), 1 − u + u cos(θ/2)).
  const RotationTrack track(quarter_turn_keys(), OrientationInterpolation::nlerp);
  const double half = deg(45);
  expect_same_rotation(track.at(0.5),
                       about_z(2 * std::atan2(0.25 * std::sin(half), 0.75 + 0.25 * std::cos(half))),
                       kRounding);
  expect_same_rotation(track.at(1.0), about_z(deg(45)), kRounding);  // symmetric: as slerp
}

TEST(RotationTrackStep, HoldsTheEarlierKeyUntilTheNextKeysTime) {
  const RotationTrack track(quarter_turn_keys(), OrientationInterpolation::step);
  EXPECT_EQ(track.at(1.999).coeffs(), Eigen::Quaterniond::Identity().coeffs());
  EXPECT_EQ(track.at(2.0).coeffs(), about_z(deg(90)).coeffs());
}

// ---- RotationTrack: squad --------------------------------------------------------------------

/// Seeded keys with turns of up to ~2 rad between neighbours, on random axes, with random signs
/// (so the track must align hemispheres itself).
std::vector<Eigen::Quaterniond> random_key_chain(std::uint64_t seed, int count) {
  math::test::Random random(seed);
  std::vector<Eigen::Quaterniond> keys = {random.unit_quaternion()};
  for (int i = 1; i < count; ++i) {
    const Eigen::Quaterniond step = math::from_rotation_vector(random.vector(1.2));
    keys.push_back(math::normalized(math::multiply(keys.back(), step)));
  }
  for (auto& key : keys) {
    if (random.uniform() < 0.5) key = math::scale(-1.0, key);
  }
  return keys;
}

std::vector<RotationKey> rotation_keys(const std::vector<Eigen::Quaterniond>& values,
                                       const std::vector<double>& times) {
  std::vector<RotationKey> keys;
  for (std::size_t i = 0; i < values.size(); ++i) keys.push_back({times[i], values[i]});
  return keys;
}

const std::vector<double> kEvenTimes = {0.0, 1.0, 2.0, 3.0, 4.0, 5.0};
const std::vector<double> kUnevenTimes = {0.0, 0.4, 2.0, 2.3, 4.5, 5.0};

TEST(RotationTrackSquad, PassesThroughEveryKey) {
  const auto values = random_key_chain(math::test::kSeed, 6);
  const RotationTrack track(rotation_keys(values, kUnevenTimes), OrientationInterpolation::squad);
  for (std::size_t i = 0; i < values.size(); ++i) {
    expect_same_rotation(track.at(kUnevenTimes[i]), values[i], 0.0);
  }
}

TEST(RotationTrackSquad, AngularVelocityIsContinuousAtInnerKeysForEvenAndUnevenSpacing) {
  // From both sides of each inner key the angular velocity (body frame) is the documented
  // Catmull-Rom tangent 2 (log(k̄_i k_{i+1}) − log(k̄_i k_{i−1})) / (t_{i+1} − t_{i−1}).
  WorstCase jump("squad: |ω(t_i−) − ω(t_i+)| in rad/s at inner keys", kDerivative);
  WorstCase off_tangent("squad: |ω(t_i) − Catmull-Rom tangent| in rad/s", kDerivative);
  for (std::uint64_t seed = math::test::kSeed; seed < math::test::kSeed + 20; ++seed) {
    const auto values = random_key_chain(seed, 6);
    const std::vector<Eigen::Quaterniond> aligned = math::align_hemispheres(values);
    for (const auto* times : {&kEvenTimes, &kUnevenTimes}) {
      const RotationTrack track(rotation_keys(values, *times), OrientationInterpolation::squad);
      const auto q = [&](double t) { return track.at(t); };
      for (std::size_t i = 1; i + 1 < values.size(); ++i) {
        const Eigen::Quaterniond k_bar = math::conjugate(aligned[i]);
        const Eigen::Vector3d a = math::log(math::multiply(k_bar, aligned[i + 1])).vec();
        const Eigen::Vector3d b = math::log(math::multiply(k_bar, aligned[i - 1])).vec();
        const Eigen::Vector3d expected = 2.0 * (a - b) / ((*times)[i + 1] - (*times)[i - 1]);
        const double t = (*times)[i];
        SCOPED_TRACE("seed " + std::to_string(seed) + ", key " + std::to_string(i) +
                     (times == &kEvenTimes ? ", even" : ", uneven"));
        const Eigen::Vector3d before = angular_velocity(q, t, -1);
        const Eigen::Vector3d after = angular_velocity(q, t, +1);
        jump.check((before - after).norm(), int(i));
        off_tangent.check((after - expected).norm(), int(i));
      }
    }
  }
}

TEST(RotationTrackSquad, ShoemakesUnadjustedPointsWouldJumpAtUnevenKeys) {
  // The check above has teeth: math's plain squad_control_points, one s_i per key, on the same
  // uneven times breaks the angular velocity at the inner keys by far more than kDerivative.
  const auto values = random_key_chain(math::test::kSeed, 6);
  const std::vector<Eigen::Quaterniond> aligned = math::align_hemispheres(values);
  const std::vector<Eigen::Quaterniond> s = math::squad_control_points(aligned);
  const auto plain = [&](double t) {
    std::size_t i = 0;
    while (i + 2 < kUnevenTimes.size() && t >= kUnevenTimes[i + 1]) ++i;
    const double u = (t - kUnevenTimes[i]) / (kUnevenTimes[i + 1] - kUnevenTimes[i]);
    return math::squad(aligned[i], s[i], s[i + 1], aligned[i + 1], u);
  };
  double largest_jump = 0.0;
  for (std::size_t i = 1; i + 1 < values.size(); ++i) {
    const double t = kUnevenTimes[i];
    largest_jump = std::max(
        largest_jump, (angular_velocity(plain, t, -1) - angular_velocity(plain, t, +1)).norm());
  }
  EXPECT_GT(largest_jump, 0.1) << "largest jump " << largest_jump << " rad/s";
  std::cout << "[  INFO    ] plain Shoemake squad at uneven keys: angular velocity jumps by up to "
            << largest_jump << " rad/s\n";
}

TEST(RotationTrackSquad, TwoKeysTurnLikeSlerp) {
  // Ends have s = k, so squad(k0, k0, k1, k1, u) = slerp(k0, k1, u): uniform turning.
  const RotationTrack track({{1.0, Eigen::Quaterniond::Identity()}, {3.0, about_z(deg(120))}},
                            OrientationInterpolation::squad);
  for (int i = 0; i <= 8; ++i) {
    expect_same_rotation(track.at(1.0 + 2.0 * i / 8), about_z(deg(120.0 * i / 8)), kRounding);
  }
}

TEST(RotationTrackSquad, IgnoresTheSignsOfTheKeys) {
  // The same rotations with other signs give the same motion (shorter arcs along the chain).
  const auto values = random_key_chain(math::test::kSeed + 1, 6);
  std::vector<Eigen::Quaterniond> flipped = values;
  for (std::size_t i = 1; i < flipped.size(); i += 2) flipped[i] = math::scale(-1.0, flipped[i]);
  const RotationTrack a(rotation_keys(values, kUnevenTimes), OrientationInterpolation::squad);
  const RotationTrack b(rotation_keys(flipped, kUnevenTimes), OrientationInterpolation::squad);
  for (double t = 0.0; t <= 5.0; t += 0.05) expect_same_rotation(a.at(t), b.at(t), kRounding);
}

// ---- RotationTrack: componentwise and euler (teaching modes) ------------------------------

TEST(RotationTrackComponentwise, DiffersFromSlerpMidSegmentForALargeTurnAndStaysUnit) {
  // 0 → 160° about z at u = ¼: the normalised chord point turns 2 atan2(¼ sin 80°, ¾ + ¼ cos 80°)
  // ≈ 34.5°, where slerp turns 40°.
  const std::vector<RotationKey> keys = {{0.0, Eigen::Quaterniond::Identity()},
                                         {1.0, about_z(deg(160))}};
  const RotationTrack track(keys, OrientationInterpolation::componentwise);
  const RotationTrack slerp(keys, OrientationInterpolation::slerp);
  const double expected = 2 * std::atan2(0.25 * std::sin(deg(80)), 0.75 + 0.25 * std::cos(deg(80)));
  expect_same_rotation(track.at(0.25), about_z(expected), kRounding);
  EXPECT_GT(math::angular_distance(track.at(0.25), slerp.at(0.25)), deg(5));
  for (double t = 0.0; t <= 1.0; t += 1.0 / 64)
    EXPECT_NEAR(math::norm(track.at(t)), 1.0, kRounding);
}

TEST(RotationTrackComponentwise, FollowsTheKeysSignsTheLongWay) {
  // The artefact the mode is there to show: identity then −(90° about z) makes the parts pass
  // through (1 − u)(1, 0) − u (cos 45°, sin 45°), the long way: 225° about z at the midpoint,
  // where slerp is at 45°.
  const std::vector<RotationKey> keys = {{0.0, Eigen::Quaterniond::Identity()},
                                         {1.0, math::scale(-1.0, about_z(deg(90)))}};
  expect_same_rotation(RotationTrack(keys, OrientationInterpolation::componentwise).at(0.5),
                       about_z(deg(225)), kRounding);
  expect_same_rotation(RotationTrack(keys, OrientationInterpolation::slerp).at(0.5),
                       about_z(deg(45)), kRounding);
}

TEST(RotationTrackEuler, YawFromZeroToNinetyIsFortyFiveAtHalfTime) {
  const auto zyx = math::parse_euler_sequence("ZYX");
  ASSERT_TRUE(zyx);
  const RotationTrack track(quarter_turn_keys(), OrientationInterpolation::euler, zyx);
  expect_same_rotation(track.at(1.0), about_z(deg(45)), kRounding);
  expect_same_rotation(track.at(2.0), about_z(deg(90)), 0.0);
}

TEST(RotationTrackEuler, IsLinearInEachAngleOfTheOrder) {
  // Intrinsic ZYX (yaw, pitch, roll) = q_z(yaw) q_y(pitch) q_x(roll): from (0, 0, 0) to
  // (90°, 60°, −30°) the midpoint is q_z(45°) q_y(30°) q_x(−15°), not slerp's midpoint.
  const auto zyx = math::parse_euler_sequence("ZYX");
  ASSERT_TRUE(zyx);
  const Eigen::Quaterniond end = about_z(deg(90)) * about_y(deg(60)) * about_x(deg(-30));
  const std::vector<RotationKey> keys = {{0.0, Eigen::Quaterniond::Identity()}, {1.0, end}};
  const RotationTrack track(keys, OrientationInterpolation::euler, zyx);
  const Eigen::Quaterniond expected = about_z(deg(45)) * about_y(deg(30)) * about_x(deg(-15));
  expect_same_rotation(track.at(0.5), expected, kRounding);
  const RotationTrack slerp(keys, OrientationInterpolation::slerp);
  EXPECT_GT(math::angular_distance(track.at(0.5), slerp.at(0.5)), deg(1));
}

TEST(RotationTrackEuler, UnwrapsEachAngleToTakeTheShortWay) {
  // Yaw 170° then −170°: the short way passes 180°, not 0°.
  const auto zyx = math::parse_euler_sequence("ZYX");
  ASSERT_TRUE(zyx);
  const RotationTrack track({{0.0, about_z(deg(170))}, {1.0, about_z(deg(-170))}},
                            OrientationInterpolation::euler, zyx);
  expect_same_rotation(track.at(0.5), about_z(deg(180)), kRounding);
  expect_same_rotation(track.at(0.25), about_z(deg(175)), kRounding);
}

// ---- ScrewTrack ----------------------------------------------------------------------------

TEST(ScrewTrack, TurningWhileTravellingAlongTheAxisIsAHelix) {
  // 90° about z with a slide of 2 along z: at u the pose turns 90u° and rises 2u; a body point
  // (1, 0.5, 0) stays at distance √1.25 from the z axis on the helix of that turn and rise.
  const math::Pose start;
  const math::Pose end{about_z(deg(90)), {0, 0, 2}};
  const ScrewTrack track({{0.0, start}, {1.0, end}});
  const math::Pose mid = track.at(0.5);
  expect_same_rotation(mid.rotation, about_z(deg(45)), kRounding);
  expect_near_vector(mid.translation, {0, 0, 1}, kRounding);
  const Eigen::Vector3d body(1.0, 0.5, 0.0);
  const double phase = std::atan2(0.5, 1.0), radius = std::sqrt(1.25);
  for (int i = 0; i <= 16; ++i) {
    const double u = i / 16.0;
    const Eigen::Vector3d p = track.at(u) * body;
    EXPECT_NEAR(std::hypot(p.x(), p.y()), radius, kRounding) << "u = " << u;
    const double angle = phase + deg(90) * u;
    expect_near_vector(p, {radius * std::cos(angle), radius * std::sin(angle), 2.0 * u}, kRounding);
  }
}

TEST(ScrewTrack, BodyCirclesAnAxisThatMissesTheOrigin) {
  // The screw axis through c = (1, 0, 0) along z: the key is c − R c + (0, 0, 2) = (1, −1, 2).
  // The body origin then moves on p(u) = c + R(90u°)(−c) + (0, 0, 2u), radius 1 about the axis.
  const Eigen::Vector3d c(1, 0, 0);
  const math::Pose end{about_z(deg(90)), {1, -1, 2}};
  const ScrewTrack track({{0.0, math::Pose{}}, {2.0, end}});
  for (int i = 0; i <= 16; ++i) {
    const double u = i / 16.0, angle = deg(90) * u;
    const math::Pose pose = track.at(2.0 * u);
    expect_same_rotation(pose.rotation, about_z(angle), kRounding);
    const Eigen::Vector3d expected =
        c + Eigen::Vector3d(-std::cos(angle), -std::sin(angle), 2.0 * u);
    expect_near_vector(pose.translation, expected, kRounding);
    EXPECT_NEAR(std::hypot(pose.translation.x() - 1.0, pose.translation.y()), 1.0, kRounding);
  }
}

TEST(ScrewTrack, EasesAndClampsAndIsTheKeyAtKeyTimes) {
  const math::Pose end{about_z(deg(90)), {0, 0, 2}};
  const ScrewTrack track({{0.0, math::Pose{}}, {1.0, end, Easing::in}});
  const math::Pose eased = track.at(0.5);  // u = ¼
  expect_same_rotation(eased.rotation, about_z(deg(22.5)), kRounding);
  expect_near_vector(eased.translation, {0, 0, 0.5}, kRounding);
  EXPECT_EQ(track.at(1.0).translation, end.translation);
  EXPECT_EQ(track.at(5.0).rotation.coeffs(), end.rotation.coeffs());
  EXPECT_EQ(track.at(-5.0).translation, Eigen::Vector3d::Zero());
}

// ---- preconditions ---------------------------------------------------------------------------

TEST(TrackPreconditions, KeyTimesMustBeSortedDistinctAndFinite) {
  const auto vector_keys = [](double t0, double t1) {
    return std::vector<VectorKey>{{t0, {0, 0, 0}}, {t1, {1, 0, 0}}};
  };
  expect_precondition_error([&] { VectorTrack({}, VectorInterpolation::linear); }, "VectorTrack",
                            {"no keys"});
  expect_precondition_error([&] { VectorTrack(vector_keys(1.0, 0.5), VectorInterpolation::cubic); },
                            "VectorTrack",
                            {"keys out of order", "keys[1].t_s = 0.5", "keys[0].t_s = 1"});
  expect_precondition_error(
      [&] { VectorTrack(vector_keys(1.0, 1.0), VectorInterpolation::linear); }, "VectorTrack",
      {"duplicate key time", "keys[1].t_s = 1"});
  expect_precondition_error(
      [&] { VectorTrack(vector_keys(0.0, kNan), VectorInterpolation::linear); }, "VectorTrack",
      {"keys[1].t_s = nan", "not finite"});
  expect_precondition_error([] { RotationTrack({}, OrientationInterpolation::slerp); },
                            "RotationTrack", {"no keys"});
  expect_precondition_error(
      [] {
        RotationTrack(
            {{2.0, Eigen::Quaterniond::Identity()}, {2.0, Eigen::Quaterniond::Identity()}},
            OrientationInterpolation::squad);
      },
      "RotationTrack", {"duplicate key time", "keys[1].t_s = 2"});
  expect_precondition_error([] { ScrewTrack({}); }, "ScrewTrack", {"no keys"});
  expect_precondition_error(
      [] {
        ScrewTrack({{1.0, math::Pose{}}, {0.0, math::Pose{}}});
      },
      "ScrewTrack", {"keys out of order", "keys[1].t_s = 0"});
}

TEST(TrackPreconditions, ValuesMustBeFiniteAndRotationsUnit) {
  expect_precondition_error(
      [] {
        VectorTrack({{0.0, {0, kInf, 0}}}, VectorInterpolation::linear);
      },
      "VectorTrack", {"keys[0].value = (0, inf, 0)", "not finite"});
  expect_precondition_error(
      [] {
        RotationTrack(
            {{0.0, Eigen::Quaterniond::Identity()}, {1.0, math::from_wxyz(1, 0, 0, 0.01)}},
            OrientationInterpolation::slerp);
      },
      "RotationTrack", {"keys[1].value = wxyz(1, 0, 0, 0.01)", "has norm"});
  expect_precondition_error(
      [] {
        ScrewTrack({{0.0, math::Pose{math::from_wxyz(2, 0, 0, 0), {0, 0, 0}}}});
      },
      "ScrewTrack", {"keys[0].pose.rotation = wxyz(2, 0, 0, 0)", "has norm"});
  expect_precondition_error(
      [] {
        ScrewTrack({{0.0, math::Pose{Eigen::Quaterniond::Identity(), {kNan, 0, 0}}}});
      },
      "ScrewTrack", {"keys[0].pose.translation = (nan, 0, 0)"});
}

TEST(TrackPreconditions, InterpolationOptionsMustMakeSense) {
  expect_precondition_error(
      [] { RotationTrack(quarter_turn_keys(), OrientationInterpolation::euler); }, "RotationTrack",
      {"euler interpolation without an euler_order"});
  expect_precondition_error(
      [] {
        RotationTrack(quarter_turn_keys(), OrientationInterpolation::euler,
                      math::EulerSequence{{2, 2, 0}, true});
      },
      "RotationTrack", {"euler_order axes (2, 2, 0)"});
  expect_precondition_error([] { VectorTrack(three_keys(), VectorInterpolation::step, true); },
                            "VectorTrack", {"constant_speed with step"});
  for (const auto interpolation :
       {OrientationInterpolation::step, OrientationInterpolation::componentwise}) {
    std::vector<RotationKey> keys = quarter_turn_keys();
    keys[1].long_way = true;
    expect_precondition_error([&] { RotationTrack(keys, interpolation); }, "RotationTrack",
                              {"keys[1].long_way is set", "no choice of arc"});
  }
  expect_precondition_error(
      [] {
        RotationTrack(
            {{0.0, about_z(deg(30))}, {1.0, math::scale(-1.0, about_z(deg(30))), {}, true}},
            OrientationInterpolation::slerp);
      },
      "RotationTrack", {"keys[1].long_way", "the same rotation"});
  expect_precondition_error(
      [] {
        RotationTrack({{0.0, about_z(deg(30))}, {1.0, math::scale(-1.0, about_z(deg(30)))}},
                      OrientationInterpolation::componentwise);
      },
      "RotationTrack", {"componentwise from keys[0]", "no direction to normalise"});
}

TEST(TrackPreconditions, TimeMustNotBeNaN) {
  expect_precondition_error([] { VectorTrack(three_keys(), VectorInterpolation::linear).at(kNan); },
                            "VectorTrack::at", {"t_s is NaN"});
  expect_precondition_error(
      [] { RotationTrack(quarter_turn_keys(), OrientationInterpolation::slerp).at(kNan); },
      "RotationTrack::at", {"t_s is NaN"});
  expect_precondition_error(
      [] {
        ScrewTrack({{0.0, math::Pose{}}}).at(kNan);
      },
      "ScrewTrack::at", {"t_s is NaN"});
}

}  // namespace
}  // namespace quatcam::anim
