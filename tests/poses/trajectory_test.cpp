// Recorded trajectories: each reader (TUM, KITTI, COLMAP images.txt, nerfstudio camera_path.json,
// CSV with EuRoC's header), the conventions each fixes or takes from the scene, the conversion
// into quatcam's frame, interpolation between samples in a scene, round trips through the
// writers, and every input error with file:line:column. Expected poses are built here from
// Eigen's AngleAxis and matrices, not from the code under test.

#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <numbers>
#include <sstream>
#include <string>

#include "base/error.h"
#include "math/pose.h"
#include "poses/camera_path.h"
#include "poses/pose_formats.h"
#include "poses/trajectory.h"
#include "scene/scene.h"
#include "scene/scene_test_support.h"
#include "support/expect_error.h"
#include "test_paths.h"

namespace quatcam::poses::test {
namespace {

using namespace quatcam::scene::test;  // parse, expect_scene_error, expect_same_rotation, ...

using quatcam::test::expect_precondition_error;

namespace fs = std::filesystem;

constexpr double kPi = std::numbers::pi;
// Values typed in a file carried through an inversion, a normalisation or one matrix-to-quaternion
// conversion in double.
constexpr double kExact = 1e-12;
// Six-decimal data (EuRoC) is only as unit as its rounding: compare with that.
constexpr double kSixDecimals = 1e-6;

fs::path data(const std::string& name) { return fs::path(quatcam::test::kTestDataDir) / "trajectories" / name; }

Eigen::Quaterniond about(const Eigen::Vector3d& axis, double deg) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(deg * kPi / 180.0, axis.normalized()));
}
// gl_from_cv: the OpenCV camera frame is the OpenGL one turned 180° about X (CONVENTIONS).
const Eigen::Quaterniond kGlFromCv = about(Eigen::Vector3d::UnitX(), 180.0);

TrajectoryOptions options(TrajectoryFormat format, TrajectoryRole role = TrajectoryRole::camera) {
  TrajectoryOptions o;
  o.format = format;
  o.role = role;
  return o;
}

// ---- TUM ---------------------------------------------------------------------------------------

TEST(Trajectory, TumIsCameraToWorldOfTheOpenCvFrameXyzwInSeconds) {
  const Trajectory t = read_trajectory(data("tum_groundtruth.txt"), options(TrajectoryFormat::tum));
  ASSERT_EQ(t.samples.size(), 2u);
  EXPECT_EQ(t.samples[0].t_s, 10.0);
  EXPECT_EQ(t.samples[1].t_s, 12.0);
  EXPECT_EQ(t.samples[0].loc.line, 5);  // after three comment lines and a blank one
  scene::test::expect_near_vector(t.samples[0].pose.translation, Eigen::Vector3d(1, 2, 3), 0.0);
  // An identity OpenCV orientation: the camera looks along world +Z with image-down world +Y, so
  // its OpenGL orientation is 180° about X.
  expect_same_rotation(t.samples[0].pose.rotation, kGlFromCv, kExact);
  EXPECT_NEAR((t.samples[0].pose.rotation * Eigen::Vector3d(0, 0, -1) - Eigen::Vector3d::UnitZ()).norm(), 0.0, kExact);
  // xyzw (0, s, 0, s): 90° about y for the OpenCV frame.
  expect_same_rotation(t.samples[1].pose.rotation, about(Eigen::Vector3d::UnitY(), 90.0) * kGlFromCv, kExact);
}

TEST(Trajectory, AnObjectKeepsTheFilesFrame) {
  const Trajectory t =
      read_trajectory(data("tum_groundtruth.txt"), options(TrajectoryFormat::tum, TrajectoryRole::object));
  expect_same_rotation(t.samples[0].pose.rotation, Eigen::Quaterniond::Identity(), 0.0);
  expect_same_rotation(t.samples[1].pose.rotation, about(Eigen::Vector3d::UnitY(), 90.0), kExact);
}

TEST(Trajectory, TimeScaleThenOffsetGiveTheScenesClock) {
  TrajectoryOptions o = options(TrajectoryFormat::tum);
  o.time_scale = 0.5;
  o.time_offset_s = -5.0;
  const Trajectory t = read_trajectory(data("tum_groundtruth.txt"), o);
  EXPECT_EQ(t.samples[0].t_s, 0.0);  // 0.5 · 10 − 5
  EXPECT_EQ(t.samples[1].t_s, 1.0);  // 0.5 · 12 − 5
}

