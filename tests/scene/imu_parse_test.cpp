// The `imu:` key of cameras and objects (docs/datasets.md): values, defaults and the errors
// with their file:line:column.

#include <gtest/gtest.h>

#include "math/rotation.h"
#include "scene/scene.h"
#include "scene/scene_test_support.h"

namespace quatcam::scene::test {
namespace {

TEST(ImuKey, ReadsEveryValueAndTheDefaults) {
  const Scene plain = parse("camera: {imu: {rate_hz: 200}}\n");
  ASSERT_TRUE(plain.camera.imu);
  const sensor::ImuSpec& d = *plain.camera.imu;
  EXPECT_EQ(d.rate_hz, 200.0);
  EXPECT_EQ(d.frame, sensor::ImuFrame::carrier);
  EXPECT_EQ(d.gravity, Eigen::Vector3d(0.0, -9.81, 0.0));
  EXPECT_EQ(d.gyro.noise_density, 0.0);
  EXPECT_EQ(d.accel.random_walk, 0.0);
  EXPECT_FALSE(d.gyro.saturation);
  EXPECT_EQ(d.seed, 0u);
  EXPECT_EQ(d.loc.line, 1);
  EXPECT_EQ(d.loc.column, 15);

  const Scene full = parse(
      "camera:\n"
      "  imu:\n"
      "    rate_hz: 400\n"
      "    T_body_camera: {position: [0.1, 0, 0], orientation: {axis: [0, 1, 0], angle_deg: 90}}\n"
      "    gravity: [0, 0, -9.8]\n"
      "    gyro: {noise_density: 1e-4, random_walk: 2e-5, bias: [0.01, 0, 0]}\n"
      "    accel: {noise_density: 2e-3, random_walk: 3e-3}\n"
      "    seed: 42\n"
      "    saturation: {gyro: 10, accel: 100}\n"
      "objects:\n"
      "  - {primitive: cube, imu: {rate_hz: 50}}\n");
  const sensor::ImuSpec& f = *full.camera.imu;
  EXPECT_EQ(f.frame, sensor::ImuFrame::body);
  EXPECT_EQ(f.body_from_camera.translation, Eigen::Vector3d(0.1, 0.0, 0.0));
  expect_same_rotation(f.body_from_camera.rotation, math::from_axis_angle(Eigen::Vector3d::UnitY(), M_PI / 2), 1e-15);
  EXPECT_EQ(f.gravity, Eigen::Vector3d(0.0, 0.0, -9.8));
  EXPECT_EQ(f.gyro.bias, Eigen::Vector3d(0.01, 0.0, 0.0));
  EXPECT_EQ(f.gyro.random_walk, 2e-5);
  EXPECT_EQ(f.accel.noise_density, 2e-3);
  EXPECT_EQ(f.seed, 42u);
  EXPECT_EQ(f.gyro.saturation, 10.0);
  EXPECT_EQ(f.accel.saturation, 100.0);
  ASSERT_TRUE(full.objects[0].imu);
  EXPECT_EQ(full.objects[0].imu->rate_hz, 50.0);
}

TEST(ImuKey, BadValuesAreReportedWhereGiven) {
  expect_scene_error("camera: {imu: {rate_hz: 0}}\n", 1, 25, "rate_hz must be positive, got 0");
  expect_scene_error("camera: {imu: {gyro: {}}}\n", 1, 15, "imu needs 'rate_hz'");
  expect_scene_error("camera: {imu: {rate_hz: 10, gyro: {noise_density: -1}}}\n", 1, 51,
                     "noise_density must be 0 or more, got -1");
  expect_scene_error("camera: {imu: {rate_hz: 10, acel: {}}}\n", 1, 29, "unknown key 'acel' in imu (did you mean 'accel'?)");
  expect_scene_error("camera: {imu: {rate_hz: 10, seed: -3}}\n", 1, 35, "seed must be 0 or more, got -3");
  expect_scene_error("camera: {imu: {rate_hz: 10, frame: body}}\n", 1, 36, "frame: body needs T_body_camera");
  expect_scene_error("camera: {imu: {rate_hz: 10, frame: camera, T_body_camera: {position: [0, 0, 0]}}}\n", 1, 36,
                     "expected one of them");
  expect_scene_error("camera: {imu: {rate_hz: 10, frame: wing}}\n", 1, 36, "frame must be camera or body, got 'wing'");
  expect_scene_error("camera: {imu: {rate_hz: 10, saturation: {gyro: 0}}}\n", 1, 48, "gyro must be positive, got 0");
  expect_scene_error("objects: [{primitive: cube, imu: {rate_hz: 10, T_body_camera: {}}}]\n", 1, 63,
                     "T_body_camera places a camera in its IMU's body");
}

}  // namespace
}  // namespace quatcam::scene::test
