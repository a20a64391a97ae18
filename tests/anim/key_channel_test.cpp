// Key channels as model files store them (src/anim/key_channel.h): anim::sample's glTF rules
// (STEP, LINEAR lerp / slerp, CUBICSPLINE Hermite, rotations normalised) against closed forms
// computed here: cubic polynomials, turns about one axis written as wxyz(cos(θ/2), 0, 0, sin(θ/2)).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <numbers>
#include <source_location>
#include <string>
#include <vector>

#include "anim/key_channel.h"
#include "base/error.h"
#include "math/math_test_support.h"
#include "math/quaternion.h"
#include "support/expect_error.h"

namespace quatcam::anim {
namespace {

using math::test::expect_near_vector;
using math::test::expect_same_rotation;
using quatcam::test::expect_precondition_error;

constexpr double kPi = std::numbers::pi;
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

// A few roundings of one interpolation of values of size ~1 in double.
constexpr double kRounding = 1e-14;
// A cubic rebuilt by the Hermite basis from values and slopes up to ~30: a handful of products
// and sums, each rounded at 1e-16 relative.
constexpr double kPolynomial = 1e-12;

double deg(double degrees) { return degrees * kPi / 180.0; }

/// The turn by angle_rad about +z, written out: wxyz(cos(θ/2), 0, 0, sin(θ/2)).
Eigen::Quaterniond about_z(double angle_rad) {
  return math::from_wxyz(std::cos(angle_rad / 2), 0.0, 0.0, std::sin(angle_rad / 2));
}

/// Three keys at uneven times 0, 1 and 3 s.
KeyChannel<Eigen::Vector3d> vector_channel(KeyInterpolation interpolation) {
  KeyChannel<Eigen::Vector3d> channel;
  channel.interpolation = interpolation;
  channel.times_s = {0.0, 1.0, 3.0};
  channel.values = {{0.0, 0.0, 0.0}, {4.0, 8.0, -4.0}, {6.0, 0.0, -4.0}};
  return channel;
}

/// p(t) = (t³ − 2t, t² + 1, 5 − 3t) and its slope p'(t) = (3t² − 2, 2t, −3), both written out.
Eigen::Vector3d cubic(double t) { return {t * t * t - 2.0 * t, t * t + 1.0, 5.0 - 3.0 * t}; }
Eigen::Vector3d cubic_slope(double t) { return {3.0 * t * t - 2.0, 2.0 * t, -3.0}; }

/// The cubic keyed at `times` with its own slopes as both tangents (units per second).
KeyChannel<Eigen::Vector3d> cubic_channel(const std::vector<double>& times) {
  KeyChannel<Eigen::Vector3d> channel;
  channel.interpolation = KeyInterpolation::cubic_spline;
  channel.times_s = times;
  for (double t : times) {
    channel.values.push_back(cubic(t));
    channel.in_tangents.push_back(cubic_slope(t));
    channel.out_tangents.push_back(cubic_slope(t));
  }
  return channel;
}

/// Turns about +z by the given angles at 0, 1 and 3 s.
KeyChannel<Eigen::Quaterniond> turn_channel(KeyInterpolation interpolation,
                                            const std::vector<double>& angles_rad) {
  KeyChannel<Eigen::Quaterniond> channel;
  channel.interpolation = interpolation;
  channel.times_s = {0.0, 1.0, 3.0};
  for (double angle : angles_rad) channel.values.push_back(about_z(angle));
  return channel;
}

TEST(KeyChannel, NamesItsInterpolations) {
  EXPECT_EQ(to_string(KeyInterpolation::step), "step");
  EXPECT_EQ(to_string(KeyInterpolation::linear), "linear");
  EXPECT_EQ(to_string(KeyInterpolation::cubic_spline), "cubic_spline");
}

TEST(KeyChannel, StepHoldsTheKeyAtOrBeforeT) {
  const auto channel = vector_channel(KeyInterpolation::step);
  EXPECT_EQ(sample(channel, 0.5), channel.values[0]);
  EXPECT_EQ(sample(channel, 1.0), channel.values[1]);  // a key's time belongs to its own segment
  EXPECT_EQ(sample(channel, 2.999), channel.values[1]);
  const auto turns = turn_channel(KeyInterpolation::step, {0.0, deg(90), deg(200)});
  EXPECT_EQ(sample(turns, 0.999).coeffs(), turns.values[0].coeffs());
  EXPECT_EQ(sample(turns, 1.5).coeffs(), turns.values[1].coeffs());
}

TEST(KeyChannel, LinearLerpsVectorsOnUnevenSegments) {
  const auto channel = vector_channel(KeyInterpolation::linear);
  // Exactly representable: s = 0.25 on [0, 1], s = 0.5 on [1, 3].
  EXPECT_EQ(sample(channel, 0.25), Eigen::Vector3d(1.0, 2.0, -1.0));
  EXPECT_EQ(sample(channel, 2.0), Eigen::Vector3d(5.0, 4.0, -4.0));
  for (int i = 1; i < 100; ++i) {
    const double t = 1.0 + 2.0 * i / 100.0;
    const double s = (t - 1.0) / 2.0;
    expect_near_vector(sample(channel, t), Eigen::Vector3d(4.0 + 2.0 * s, 8.0 - 8.0 * s, -4.0),
                       kRounding);
  }
}

TEST(KeyChannel, LinearSlerpsRotationsAlongTheShorterArc) {
  // 0° -> 90° -> 300°: the second segment turns by -150° (the shorter arc), not +210°.
  const auto channel = turn_channel(KeyInterpolation::linear, {0.0, deg(90), deg(300)});
  for (int i = 0; i <= 100; ++i) {
    const double t = 3.0 * i / 100.0;
    const double angle = t <= 1.0 ? deg(90) * t : deg(90) - deg(150) * (t - 1.0) / 2.0;
    expect_same_rotation(sample(channel, t), about_z(angle), kRounding);
  }
}

TEST(KeyChannel, CubicReproducesACubicFromItsSlopes) {
  // Hermite interpolation is exact for a cubic given its values and slopes, on any segment length.
  const auto channel = cubic_channel({-1.0, 0.5, 1.0, 3.0});
  for (int i = 0; i <= 400; ++i) {
    const double t = -1.0 + 4.0 * i / 400.0;
    expect_near_vector(sample(channel, t), cubic(t), kPolynomial);
  }
}

TEST(KeyChannel, CubicScalesTheTangentsByTheSegmentsDuration) {
  // One segment of 2 s from 0 to 1 with both tangents 0.5 / s: m = 1 in the basis, so
  // p(s) = (s³ - 2s² + s) + (-2s³ + 3s²) + (s³ - s²) = s, a straight line at s = t / 2.
  KeyChannel<Eigen::Vector3d> channel;
  channel.interpolation = KeyInterpolation::cubic_spline;
  channel.times_s = {0.0, 2.0};
  channel.values = {Eigen::Vector3d::Zero(), Eigen::Vector3d::Ones()};
  channel.in_tangents = {Eigen::Vector3d::Constant(0.5), Eigen::Vector3d::Constant(0.5)};
  channel.out_tangents = channel.in_tangents;
  for (double t : {0.25, 0.5, 1.0, 1.5, 1.75}) {
    expect_near_vector(sample(channel, t), Eigen::Vector3d::Constant(t / 2.0), kRounding);
  }
}

TEST(KeyChannel, CubicRotationsAreNormalised) {
  // Zero tangents: p(s) = h00 q0 + h01 q1 with h00 + h01 = 1, shorter than unit between the keys;
  // normalised it lies on the arc, and by symmetry at s = 1/2 it bisects it.
  auto channel = turn_channel(KeyInterpolation::cubic_spline, {0.0, deg(90), deg(180)});
  const Eigen::Quaterniond zero(Eigen::Vector4d::Zero());  // coeffs() x, y, z, w all 0
  channel.in_tangents.assign(3, zero);
  channel.out_tangents.assign(3, zero);
  expect_same_rotation(sample(channel, 0.5), about_z(deg(45)), kRounding);
  expect_same_rotation(sample(channel, 2.0), about_z(deg(135)), kRounding);
  // Tangents off the unit sphere: the componentwise result is normalised, whatever its length.
  channel.out_tangents[0] = math::from_wxyz(0.3, -0.2, 0.7, 0.1);
  channel.in_tangents[1] = math::from_wxyz(-0.4, 0.5, 0.0, 0.9);
  for (int i = 1; i < 100; ++i) {
    const Eigen::Quaterniond q = sample(channel, 3.0 * i / 100.0);
    EXPECT_NEAR(q.norm(), 1.0, kRounding) << "t = " << 3.0 * i / 100.0;
  }
}

TEST(KeyChannel, HoldsTheFirstKeyBeforeAndTheLastKeyAfter) {
  for (KeyInterpolation mode :
       {KeyInterpolation::step, KeyInterpolation::linear, KeyInterpolation::cubic_spline}) {
    SCOPED_TRACE(std::string(to_string(mode)));
    auto channel = vector_channel(mode);
    auto turns = turn_channel(mode, {deg(10), deg(90), deg(200)});
    if (mode == KeyInterpolation::cubic_spline) {
      channel.in_tangents.assign(3, Eigen::Vector3d(1.0, -2.0, 3.0));
      channel.out_tangents = channel.in_tangents;
      turns.in_tangents.assign(3, math::from_wxyz(0.1, 0.2, 0.3, 0.4));
      turns.out_tangents = turns.in_tangents;
    }
    // The stored values themselves, bit for bit (NaN: the first key too).
    for (double t : {-kInf, -1.0, 0.0, kNan}) {
      EXPECT_EQ(sample(channel, t), channel.values.front()) << "t = " << t;
      EXPECT_EQ(sample(turns, t).coeffs(), turns.values.front().coeffs()) << "t = " << t;
    }
    for (double t : {3.0, 3.5, 1e9, kInf}) {
      EXPECT_EQ(sample(channel, t), channel.values.back()) << "t = " << t;
      EXPECT_EQ(sample(turns, t).coeffs(), turns.values.back().coeffs()) << "t = " << t;
    }
  }
}

TEST(KeyChannel, OneKeyHoldsEverywhere) {
  KeyChannel<Eigen::Vector3d> channel;
  channel.times_s = {0.5};
  channel.values = {Eigen::Vector3d(1.0, 2.0, 3.0)};
  for (double t : {-1.0, 0.5, 2.0}) EXPECT_EQ(sample(channel, t), channel.values[0]);
}

TEST(KeyChannel, BrokenChannelsAreNamed) {
  KeyChannel<Eigen::Vector3d> empty;
  expect_precondition_error([&] { sample(empty, 0.0); }, "sample",
                            "0 times and 0 values; expected as many, at least one");
  auto uneven = vector_channel(KeyInterpolation::linear);
  uneven.values.pop_back();
  expect_precondition_error([&] { sample(uneven, 0.5); }, "sample", "3 times and 2 values");
  auto no_tangents = turn_channel(KeyInterpolation::cubic_spline, {0.0, deg(90), deg(180)});
  expect_precondition_error([&] { sample(no_tangents, 0.5); }, "sample",
                            "a cubic_spline channel needs an in and an out tangent per key");
  // A NaN time is in order with nothing: the segment [1, 2] it starts cannot be sampled.
  auto nan_time = vector_channel(KeyInterpolation::linear);
  nan_time.times_s[1] = kNan;
  expect_precondition_error([&] { sample(nan_time, 0.5); }, "sample",
                            "key times out of order at key 1");
  // q and -q with zero tangents: the Hermite sum 0.5 q + 0.5 (-q) is exactly zero at s = 1/2.
  auto opposite = turn_channel(KeyInterpolation::cubic_spline, {0.0, 0.0, 0.0});
  opposite.values[1] = math::from_wxyz(-1.0, 0.0, 0.0, 0.0);
  const Eigen::Quaterniond zero(Eigen::Vector4d::Zero());
  opposite.in_tangents.assign(3, zero);
  opposite.out_tangents.assign(3, zero);
  expect_precondition_error([&] { sample(opposite, 0.5); }, "sample",
                            "cubic rotation of zero or non-finite length at t = 0.5 s");
}

}  // namespace
}  // namespace quatcam::anim
