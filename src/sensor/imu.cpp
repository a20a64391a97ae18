#include "sensor/imu.h"

#include <fmt/format.h>

#include <cmath>
#include <numbers>

#include "math/quaternion.h"

namespace quatcam::sensor {
namespace {

// Shortest round-trip decimal (fmt's default), −0 written as 0: as pose_formats.h's files.
std::string number(double value) { return fmt::format("{}", value + 0.0); }

void require(bool ok, std::string_view function, const std::string& detail) {
  if (!ok) throw PreconditionError(function, detail);
}

void check_noise(const TriadNoise& noise, std::string_view function, std::string_view which) {
  require(std::isfinite(noise.noise_density) && noise.noise_density >= 0.0, function,
          fmt::format("{}.noise_density = {} is not finite and >= 0", which, noise.noise_density));
  require(std::isfinite(noise.random_walk) && noise.random_walk >= 0.0, function,
          fmt::format("{}.random_walk = {} is not finite and >= 0", which, noise.random_walk));
  require(!noise.saturation || (std::isfinite(*noise.saturation) && *noise.saturation > 0.0), function,
          fmt::format("{}.saturation is not finite and > 0", which));
}

Eigen::Vector3d saturated(const Eigen::Vector3d& v, const std::optional<double>& limit) {
  if (!limit) return v;
  return v.cwiseMax(-*limit).cwiseMin(*limit);
}

}  // namespace

ImuReading ideal_reading(const math::Pose& world_from_imu, const math::PoseRates& rates,
                         const Eigen::Vector3d& gravity) {
  require(rates.angular_order >= 1 && rates.linear_order >= 2, "ideal_reading",
          fmt::format("the pose has derivatives of orders {} (angular) and {} (linear); an IMU needs 1 and 2",
                      rates.angular_order, rates.linear_order));
  math::require_unit(world_from_imu.rotation, "ideal_reading", "world_from_imu.rotation");
  const Eigen::Quaterniond imu_from_world = math::conjugate(world_from_imu.rotation);
  ImuReading out;
  out.angular_velocity = math::rotate(imu_from_world, rates.angular_velocity_world);
  out.specific_force = math::rotate(imu_from_world, rates.acceleration - gravity);
  return out;
}

double StandardNormal::next() {
  if (spare_) {
    const double z = *spare_;
    spare_.reset();
    return z;
  }
  // 53 random bits as a double in [0, 1): exact, the same on every platform.
  constexpr double kTwoToMinus53 = 1.0 / 9007199254740992.0;
  const double u1 = (static_cast<double>(engine_() >> 11) + 1.0) * kTwoToMinus53;  // (0, 1]: log is finite
  const double u2 = static_cast<double>(engine_() >> 11) * kTwoToMinus53;          // [0, 1)
  const double radius = std::sqrt(-2.0 * std::log(u1));
  const double angle = 2.0 * std::numbers::pi * u2;
  spare_ = radius * std::sin(angle);
  return radius * std::cos(angle);
}

ImuNoise::ImuNoise(const ImuSpec& spec)
    : gyro_(spec.gyro), accel_(spec.accel), gyro_bias_(spec.gyro.bias), accel_bias_(spec.accel.bias),
      normal_(spec.seed) {
  require(std::isfinite(spec.rate_hz) && spec.rate_hz > 0.0, "ImuNoise",
          fmt::format("rate_hz = {} is not finite and > 0", spec.rate_hz));
  check_noise(spec.gyro, "ImuNoise", "gyro");
  check_noise(spec.accel, "ImuNoise", "accel");
  const double dt = 1.0 / spec.rate_hz;
  // Kalibr's discrete forms: σ_d = σ_c / √Δt (white noise), σ_bd = σ_b √Δt (bias walk).
  white_scale_gyro_ = spec.gyro.noise_density / std::sqrt(dt);
  white_scale_accel_ = spec.accel.noise_density / std::sqrt(dt);
  walk_scale_gyro_ = spec.gyro.random_walk * std::sqrt(dt);
  walk_scale_accel_ = spec.accel.random_walk * std::sqrt(dt);
}

ImuReading ImuNoise::apply(const ImuReading& ideal) {
  const auto draw3 = [this] {
    const double x = normal_.next();
    const double y = normal_.next();
    const double z = normal_.next();
    return Eigen::Vector3d(x, y, z);
  };
  // The draws happen every sample in one order, so the sequence does not depend on which
  // densities are zero.
  const Eigen::Vector3d gyro_white = draw3();
  const Eigen::Vector3d gyro_walk = draw3();
  const Eigen::Vector3d accel_white = draw3();
  const Eigen::Vector3d accel_walk = draw3();
  if (!first_) {
    gyro_bias_ += walk_scale_gyro_ * gyro_walk;
    accel_bias_ += walk_scale_accel_ * accel_walk;
  }
  first_ = false;
  ImuReading out;
  out.angular_velocity =
      saturated(ideal.angular_velocity + gyro_bias_ + white_scale_gyro_ * gyro_white, gyro_.saturation);
  out.specific_force =
      saturated(ideal.specific_force + accel_bias_ + white_scale_accel_ * accel_white, accel_.saturation);
  return out;
}

std::vector<double> sample_times(double rate_hz, double start_s, double end_s) {
  require(std::isfinite(rate_hz) && rate_hz > 0.0, "sample_times", fmt::format("rate_hz = {} is not finite and > 0", rate_hz));
  require(std::isfinite(start_s) && std::isfinite(end_s) && end_s >= start_s, "sample_times",
          fmt::format("the span [{}, {}] is not finite and ordered", start_s, end_s));
  // 1e-9 s: a frame time i / fps and an IMU time k / rate that are the same number may differ in
  // their last bits; no two IMU samples are that close.
  const double count = std::floor((end_s - start_s + 1e-9) * rate_hz) + 1.0;
  require(count <= 1e8, "sample_times", fmt::format("{} samples (more than 100 million)", count));
  std::vector<double> times;
  times.reserve(static_cast<std::size_t>(count));
  for (std::int64_t k = 0; k < static_cast<std::int64_t>(count); ++k) {
    times.push_back(start_s + static_cast<double>(k) / rate_hz);
  }
  return times;
}

std::string to_imu_csv(const std::vector<ImuSample>& samples) {
  std::string out =
      "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
      "a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]\n";
  for (const ImuSample& s : samples) {
    const Eigen::Vector3d& w = s.measured.angular_velocity;
    const Eigen::Vector3d& a = s.measured.specific_force;
    out += fmt::format("{},{},{},{},{},{},{}\n", s.timestamp_ns, number(w.x()), number(w.y()), number(w.z()),
                       number(a.x()), number(a.y()), number(a.z()));
  }
  return out;
}

std::string to_imu_sensor_yaml(const ImuSpec& spec) {
  std::string out;
  out += "# General sensor definitions.\n";
  out += "sensor_type: imu\n";
  out += "comment: quatcam synthetic IMU; docs/datasets.md\n\n";
  out += "# Sensor extrinsics wrt. the body-frame: the IMU is the body.\n";
  out += "T_BS:\n  cols: 4\n  rows: 4\n  data: [1, 0, 0, 0,\n         0, 1, 0, 0,\n         0, 0, 1, 0,\n"
         "         0, 0, 0, 1]\n";
  out += fmt::format("rate_hz: {}\n\n", number(spec.rate_hz));
  out += "# inertial sensor noise model parameters (static)\n";
  out += fmt::format("gyroscope_noise_density: {}  # [ rad / s / sqrt(Hz) ] (gyro white noise)\n",
                     number(spec.gyro.noise_density));
  out += fmt::format("gyroscope_random_walk: {}  # [ rad / s^2 / sqrt(Hz) ] (gyro bias diffusion)\n",
                     number(spec.gyro.random_walk));
  out += fmt::format("accelerometer_noise_density: {}  # [ m / s^2 / sqrt(Hz) ] (accel white noise)\n",
                     number(spec.accel.noise_density));
  out += fmt::format("accelerometer_random_walk: {}  # [ m / s^3 / sqrt(Hz) ] (accel bias diffusion)\n",
                     number(spec.accel.random_walk));
  return out;
}

}  // namespace quatcam::sensor
