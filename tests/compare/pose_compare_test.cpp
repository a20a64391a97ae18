// Pose goldens: camera paths read back from quatcam's json and TUM, compared frame by frame.
// The sequences are built by hand and written with pose_formats' writers, so the reader is
// checked against the writer, and the errors against values computed here.

#include "compare/pose_compare.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "base/error.h"
#include "math/rotation.h"
#include "poses/pose_formats.h"
#include "scene/scene_test_support.h"
#include "support/expect_error.h"

namespace quatcam::compare {
namespace {

using namespace quatcam::scene::test;  // parse, expect_scene_error, expect_same_rotation, ...

using quatcam::test::expect_input_error;
using quatcam::test::expect_precondition_error;
using quatcam::test::kNoSourceLoc;

using quatcam::scene::test::expect_input_error;

// Reading back what the writers wrote: shortest round-trip decimals, and TUM's OpenCV frame
// turned back by an exact permutation with signs, so only normalised_within may touch the last
// bit of a quaternion part.
constexpr double kRoundTrip = 1e-15;
// atan2 and one quaternion product on values near 1e-3: a few ulps.
constexpr double kAngleTol = 1e-12;

poses::PoseSequence three_frames() {
  poses::PoseSequence s;
  s.width = 64;
  s.height = 48;
  s.fps = 4.0;
  s.intrinsics = camera::Intrinsics{100, 100, 31.5, 23.5};
  for (int i = 0; i < 3; ++i) {
    poses::FrameRecord f;
    f.frame = i;
    f.t_s = i / 4.0;
    f.file = fmt::format("frame_{:04}.png", i);
    f.world_from_camera.rotation = math::from_axis_angle(Eigen::Vector3d(0, 1, 0), 0.3 * i);
    f.world_from_camera.translation = Eigen::Vector3d(1.0 * i, 2.0, 3.0);
    s.frames.push_back(f);
  }
  return s;
}

TEST(PoseCompare, JsonAndTumReadBackTheWrittenPath) {
  const poses::PoseSequence s = three_frames();
  const poses::CameraPath json = poses::parse_camera_path(poses::to_quatcam_json(s), "poses.json");
  const poses::CameraPath tum = poses::parse_camera_path(poses::to_tum(s), "poses.tum");
  EXPECT_EQ(json.format, "json");
  EXPECT_EQ(tum.format, "tum");
  ASSERT_EQ(json.samples.size(), 3u);
  ASSERT_EQ(tum.samples.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    for (const poses::CameraPath* path : {&json, &tum}) {
      const poses::CameraSample& sample = path->samples[i];
      EXPECT_EQ(sample.frame, static_cast<int>(i));
      EXPECT_EQ(sample.time_s, s.frames[i].t_s);
      EXPECT_TRUE(sample.world_from_camera.translation == s.frames[i].world_from_camera.translation);
      expect_same_rotation(sample.world_from_camera.rotation, s.frames[i].world_from_camera.rotation,
                           kRoundTrip);
    }
  }
  EXPECT_GT(tum.samples[0].line, 1);  // after the header comments
}

TEST(PoseCompare, IdenticalPathsPassExactlyAcrossFormats) {
  const poses::PoseSequence s = three_frames();
  const PoseComparison c = compare_camera_paths(poses::parse_camera_path(poses::to_quatcam_json(s), "a"),
                                                poses::parse_camera_path(poses::to_tum(s), "b"), {});
  ASSERT_EQ(c.frames.size(), 3u);
  EXPECT_FALSE(c.count_mismatch);
  EXPECT_EQ(c.max_position_error, 0.0);
  EXPECT_LE(c.max_angle_rad, kAngleTol);
  // json vs json is bit-exact: the angle is exactly 0.
  const PoseComparison same = compare_camera_paths(poses::parse_camera_path(poses::to_quatcam_json(s), "a"),
                                                   poses::parse_camera_path(poses::to_quatcam_json(s), "b"), {});
  EXPECT_EQ(same.max_angle_rad, 0.0);
  EXPECT_TRUE(same.passed);
}

TEST(PoseCompare, ReportsPositionErrorAndAngleAgainstTolerances) {
  const poses::PoseSequence expected = three_frames();
  poses::PoseSequence actual = expected;
  // Frame 1: 3 mm off along x and z (|(0.003, 0, 0.004)| = 0.005), turned 0.5° more about Y.
  actual.frames[1].world_from_camera.translation += Eigen::Vector3d(0.003, 0.0, 0.004);
  const double half_degree = 0.5 * std::numbers::pi / 180.0;
  actual.frames[1].world_from_camera.rotation =
      math::from_axis_angle(Eigen::Vector3d(0, 1, 0), 0.3 + half_degree);
  const poses::CameraPath a = poses::parse_camera_path(poses::to_quatcam_json(actual), "a");
  const poses::CameraPath b = poses::parse_camera_path(poses::to_quatcam_json(expected), "b");

  const PoseComparison strict = compare_camera_paths(a, b, {});
  ASSERT_EQ(strict.frames.size(), 3u);
  EXPECT_TRUE(strict.frames[0].passed);
  EXPECT_FALSE(strict.frames[1].passed);
  EXPECT_NEAR(strict.frames[1].position_error, 0.005, 1e-15);
  EXPECT_NEAR(strict.frames[1].angle_rad, half_degree, kAngleTol);
  EXPECT_NEAR(strict.max_angle_rad, half_degree, kAngleTol);
  EXPECT_FALSE(strict.passed);
  EXPECT_EQ(to_string(strict.frames[1]),
            "frame 1 (t 0.25 s): position error 0.005 m, angle 0.5 deg: failed");
  EXPECT_EQ(to_string(strict), "poses: 3 frames, max position error 0.005 m, max angle 0.5 deg: failed");

  PoseCompareOptions loose;
  loose.max_position_error = 0.006;
  loose.max_angle_rad = 2 * half_degree;
  EXPECT_TRUE(compare_camera_paths(a, b, loose).passed);
  loose.max_position_error = 0.004;
  EXPECT_FALSE(compare_camera_paths(a, b, loose).passed);
}

TEST(PoseCompare, QAndMinusQAreTheSameRotation) {
  const Eigen::Quaterniond q = math::from_axis_angle(Eigen::Vector3d(1, 2, 3), 2.0);
  const Eigen::Quaterniond minus_q = math::from_wxyz(-q.w(), -q.x(), -q.y(), -q.z());
  EXPECT_EQ(math::angular_distance(q, minus_q), 0.0);
  // A 180° turn is π away from the identity, whichever sign it is written with.
  const Eigen::Quaterniond half_turn = math::from_wxyz(0, 0, 1, 0);
  EXPECT_NEAR(math::angular_distance(Eigen::Quaterniond::Identity(), half_turn), std::numbers::pi,
              kAngleTol);
  expect_precondition_error([&] { (void)math::angular_distance(math::from_wxyz(2, 0, 0, 0), q); },
                            "angular_distance", "unit_a = wxyz(2, 0, 0, 0) has norm 2");

  const std::string tum_a = "0 1 2 3 0 0 0 1\n";
  const std::string tum_b = "0 1 2 3 -0 -0 -0 -1\n";
  EXPECT_TRUE(compare_camera_paths(poses::parse_camera_path(tum_a, "a"), poses::parse_camera_path(tum_b, "b"),
                                   {})
                  .passed);
}

TEST(PoseCompare, CountAndTimeMismatchFail) {
  const poses::PoseSequence s = three_frames();
  poses::PoseSequence fewer = s;
  fewer.frames.pop_back();
  const PoseComparison c = compare_camera_paths(poses::parse_camera_path(poses::to_tum(fewer), "a"),
                                                poses::parse_camera_path(poses::to_tum(s), "b"), {});
  EXPECT_TRUE(c.count_mismatch);
  EXPECT_EQ(c.frames.size(), 2u);
  EXPECT_FALSE(c.passed);
  EXPECT_EQ(to_string(c), "poses: 2 frames in actual, 3 in expected, max position error 0 m, max "
                          "angle 0 deg: failed");
  poses::PoseSequence later = s;
  later.frames[2].t_s = 0.6;
  const PoseComparison t = compare_camera_paths(poses::parse_camera_path(poses::to_tum(later), "a"),
                                                poses::parse_camera_path(poses::to_tum(s), "b"), {});
  EXPECT_TRUE(t.frames[2].time_mismatch);
  EXPECT_FALSE(t.passed);
  EXPECT_EQ(to_string(t.frames[2]),
            "frame 2 (t 0.6 s vs 0.5 s): position error 0 m, angle 0 deg: failed");
}

TEST(PoseCompare, BadFilesAreInputErrorsNamingWhere) {
  expect_input_error([] { poses::parse_camera_path("# header\n0 1 2 3 0 0 0\n", "p.tum"); }, 2, 1,
                     "8 numbers", "p.tum");
  // The column of the offending field (the number; for a quaternion, its first part qx).
  expect_input_error([] { poses::parse_camera_path("0 1 2 x 0 0 0 1\n", "p.tum"); }, 1, 7,
                     "'x' is not a number", "p.tum");
  expect_input_error([] { poses::parse_camera_path("0 1 2 3 0 0 0 2\n", "p.tum"); }, 1, 9, "norm",
                     "p.tum");
  expect_input_error(
      [] { poses::parse_camera_path("{\"frames\": [{\"frame\": 0, \"time\": 0}]}", "p.json"); }, 0, 0,
      "frames[0] lacks \"camera\"", "p.json");
  expect_input_error([] { poses::parse_camera_path("{\"frames\": [", "p.json"); }, 0, 0,
                     "not valid JSON", "p.json");
  expect_input_error([] { poses::parse_camera_path("{}", "p.json"); }, 0, 0, "lacks \"frames\"",
                     "p.json");
  expect_input_error([] { poses::read_camera_path("/nonexistent/poses.json"); }, 0, 0,
                     "cannot read pose file", "/nonexistent/poses.json");
}

TEST(PoseCompare, BadOptionsAreRefused) {
  PoseCompareOptions options;
  options.max_position_error = -1;
  expect_input_error([&] { (void)validate(options); }, kNoSourceLoc,
                     "max position error -1 must be finite and >= 0");
  options.max_position_error = NAN;
  expect_input_error([&] { (void)validate(options); }, kNoSourceLoc,
                     "max position error nan must be finite and >= 0");
  options = {};
  options.max_angle_rad = 4.0;
  expect_input_error([&] { (void)validate(options); }, kNoSourceLoc,
                     "max angle 229.1831180523293 deg must be in [0, 180]");
  expect_precondition_error([&] { (void)compare_camera_paths({}, {}, options); },
                            "compare_camera_paths",
                            "max angle 229.1831180523293 deg must be in [0, 180]");
  EXPECT_TRUE(compare_camera_paths({}, {}, {}).passed);  // two empty paths agree
}

}  // namespace
}  // namespace quatcam::compare
