// Reading quaternions from text: every notation of CONVENTIONS.md and the course's written form,
// and for each kind of mistake the exception type, the message and the column.
// Eigen's coeffs(), compared below, is the storage order (x, y, z, w).

#include "math/quaternion_text.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>

#include "math/math_test_support.h"
#include "math/quaternion.h"
#include "math/rotation.h"
#include "support/expect_error.h"

namespace quatcam::math {
namespace {

using quatcam::test::expect_input_error;

using ::testing::HasSubstr;

constexpr double kExact = 0.0;          // parts written as decimals are read exactly (from_chars)
constexpr double kConversion = 1e-15;   // one conversion from axis–angle, Euler or matrix

TEST(QuaternionText, ReadsTheWrittenForm) {
  test::expect_same_quaternion(parse_quaternion("0.7071+0.7071k"), from_wxyz(0.7071, 0, 0, 0.7071), kExact);
  test::expect_same_quaternion(parse_quaternion("1 - 2i + 3j + 0.5*k"), from_wxyz(1, -2, 3, 0.5), kExact);
  test::expect_same_quaternion(parse_quaternion("-i"), from_wxyz(0, -1, 0, 0), kExact);
  test::expect_same_quaternion(parse_quaternion("k + 1"), from_wxyz(1, 0, 0, 1), kExact);
  test::expect_same_quaternion(parse_quaternion("2"), from_wxyz(2, 0, 0, 0), kExact);
  test::expect_same_quaternion(parse_quaternion("  1.5e-3j "), from_wxyz(0, 0, 1.5e-3, 0), kExact);
  test::expect_same_quaternion(parse_quaternion("-0.5+0.5i-0.5j+0.5k"), from_wxyz(-0.5, 0.5, -0.5, 0.5), kExact);
  test::expect_same_quaternion(parse_quaternion(".5i+.5"), from_wxyz(0.5, 0.5, 0, 0), kExact);
}

TEST(QuaternionText, ReadsExplicitOrders) {
  test::expect_same_quaternion(parse_quaternion("wxyz:[1, 2, 3, 4]"), from_wxyz(1, 2, 3, 4), kExact);
  test::expect_same_quaternion(parse_quaternion("wxyz: [0.5 0.5 0.5 -0.5]"), from_wxyz(0.5, 0.5, 0.5, -0.5), kExact);
  test::expect_same_quaternion(parse_quaternion("xyzw:[1, 2, 3, 4]"), from_wxyz(4, 1, 2, 3), kExact);
  test::expect_same_quaternion(parse_quaternion("xyzw(1,2,3,4)"), from_wxyz(4, 1, 2, 3), kExact);
  // What to_string_wxyz prints reads back.
  const Eigen::Quaterniond q = from_wxyz(0.25, -0.5, 0.125, 1e-9);
  test::expect_same_quaternion(parse_quaternion(to_string_wxyz(q)), q, kExact);
  test::expect_same_quaternion(parse_quaternion(to_string_xyzw(q)), q, kExact);
}

TEST(QuaternionText, ReadsBraces) {
  test::expect_same_quaternion(parse_quaternion("{w: 1, x: 0, y: 0, z: 0}"), from_wxyz(1, 0, 0, 0), kExact);
  test::expect_same_quaternion(parse_quaternion("{z: 4, y: 3, x: 2, w: 1}"), from_wxyz(1, 2, 3, 4), kExact);
  // JSON, as `quatcam quat --json` prints it.
  test::expect_same_quaternion(parse_quaternion(R"({"w":0.5,"x":0.5,"y":-0.5,"z":0.5})"),
                               from_wxyz(0.5, 0.5, -0.5, 0.5), kExact);
  test::expect_same_quaternion(parse_quaternion("{xyzw: [0, 0, 1, 0]}"), from_wxyz(0, 0, 0, 1), kExact);
  test::expect_same_quaternion(parse_quaternion("{wxyz: [0, 0, 1, 0]}"), from_wxyz(0, 0, 1, 0), kExact);
  const double h = std::numbers::sqrt2 / 2.0;
  test::expect_same_quaternion(parse_quaternion("{axis: [0, 0, 2], angle_deg: 90}"), from_wxyz(h, 0, 0, h), kConversion);
  test::expect_same_quaternion(parse_quaternion("{angle_rad: 1.5707963267948966, axis: [0, 0, 1]}"),
                               from_wxyz(h, 0, 0, h), kConversion);
  test::expect_same_quaternion(parse_quaternion("{euler_deg: [90, 0, 0], order: ZYX}"), from_wxyz(h, 0, 0, h),
                               kConversion);
  test::expect_same_quaternion(parse_quaternion("{euler_rad: [0, 0, 1.5707963267948966], order: 'xyz'}"),
                               from_wxyz(h, 0, 0, h), kConversion);
  test::expect_same_rotation(parse_quaternion("{matrix: [[0, -1, 0], [1, 0, 0], [0, 0, 1]]}"),
                             from_wxyz(h, 0, 0, h), kConversion);
}

// The error of parse_quaternion(text) as (column, message).
std::pair<int, std::string> error_of(const std::string& text, const SourceLoc& origin = {}) {
  try {
    parse_quaternion(text, origin);
  } catch (const InputError& e) {
    return {e.loc().column, e.what()};
  }
  ADD_FAILURE() << "no InputError for '" << text << "'";
  return {0, ""};
}

TEST(QuaternionTextErrors, NameTheTextWhatWasExpectedAndTheColumn) {
  auto [column, message] = error_of("0.5+x");
  EXPECT_EQ(column, 5);
  EXPECT_EQ(message, "cannot read quaternion '0.5+x': expected a number, or i, j, k (column 5)");
}

TEST(QuaternionTextErrors, ColumnsCountFromTheOrigin) {
  const auto [column, message] = error_of("0.5+x", SourceLoc{"scene.yaml", 4, 10});
  EXPECT_EQ(column, 14);
  EXPECT_THAT(message, HasSubstr("scene.yaml:4:14: cannot read quaternion '0.5+x'"));
}

TEST(QuaternionTextErrors, EachMistakeHasItsMessage) {
  struct Case {
    const char* text;
    int column;
    const char* expected;
  };
  const Case cases[] = {
      {"", 1, "expected a quaternion: w + xi + yj + zk (like 0.7071+0.7071k)"},
      {"   ", 4, "expected a quaternion"},
      {"1+2i+3i", 5, "each part once, but the i part is given twice"},
      {"1+2+3i", 2, "each part once, but the real part is given twice"},
      {"1.2.3", 4, "'+' or '-' before the next part"},
      {"2ix", 3, "'+' or '-' before the next part"},
      {"1e+", 2, "digits after the exponent 'e'"},
      {"1e400", 1, "a number within the range of double"},
      {"2*", 3, "a number, or i, j, k"},
      {"1 + ", 5, "a number, or i, j, k"},
      {"wzyx:[1,0,0,0]", 1, "'wxyz' or 'xyzw' before a list"},
      {"wxyz[1,0,0,0]", 5, "':[' or '(' after 'wxyz'"},
      {"wxyz:[1,2,3]", 12, "4 numbers, not 3"},
      {"wxyz:[1,2,3,4,5]", 15, "']' after 4 numbers"},
      {"wxyz:[1,2,,3,4]", 11, "a number"},
      {"wxyz:[1,2,3,4", 14, "',' or ']'"},
      {"wxyz:[1,2,3,4] x", 16, "the end of the text"},
      {"{w: 1, x: 0, y: 0}", 18, "all four parts w, x, y, z, but 'z' is missing"},
      {"{w: 1, q: 0}", 8, "a key among w, x, y, z"},
      {"{w: 1, w: 0}", 8, "each key once, but 'w' is given twice"},
      {"{w: 1, axis: [1, 0, 0]}", 8, "only the keys of named parts {w, x, y, z}, not 'axis'"},
      {"{w: [1], x: 0, y: 0, z: 0}", 5, "a number for 'w'"},
      {"{w 1}", 4, "':' after 'w'"},
      {"{w: 1 x: 0}", 7, "',' or '}'"},
      {"{}", 1, "not empty braces"},
      {"{axis: [0, 0, 0], angle_deg: 5}", 8, "a non-zero axis"},
      {"{axis: [0, 0], angle_deg: 5}", 8, "a list of 3 numbers for 'axis'"},
      {"{axis: [0, 0, 1]}", 17, "'angle_deg: ..' or 'angle_rad: ..' with the axis"},
      {"{axis: [0, 0, 1], angle_deg: 1, angle_rad: 1}", 33, "angle_deg or angle_rad, not both"},
      {"{euler_deg: [1, 2, 3], order: ZZY}", 31, "an Euler order: three of x, y, z"},
      {"{euler_deg: [1, 2, 3]}", 22, "'order: ..' with the Euler angles"},
      {"{matrix: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}", 10, "a rotation matrix (orthonormal to 1e-3, determinant +1)"},
      {"{matrix: [[1, 0, 0], [0, 1, 0]]}", 10, "three rows of three numbers for 'matrix'"},
  };
  for (const Case& c : cases) {
    const auto [column, message] = error_of(c.text);
    EXPECT_EQ(column, c.column) << "'" << c.text << "': " << message;
    EXPECT_THAT(message, HasSubstr(c.expected)) << "'" << c.text << "'";
    EXPECT_THAT(message, HasSubstr("(column " + std::to_string(c.column) + ")")) << "'" << c.text << "'";
  }
}

TEST(NumberText, ReadsDecimalsAndRejectsTheRest) {
  EXPECT_EQ(parse_number("1.5"), 1.5);
  EXPECT_EQ(parse_number(" -2e-3 "), -2e-3);
  EXPECT_EQ(parse_number("+7"), 7.0);
  for (const char* bad : {"", "abc", "1.5x", "inf", "nan", "0x10", "--1", "1,5"}) {
    try {
      parse_number(bad, SourceLoc{"argument T", 1, 1});
      ADD_FAILURE() << "no InputError for '" << bad << "'";
    } catch (const InputError& e) {
      EXPECT_THAT(e.what(), HasSubstr("cannot read number '" + std::string(bad) + "': expected")) << bad;
    }
  }
  try {
    parse_number("1.5x");
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().column, 4);
    EXPECT_EQ(std::string(e.what()), "cannot read number '1.5x': expected the end of the text (column 4)");
  }
}

TEST(EulerOrderText, ReadsSciPyNames) {
  EXPECT_TRUE(parse_euler_order("ZYX").intrinsic);
  EXPECT_FALSE(parse_euler_order(" zyx ").intrinsic);
  expect_input_error(
      [&] { (void)parse_euler_order("ZyX"); }, SourceLoc{"", 0, 1},
      "cannot read Euler order 'ZyX': expected three of x, y, z without equal neighbours");
  try {
    parse_euler_order("XXY");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot read Euler order 'XXY': expected three of x, y, z"));
  }
}

TEST(MatrixText, ReadsRows) {
  Eigen::Matrix3d expected;
  expected << 1, 2, 3, 4, 5, 6, 7, 8, 9;
  EXPECT_EQ(parse_matrix3("[[1, 2, 3], [4, 5, 6], [7, 8, 9]]"), expected);
  EXPECT_EQ(parse_matrix3("[[1 2 3] [4 5 6] [7 8 9]]"), expected);
  expect_input_error([&] { (void)parse_matrix3("[[1, 2, 3], [4, 5, 6]]"); }, SourceLoc{"", 0, 1},
                     "cannot read matrix '[[1, 2, 3], [4, 5, 6]]': expected three rows");
  expect_input_error(
      [&] { (void)parse_matrix3("[[1, 2, 3], [4, 5, 6], [7, 8]]"); }, SourceLoc{"", 0, 24},
      "cannot read matrix '[[1, 2, 3], [4, 5, 6], [7, 8]]': expected a row of three numbers");
  expect_input_error([&] { (void)parse_matrix3("1 2 3"); }, SourceLoc{"", 0, 1},
                     "cannot read matrix '1 2 3': expected '[' starting rows");
}

}  // namespace
}  // namespace quatcam::math