TEST(Trajectory, MalformedLinesNameFileLineAndColumn) {
  const std::string file = data("tum_malformed.txt").string();
  expect_input_error([&] { read_trajectory(file, options(TrajectoryFormat::tum)); }, 3, 1,
                     "a TUM line has 8 numbers 'timestamp tx ty tz qx qy qz qw', this one 7", file);
  expect_input_error([] { parse_trajectory("0 1 2 x 0 0 0 1\n", "p.tum", options(TrajectoryFormat::tum)); }, 1, 7,
                     "'x' is not a number (expected tz)", "p.tum");
  expect_input_error([] { parse_trajectory("0 1 2 3 0 0 0 1e999\n", "p.tum", options(TrajectoryFormat::tum)); },
                     1, 15, "not a number", "p.tum");  // out of range: from_chars refuses it
  expect_input_error([] { parse_trajectory("  0 1 2 3 0 0 0 nan\n", "p.tum", options(TrajectoryFormat::tum)); },
                     1, 17, "qw = nan is not finite", "p.tum");
  expect_input_error([] { parse_trajectory("# only comments\n\n", "p.tum", options(TrajectoryFormat::tum)); }, 0, 0,
                     "the tum trajectory holds no pose", "p.tum");
}

TEST(Trajectory, NonUnitQuaternionIsReportedWithItsLineOrNormalisedWithinTheBound) {
  const std::string file = data("tum_non_unit.txt").string();
  // (0, 0, 0.5, 0.5) has norm 0.70710678: the error names the value and its norm at qx's column.
  expect_input_error([&] { read_trajectory(file, options(TrajectoryFormat::tum)); }, 3, 11, "norm 0.70710678", file);
  expect_input_error([&] { read_trajectory(file, options(TrajectoryFormat::tum)); }, 3, 11, "wxyz(0.5, 0, 0, 0.5)", file);
  // Within 1e-3 of unit (CONVENTIONS' input rule): normalised; beyond it an error.
  const Trajectory t =
      parse_trajectory("0 0 0 0 0 0 0 1.0009\n", "p.tum", options(TrajectoryFormat::tum, TrajectoryRole::object));
  EXPECT_NEAR(t.samples[0].pose.rotation.norm(), 1.0, 1e-15);
  expect_input_error(
      [] { parse_trajectory("0 0 0 0 0 0 0 1.0011\n", "p.tum", options(TrajectoryFormat::tum)); }, 1, 9,
      "has norm 1.001", "p.tum");
  expect_input_error(
      [] { parse_trajectory("0 0 0 0 0 0 0 1.0011\n", "p.tum", options(TrajectoryFormat::tum)); }, 1, 9,
      "normalise it", "p.tum");
}

TEST(Trajectory, RealTumGroundTruthWithFourDecimalsLoadsAndReportsItsCorrection) {
  // A TUM RGB-D groundtruth.txt line as published, 4 decimals (issue 18): |q| = 0.99995728…
  const std::string line = "1305031102.175304 1.3405 0.6266 1.6575 0.6574 0.6126 -0.2949 -0.3248\n";
  const Trajectory t = parse_trajectory(line, "groundtruth.txt", options(TrajectoryFormat::tum));
  ASSERT_EQ(t.samples.size(), 1u);
  EXPECT_NEAR(t.samples[0].pose.rotation.norm(), 1.0, 1e-15);
  EXPECT_EQ(t.normalisations.quaternions, 1);
  const double n = std::sqrt(0.6574 * 0.6574 + 0.6126 * 0.6126 + 0.2949 * 0.2949 + 0.3248 * 0.3248);
  EXPECT_NEAR(t.normalisations.largest_correction, 1.0 - n, 1e-15);
  EXPECT_EQ(quatcam::to_string(t.normalisations.largest_at), "groundtruth.txt:1:40");  // qx's column
}

TEST(Trajectory, NearlyOrthonormalKittiMatrixIsProjectedFartherOffAnError) {
  TrajectoryOptions o = options(TrajectoryFormat::kitti);
  o.rate_hz = 10.0;
  // R = I with a 9e-4 skew: within 1e-3 of orthonormal, projected to the nearest rotation.
  const Trajectory t = parse_trajectory("1 0.0009 0 0 0 1 0 0 0 0 1 0\n", "poses.txt", o);
  EXPECT_NEAR(t.samples[0].pose.rotation.norm(), 1.0, 1e-15);
  EXPECT_EQ(t.normalisations.matrices, 1);
  expect_input_error([&] { parse_trajectory("1 0.0011 0 0 0 1 0 0 0 0 1 0\n", "poses.txt", o); }, 1, 1,
                     "the rotation part is not a rotation: max |RᵀR − I| = 0.0011", "poses.txt");
}

TEST(Trajectory, TimesMustIncrease) {
  expect_input_error([] { parse_trajectory("1 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n", "p.tum", options(TrajectoryFormat::tum)); },
                     2, 1, "time 1 s repeats the previous sample's 1 s (line 1)", "p.tum");
  expect_input_error([] { parse_trajectory("2 0 0 0 0 0 0 1\n1 0 0 0 0 0 0 1\n", "p.tum", options(TrajectoryFormat::tum)); },
                     2, 1, "comes before", "p.tum");
}

