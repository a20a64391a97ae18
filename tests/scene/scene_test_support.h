#pragma once
// Test support for the scene module: parsing inline scene text, checking an InputError's
// type, file:line:column and message in one call, and comparing rotations as rotations
// (q or -q), with quaternions printed in a spelled-out order.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <algorithm>
#include <exception>
#include <iomanip>
#include <ostream>
#include <source_location>
#include <string>
#include <string_view>
#include <utility>

#include "base/error.h"
#include "scene/scene.h"
#include "support/expect_error.h"

namespace Eigen {
/// gtest printer: full precision, order spelled out, wxyz(w, x, y, z).
/// (Eigen stores coeffs() as (x, y, z, w); printed here as w, x, y, z.)
inline void PrintTo(const Quaterniond& q, std::ostream* os) {
  *os << std::setprecision(17) << "wxyz(" << q.w() << ", " << q.x() << ", " << q.y() << ", "
      << q.z() << ")";
}
}  // namespace Eigen

namespace quatcam::scene::test {

/// The file name every inline scene pretends to come from; it prefixes every message.
inline constexpr const char* kSceneFile = "scene.yaml";

/// Parses inline scene text as if read from scene.yaml (in the working directory).
inline Scene parse(const std::string& text) { return parse_scene(text, kSceneFile); }

/// Runs `f` and expects it to throw quatcam::InputError at line:column (1-based) of
/// scene.yaml (or of `file` when given), whose message contains `substring`, and whose
/// what() is "file:line:column: message" (quatcam::test::expect_input_error, scene.yaml default).
template <typename F>
void expect_input_error(F&& f, int line, int column, std::string_view substring,
                        std::string_view file = kSceneFile,
                        std::source_location where = std::source_location::current()) {
  (void)quatcam::test::expect_input_error(
      std::forward<F>(f), SourceLoc{std::string(file), line, column}, substring, where);
}

/// Same as expect_input_error for a scene given as text: parses it as scene.yaml.
inline void expect_scene_error(const std::string& text, int line, int column,
                               std::string_view substring,
                               std::source_location where = std::source_location::current()) {
  expect_input_error([&] { (void)parse(text); }, line, column, substring, kSceneFile, where);
}

/// Line and column (1-based) of the first occurrence of `needle` in `text`.
struct TextPosition {
  int line = 0;
  int column = 0;
};
inline TextPosition position_of(std::string_view text, std::string_view needle) {
  const std::size_t offset = text.find(needle);
  EXPECT_NE(offset, std::string_view::npos) << "'" << needle << "' not in the text";
  if (offset == std::string_view::npos) return {};
  const std::string_view before = text.substr(0, offset);
  const std::size_t line_start = before.rfind('\n');
  const int line = 1 + static_cast<int>(std::count(before.begin(), before.end(), '\n'));
  const std::size_t column0 = line_start == std::string_view::npos ? offset : offset - line_start - 1;
  return {line, 1 + static_cast<int>(column0)};
}

/// expect_scene_error with the error expected where `at` first appears in `text`.
inline void expect_scene_error_at(const std::string& text, std::string_view at,
                                  std::string_view substring,
                                  std::source_location where = std::source_location::current()) {
  const TextPosition pos = position_of(text, at);
  expect_scene_error(text, pos.line, pos.column, substring, where);
}

/// The largest difference of parts between a and b taken as rotations: q and -q are one rotation,
/// so the smaller of max|a - b| and max|a + b| over the four parts.
inline double rotation_difference(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  // coeffs() is (x, y, z, w); the order does not matter for a part-by-part maximum.
  const double same = (a.coeffs() - b.coeffs()).cwiseAbs().maxCoeff();
  const double opposite = (a.coeffs() + b.coeffs()).cwiseAbs().maxCoeff();
  return std::min(same, opposite);
}

/// Expects a and b to be the same rotation (q or -q) to `tolerance` in every part.
inline void expect_same_rotation(const Eigen::Quaterniond& actual,
                                 const Eigen::Quaterniond& expected, double tolerance,
                                 std::source_location where = std::source_location::current()) {
  const testing::ScopedTrace trace(where.file_name(), static_cast<int>(where.line()),
                                   "expect_same_rotation called here");
  EXPECT_LE(rotation_difference(actual, expected), tolerance)
      << "actual   " << testing::PrintToString(actual) << "\nexpected "
      << testing::PrintToString(expected) << " (or its negative)";
}

/// Expects two vectors to agree to `tolerance` in every component.
template <typename A, typename B>
void expect_near_vector(const A& actual, const B& expected, double tolerance,
                        std::source_location where = std::source_location::current()) {
  const testing::ScopedTrace trace(where.file_name(), static_cast<int>(where.line()),
                                   "expect_near_vector called here");
  ASSERT_EQ(actual.size(), expected.size());
  for (Eigen::Index i = 0; i < actual.size(); ++i) {
    EXPECT_NEAR(static_cast<double>(actual[i]), static_cast<double>(expected[i]), tolerance)
        << "component " << i;
  }
}

}  // namespace quatcam::scene::test
