// Every orientation notation of CONVENTIONS.md, parsed from inline scene text, and every way
// an orientation can be wrong (type, file:line:column and message of the InputError).

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "math/quaternion.h"
#include "math/rotation.h"
#include "scene/scene.h"
#include "scene/scene_test_support.h"

namespace quatcam::scene::test {
namespace {

// The reference rotation, and the same rotation in each other notation (worked out to 16
// significant digits from it).
const Eigen::Quaterniond kReference =
    math::from_wxyz(0.8782884926686126, 0.16914290894358025, -0.4391442463343064,
                    0.08457145447179013);
constexpr double kReferenceAngleDeg = 57.12682095178625;

// The inputs carry 16 significant digits and each notation is one conversion in double
// (a few roundings of 1e-16): 1e-12 leaves four orders of margin and still catches any
// wrong convention, which is off by far more than 1e-3.
constexpr double kNotationTolerance = 1e-12;
// Directions computed from a parsed rotation: one rotation of a vector on top of the above.
constexpr double kDirectionTolerance = 1e-12;

// An object whose orientation is the given text. The orientation value starts on line 3,
// column 18, right after "    orientation: ".
std::string cube_with(std::string_view orientation) {
  return "objects:\n  - primitive: cube\n    orientation: " + std::string(orientation) + "\n";
}
constexpr int kLine = 3;
constexpr int kColumn = 18;

/// Column (1-based) of `needle` inside the orientation text placed by cube_with.
int column_of(std::string_view orientation, std::string_view needle) {
  const std::size_t offset = orientation.find(needle);
  EXPECT_NE(offset, std::string_view::npos) << needle << " not in " << orientation;
  return kColumn + static_cast<int>(offset);
}

Eigen::Quaterniond parsed_rotation(const std::string& orientation) {
  const Scene scene = parse(cube_with(orientation));
  EXPECT_EQ(scene.objects.size(), 1u);
  return scene.objects.at(0).parent_from_object.rotation;
}

/// Full precision, so that text round-trips to the same double.
std::string num(double v) { return fmt::format("{:.17g}", v); }

struct Notation {
  std::string name;
  std::string text;
};

// Test names then show the notation's text, not the struct's bytes (pointers that change from
// one run to the next).
void PrintTo(const Notation& n, std::ostream* os) { *os << n.text; }

std::vector<Notation> reference_notations() {
  const Eigen::Quaterniond& q = kReference;
  const std::string axis = "[0.353758452952186, -0.9184599589563472, 0.176879226476093]";
  const double angle_rad = kReferenceAngleDeg * std::numbers::pi / 180.0;
  return {
      {"named_parts",
       fmt::format("{{w: {}, x: {}, y: {}, z: {}}}", num(q.w()), num(q.x()), num(q.y()), num(q.z()))},
      {"named_parts_in_another_order",
       fmt::format("{{z: {}, y: {}, x: {}, w: {}}}", num(q.z()), num(q.y()), num(q.x()), num(q.w()))},
      {"wxyz", fmt::format("{{wxyz: [{}, {}, {}, {}]}}", num(q.w()), num(q.x()), num(q.y()), num(q.z()))},
      {"xyzw", fmt::format("{{xyzw: [{}, {}, {}, {}]}}", num(q.x()), num(q.y()), num(q.z()), num(q.w()))},
      {"axis_angle_deg", fmt::format("{{axis: {}, angle_deg: {}}}", axis, num(kReferenceAngleDeg))},
      // The axis scaled by 2.5: the notation accepts any non-zero length.
      {"axis_angle_rad_non_unit_axis",
       fmt::format("{{axis: [{}, {}, {}], angle_rad: {}}}", num(2.5 * 0.353758452952186),
                   num(2.5 * -0.9184599589563472), num(2.5 * 0.176879226476093), num(angle_rad))},
      {"euler_deg_intrinsic_ZYX",
       "{euler_deg: [0, -53.13010235415599, 21.80140948635181], order: ZYX}"},
      {"euler_rad_intrinsic_ZYX",
       fmt::format("{{euler_rad: [0, {}, {}], order: ZYX}}",
                   num(-53.13010235415599 * std::numbers::pi / 180.0),
                   num(21.80140948635181 * std::numbers::pi / 180.0))},
      // Extrinsic xyz with the angles reversed is the same rotation as intrinsic ZYX.
      {"euler_deg_extrinsic_xyz",
       "{euler_deg: [21.80140948635181, -53.13010235415599, 0], order: xyz}"},
      {"look_at_with_up", "{look_at: [2, 1, -1.5], up: [0, 1, 0]}"},
      {"look_at_default_up", "{look_at: [2, 1, -1.5]}"},
      {"matrix",
       "{matrix: [[0.6, -0.297112541083283, -0.7427813527082074], "
       "[0.0, 0.9284766908852593, -0.3713906763541037], "
       "[0.8, 0.22283440581246222, 0.5570860145311556]]}"},
      {"matrix_block_style",
       "\n      matrix:\n        - [0.6, -0.297112541083283, -0.7427813527082074]\n"
       "        - [0.0, 0.9284766908852593, -0.3713906763541037]\n"
       "        - [0.8, 0.22283440581246222, 0.5570860145311556]"},
  };
}

class OrientationNotation : public testing::TestWithParam<Notation> {};

TEST_P(OrientationNotation, GivesTheReferenceRotation) {
  const Eigen::Quaterniond q = parsed_rotation(GetParam().text);
  EXPECT_TRUE(math::is_unit(q, 1e-15)) << testing::PrintToString(q);  // normalised to rounding
  expect_same_rotation(q, kReference, kNotationTolerance);
}

INSTANTIATE_TEST_SUITE_P(EveryNotation, OrientationNotation,
                         testing::ValuesIn(reference_notations()),
                         [](const testing::TestParamInfo<Notation>& p) { return p.param.name; });

TEST(OrientationParse, IdentityInEveryNotationGivesIdentity) {
  for (const char* text : {"{w: 1, x: 0, y: 0, z: 0}", "{wxyz: [1, 0, 0, 0]}", "{xyzw: [0, 0, 0, 1]}",
                           "{axis: [0, 0, 1], angle_deg: 0}", "{euler_deg: [0, 0, 0], order: XYZ}",
                           "{look_at: [0, 0, -1]}", "{matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}"}) {
    SCOPED_TRACE(text);
    expect_same_rotation(parsed_rotation(text), Eigen::Quaterniond::Identity(), kNotationTolerance);
  }
}

TEST(OrientationParse, WxyzAndXyzwReadTheirOwnOrder) {
  // A quarter turn about +Z: wxyz(√½, 0, 0, √½). Read in the wrong order it would be a turn
  // about another axis.
  const Eigen::Quaterniond quarter_z = math::from_axis_angle(Eigen::Vector3d::UnitZ(), std::numbers::pi / 2);
  const std::string h = num(std::sqrt(0.5));
  expect_same_rotation(parsed_rotation("{wxyz: [" + h + ", 0, 0, " + h + "]}"), quarter_z, kNotationTolerance);
  expect_same_rotation(parsed_rotation("{xyzw: [0, 0, " + h + ", " + h + "]}"), quarter_z, kNotationTolerance);
  // xyzw [0, 0, 1, 0] is a half turn about +Z, not about +Y.
  expect_same_rotation(parsed_rotation("{xyzw: [0, 0, 1, 0]}"), math::from_wxyz(0, 0, 0, 1), kNotationTolerance);
}

TEST(OrientationParse, AxisAngleTurnsCounterClockwise) {
  // +90 degrees about +Z takes +X to +Y (right-hand rule).
  const Eigen::Quaterniond q = parsed_rotation("{axis: [0, 0, 3], angle_deg: 90}");
  expect_near_vector(math::rotate(q, Eigen::Vector3d::UnitX()), Eigen::Vector3d::UnitY(),
                     kDirectionTolerance);
}

TEST(OrientationParse, LookAtCameraPointsItsMinusZAtTheTarget) {
  // The camera is away from the origin so that the target is taken relative to its position.
  const Scene scene = parse(
      "camera:\n"
      "  position: [1, 2, 3]\n"
      "  orientation: {look_at: [3, 3, 1.5], up: [0, 1, 0]}\n");
  const math::Pose& pose = scene.camera.world_from_camera;
  expect_same_rotation(pose.rotation, kReference, kNotationTolerance);
  const Eigen::Vector3d view = math::rotate(pose.rotation, -Eigen::Vector3d::UnitZ());
  expect_near_vector(view, Eigen::Vector3d(2, 1, -1.5).normalized(), kDirectionTolerance);
  // The image's up (+Y of the camera) leans towards the world's up and is square to the view.
  const Eigen::Vector3d up = math::rotate(pose.rotation, Eigen::Vector3d::UnitY());
  EXPECT_GT(up.dot(Eigen::Vector3d::UnitY()), 0.0);
  EXPECT_NEAR(up.dot(view), 0.0, kDirectionTolerance);
  // +X of the camera is to the right: view × up.
  expect_near_vector(math::rotate(pose.rotation, Eigen::Vector3d::UnitX()), view.cross(up),
                     kDirectionTolerance);
}

TEST(OrientationParse, LookAtUsesTheObjectsPosition) {
  const Scene scene = parse(
      "objects:\n"
      "  - primitive: cube\n"
      "    position: [-2, -1, 1.5]\n"
      "    orientation: {look_at: [0, 0, 0]}\n");
  expect_same_rotation(scene.objects.at(0).parent_from_object.rotation, kReference, kNotationTolerance);
}

TEST(OrientationParse, NearlyUnitQuaternionIsNormalisedSilently) {
  // |q| = 1 + 5e-7 is within CONVENTIONS' 1e-6 of unit length.
  const double s = 1.0 + 5e-7;
  const Eigen::Quaterniond& q = kReference;
  for (const std::string& text :
       {fmt::format("{{w: {}, x: {}, y: {}, z: {}}}", num(s * q.w()), num(s * q.x()), num(s * q.y()), num(s * q.z())),
        fmt::format("{{wxyz: [{}, {}, {}, {}]}}", num(s * q.w()), num(s * q.x()), num(s * q.y()), num(s * q.z())),
        fmt::format("{{xyzw: [{}, {}, {}, {}]}}", num(s * q.x()), num(s * q.y()), num(s * q.z()), num(s * q.w()))}) {
    SCOPED_TRACE(text);
    const Eigen::Quaterniond parsed = parsed_rotation(text);
    EXPECT_NEAR(math::norm(parsed), 1.0, 1e-15);  // normalised to rounding, not left at 1 + 5e-7
    expect_same_rotation(parsed, kReference, kNotationTolerance);
  }
}

TEST(OrientationParse, TypedFourDecimalQuaternionIsNormalisedAndReported) {
  // CONVENTIONS' input rule: people type 0.7071 for sqrt(1/2); |q| = 0.99999040 is within 1e-3.
  const Scene scene = parse(cube_with("{w: 0.7071, x: 0, y: 0.7071, z: 0}"));
  const Eigen::Quaterniond q = scene.objects.at(0).parent_from_object.rotation;
  EXPECT_NEAR(math::norm(q), 1.0, 1e-15);  // one division
  expect_same_rotation(q, math::from_axis_angle(Eigen::Vector3d::UnitY(), std::numbers::pi / 2), 1e-15);
  EXPECT_EQ(scene.normalisations.quaternions, 1);
  EXPECT_NEAR(scene.normalisations.largest_correction, 1.0 - std::sqrt(2 * 0.7071 * 0.7071), 1e-15);
  EXPECT_EQ(scene.normalisations.largest_at.line, kLine);
  EXPECT_EQ(scene.normalisations.largest_at.column, kColumn);
}

TEST(OrientationParse, QuaternionAtTheInputBoundIsNormalisedBeyondItAnError) {
  // |q| = 1 + 1e-3 (to rounding: 1.0009999 keeps clear of the bound) is accepted and normalised.
  const Scene scene = parse(cube_with("{w: 1.0009999, x: 0, y: 0, z: 0}"));
  EXPECT_NEAR(scene.objects.at(0).parent_from_object.rotation.w(), 1.0, 1e-15);  // one rounding
  // 1 + 1.1e-3 is beyond the input rule's 1e-3: an error that names value, norm and remedy.
  expect_scene_error(cube_with("{w: 1.0011, x: 0, y: 0, z: 0}"), kLine, kColumn,
                     "quaternion wxyz(1.0011, 0, 0, 0) has norm 1.001");
  expect_scene_error(cube_with("{w: 1.0011, x: 0, y: 0, z: 0}"), kLine, kColumn,
                     "(norm within 0.001 of 1): normalise it");
  const std::string seq = "{wxyz: [1.0011, 0, 0, 0]}";
  expect_scene_error(cube_with(seq), kLine, column_of(seq, "["), "has norm 1.00");
  const std::string xyzw = "{xyzw: [0, 0, 0, 1.0011]}";
  expect_scene_error(cube_with(xyzw), kLine, column_of(xyzw, "["), "wxyz(1.0011, 0, 0, 0) has norm");
}

TEST(OrientationError, NonUnitQuaternionNamesValueAndNorm) {
  expect_scene_error(cube_with("{w: 2, x: 0, y: 0, z: 0}"), kLine, kColumn,
                     "quaternion wxyz(2, 0, 0, 0) has norm 2;");
  expect_scene_error(cube_with("{w: 1, x: 1, y: 0, z: 0}"), kLine, kColumn,
                     "quaternion wxyz(1, 1, 0, 0) has norm 1.41421356");
}

TEST(OrientationError, ZeroQuaternionIsAnError) {
  expect_scene_error(cube_with("{w: 0, x: 0, y: 0, z: 0}"), kLine, kColumn,
                     "quaternion wxyz(0, 0, 0, 0) is zero");
  const std::string seq = "{wxyz: [0, 0, 0, 0]}";
  expect_scene_error(cube_with(seq), kLine, column_of(seq, "["), "is zero");
}

TEST(OrientationError, NanPartIsAnErrorAtThatPart) {
  const std::string parts = "{w: .nan, x: 0, y: 0, z: 0}";
  expect_scene_error(cube_with(parts), kLine, column_of(parts, ".nan"),
                     "expected a finite number for w, got '.nan'");
  const std::string seq = "{wxyz: [1, 0, .inf, 0]}";
  expect_scene_error(cube_with(seq), kLine, column_of(seq, ".inf"), "expected a finite number for wxyz");
}

TEST(OrientationError, MixedNotationsAreAnError) {
  expect_scene_error(cube_with("{w: 1, axis: [0, 0, 1]}"), kLine, kColumn,
                     "orientation has keys 'w', 'axis' that belong to no single notation");
  expect_scene_error(cube_with("{wxyz: [1, 0, 0, 0], xyzw: [0, 0, 0, 1]}"), kLine, kColumn,
                     "belong to no single notation");
  expect_scene_error(cube_with("{axis: [0, 0, 1], angle_deg: 30, angle_rad: 0.5}"), kLine, kColumn,
                     "belong to no single notation");
  expect_scene_error(cube_with("{look_at: [0, 0, -1], matrix: [[1, 0, 0], [0, 1, 0], [0, 0, 1]]}"),
                     kLine, kColumn, "belong to no single notation");
}

TEST(OrientationError, MissingPartsAreNamed) {
  expect_scene_error(cube_with("{w: 1, x: 0, y: 0}"), kLine, kColumn,
                     "orientation by parts needs all of w, x, y, z; got 'w', 'x', 'y'");
  expect_scene_error(cube_with("{axis: [0, 0, 1]}"), kLine, kColumn, "axis needs angle_deg or angle_rad");
  expect_scene_error(cube_with("{angle_deg: 30}"), kLine, kColumn, "an angle needs an axis");
  expect_scene_error(cube_with("{up: [0, 1, 0]}"), kLine, kColumn, "up needs look_at");
  expect_scene_error(cube_with("{order: ZYX}"), kLine, kColumn, "order needs euler_deg or euler_rad");
  expect_scene_error(cube_with("{}"), kLine, kColumn, "orientation is empty");
}

TEST(OrientationError, UnknownKeySuggestsNearest) {
  const std::string text = "{axis: [0, 0, 1], angle_dg: 30}";
  expect_scene_error(cube_with(text), kLine, column_of(text, "angle_dg"),
                     "unknown key 'angle_dg' in orientation (did you mean 'angle_deg'?)");
}

TEST(OrientationError, WrongTypeIsAnError) {
  expect_scene_error(cube_with("30"), kLine, kColumn, "expected a mapping for orientation, got '30'");
  const std::string seq = "{wxyz: [1, 0, 0]}";
  expect_scene_error(cube_with(seq), kLine, column_of(seq, "["),
                     "expected a sequence of 4 numbers for wxyz, got a sequence of 3");
}

TEST(OrientationError, ZeroAxisIsAnError) {
  const std::string text = "{axis: [0, 0, 0], angle_deg: 30}";
  expect_scene_error(cube_with(text), kLine, column_of(text, "["), "axis [0, 0, 0] has no direction");
}

TEST(OrientationError, EulerWithoutOrderIsAnError) {
  expect_scene_error(cube_with("{euler_deg: [10, 20, 30]}"), kLine, kColumn,
                     "Euler angles need an explicit order");
  expect_scene_error(cube_with("{euler_rad: [0.1, 0.2, 0.3]}"), kLine, kColumn,
                     "Euler angles need an explicit order");
}

TEST(OrientationError, BadEulerOrderIsAnError) {
  for (const char* order : {"ZZY", "XYz", "ABC", "ZY", "ZYXZ"}) {
    SCOPED_TRACE(order);
    const std::string text = fmt::format("{{euler_deg: [10, 20, 30], order: {}}}", order);
    expect_scene_error(cube_with(text), kLine, column_of(text, order),
                       fmt::format("Euler order '{}' is not a sequence", order));
  }
}

TEST(OrientationError, LookAtTargetAtThePositionIsAnError) {
  const std::string text = "{look_at: [1, 2, 3]}";
  const std::string doc =
      "camera:\n"
      "  position: [1, 2, 3]\n"
      "  orientation: " + text + "\n";
  // "  orientation: " is 15 characters: the mapping starts at column 16.
  expect_scene_error(doc, 3, 16 + static_cast<int>(text.find('[')),
                     "look_at target [1, 2, 3] equals the position");
}

TEST(OrientationError, UpParallelToTheViewIsAnError) {
  // The default camera position is [0, 0, 5] only without a camera section; here it is the
  // origin, so looking at [0, 0, -4] is a view along -Z.
  const std::string along = "{look_at: [0, 0, -4], up: [0, 0, 2]}";
  expect_scene_error(cube_with(along), kLine, column_of(along, "[0, 0, 2]"),
                     "up [0, 0, 2] is parallel to the view direction [0, 0, -4]");
  const std::string against = "{look_at: [0, 0, -4], up: [0, 0, -1]}";
  expect_scene_error(cube_with(against), kLine, column_of(against, "[0, 0, -1]"), "is parallel to the view");
  // With the default up (+Y), looking straight down has no image up either: the error points at
  // the target, as there is no up to point at.
  const std::string down = "{look_at: [0, -3, 0]}";
  expect_scene_error(cube_with(down), kLine, column_of(down, "["), "up [0, 1, 0] is parallel to the view");
  const std::string zero = "{look_at: [0, 0, -4], up: [0, 0, 0]}";
  expect_scene_error(cube_with(zero), kLine, column_of(zero, "[0, 0, 0]"), "up must not be zero");
}

TEST(OrientationError, NonRotationMatrixIsAnError) {
  const std::string scaled = "{matrix: [[2, 0, 0], [0, 2, 0], [0, 0, 2]]}";
  expect_scene_error(cube_with(scaled), kLine, column_of(scaled, "[["), "matrix is not a rotation");
  // A reflection is orthonormal but has determinant -1.
  const std::string reflection = "{matrix: [[1, 0, 0], [0, 1, 0], [0, 0, -1]]}";
  expect_scene_error(cube_with(reflection), kLine, column_of(reflection, "[["), "det = -1");
  // Off orthonormal by 1.1e-3 (an entry of RᵀR − I), beyond the 1e-3 that is projected.
  const std::string skewed = "{matrix: [[1, 0.0011, 0], [0, 1, 0], [0, 0, 1]]}";
  expect_scene_error(cube_with(skewed), kLine, column_of(skewed, "[["),
                     "matrix is not a rotation: max |RᵀR − I| = 0.0011");
}

TEST(OrientationParse, NearlyOrthonormalMatrixIsProjectedToTheNearestRotation) {
  // A 90° turn about z printed with 4 decimals, and skewed by 9e-4: within 1e-3, projected.
  const std::string rounded = "{matrix: [[0, -1, 0], [1, 0.0009, 0], [0, 0, 1]]}";
  const Scene scene = parse(cube_with(rounded));
  const Eigen::Quaterniond q = scene.objects.at(0).parent_from_object.rotation;
  EXPECT_NEAR(math::norm(q), 1.0, 1e-15);
  EXPECT_TRUE(math::is_rotation_matrix(math::to_rotation_matrix(q), 1e-14));
  // The nearest rotation of [[0, -1], [1, e]] turns by 90° − e/2 (to first order in e).
  expect_same_rotation(q, math::from_axis_angle(Eigen::Vector3d::UnitZ(), std::numbers::pi / 2 - 0.00045), 1e-9);
  EXPECT_EQ(scene.normalisations.matrices, 1);
}

TEST(OrientationError, WrongMatrixShapeIsAnError) {
  const std::string two_rows = "{matrix: [[1, 0, 0], [0, 1, 0]]}";
  expect_scene_error(cube_with(two_rows), kLine, column_of(two_rows, "[["),
                     "expected 3 rows of 3 numbers for matrix, got a sequence of 2");
  const std::string short_row = "{matrix: [[1, 0, 0], [0, 1], [0, 0, 1]]}";
  expect_scene_error(cube_with(short_row), kLine, column_of(short_row, "[0, 1]"),
                     "expected a sequence of 3 numbers for a matrix row, got a sequence of 2");
  const std::string flat = "{matrix: [1, 0, 0, 0, 1, 0, 0, 0, 1]}";
  expect_scene_error(cube_with(flat), kLine, column_of(flat, "["), "for matrix");
}

}  // namespace
}  // namespace quatcam::scene::test