// ---- KITTI -------------------------------------------------------------------------------------

TEST(Trajectory, KittiIsRowMajorCameraToWorldOfTheOpenCvFrameWithTimesOrRate) {
  TrajectoryOptions o = options(TrajectoryFormat::kitti);
  o.times_file = data("kitti_times.txt");
  const Trajectory t = read_trajectory(data("kitti_poses.txt"), o);
  ASSERT_EQ(t.samples.size(), 2u);
  EXPECT_EQ(t.samples[0].t_s, 0.0);
  EXPECT_EQ(t.samples[1].t_s, 0.1);
  scene::test::expect_near_vector(t.samples[1].pose.translation, Eigen::Vector3d(0, 0, 2), 0.0);
  // Rows [0 0 1; 0 1 0; -1 0 0] are 90° about y (row-major: not its transpose, −90°).
  expect_same_rotation(t.samples[1].pose.rotation, about(Eigen::Vector3d::UnitY(), 90.0) * kGlFromCv, kExact);

  TrajectoryOptions r = options(TrajectoryFormat::kitti);
  r.rate_hz = 4.0;
  const Trajectory at_rate = read_trajectory(data("kitti_poses.txt"), r);
  EXPECT_EQ(at_rate.samples[1].t_s, 0.25);
}

TEST(Trajectory, KittiErrors) {
  TrajectoryOptions o = options(TrajectoryFormat::kitti);
  o.rate_hz = 1.0;
  const std::string bad = data("kitti_not_rotation.txt").string();
  expect_input_error([&] { read_trajectory(bad, o); }, 2, 1, "not a rotation", bad);
  expect_input_error([&] { parse_trajectory("1 0 0 0 0 1 0 0 0 0 1\n", "k.txt", o); }, 1, 1, "12 numbers", "k.txt");

  TrajectoryOptions short_times = options(TrajectoryFormat::kitti);
  short_times.times_file = data("kitti_times_short.txt");
  const std::string times = data("kitti_times_short.txt").string();
  expect_input_error([&] { read_trajectory(data("kitti_poses.txt"), short_times); }, 1, 0,
                     "1 times for the 2 poses", times);

  TrajectoryOptions neither = options(TrajectoryFormat::kitti);
  neither.given_at = SourceLoc{"scene.yaml", 4, 9};
  expect_input_error([&] { read_trajectory(data("kitti_poses.txt"), neither); }, 4, 9,
                     "give times: FILE (one time in seconds per pose) or rate: HZ");
}

// ---- COLMAP ------------------------------------------------------------------------------------

TEST(Trajectory, ColmapWorldToCameraIsInvertedAndOrderedByImageId) {
  TrajectoryOptions o = options(TrajectoryFormat::colmap);
  o.rate_hz = 2.0;
  const Trajectory t = read_trajectory(data("colmap_images.txt"), o);
  ASSERT_EQ(t.samples.size(), 2u);
  // Image 1 (listed second): R_cw = I, t = (0, 0, 5) → centre −R_cwᵀ t = (0, 0, −5), at (1 − 1) / 2.
  EXPECT_EQ(t.samples[0].t_s, 0.0);
  EXPECT_EQ(t.samples[0].loc.line, 7);
  scene::test::expect_near_vector(t.samples[0].pose.translation, Eigen::Vector3d(0, 0, -5), 0.0);
  expect_same_rotation(t.samples[0].pose.rotation, kGlFromCv, kExact);
  // Image 2: R_cw = 90° about y, t = (1, 2, 3): world_from_cv = R_cwᵀ, centre = −R_cwᵀ t.
  const Eigen::Matrix3d r_cw = about(Eigen::Vector3d::UnitY(), 90.0).toRotationMatrix();
  const Eigen::Vector3d centre = -r_cw.transpose() * Eigen::Vector3d(1, 2, 3);
  EXPECT_EQ(t.samples[1].t_s, 0.5);
  scene::test::expect_near_vector(t.samples[1].pose.translation, centre, kExact);
  expect_same_rotation(t.samples[1].pose.rotation, Eigen::Quaterniond(r_cw.transpose()) * kGlFromCv, kExact);
  // The camera looks along its OpenCV +z: the world's R_cwᵀ (0, 0, 1) = (−1, 0, 0).
  scene::test::expect_near_vector(t.samples[1].pose.rotation * Eigen::Vector3d(0, 0, -1), Eigen::Vector3d(-1, 0, 0), kExact);
}

