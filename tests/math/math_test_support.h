#pragma once
// Test support for the math module: seeded random quaternions and vectors (portable: a
// mt19937_64 stream turned into doubles by hand, so every platform sees the same samples), a
// comparison of rotations that accepts q or −q, a tracker of the worst error of a property, and a
// gtest printer that spells out the order, wxyz(...).

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <algorithm>
#include <iomanip>
#include <iostream>
#include <limits>
#include <numbers>
#include <ostream>
#include <random>
#include <source_location>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "math/pose.h"
#include "math/quaternion.h"
#include "math/rotation.h"

namespace Eigen {
/// gtest printer: full precision, order spelled out: wxyz(0.70710678118654757, 0, 0, ...).
/// (Eigen stores coeffs() as (x, y, z, w); printed here as w, x, y, z.)
inline void PrintTo(const Quaterniond& q, std::ostream* os) {
  *os << std::setprecision(17) << "wxyz(" << q.w() << ", " << q.x() << ", " << q.y() << ", "
      << q.z() << ")";
}
}  // namespace Eigen

namespace quatcam::math {
// gtest printers for the math module's value types, so that a failing EXPECT reads plainly.
inline void PrintTo(const AxisAngle& a, std::ostream* os) {
  *os << std::setprecision(17) << "AxisAngle{axis (" << a.unit_axis.x() << ", " << a.unit_axis.y()
      << ", " << a.unit_axis.z() << "), angle_rad " << a.angle_rad << "}";
}
inline void PrintTo(const EulerSequence& s, std::ostream* os) { *os << to_string(s); }
inline void PrintTo(const EulerAngles& e, std::ostream* os) {
  *os << std::setprecision(17) << "EulerAngles{(" << e.angles_rad[0] << ", " << e.angles_rad[1]
      << ", " << e.angles_rad[2] << ") rad" << (e.gimbal_lock ? ", gimbal lock" : "") << "}";
}
inline void PrintTo(const Pose& p, std::ostream* os) {
  *os << "Pose{rotation ";
  Eigen::PrintTo(p.rotation, os);
  *os << std::setprecision(17) << ", translation (" << p.translation.x() << ", "
      << p.translation.y() << ", " << p.translation.z() << ")}";
}
}  // namespace quatcam::math

namespace quatcam::math::test {

/// The seed of every property test unless a test says otherwise; printed on failure.
inline constexpr std::uint64_t kSeed = 20240917;
/// Samples per property: thousands, as the issue asks, and still well under a second.
inline constexpr int kSamples = 10'000;

/// Deterministic uniform doubles from a seed, the same on every platform and standard library.
class Random {
 public:
  explicit Random(std::uint64_t seed) : engine_(seed) {}
  /// Uniform in [0, 1): the top 53 bits of one 64-bit draw.
  double uniform() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  /// A unit quaternion uniformly distributed over S³ (Shoemake, "Uniform random rotations",
  /// Graphics Gems III, 1992), normalised to rounding. Both signs of w occur.
  Eigen::Quaterniond unit_quaternion() {
    const double u1 = uniform(), u2 = uniform(), u3 = uniform();
    const double r1 = std::sqrt(1.0 - u1), r2 = std::sqrt(u1);
    const double a = 2.0 * std::numbers::pi * u2, b = 2.0 * std::numbers::pi * u3;
    const Eigen::Quaterniond q =
        from_wxyz(r2 * std::cos(b), r1 * std::sin(a), r1 * std::cos(a), r2 * std::sin(b));
    return normalized(q);
  }
  /// A quaternion with parts uniform in [−scale, scale) (not unit).
  Eigen::Quaterniond quaternion(double scale = 2.0) {
    return from_wxyz(uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale),
                     uniform(-scale, scale));
  }
  /// A vector with parts uniform in [−scale, scale).
  Eigen::Vector3d vector(double scale = 1.0) {
    return {uniform(-scale, scale), uniform(-scale, scale), uniform(-scale, scale)};
  }
  /// A unit vector uniform on S².
  Eigen::Vector3d unit_vector() {
    const double z = uniform(-1.0, 1.0), phi = uniform(0.0, 2.0 * std::numbers::pi);
    const double r = std::sqrt(1.0 - z * z);
    return Eigen::Vector3d(r * std::cos(phi), r * std::sin(phi), z).normalized();
  }

 private:
  std::mt19937_64 engine_;
};

inline std::vector<Eigen::Quaterniond> random_unit_quaternions(std::uint64_t seed, int count) {
  Random random(seed);
  std::vector<Eigen::Quaterniond> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) out.push_back(random.unit_quaternion());
  return out;
}

