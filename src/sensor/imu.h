#pragma once
// A synthetic IMU: what a gyroscope and an accelerometer strapped to a moving body measure,
// from the body's exact pose and rates (math::PoseRates), with white noise and a bias random
// walk in the discrete-time form of Kalibr's IMU noise model, deterministic for a seed.
//
// Conventions (CONVENTIONS.md "Ground truth beside frames", docs/datasets.md):
//   gyroscope      ω_m = ω_body + b_g + n_g, ω_body = q̄ ω_world q (rad/s, the IMU's axes);
//   accelerometer  a_m = Rᵀ (p̈ − g) + b_a + n_a, the specific force (m/s², the IMU's axes),
//                  R = the IMU's orientation (IMU to world), g the world's gravity vector
//                  (default (0, −9.81, 0): quatcam's world is +Y up), so an IMU at rest reads
//                  +9.81 m/s² along its axis that points up;
//   noise          for a sample spacing Δt = 1 / rate_hz and continuous-time densities σ_c
//                  (noise_density: rad/s/√Hz, m/s²/√Hz) and σ_b (random_walk: rad/s²/√Hz,
//                  m/s³/√Hz), per axis and sample k:
//                    n_k ~ N(0, σ_d²),  σ_d = σ_c / √Δt;
//                    b_k = b_{k−1} + σ_bd w_k,  σ_bd = σ_b √Δt,  w_k ~ N(0, 1),  b_0 = `bias`;
//                  (Kalibr wiki, "IMU Noise Model": the discrete-time white noise and bias
//                  random walk; Furgale et al., "Unified temporal and spatial calibration for
//                  multi-sensor systems", IROS 2013);
//   saturation     a reading beyond ±saturation on an axis reads ±saturation (a real sensor's
//                  full-scale range), applied after the noise.
//
// Normal numbers: std::mt19937_64 (its sequence is fixed by the C++ standard) and the Box–Muller
// transform written here (std::normal_distribution is implementation-defined, and differs
// between standard libraries), so a seed gives the same readings everywhere.

#include <Eigen/Core>
#include <cstdint>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "base/error.h"
#include "math/jet.h"
#include "math/pose.h"

namespace quatcam::sensor {

/// World gravity by default: 9.81 m/s² down quatcam's −Y (world +Y up).
inline const Eigen::Vector3d kDefaultGravity{0.0, -9.81, 0.0};

/// The noise of one sensor triad (gyroscope or accelerometer), the same on its three axes.
struct TriadNoise {
  double noise_density = 0.0;  ///< σ_c: rad/s/√Hz (gyro), m/s²/√Hz (accel); >= 0
  double random_walk = 0.0;    ///< σ_b: rad/s²/√Hz (gyro), m/s³/√Hz (accel); >= 0
  Eigen::Vector3d bias = Eigen::Vector3d::Zero();  ///< b_0, the bias at t = 0 (rad/s, m/s²)
  std::optional<double> saturation;  ///< full-scale range per axis (> 0); absent: none
};

/// Which frame an IMU measures in (`imu.frame`).
enum class ImuFrame {
  carrier,  ///< `frame: camera` (on the camera) or the object's own frame: the IMU's axes and
            ///< origin are those of what carries it (a camera: quatcam's camera frame,
            ///< x right, y up, z backwards)
  body,     ///< `frame: body`: the IMU is the rig body, the camera sits at T_body_camera in it
};

/// The `imu:` of a camera or an object (docs/datasets.md).
struct ImuSpec {
  double rate_hz = 200.0;  ///< > 0
  ImuFrame frame = ImuFrame::carrier;
  /// `T_body_camera`: the camera's pose in the IMU's (body's) frame, camera axes quatcam's
  /// OpenGL camera frame. Set exactly when frame == body.
  math::Pose body_from_camera;
  Eigen::Vector3d gravity = kDefaultGravity;  ///< world frame, m/s²
  TriadNoise gyro;
  TriadNoise accel;
  std::uint64_t seed = 0;
  SourceLoc loc;  ///< where `imu` is given
};

/// One reading (or the ideal values) of the two triads, in the IMU's axes.
struct ImuReading {
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();  ///< rad/s
  Eigen::Vector3d specific_force = Eigen::Vector3d::Zero();    ///< m/s²
};

/// The ideal (noise-free) reading of an IMU whose pose is world_from_imu and whose rates are
/// `rates` (world frame): ω = q̄ ω_world q, f = Rᵀ (a − g).
/// Throws PreconditionError when the rates lack a derivative (orders below 1 angular, 2
/// linear: an IMU reading needs the acceleration) or the rotation is not unit.
ImuReading ideal_reading(const math::Pose& world_from_imu, const math::PoseRates& rates,
                         const Eigen::Vector3d& gravity);

/// Standard normal numbers from std::mt19937_64 by Box–Muller: u1 in (0, 1], u2 in [0, 1) from
/// the top 53 bits of one draw each, z0 = √(−2 ln u1) cos(2π u2), z1 = √(−2 ln u1) sin(2π u2),
/// returned z0, then z1, then the next pair. The same numbers for a seed on every platform.
class StandardNormal {
 public:
  explicit StandardNormal(std::uint64_t seed) : engine_(seed) {}
  double next();