TEST(Trajectory, ColmapErrors) {
  TrajectoryOptions o = options(TrajectoryFormat::colmap);
  o.rate_hz = 1.0;
  expect_input_error([&] { parse_trajectory("1 1 0 0 0 0 0 0 1 a.png\n", "images.txt", o); }, 1, 1,
                     "image 1 lacks its POINTS2D line", "images.txt");
  expect_input_error([&] { parse_trajectory("1 1 0 0 0 0 0 0 1 a.png\n2 1 0 0 0 0 0 0 1 b.png\n", "images.txt", o); },
                     2, 1, "POINTS2D line of image 1 has 10 fields", "images.txt");
  expect_input_error([&] { parse_trajectory("0 1 0 0 0 0 0 0 1 a.png\n\n", "images.txt", o); }, 1, 1,
                     "IMAGE_ID '0' is not a positive integer", "images.txt");
  expect_input_error(
      [&] { parse_trajectory("1 1 0 0 0 0 0 0 1 a.png\n\n1 1 0 0 0 0 0 0 1 b.png\n\n", "images.txt", o); }, 3, 1,
      "IMAGE_ID 1 appears twice (also at line 1)", "images.txt");
  expect_input_error([&] { parse_trajectory("1 2 0 0 0 0 0 0 1 a.png\n\n", "images.txt", o); }, 1, 3, "norm 2",
                     "images.txt");
  TrajectoryOptions no_rate = options(TrajectoryFormat::colmap);
  no_rate.given_at = SourceLoc{"scene.yaml", 3, 5};
  expect_input_error([&] { parse_trajectory("", "images.txt", no_rate); }, 3, 5, "give rate: HZ");
  // Read without a scene, the error names the file itself.
  expect_input_error([&] { parse_trajectory("", "images.txt", options(TrajectoryFormat::colmap)); }, 0, 0,
                     "give rate: HZ", "images.txt");
}

TEST(CameraPath, ColmapImagesAreToldByContentAndNeedNoRate) {
  // tests/data's COLMAP file is not named images.txt: its 10-field image lines tell it.
  const std::string text = "# comment\n2 1 0 0 0 0 0 5 1 b.png\n\n1 1 0 0 0 0 0 3 1 a.png\n\n";
  EXPECT_TRUE(looks_like_colmap_images(text));
  EXPECT_FALSE(looks_like_colmap_images("# t tx ty tz qx qy qz qw\n0 1 2 3 0 0 0 1\n"));
  const CameraPath path = parse_camera_path(text, "colmap_images.txt");
  EXPECT_EQ(path.format, "colmap");
  EXPECT_FALSE(path.has_times);
  ASSERT_EQ(path.samples.size(), 2u);
  // Frame N is the Nth image in IMAGE_ID order; world-to-camera inverted (t = −R^T t_wc).
  EXPECT_EQ(path.samples[0].frame, 0);
  EXPECT_EQ(path.samples[0].line, 4);
  scene::test::expect_near_vector(path.samples[0].world_from_camera.translation, Eigen::Vector3d(0, 0, -3), 0.0);
  EXPECT_EQ(path.samples[1].line, 2);
  const CameraPath file = read_camera_path(data("colmap_images.txt"));
  EXPECT_EQ(file.format, "colmap");
  EXPECT_EQ(file.samples.size(), 2u);
  EXPECT_EQ(read_camera_path(data("tum_groundtruth.txt")).format, "tum");
}

// ---- nerfstudio --------------------------------------------------------------------------------

TEST(Trajectory, NerfstudioCameraPathIsRowMajorCameraToWorldOpenGlOverSeconds) {
  const Trajectory t = read_trajectory(data("nerfstudio_camera_path.json"), options(TrajectoryFormat::nerfstudio));
  ASSERT_EQ(t.samples.size(), 2u);
  // Two cameras over 2 seconds: fps = 1, frame i at i s.
  EXPECT_EQ(t.samples[0].t_s, 0.0);
  EXPECT_EQ(t.samples[1].t_s, 1.0);
  EXPECT_EQ(t.samples[0].loc.line, 7);  // the camera's object
  scene::test::expect_near_vector(t.samples[0].pose.translation, Eigen::Vector3d(0, 1.5, 4), 0.0);
  expect_same_rotation(t.samples[0].pose.rotation, Eigen::Quaterniond::Identity(), 0.0);  // no axes turned
  scene::test::expect_near_vector(t.samples[1].pose.translation, Eigen::Vector3d(2, 1.5, 4), 0.0);
  expect_same_rotation(t.samples[1].pose.rotation, about(Eigen::Vector3d::UnitY(), 90.0), kExact);
}

