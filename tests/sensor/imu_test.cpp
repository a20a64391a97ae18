// The synthetic IMU's model alone: ideal readings, the normal numbers, and Kalibr's discrete
// noise model checked by the Allan deviation of long records (no scene, no files).

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <vector>

#include "math/quaternion.h"
#include "math/rotation.h"
#include "sensor/imu.h"
#include "support/expect_error.h"

namespace quatcam::sensor {
namespace {

/// Overlapping Allan deviation of a rate signal y sampled every dt, at cluster time m·dt:
/// σ²(τ) = Σ_k (θ_{k+2m} − 2θ_{k+m} + θ_k)² / (2 τ² (N − 2m)), θ the integral of y
/// (IEEE Std 952, the overlapping estimator from the integrated signal).
double allan_deviation(const std::vector<double>& y, double dt, std::size_t m) {
  std::vector<double> theta(y.size() + 1, 0.0);
  for (std::size_t k = 0; k < y.size(); ++k) theta[k + 1] = theta[k] + y[k] * dt;
  const std::size_t n = theta.size();
  double sum = 0.0;
  for (std::size_t k = 0; k + 2 * m < n; ++k) {
    const double d = theta[k + 2 * m] - 2.0 * theta[k + m] + theta[k];
    sum += d * d;
  }
  const double tau = static_cast<double>(m) * dt;
  return std::sqrt(sum / (2.0 * tau * tau * static_cast<double>(n - 2 * m)));
}

/// A long record of pure noise (ideal readings 0): per axis, the gyro and accel series.
struct Record {
  std::vector<std::vector<double>> gyro{3}, accel{3};
};
Record noise_record(const ImuSpec& spec, std::size_t samples) {
  ImuNoise noise(spec);
  Record r;
  for (int a = 0; a < 3; ++a) {
    r.gyro[a].reserve(samples);
    r.accel[a].reserve(samples);
  }
  for (std::size_t k = 0; k < samples; ++k) {
    const ImuReading m = noise.apply(ImuReading{});
    for (int a = 0; a < 3; ++a) {
      r.gyro[a].push_back(m.angular_velocity[a]);
      r.accel[a].push_back(m.specific_force[a]);
    }
  }
  return r;
}

// The spec's 10 %: an Allan deviation estimated from a record of T seconds at τ has a relative
// spread of about 1/√(edf), edf ≈ 1.5 T/τ (white noise) or ≈ 0.8 T/τ (random walk); the records
// below keep that spread at 1–4 %, so 10 % is a real check, not noise.
constexpr double kAllanTolerance = 0.10;

TEST(ImuNoise, AllanDeviationOfWhiteNoiseGivesTheNoiseDensity) {
  ImuSpec spec;
  spec.rate_hz = 200.0;
  spec.gyro.noise_density = 1.7e-4;  // rad/s/√Hz
  spec.accel.noise_density = 2.0e-3;  // m/s²/√Hz
  spec.seed = 11;
  const double dt = 1.0 / spec.rate_hz;
  const Record r = noise_record(spec, 60'000);  // 300 s
  for (int a = 0; a < 3; ++a) {
    // White rate noise: σ(τ) = N / √τ, so N = σ(τ) √τ; read at τ = 0.1 s and 1 s.
    for (const std::size_t m : {20u, 200u}) {
      const double tau = static_cast<double>(m) * dt;
      EXPECT_NEAR(allan_deviation(r.gyro[a], dt, m) * std::sqrt(tau) / spec.gyro.noise_density, 1.0, kAllanTolerance)
          << "gyro axis " << a << " tau " << tau;
      EXPECT_NEAR(allan_deviation(r.accel[a], dt, m) * std::sqrt(tau) / spec.accel.noise_density, 1.0, kAllanTolerance)
          << "accel axis " << a << " tau " << tau;
    }
  }
}

TEST(ImuNoise, AllanDeviationOfTheBiasWalkGivesTheRandomWalk) {
  ImuSpec spec;
  spec.rate_hz = 100.0;
  spec.gyro.random_walk = 2.0e-5;  // rad/s²/√Hz
  spec.accel.random_walk = 3.0e-3;  // m/s³/√Hz
  spec.seed = 12;
  const double dt = 1.0 / spec.rate_hz;
  const Record r = noise_record(spec, 600'000);  // 6000 s
  for (int a = 0; a < 3; ++a) {
    // Rate random walk: σ(τ) = K √(τ / 3), so K = σ(τ) √(3 / τ); read at τ = 3 s and 10 s.
    for (const std::size_t m : {300u, 1000u}) {
      const double tau = static_cast<double>(m) * dt;
      EXPECT_NEAR(allan_deviation(r.gyro[a], dt, m) * std::sqrt(3.0 / tau) / spec.gyro.random_walk, 1.0, kAllanTolerance)
          << "gyro axis " << a << " tau " << tau;
      EXPECT_NEAR(allan_deviation(r.accel[a], dt, m) * std::sqrt(3.0 / tau) / spec.accel.random_walk, 1.0,
                  kAllanTolerance)
          << "accel axis " << a << " tau " << tau;
    }
  }
}

TEST(ImuNoise, BiasStartsAtTheGivenBiasAndWalksFromTheSecondSample) {
  ImuSpec spec;
  spec.gyro.bias = Eigen::Vector3d(0.01, -0.02, 0.03);
  spec.accel.bias = Eigen::Vector3d(0.1, 0.2, -0.3);
  spec.gyro.random_walk = 1e-3;
  ImuNoise noise(spec);
  const ImuReading first = noise.apply(ImuReading{});
  EXPECT_EQ(first.angular_velocity, spec.gyro.bias);  // no white noise: the reading is the bias
  EXPECT_EQ(first.specific_force, spec.accel.bias);
  const ImuReading second = noise.apply(ImuReading{});
  EXPECT_NE(second.angular_velocity, spec.gyro.bias);  // the gyro bias walked
  EXPECT_EQ(second.specific_force, spec.accel.bias);   // the accel's has no walk
  EXPECT_EQ(second.angular_velocity, noise.gyro_bias());
}

TEST(ImuNoise, SameSeedSameReadingsAnotherSeedOthers) {
  ImuSpec spec;
  spec.gyro.noise_density = 1e-3;
  spec.accel.noise_density = 1e-2;
  spec.seed = 5;
  ImuNoise a(spec), b(spec);
  spec.seed = 6;
  ImuNoise c(spec);
  for (int k = 0; k < 100; ++k) {
    const ImuReading ra = a.apply(ImuReading{}), rb = b.apply(ImuReading{}), rc = c.apply(ImuReading{});
    EXPECT_EQ(ra.angular_velocity, rb.angular_velocity);
    EXPECT_EQ(ra.specific_force, rb.specific_force);
    EXPECT_NE(ra.angular_velocity, rc.angular_velocity);
  }
}

TEST(ImuNoise, SaturationClipsEachAxis) {
  ImuSpec spec;
  spec.gyro.saturation = 2.0;
  spec.accel.saturation = 16.0;
  ImuNoise noise(spec);
  const ImuReading m = noise.apply({Eigen::Vector3d(3.0, -1.0, -5.0), Eigen::Vector3d(20.0, 9.81, -30.0)});
  EXPECT_EQ(m.angular_velocity, Eigen::Vector3d(2.0, -1.0, -2.0));
  EXPECT_EQ(m.specific_force, Eigen::Vector3d(16.0, 9.81, -16.0));
}

TEST(StandardNormal, IsTheBoxMullerOfMt19937_64AndStandard) {
  // std::mt19937_64's sequence is fixed by the C++ standard ([rand.predef]: the 10000th value of
  // a default-constructed engine is 9981545732273789042); the normals are Box–Muller of it,
  // recomputed here from the engine, so any change of the draw order or the transform fails.
  std::mt19937_64 engine(42);
  const double u1 = (static_cast<double>(engine() >> 11) + 1.0) / 9007199254740992.0;
  const double u2 = static_cast<double>(engine() >> 11) / 9007199254740992.0;
  StandardNormal normal(42);
  const double r = std::sqrt(-2.0 * std::log(u1));
  EXPECT_EQ(normal.next(), r * std::cos(2.0 * M_PI * u2));
  EXPECT_EQ(normal.next(), r * std::sin(2.0 * M_PI * u2));
  std::mt19937_64 standard;
  standard.discard(9999);
  EXPECT_EQ(standard(), 9981545732273789042ull);
  // Moments of 400 000 draws: mean 0 (σ/√n = 0.0016) and variance 1 (√(2/n) = 0.0022).
  StandardNormal many(1);
  double sum = 0.0, sum2 = 0.0;
  constexpr int kN = 400'000;
  for (int i = 0; i < kN; ++i) {
    const double z = many.next();
    sum += z;
    sum2 += z * z;
  }
  EXPECT_NEAR(sum / kN, 0.0, 0.008);  // 5 standard errors
  EXPECT_NEAR(sum2 / kN, 1.0, 0.011);
}

TEST(IdealReading, AtRestTheAccelerometerReadsUpAndTheGyroZero) {
  const math::PoseRates rest;
  const ImuReading level = ideal_reading(math::Pose{}, rest, kDefaultGravity);
  EXPECT_EQ(level.specific_force, Eigen::Vector3d(0.0, 9.81, 0.0));  // world +Y up: reads +9.81 on y
  EXPECT_EQ(level.angular_velocity, Eigen::Vector3d::Zero());
  // Turned 90° about +X: R maps the IMU's z to the world's −Y, so the world's up in IMU axes is
  // Rᵀ (0, 1, 0) = (0, 0, −1), and so is the world's +Y spin axis.
  math::Pose turned;
  turned.rotation = math::from_axis_angle(Eigen::Vector3d::UnitX(), M_PI / 2.0);
  math::PoseRates spinning;
  spinning.angular_velocity_world = Eigen::Vector3d(0.0, 2.0, 0.0);  // about world +Y
  const ImuReading r = ideal_reading(turned, spinning, kDefaultGravity);
  const Eigen::Vector3d up_in_imu = math::rotate(math::conjugate(turned.rotation), Eigen::Vector3d::UnitY());
  EXPECT_NEAR((r.specific_force - 9.81 * up_in_imu).norm(), 0.0, 1e-12);
  EXPECT_NEAR((up_in_imu - Eigen::Vector3d(0.0, 0.0, -1.0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((r.angular_velocity - Eigen::Vector3d(0.0, 0.0, -2.0)).norm(), 0.0, 1e-12);
}

TEST(IdealReading, RefusesRatesWithoutAcceleration) {
  math::PoseRates c1;
  c1.linear_order = 1;
  test::expect_precondition_error([&] { (void)ideal_reading(math::Pose{}, c1, kDefaultGravity); }, "ideal_reading",
                                  "orders 2 (angular) and 1 (linear)");
}

TEST(SampleTimes, AreOnTheImuRateFromTheStartAndHitEveryFrameTime) {
  const std::vector<double> t = sample_times(200.0, 0.0, 0.95);  // 20 frames at 20 fps: last at 0.95 s
  ASSERT_EQ(t.size(), 191u);
  EXPECT_EQ(t.front(), 0.0);
  for (int i = 0; i < 20; ++i) EXPECT_EQ(std::llround(t[static_cast<std::size_t>(10 * i)] * 1e9), std::llround(i / 20.0 * 1e9));
  EXPECT_EQ(sample_times(100.0, 0.0, 0.0).size(), 1u);
  test::expect_precondition_error([] { (void)sample_times(0.0, 0.0, 1.0); }, "sample_times", "rate_hz = 0");
}

TEST(ImuCsv, HasEuRoCsHeaderAndIntegerTimestamps) {
  ImuSample s;
  s.timestamp_ns = 5'000'000;
  s.measured.angular_velocity = Eigen::Vector3d(0.1, -0.0, 3.0);
  s.measured.specific_force = Eigen::Vector3d(0.0, 9.81, -1.5);
  EXPECT_EQ(to_imu_csv({s}),
            "#timestamp [ns],w_RS_S_x [rad s^-1],w_RS_S_y [rad s^-1],w_RS_S_z [rad s^-1],"
            "a_RS_S_x [m s^-2],a_RS_S_y [m s^-2],a_RS_S_z [m s^-2]\n"
            "5000000,0.1,0,3,0,9.81,-1.5\n");
}

}  // namespace
}  // namespace quatcam::sensor