 private:
  std::mt19937_64 engine_;
  std::optional<double> spare_;
};

/// The noise of an IMU sampled every 1 / rate_hz seconds (see the header's formulas). Each call
/// of apply() is the next sample: it first steps the biases (except for the first sample, which
/// has b_0), then adds bias and white noise, then saturates. Normal numbers are drawn in the
/// order gyro white x y z, gyro walk x y z, accel white x y z, accel walk x y z, every sample.
class ImuNoise {
 public:
  /// Throws PreconditionError for a rate that is not positive and finite, or densities below 0.
  explicit ImuNoise(const ImuSpec& spec);
  /// The measured reading of the next sample, whose ideal reading is `ideal`.
  ImuReading apply(const ImuReading& ideal);
  /// The biases of the last sample applied (b_0 before the first).
  const Eigen::Vector3d& gyro_bias() const { return gyro_bias_; }
  const Eigen::Vector3d& accel_bias() const { return accel_bias_; }

 private:
  TriadNoise gyro_, accel_;
  double white_scale_gyro_, white_scale_accel_, walk_scale_gyro_, walk_scale_accel_;
  Eigen::Vector3d gyro_bias_, accel_bias_;
  bool first_ = true;
  StandardNormal normal_;
};

/// One IMU sample: its time, the measured reading, the true biases at that time (EuRoC's ground
/// truth has them), and the IMU's true pose and rates (world frame).
struct ImuSample {
  std::int64_t timestamp_ns = 0;  ///< round(t_s · 1e9)
  double t_s = 0.0;
  ImuReading measured;
  Eigen::Vector3d gyro_bias = Eigen::Vector3d::Zero();
  Eigen::Vector3d accel_bias = Eigen::Vector3d::Zero();
  math::Pose world_from_imu;
  math::PoseRates rates;
};

/// The sample times of an IMU at rate_hz over [start_s, end_s]: t_k = start_s + k / rate_hz for
/// k = 0, 1, … while t_k <= end_s (to 1e-9 s, so a frame time that is a whole number of IMU
/// periods is a sample time: a 200 Hz IMU has a sample at every frame of 20 fps). At least
/// one (start_s). Throws PreconditionError for a rate that is not positive and finite, end_s <
/// start_s, or more than 100 million samples.
std::vector<double> sample_times(double rate_hz, double start_s, double end_s);

/// EuRoC's imu0/data.csv (and `quatcam imu`'s file): the header line
///   #timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],
///   a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]
/// then one line per sample: the integer timestamp and the six measured values as shortest
/// round-trip decimals, comma-separated, "\n" line ends.
std::string to_imu_csv(const std::vector<ImuSample>& samples);

/// EuRoC's imu0/sensor.yaml: sensor_type imu, comment, T_BS (identity: the IMU is the body),
/// rate_hz, gyroscope_noise_density, gyroscope_random_walk, accelerometer_noise_density,
/// accelerometer_random_walk (Kalibr's imu.yaml names and units).
std::string to_imu_sensor_yaml(const ImuSpec& spec);

}  // namespace quatcam::sensor