TEST(Trajectory, NerfstudioErrorsAreLocatedInTheJson) {
  const auto o = options(TrajectoryFormat::nerfstudio);
  const std::string head = "{\"render_height\": 4, \"render_width\": 4, \"seconds\": 1,\n \"camera_path\": [\n";
  expect_input_error([&] { parse_trajectory(fmt::format("{}{}", head, "  {\"camera_to_world\": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 1, 1]}]}"), "p.json", o); },
                     3, 23, "last row of camera_to_world", "p.json");
  expect_input_error([&] { parse_trajectory(fmt::format("{}{}", head, "  {\"camera_to_world\": [1, 0, 0]}]}"), "p.json", o); }, 3, 23,
                     "expected a sequence of 16 numbers", "p.json");
  expect_input_error([&] { parse_trajectory(fmt::format("{}{}", head, "  {\"camera_to_world\": [2, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], \"fov\": 50}]}"), "p.json", o); },
                     3, 23, "not a rotation", "p.json");
  expect_input_error([&] { parse_trajectory(fmt::format("{}{}", head, "  {\"camera_to_world\": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1], \"fov\": 180}]}"), "p.json", o); },
                     3, 80, "fov = 180", "p.json");
  expect_input_error([&] { parse_trajectory("{\"render_height\": 4, \"render_width\": 4, \"camera_path\": []}", "p.json", o); },
                     1, 1, "lacks \"seconds\"", "p.json");
  expect_input_error([&] { parse_trajectory("{\"seconds\": 1,\n \"camera_path\": [}\n", "p.json", o); }, 2, 18, "not valid JSON", "p.json");
}

// ---- CSV ---------------------------------------------------------------------------------------

TEST(Trajectory, EurocCsvHeaderImpliesColumnsWFirstAndNanoseconds) {
  TrajectoryOptions o = options(TrajectoryFormat::csv, TrajectoryRole::object);
  o.direction = PoseDirection::camera_to_world;  // EuRoC: the pose of the body S in the world R
  o.time_offset_s = -1403636580.0;
  const Trajectory t = read_trajectory(data("euroc_groundtruth.csv"), o);
  ASSERT_EQ(t.samples.size(), 2u);
  // 1403636580838555648 ns as a double of seconds holds 2.4e-7 s (its magnitude, 1.4e9 s).
  EXPECT_NEAR(t.samples[0].t_s, 0.838555648, 5e-7);
  EXPECT_NEAR(t.samples[1].t_s - t.samples[0].t_s, 0.00499968, 5e-7);
  scene::test::expect_near_vector(t.samples[0].pose.translation, Eigen::Vector3d(4.688319, -1.786938, 0.783338), 0.0);
  // q_RS_w first in the file: wxyz(0.534108, -0.153029, -0.827383, -0.082152), normalised.
  const Eigen::Quaterniond expected = Eigen::Quaterniond(0.534108, -0.153029, -0.827383, -0.082152).normalized();  // Eigen's (w, x, y, z)
  expect_same_rotation(t.samples[0].pose.rotation, expected, kExact);
  EXPECT_GT(kSixDecimals, std::abs(Eigen::Quaterniond(0.534108, -0.153029, -0.827383, -0.082152).norm() - 1.0));
}

TEST(Trajectory, CsvColumnsGivenByNameAnyOrderAndUnitFromTheScene) {
  TrajectoryOptions o = options(TrajectoryFormat::csv);
  o.direction = PoseDirection::world_to_camera;
  o.camera_axes = CameraAxes::opengl;
  o.time_unit = TimeUnit::ms;
  o.columns.t = "stamp";
  o.columns.qw = "real";
  const std::string text = "stamp,qx,qy,qz,real,x,y,z\n500,0,0,0,1,1,2,3\n1500,0,0,0,1,1,2,4\n";
  const Trajectory t = parse_trajectory(text, "c.csv", o);
  EXPECT_EQ(t.samples[0].t_s, 0.5);
  EXPECT_EQ(t.samples[1].t_s, 1.5);
  // world_to_camera (identity rotation): the centre is −t.
  scene::test::expect_near_vector(t.samples[0].pose.translation, Eigen::Vector3d(-1, -2, -3), 0.0);
}