inline std::vector<std::pair<Eigen::Quaterniond, Eigen::Quaterniond>> random_unit_pairs(
    std::uint64_t seed, int count) {
  Random random(seed);
  std::vector<std::pair<Eigen::Quaterniond, Eigen::Quaterniond>> out;
  out.reserve(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) {
    Eigen::Quaterniond a = random.unit_quaternion();
    out.emplace_back(a, random.unit_quaternion());
  }
  return out;
}

/// |a − b| over the four parts (coeffs() (x, y, z, w); the order does not matter here).
inline double quaternion_error(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return (a.coeffs() - b.coeffs()).norm();
}

/// min(|a − b|, |a + b|): how far a and b are as rotations, q and −q being the same.
inline double rotation_error(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return std::min((a.coeffs() - b.coeffs()).norm(), (a.coeffs() + b.coeffs()).norm());
}

inline std::string text(const Eigen::Quaterniond& q) {
  std::ostringstream out;
  Eigen::PrintTo(q, &out);
  return out.str();
}

/// Passes when a and b are the same rotation to `tolerance`: a ≈ b or a ≈ −b.
inline ::testing::AssertionResult same_rotation(const Eigen::Quaterniond& a,
                                                const Eigen::Quaterniond& b, double tolerance) {
  const double error = rotation_error(a, b);
  if (error <= tolerance) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << text(a) << " and " << text(b)
                                       << " are not the same rotation: min(|a-b|, |a+b|) = "
                                       << error << " > " << tolerance;
}

/// EXPECT that a and b are the same rotation (q or −q) to `tolerance`; a failure names the
/// caller's line.
inline void expect_same_rotation(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b,
                                 double tolerance,
                                 std::source_location where = std::source_location::current()) {
  const ::testing::AssertionResult result = same_rotation(a, b, tolerance);
  if (!result) ADD_FAILURE_AT(where.file_name(), static_cast<int>(where.line())) << result.message();
}

/// EXPECT that a and b are equal as quaternions (sign included) to `tolerance`.
inline void expect_same_quaternion(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b,
                                   double tolerance,
                                   std::source_location where = std::source_location::current()) {
  const double error = quaternion_error(a, b);
  if (!(error <= tolerance)) {
    ADD_FAILURE_AT(where.file_name(), static_cast<int>(where.line()))
        << text(a) << " != " << text(b) << ": |a-b| = " << error << " > " << tolerance;
  }
}

/// The worst error of a property over its samples. Each sample's error is checked against the
/// tolerance (the first failing sample is reported with its index and the seed); at the end the
/// worst case is printed, "[  WORST   ] <what>: 2.2e-16 (tolerance 1e-12, seed ..., n samples)",
/// so the measured margins can be read off a test run.
class WorstCase {
 public:
  WorstCase(std::string what, double tolerance, std::uint64_t seed = kSeed)
      : what_(std::move(what)), tolerance_(tolerance), seed_(seed) {}
  WorstCase(const WorstCase&) = delete;
  WorstCase& operator=(const WorstCase&) = delete;
  ~WorstCase() {
    std::ostringstream out;
    out << std::setprecision(2) << "[  WORST   ] " << what_ << ": " << worst_ << " (tolerance "
        << tolerance_ << ", seed " << seed_ << ", " << samples_ << " samples)\n";
    std::cout << out.str();
  }

  /// Records one sample's error; context is printed with a failure only.
  void check(double error, int sample, const std::string& context = {},
             std::source_location where = std::source_location::current()) {
    ++samples_;
    if (std::isnan(error)) error = std::numeric_limits<double>::infinity();
    if (error > worst_) worst_ = error;
    if (error > tolerance_ && !failed_) {
      failed_ = true;
      ADD_FAILURE_AT(where.file_name(), static_cast<int>(where.line()))
          << what_ << ": error " << std::setprecision(3) << error << " > tolerance " << tolerance_
          << " at sample " << sample << " of seed " << seed_ << (context.empty() ? "" : ": ")
          << context;
    }
  }
  double worst() const { return worst_; }

 private:
  std::string what_;
  double tolerance_;
  std::uint64_t seed_;
  double worst_ = 0.0;
  int samples_ = 0;
  bool failed_ = false;
};

/// |actual - expected| <= tolerance, reported at the caller with both vectors and the distance.
inline void expect_near_vector(const Eigen::Vector3d& actual, const Eigen::Vector3d& expected,
                        double tolerance,
                        std::source_location where = std::source_location::current()) {
  const double error = (actual - expected).norm();
  if (!(error <= tolerance)) {
    ADD_FAILURE_AT(where.file_name(), static_cast<int>(where.line()))
        << "(" << actual.transpose() << ") != (" << expected.transpose() << "): |a-b| = " << error
        << " > " << tolerance;
  }
}

}  // namespace quatcam::math::test
