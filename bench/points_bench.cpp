// Google Benchmark: a point cloud of 1.5 M coloured points (a binary PLY this benchmark writes
// to a temporary folder, not committed), imported with quatcam's loader and drawn by
// render::Renderer as round 2-pixel splats at 640x480, one sample. The baseline, measured in
// the same run on the same renderer and image: the same 1.5 M vertices as 0.5 M small
// triangles. Counters: points/s (items_per_second) and the ratio to the triangles' vertices/s.
// Run: build/bench/points_bench --benchmark_min_time=2

#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>
#include <vector>

#include "base/error.h"
#include "model/model.h"
#include "render/context.h"
#include "render/renderer.h"

namespace {

using namespace quatcam;
namespace fs = std::filesystem;

constexpr std::size_t kPoints = 1'500'000;
constexpr int kWidth = 640;
constexpr int kHeight = 480;

/// A cloud of kPoints in a 4 m cube (a random lidar-like slab: a noisy ground plane and a
/// scatter above it), as a binary little-endian PLY with colours.
fs::path write_cloud() {
  const fs::path dir = fs::temp_directory_path() / "quatcam_points_bench";
  fs::create_directories(dir);
  const fs::path file = dir / "cloud.ply";
  std::ofstream out(file, std::ios::binary);
  out << "ply\nformat binary_little_endian 1.0\nelement vertex " << kPoints
      << "\nproperty float x\nproperty float y\nproperty float z\n"
         "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n";
  std::mt19937 engine(20261221);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  std::normal_distribution<float> noise(0.0f, 0.02f);
  for (std::size_t i = 0; i < kPoints; ++i) {
    const float x = u(engine), z = u(engine);
    const float y = (i % 4 == 0) ? u(engine) * 0.5f + 1.0f : -1.0f + noise(engine);
    const unsigned char c[3] = {static_cast<unsigned char>(128 + 30 * x), static_cast<unsigned char>(100 + 60 * (y + 1)),
                                static_cast<unsigned char>(128 + 30 * z)};
    out.write(reinterpret_cast<const char*>(&x), 4);
    out.write(reinterpret_cast<const char*>(&y), 4);
    out.write(reinterpret_cast<const char*>(&z), 4);
    out.write(reinterpret_cast<const char*>(c), 3);
  }
  return file;
}

render::DrawList frame_of(std::shared_ptr<const render::Mesh> mesh, const render::Material& material) {
  render::DrawList list;
  list.camera.intrinsics = camera::intrinsics_from_fov_y(0.9, kWidth, kHeight);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.0, 1.5, 6.0);
  pose.linear() = Eigen::AngleAxisd(-0.25, Eigen::Vector3d::UnitX()).toRotationMatrix();
  list.camera.world_from_camera = pose;
  list.items.push_back({std::move(mesh), Eigen::Affine3d::Identity(), material});
  return list;
}

/// The same vertices as triangles of three consecutive points (each about a pixel or two).
std::shared_ptr<const render::Mesh> as_triangles(const render::Mesh& cloud) {
  auto mesh = std::make_shared<render::Mesh>();
  mesh->positions = cloud.positions;
  mesh->colors = cloud.colors;
  mesh->normals.assign(cloud.positions.size(), Eigen::Vector3f::UnitY());
  for (std::size_t i = 0; i + 2 < cloud.positions.size(); i += 3) {
    // Tiny triangles: move the 2nd and 3rd vertex next to the 1st.
    mesh->positions[i + 1] = mesh->positions[i] + Eigen::Vector3f(0.01f, 0.0f, 0.0f);
    mesh->positions[i + 2] = mesh->positions[i] + Eigen::Vector3f(0.0f, 0.0f, 0.01f);
    for (std::uint32_t k = 0; k < 3; ++k) mesh->indices.push_back(static_cast<std::uint32_t>(i) + k);
  }
  return mesh;
}

void BM_PointCloud(benchmark::State& state) {
  const fs::path file = write_cloud();
  const auto t0 = std::chrono::steady_clock::now();
  const std::shared_ptr<const model::Model> model = model::load_model(file, SourceLoc{file.string(), 0, 0});
  const double import_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::shared_ptr<const render::Mesh> cloud = model->parts.at(0).mesh;
  render::Context context;
  render::Renderer renderer(context);
  render::Material splat;
  splat.point_size_px = 2.0f;
  const render::DrawList points = frame_of(cloud, splat);
  const render::DrawList triangles = frame_of(as_triangles(*cloud), render::Material{});
  const render::RenderSize size{kWidth, kHeight, 1};
  (void)renderer.render(points, size);  // uploads
  (void)renderer.render(triangles, size);
  double points_s = 0.0, triangles_s = 0.0;
  for (auto _ : state) {
    auto a = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(renderer.render(points, size));
    auto b = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(renderer.render(triangles, size));
    auto c = std::chrono::steady_clock::now();
    points_s += std::chrono::duration<double>(b - a).count();
    triangles_s += std::chrono::duration<double>(c - b).count();
    state.SetIterationTime(std::chrono::duration<double>(b - a).count());
  }
  const double n = static_cast<double>(cloud->indices.size());
  const double frames = static_cast<double>(state.iterations());
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()) * static_cast<std::int64_t>(n));
  state.counters["points"] = n;
  state.counters["import_s"] = import_s;
  state.counters["triangle_vertices_per_s"] = n * frames / triangles_s;
  state.counters["ratio_to_triangles"] = (n * frames / points_s) / (n * frames / triangles_s);
  std::error_code ignored;
  fs::remove_all(file.parent_path(), ignored);
}
BENCHMARK(BM_PointCloud)->UseManualTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