TEST(Trajectory, CsvErrors) {
  TrajectoryOptions o = options(TrajectoryFormat::csv, TrajectoryRole::object);
  o.direction = PoseDirection::camera_to_world;
  o.given_at = SourceLoc{"scene.yaml", 2, 3};
  const std::string header = "t [s], x, y, z, qw, qx, qy, qz\n";
  expect_input_error([&] { parse_trajectory(fmt::format("{}{}", header, "0, 1, 2, 3, 1, 0, 0\n"), "c.csv", o); }, 2, 1,
                     "this line has 7 fields, the header (line 1) 8", "c.csv");
  expect_input_error([&] { parse_trajectory(fmt::format("{}{}", header, "0, 1, 2, 3, 1, 0, zero, 0\n"), "c.csv", o); }, 2, 19,
                     "'zero' is not a number (expected a number for qy (column 'qy'))", "c.csv");
  expect_input_error([&] { parse_trajectory(fmt::format("{}{}", header, "0, 1, 2, 3, 2, 0, 0, 0\n"), "c.csv", o); }, 2, 13, "norm 2", "c.csv");
  expect_input_error([&] { parse_trajectory("t [s], x, y, z, qw, qx, qy\n", "c.csv", o); }, 1, 1,
                     "no column of the header is qz", "c.csv");
  expect_input_error([&] { parse_trajectory("t, time, x, y, z, qw, qx, qy, qz\n", "c.csv", o); }, 1, 4,
                     "two columns fit t: 't' and 'time'", "c.csv");
  expect_input_error([&] { parse_trajectory("t [min], x, y, z, qw, qx, qy, qz\n", "c.csv", o); }, 1, 1,
                     "unit [min] is not one of s, ms, us, ns", "c.csv");
  expect_input_error([&] { parse_trajectory("t, x, y, z, qw, qx, qy, qz\n", "c.csv", o); }, 2, 3,
                     "states no unit; give time_unit");
  TrajectoryOptions contradicts = o;
  contradicts.time_unit = TimeUnit::ns;
  expect_input_error([&] { parse_trajectory(header, "c.csv", contradicts); }, 2, 3,
                     "time_unit ns contradicts the header");
  TrajectoryOptions camera = options(TrajectoryFormat::csv);
  camera.direction = PoseDirection::camera_to_world;
  camera.given_at = SourceLoc{"scene.yaml", 2, 3};
  expect_input_error([&] { parse_trajectory(header, "c.csv", camera); }, 2, 3, "needs camera_axes: opencv | opengl");
  TrajectoryOptions columns = o;
  columns.columns.qw = "q_real_part";
  expect_input_error([&] { parse_trajectory(header, "c.csv", columns); }, 2, 3, "columns.qw = 'q_real_part' is not a column");
}

TEST(Trajectory, WhatEachFormatFixes) {
  using F = TrajectoryFormat;
  const auto camera = TrajectoryRole::camera;
  EXPECT_EQ(fixed_by_format(F::tum, "quaternion_order", camera), "tum fixes the quaternion order: qx qy qz qw (xyzw)");
  EXPECT_EQ(fixed_by_format(F::colmap, "direction", camera), "colmap fixes the direction: world_to_camera");
  EXPECT_EQ(fixed_by_format(F::kitti, "camera_axes", camera),
            "kitti fixes the camera axes: OpenCV (x right, y down, z forward)");
  EXPECT_EQ(fixed_by_format(F::kitti, "rate", camera), "");
  EXPECT_EQ(fixed_by_format(F::kitti, "times", camera), "");
  EXPECT_EQ(fixed_by_format(F::colmap, "rate", camera), "");
  EXPECT_NE(fixed_by_format(F::colmap, "times", camera), "");
  EXPECT_EQ(fixed_by_format(F::csv, "camera_axes", camera), "");
  EXPECT_NE(fixed_by_format(F::csv, "camera_axes", TrajectoryRole::object), "");
  EXPECT_EQ(fixed_by_format(F::csv, "time_unit", camera), "");
  EXPECT_NE(fixed_by_format(F::csv, "quaternion_order", camera), "");
  EXPECT_NE(fixed_by_format(F::nerfstudio, "rate", camera), "");
  expect_precondition_error(
      [&] {
        (void)parse_trajectory("", "p.tum", [] {
          TrajectoryOptions o;
          o.rate_hz = 1.0;  // tum gives its own times: a broken contract, not input
          return o;
        }());
      },
      "parse_trajectory", "tum gives each pose its own time");
}

// ---- round trips through the writers -----------------------------------------------------------

PoseSequence sequence() {
  PoseSequence s;
  s.width = 64;
  s.height = 48;
  s.fps = 10.0;
  s.intrinsics = {50.0, 50.0, 31.5, 23.5};
  for (int i = 0; i < 5; ++i) {
    FrameRecord f;
    f.frame = i;
    f.t_s = i / 10.0;
    f.file = fmt::format("frame_{:04}.png", i);
    f.world_from_camera.rotation = about(Eigen::Vector3d(1, 2, 3), 37.0 * i + 11.0);
    f.world_from_camera.translation = Eigen::Vector3d(0.1 * i, -1.0 / 3.0, 2.0 + i);
    s.frames.push_back(f);
  }
  return s;
}

void expect_same_poses(const Trajectory& t, const PoseSequence& s, double tolerance) {
  ASSERT_EQ(t.samples.size(), s.frames.size());
  for (std::size_t i = 0; i < s.frames.size(); ++i) {
    EXPECT_EQ(t.samples[i].t_s, s.frames[i].t_s);
    scene::test::expect_near_vector(t.samples[i].pose.translation, s.frames[i].world_from_camera.translation, tolerance);
    expect_same_rotation(t.samples[i].pose.rotation, s.frames[i].world_from_camera.rotation, tolerance);
  }
}

