// Google Benchmark: quatcam::math beside Eigen's own implementation, on the same arrays of random
// data in the same run. Pairs: product (multiply vs operator*), rotate-vector (rotate vs q * v),
// quaternion→matrix (to_rotation_matrix vs toRotationMatrix) and slerp (slerp vs
// Quaterniond::slerp). Ours carries its unit-length precondition checks; Eigen's checks nothing.
// Run: build/bench/math_bench --benchmark_min_time=0.5

#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <cstdint>
#include <numbers>
#include <random>
#include <vector>

#include "math/interpolation.h"
#include "math/quaternion.h"
#include "math/rotation.h"

namespace {

namespace qm = quatcam::math;

constexpr std::size_t kCount = 4096;  // fits in L1/L2 with its outputs: measures arithmetic
constexpr std::uint64_t kSeed = 20240917;

struct Data {
  std::vector<Eigen::Quaterniond> a, b;
  std::vector<Eigen::Vector3d> v;
  std::vector<double> t;
};

const Data& data() {
  static const Data d = [] {
    std::mt19937_64 engine(kSeed);
    auto uniform = [&] { return static_cast<double>(engine() >> 11) * 0x1.0p-53; };
    auto unit_quaternion = [&] {  // Shoemake's uniform rotations
      const double u1 = uniform(), u2 = uniform(), u3 = uniform();
      const double r1 = std::sqrt(1.0 - u1), r2 = std::sqrt(u1);
      const double p = 2.0 * std::numbers::pi * u2, q = 2.0 * std::numbers::pi * u3;
      return qm::normalized(qm::from_wxyz(r2 * std::cos(q), r1 * std::sin(p), r1 * std::cos(p), r2 * std::sin(q)));
    };
    Data out;
    for (std::size_t i = 0; i < kCount; ++i) {
      out.a.push_back(unit_quaternion());
      out.b.push_back(unit_quaternion());
      out.v.emplace_back(2 * uniform() - 1, 2 * uniform() - 1, 2 * uniform() - 1);
      out.t.push_back(uniform());
    }
    return out;
  }();
  return d;
}

template <typename F>
void run(benchmark::State& state, F&& f) {
  for (auto _ : state) {
    f();
    benchmark::ClobberMemory();
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(kCount));
}

// ---- product ----------------------------------------------------------------------------------

void BM_Product_Ours(benchmark::State& state) {
  const Data& d = data();
  std::vector<Eigen::Quaterniond> out(kCount, Eigen::Quaterniond::Identity());
  run(state, [&] {
    for (std::size_t i = 0; i < kCount; ++i) out[i] = qm::multiply(d.a[i], d.b[i]);
    benchmark::DoNotOptimize(out.data());
  });
}
void BM_Product_Eigen(benchmark::State& state) {
  const Data& d = data();
  std::vector<Eigen::Quaterniond> out(kCount, Eigen::Quaterniond::Identity());
  run(state, [&] {
    for (std::size_t i = 0; i < kCount; ++i) out[i] = d.a[i] * d.b[i];
    benchmark::DoNotOptimize(out.data());
  });
}

// ---- rotate a vector ------------------------------------------------------------------------------

void BM_RotateVector_Ours(benchmark::State& state) {
  const Data& d = data();
  std::vector<Eigen::Vector3d> out(kCount, Eigen::Vector3d::Zero());
  run(state, [&] {
    for (std::size_t i = 0; i < kCount; ++i) out[i] = qm::rotate(d.a[i], d.v[i]);
    benchmark::DoNotOptimize(out.data());
  });
}
void BM_RotateVector_Eigen(benchmark::State& state) {
  const Data& d = data();
  std::vector<Eigen::Vector3d> out(kCount, Eigen::Vector3d::Zero());
  run(state, [&] {
    for (std::size_t i = 0; i < kCount; ++i) out[i] = d.a[i] * d.v[i];
    benchmark::DoNotOptimize(out.data());
  });
}

// ---- quaternion → matrix -------------------------------------------------------------------------

void BM_ToMatrix_Ours(benchmark::State& state) {
  const Data& d = data();
  std::vector<Eigen::Matrix3d> out(kCount, Eigen::Matrix3d::Zero());
  run(state, [&] {
    for (std::size_t i = 0; i < kCount; ++i) out[i] = qm::to_rotation_matrix(d.a[i]);
    benchmark::DoNotOptimize(out.data());
  });
}
void BM_ToMatrix_Eigen(benchmark::State& state) {
  const Data& d = data();
  std::vector<Eigen::Matrix3d> out(kCount, Eigen::Matrix3d::Zero());
  run(state, [&] {
    for (std::size_t i = 0; i < kCount; ++i) out[i] = d.a[i].toRotationMatrix();
    benchmark::DoNotOptimize(out.data());
  });
}

// ---- slerp ------------------------------------------------------------------------------------------

void BM_Slerp_Ours(benchmark::State& state) {
  const Data& d = data();
  std::vector<Eigen::Quaterniond> out(kCount, Eigen::Quaterniond::Identity());
  run(state, [&] {
    for (std::size_t i = 0; i < kCount; ++i) out[i] = qm::slerp(d.a[i], d.b[i], d.t[i]);
    benchmark::DoNotOptimize(out.data());
  });
}
void BM_Slerp_Eigen(benchmark::State& state) {
  const Data& d = data();
  std::vector<Eigen::Quaterniond> out(kCount, Eigen::Quaterniond::Identity());
  run(state, [&] {
    for (std::size_t i = 0; i < kCount; ++i) out[i] = d.a[i].slerp(d.t[i], d.b[i]);
    benchmark::DoNotOptimize(out.data());
  });
}

BENCHMARK(BM_Product_Ours);
BENCHMARK(BM_Product_Eigen);
BENCHMARK(BM_RotateVector_Ours);
BENCHMARK(BM_RotateVector_Eigen);
BENCHMARK(BM_ToMatrix_Ours);
BENCHMARK(BM_ToMatrix_Eigen);
BENCHMARK(BM_Slerp_Ours);
BENCHMARK(BM_Slerp_Eigen);

}  // namespace

BENCHMARK_MAIN();
