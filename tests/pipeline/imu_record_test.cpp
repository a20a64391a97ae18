// A scene's synthetic IMU: the noise-free readings, integrated with RK4 from the true initial
// state, give back the trajectory poses_at gives; the samples sit on the IMU's rate; paths that
// have no acceleration are refused where the imu is given.

#include <gtest/gtest.h>

#include <cmath>
#include <sstream>
#include <string>

#include "math/quaternion.h"
#include "math/rotation.h"
#include "pipeline/imu_record.h"
#include "pipeline/pipeline_test_support.h"
#include "scene/scene.h"

namespace quatcam::pipeline {
namespace {

// A camera on a C² path over the 10 s of frames: cubic B-splines of eight control keys 2 s
// apart, from before the first frame to after the last (a spline holds its end values outside
// its keys: its derivatives jump at the first and last key), metres of travel and turns of up
// to about 100°. `imu` is the camera's imu: mapping.
std::string scene_text(const std::string& imu) {
  return "render: {width: 64, height: 48, fps: 10, duration: 10}\n"
         "camera:\n"
         "  interpolation: bspline\n"
         "  keyframes:\n"
         "    - {t: -2, position: [-1, 1, 5], orientation: {axis: [0, 1, 0], angle_deg: -20}}\n"
         "    - {t: 0, position: [0, 1, 4], orientation: {axis: [0, 1, 0], angle_deg: 0}}\n"
         "    - {t: 2, position: [2, 1.5, 3], orientation: {axis: [0, 1, 0], angle_deg: 40}}\n"
         "    - {t: 4, position: [3, 0.5, 0], orientation: {axis: [1, 1, 0], angle_deg: 70}}\n"
         "    - {t: 6, position: [1, 2, -2], orientation: {axis: [0, 1, 1], angle_deg: 100}}\n"
         "    - {t: 8, position: [-2, 1, -1], orientation: {axis: [1, 0, 0], angle_deg: -30}}\n"
         "    - {t: 10, position: [-3, 1, 2], orientation: {axis: [0, 1, 0], angle_deg: -90}}\n"
         "    - {t: 12, position: [-3, 2, 4], orientation: {axis: [0, 1, 0], angle_deg: -120}}\n"
         "  imu: " + imu + "\n"
         "objects:\n"
         "  - {primitive: cube}\n";
}

/// The state an IMU integration carries: position, velocity (world) and orientation (IMU to world).
struct State {
  Eigen::Vector3d p, v;
  Eigen::Vector4d q;  // Eigen's coeffs() order (x, y, z, w)
};
State operator+(const State& a, const State& b) { return {a.p + b.p, a.v + b.v, a.q + b.q}; }
State operator*(double s, const State& a) { return {s * a.p, s * a.v, s * a.q}; }

/// ṗ = v, v̇ = R(q) f + g, q̇ = ½ q ⊗ (0, ω): the strapdown equations with body-axes readings.
State derivative(const State& x, const sensor::ImuReading& m, const Eigen::Vector3d& gravity) {
  Eigen::Quaterniond q(x.q.w(), x.q.x(), x.q.y(), x.q.z());  // Eigen's constructor: (w, x, y, z)
  const Eigen::Quaterniond unit = q.normalized();
  const Eigen::Quaterniond omega(0.0, m.angular_velocity.x(), m.angular_velocity.y(), m.angular_velocity.z());
  const Eigen::Quaterniond q_dot = q * omega;  // Hamilton product; halved below
  return {x.v, math::rotate(unit, m.specific_force) + gravity, 0.5 * q_dot.coeffs()};
}

/// RK4 over the samples with step h = 2 Δt: sample k is the start, k+1 the midpoint, k+2 the end
/// (only the readings are used, as from a real IMU's file). Returns the largest position error
/// (m) and orientation error (rad) against `truth` (the IMU's true pose at each even sample).
struct Errors {
  double position_m = 0.0;
  double angle_rad = 0.0;
};
template <class Truth>
Errors integrate(const ImuRecord& record, const Truth& truth) {
  const auto& s = record.samples;
  const double h = 2.0 / record.spec.rate_hz;
  const Eigen::Vector3d g = record.spec.gravity;
  State x{s[0].world_from_imu.translation, s[0].rates.velocity, s[0].world_from_imu.rotation.coeffs()};
  Errors worst;
  for (std::size_t k = 0; k + 2 < s.size(); k += 2) {
    const State k1 = derivative(x, s[k].measured, g);
    const State k2 = derivative(x + (h / 2) * k1, s[k + 1].measured, g);
    const State k3 = derivative(x + (h / 2) * k2, s[k + 1].measured, g);
    const State k4 = derivative(x + h * k3, s[k + 2].measured, g);
    x = x + (h / 6) * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
    x.q.normalize();
    const math::Pose expected = truth(s[k + 2].t_s);
    const Eigen::Quaterniond q(x.q.w(), x.q.x(), x.q.y(), x.q.z());  // (w, x, y, z)
    worst.position_m = std::max(worst.position_m, (x.p - expected.translation).norm());
    worst.angle_rad = std::max(worst.angle_rad, q.angularDistance(expected.rotation));
  }
  return worst;
}

// The bounds: over 10 s at 1 kHz, 1 mm and 0.01°.
constexpr double kPositionBound_m = 1e-3;
const double kAngleBound_rad = 0.01 * M_PI / 180.0;

TEST(ImuRecord, NoiseFreeReadingsIntegrateBackToTheCameraPath) {
  const scene::Scene scene = scene::parse_scene(scene_text("{rate_hz: 1000}"), "vio.yaml");
  const ImuRecord record = imu_record(scene, scene::timeline(scene));
  ASSERT_EQ(record.samples.size(), 9901u);  // 0 … 9.9 s, the last frame's time, at 1 kHz
  const Errors e = integrate(record, [&](double t) { return scene::poses_at(scene, t).world_from_camera; });
  std::ostringstream measured;
  measured << "position error " << e.position_m << " m, orientation error " << e.angle_rad * 180.0 / M_PI << " deg";
  RecordProperty("errors", measured.str());
  EXPECT_LE(e.position_m, kPositionBound_m);
  EXPECT_LE(e.angle_rad, kAngleBound_rad);
  // The path moves enough that a wrong sign or frame would show: metres and radians, not noise.
  const Eigen::Vector3d travelled =
      record.samples.back().world_from_imu.translation - record.samples.front().world_from_imu.translation;
  EXPECT_GT(travelled.norm(), 2.0);
}

TEST(ImuRecord, BodyImuOffsetFromTheCameraIntegratesBackToTheBodyPath) {
  // The camera 10 cm in front of the IMU, turned 90° about the body's y: the lever arm adds
  // centripetal and tangential accelerations that the body's readings must hold.
  const std::string imu =
      "{rate_hz: 1000, T_body_camera: {position: [0.1, -0.05, 0.02], orientation: {axis: [0, 1, 0], angle_deg: 90}}}";
  const scene::Scene scene = scene::parse_scene(scene_text(imu), "vio.yaml");
  const ImuRecord record = imu_record(scene, scene::timeline(scene));
  const math::Pose camera_from_body = scene.camera.imu->body_from_camera.inverse();
  const Errors e =
      integrate(record, [&](double t) { return scene::poses_at(scene, t).world_from_camera * camera_from_body; });
  EXPECT_LE(e.position_m, kPositionBound_m);
  EXPECT_LE(e.angle_rad, kAngleBound_rad);
}

TEST(ImuRecord, TimestampsAreOnTheImuRateAndShareTheFrameTimes) {
  const scene::Scene scene = scene::parse_scene(
      "render: {fps: 20, duration: 1}\n"
      "camera: {imu: {rate_hz: 200, gyro: {noise_density: 1e-3}, seed: 3}}\n",
      "still.yaml");
  const ImuRecord record = imu_record(scene, scene::timeline(scene));
  ASSERT_EQ(record.samples.size(), 191u);  // 0 … 0.95 s
  for (std::size_t k = 0; k < record.samples.size(); ++k) {
    EXPECT_EQ(record.samples[k].timestamp_ns, static_cast<std::int64_t>(k) * 5'000'000);
  }
  // At rest the accelerometer reads +9.81 on the camera's y (up) and the gyro only its noise.
  EXPECT_EQ(record.samples[0].measured.specific_force, Eigen::Vector3d(0.0, 9.81, 0.0));
  EXPECT_LT(record.samples[0].measured.angular_velocity.norm(), 0.1);
  EXPECT_NE(record.samples[0].measured.angular_velocity, Eigen::Vector3d::Zero());
}

TEST(ImuRecord, PathWithoutAccelerationAtASampleIsRefusedAtTheImu) {
  // Linear interpolation has a corner at t = 1: no acceleration (nor velocity) there.
  const scene::Scene scene = scene::parse_scene(
      "render: {fps: 10, duration: 2}\n"
      "camera:\n"
      "  keyframes: [{t: 0, position: [0, 0, 0]}, {t: 1, position: [1, 0, 0]}, {t: 2, position: [1, 1, 0]}]\n"
      "  imu: {rate_hz: 100}\n",
      "corner.yaml");
  testing_support::expect_input_error(
      [&] { (void)imu_record(scene, scene::timeline(scene)); }, SourceLoc{"corner.yaml", 4, 8},
      "the camera has no acceleration at t = 0 s (a key of a path that is not C², its first or last key, an orbit's "
      "start or end, or a camera from a model); an imu needs a path that is C² over the frames' span: "
      "interpolation: bspline with keys before the first frame and after the last, an orbit from before the first "
      "frame to after the last, or a fixed pose");
}

TEST(ImuRecord, AnObjectsImuAndMissingOnesAreNamed) {
  const scene::Scene scene = scene::parse_scene(
      "render: {fps: 10, duration: 1}\n"
      "objects:\n"
      "  - {name: drone, primitive: cube, orientation: {axis: [1, 0, 0], angle_deg: 90}, imu: {rate_hz: 50}}\n"
      "  - {name: box, primitive: cube}\n",
      "objects.yaml");
  const ImuRecord record = imu_record(scene, scene::timeline(scene), std::string("drone"));
  EXPECT_EQ(record.carrier, "drone");
  ASSERT_EQ(record.samples.size(), 46u);  // 0 … 0.9 s at 50 Hz
  // Turned 90° about +X, the object's −z points up: at rest its accelerometer reads 9.81 there.
  EXPECT_NEAR((record.samples[10].measured.specific_force - Eigen::Vector3d(0.0, 0.0, -9.81)).norm(), 0.0, 1e-12);
  testing_support::expect_input_error([&] { (void)imu_record(scene, scene::timeline(scene), std::string("box")); },
                                      SourceLoc{"objects.yaml", 4, 5},
                                      "object 'box' has no imu; expected an imu: {rate_hz, ...} on it (docs/datasets.md)");
  testing_support::expect_input_error([&] { (void)imu_record(scene, scene::timeline(scene)); },
                                      SourceLoc{"objects.yaml", 0, 0},
                                      "the camera has no imu; expected camera: {imu: {rate_hz: 200, ...}} (docs/datasets.md)");
}

}  // namespace
}  // namespace quatcam::pipeline