TEST(Trajectory, WhatTheWritersWriteReadsBack) {
  const PoseSequence s = sequence();
  expect_same_poses(parse_trajectory(to_tum(s), "p.tum", options(TrajectoryFormat::tum)), s, kExact);

  const fs::path dir = fs::path(quatcam::test::kBinaryDir) / "scene_test_scratch" / "trajectory_round_trip";
  fs::create_directories(dir);
  const KittiPoses kitti = to_kitti(s);
  {
    std::ofstream(dir / "times.txt") << kitti.times_txt;
  }
  TrajectoryOptions k = options(TrajectoryFormat::kitti);
  k.times_file = dir / "times.txt";
  expect_same_poses(parse_trajectory(kitti.poses_txt, "poses.txt", k), s, kExact);
  TrajectoryOptions by_rate = options(TrajectoryFormat::kitti);
  by_rate.rate_hz = s.fps;
  expect_same_poses(parse_trajectory(kitti.poses_txt, "poses.txt", by_rate), s, kExact);

  TrajectoryOptions colmap = options(TrajectoryFormat::colmap);
  colmap.rate_hz = s.fps;
  expect_same_poses(parse_trajectory(to_colmap(s).images_txt, "images.txt", colmap), s, kExact);
}

TEST(Trajectory, KittiWriterWritesRowsOfCameraToWorldOfTheOpenCvFrame) {
  // The README's camera: at (1, 2, 3), turned 90° about +Y (looks along world −X).
  PoseSequence s = sequence();
  s.frames.resize(1);
  s.frames[0].t_s = 0.25;
  s.frames[0].world_from_camera = {about(Eigen::Vector3d::UnitY(), 90.0), Eigen::Vector3d(1, 2, 3)};
  const KittiPoses kitti = to_kitti(s);
  EXPECT_EQ(kitti.times_txt, "0.25\n");
  std::istringstream line(kitti.poses_txt);
  Eigen::Matrix<double, 3, 4> m;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) line >> m(r, c);
  ASSERT_TRUE(line) << kitti.poses_txt;
  std::string rest;
  EXPECT_FALSE(line >> rest) << "more than 12 numbers: " << kitti.poses_txt;
  // R_cv = R_gl diag(1, −1, −1): the OpenCV axes x, y, z (columns) are the OpenGL X, −Y, −Z.
  const Eigen::Matrix3d r_cv = about(Eigen::Vector3d::UnitY(), 90.0).toRotationMatrix() *
                               Eigen::Vector3d(1, -1, -1).asDiagonal();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(m(r, c), r_cv(r, c), kExact) << r << ", " << c;
  }
  scene::test::expect_near_vector(Eigen::Vector3d(m.col(3)), Eigen::Vector3d(1, 2, 3), 0.0);
}

// ---- in a scene --------------------------------------------------------------------------------

const std::string kTrajectoryScene = (fs::path(quatcam::test::kTestDataDir) / "trajectories" / "scene.yaml").string();

scene::Scene parse_here(const std::string& text) { return scene::parse_scene(text, kTrajectoryScene); }

TEST(Trajectory, SceneInterpolatesLinearPositionSlerpRotationAndHoldsTheEnds) {
  const scene::Scene scene = parse_here(
      "camera:\n"
      "  trajectory: {file: tum_groundtruth.txt, format: tum, time_offset: -10}\n"
      "objects:\n"
      "  - primitive: cube\n"
      "    trajectory: {file: tum_groundtruth.txt, format: tum, time_offset: -10, time_scale: 1}\n");
  // Samples at 0 s and 2 s on the scene's clock.
  const scene::ScenePoses mid = scene::poses_at(scene, 1.0);
  scene::test::expect_near_vector(mid.world_from_camera.translation, Eigen::Vector3d(2, 2, 4), kExact);
  expect_same_rotation(mid.world_from_camera.rotation, about(Eigen::Vector3d::UnitY(), 45.0) * kGlFromCv, kExact);
  expect_same_rotation(mid.world_from_object[0].rotation, about(Eigen::Vector3d::UnitY(), 45.0), kExact);
  const scene::ScenePoses quarter = scene::poses_at(scene, 0.5);
  scene::test::expect_near_vector(quarter.world_from_camera.translation, Eigen::Vector3d(1.5, 2, 3.5), kExact);
  expect_same_rotation(quarter.world_from_camera.rotation, about(Eigen::Vector3d::UnitY(), 22.5) * kGlFromCv, kExact);
  // Before the first sample and after the last: the end poses are held.
  scene::test::expect_near_vector(scene::poses_at(scene, -3.0).world_from_camera.translation, Eigen::Vector3d(1, 2, 3), 0.0);
  scene::test::expect_near_vector(scene::poses_at(scene, 9.0).world_from_camera.translation, Eigen::Vector3d(3, 2, 5), 0.0);
  EXPECT_TRUE(scene::is_animated(scene));
  EXPECT_EQ(scene::timeline(scene).frame_count, 48);  // the last sample at 2 s ends the timeline at 24 fps
}

TEST(Trajectory, SceneKeyErrorsAreLocatedInTheSceneFile) {
  const std::string& f = kTrajectoryScene;
  const auto expect_at = [&](const std::string& text, std::string_view at, std::string_view message) {
    const scene::test::TextPosition p = scene::test::position_of(text, at);
    expect_input_error([&] { (void)parse_here(text); }, p.line, p.column, message, f);
  };
  const std::string both = "camera:\n  keyframes: [{t: 0, position: [0, 0, 0]}]\n  trajectory: {file: tum_groundtruth.txt, format: tum}\n";
  expect_at(both, "[{t: 0", "keyframes and trajectory both set the pose");
  expect_at("camera:\n  trajectory: {file: tum_groundtruth.txt, format: tum, quaternion_order: xyzw}\n", "xyzw}",
            "tum fixes the quaternion order: qx qy qz qw (xyzw); remove quaternion_order");
  expect_at("camera:\n  trajectory: {file: tum_groundtruth.txt, format: colmap, direction: world_to_camera, rate: 1}\n",
            "world_to_camera,", "colmap fixes the direction");
  expect_at("camera:\n  trajectory: {file: tum_groundtruth.txt, format: tumm}\n", "tumm", "did you mean 'tum'");
  expect_at("camera:\n  trajectory: {file: missing.txt, format: tum}\n", "missing.txt", "cannot read trajectory file");
  expect_at("camera:\n  trajectory: {file: kitti_poses.txt, format: kitti}\n", "kitti_poses.txt", "give times: FILE");
  expect_at("camera:\n  trajectory: {file: kitti_poses.txt, format: kitti, times: nope.txt}\n", "nope.txt",
            "cannot read KITTI times file");
  expect_at("camera:\n  trajectory: {file: kitti_poses.txt, format: kitti, rate: 10, times: kitti_times.txt}\n",
            "kitti_times.txt}", "not both");
  expect_at("camera:\n  trajectory: {file: kitti_poses.txt, format: kitti, rate: -1}\n", "-1}", "rate must be positive");
  expect_at("camera:\n  trajectory: {file: tum_groundtruth.txt, format: tum, time_scale: 0}\n", "0}",
            "time_scale must be positive");
  expect_at("objects:\n  - primitive: cube\n    trajectory: {file: euroc_groundtruth.csv, format: csv, direction: camera_to_world, camera_axes: opencv}\n",
            "opencv}", "camera_axes applies to a camera's trajectory");
  expect_at("camera:\n  trajectory: {file: euroc_groundtruth.csv, format: csv, direction: sideways, camera_axes: opencv}\n",
            "sideways", "unknown direction 'sideways'");
  // A bad line of the trajectory file is reported in that file.
  const std::string bad = data("tum_malformed.txt").string();
  expect_input_error([&] { (void)parse_here("camera:\n  trajectory: {file: tum_malformed.txt, format: tum}\n"); }, 3, 1,
                     "8 numbers", bad);
}

TEST(Trajectory, SceneReadsEachFormat) {
  const scene::Scene scene = parse_here(
      "camera:\n"
      "  trajectory: {file: colmap_images.txt, format: colmap, rate: 2}\n"
      "objects:\n"
      "  - primitive: cube\n"
      "    trajectory: {file: nerfstudio_camera_path.json, format: nerfstudio}\n"
      "  - primitive: cube\n"
      "    trajectory: {file: kitti_poses.txt, format: kitti, times: kitti_times.txt}\n"
      "  - primitive: sphere\n"
      "    trajectory: {file: euroc_groundtruth.csv, format: csv, direction: camera_to_world,\n"
      "                 time_offset: -1403636580.838555648}\n");
  const scene::ScenePoses p = scene::poses_at(scene, 0.0);
  scene::test::expect_near_vector(p.world_from_camera.translation, Eigen::Vector3d(0, 0, -5), 0.0);
  scene::test::expect_near_vector(p.world_from_object[0].translation, Eigen::Vector3d(0, 1.5, 4), 0.0);
  scene::test::expect_near_vector(scene::poses_at(scene, 0.05).world_from_object[1].translation, Eigen::Vector3d(0, 0, 1), kExact);
  // The first sample is at 0 s to the 2.4e-7 s that a double of 1.4e9 s holds.
  scene::test::expect_near_vector(p.world_from_object[2].translation, Eigen::Vector3d(4.688319, -1.786938, 0.783338), 1e-6);
}

}  // namespace
}  // namespace quatcam::poses::test
