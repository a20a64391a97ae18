#include "diagram/primitives.h"

#include <cmath>
#include <numbers>

#include "diagram/detail/mesh_builder.h"

namespace quatcam::diagram {
namespace {

using Eigen::Vector3f;

struct Builder : diagram::detail::MeshBuilder {
  /// A flat disc at height y facing +Y (up) or -Y.
  void disc(float y, float radius, int segments, bool up) {
    const Vector3f n(0.0f, up ? 1.0f : -1.0f, 0.0f);
    const std::uint32_t centre = vertex({0.0f, y, 0.0f}, n);
    const std::uint32_t first = static_cast<std::uint32_t>(mesh->positions.size());
    for (int i = 0; i < segments; ++i) {
      const float a = 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(segments);
      vertex({radius * std::cos(a), y, -radius * std::sin(a)}, n);
    }
    for (int i = 0; i < segments; ++i) {
      const auto a = first + static_cast<std::uint32_t>(i);
      const auto b = first + static_cast<std::uint32_t>((i + 1) % segments);
      // Angles run counter-clockwise seen from +Y (x = cos, z = -sin).
      if (up) triangle(centre, a, b); else triangle(centre, b, a);
    }
  }
};

float angle(int i, int n) {
  return 2.0f * std::numbers::pi_v<float> * static_cast<float>(i) / static_cast<float>(n);
}

}  // namespace

std::shared_ptr<const render::Mesh> make_cube() {
  Builder b;
  b.mesh->name = "cube";
  // For each face: its normal and two in-plane axes u, v with u x v = n (counter-clockwise).
  const Vector3f normals[6] = {Vector3f::UnitX(), -Vector3f::UnitX(), Vector3f::UnitY(),
                               -Vector3f::UnitY(), Vector3f::UnitZ(), -Vector3f::UnitZ()};
  for (const Vector3f& n : normals) {
    const Vector3f u = (std::abs(n.y()) > 0.5f ? Vector3f::UnitZ() : Vector3f::UnitY()).cross(n);
    const Vector3f v = n.cross(u);
    const Vector3f c = 0.5f * n;
    const auto p0 = b.vertex(c - 0.5f * u - 0.5f * v, n);
    const auto p1 = b.vertex(c + 0.5f * u - 0.5f * v, n);
    const auto p2 = b.vertex(c + 0.5f * u + 0.5f * v, n);
    const auto p3 = b.vertex(c - 0.5f * u + 0.5f * v, n);
    b.quad(p0, p1, p2, p3);
  }
  return b.mesh;
}

std::shared_ptr<const render::Mesh> make_sphere(int segments, int rings) {
  Builder b;
  b.mesh->name = "sphere";
  for (int r = 0; r <= rings; ++r) {
    const float polar = std::numbers::pi_v<float> * static_cast<float>(r) / static_cast<float>(rings);
    for (int s = 0; s <= segments; ++s) {
      const float a = angle(s, segments);
      const Vector3f n(std::sin(polar) * std::cos(a), std::cos(polar), -std::sin(polar) * std::sin(a));
      b.vertex(0.5f * n, n);
    }
  }
  const auto row = static_cast<std::uint32_t>(segments + 1);
  for (int r = 0; r < rings; ++r) {
    for (int s = 0; s < segments; ++s) {
      const auto a = static_cast<std::uint32_t>(r) * row + static_cast<std::uint32_t>(s);
      // a is above-left, going down the rows and counter-clockwise around +Y.
      b.quad(a, a + row, a + row + 1, a + 1);
    }
  }
  return b.mesh;
}

std::shared_ptr<const render::Mesh> make_cylinder(int segments) {
  Builder b;
  b.mesh->name = "cylinder";
  const auto first = static_cast<std::uint32_t>(b.mesh->positions.size());
  for (int i = 0; i <= segments; ++i) {
    const float a = angle(i, segments);
    const Vector3f n(std::cos(a), 0.0f, -std::sin(a));
    b.vertex(0.5f * n + Vector3f(0.0f, -0.5f, 0.0f), n);
    b.vertex(0.5f * n + Vector3f(0.0f, 0.5f, 0.0f), n);
  }
  for (int i = 0; i < segments; ++i) {
    const auto a = first + 2u * static_cast<std::uint32_t>(i);
    b.quad(a, a + 2, a + 3, a + 1);
  }
  b.disc(0.5f, 0.5f, segments, true);
  b.disc(-0.5f, 0.5f, segments, false);
  return b.mesh;
}

std::shared_ptr<const render::Mesh> make_cone(int segments) {
  Builder b;
  b.mesh->name = "cone";
  // Side normals lean up by the half-angle: slope of radius 0.5 over height 1.
  const float ny = 0.5f / std::sqrt(1.25f);
  const float nr = 1.0f / std::sqrt(1.25f);
  for (int i = 0; i < segments; ++i) {
    const float a0 = angle(i, segments);
    const float a1 = angle(i + 1, segments);
    const float am = 0.5f * (a0 + a1);
    const auto p0 = b.vertex({0.5f * std::cos(a0), -0.5f, -0.5f * std::sin(a0)},
                             {nr * std::cos(a0), ny, -nr * std::sin(a0)});
    const auto p1 = b.vertex({0.5f * std::cos(a1), -0.5f, -0.5f * std::sin(a1)},
                             {nr * std::cos(a1), ny, -nr * std::sin(a1)});
    // One apex vertex per face, with the face's mid normal, so the tip shades smoothly.
    const auto apex = b.vertex({0.0f, 0.5f, 0.0f}, {nr * std::cos(am), ny, -nr * std::sin(am)});
    b.triangle(p0, p1, apex);
  }
  b.disc(-0.5f, 0.5f, segments, false);
  return b.mesh;
}

std::shared_ptr<const render::Mesh> make_plane() {
  Builder b;
  b.mesh->name = "plane";
  const Vector3f n = Vector3f::UnitY();
  const auto p0 = b.vertex({-0.5f, 0.0f, 0.5f}, n);
  const auto p1 = b.vertex({0.5f, 0.0f, 0.5f}, n);
  const auto p2 = b.vertex({0.5f, 0.0f, -0.5f}, n);
  const auto p3 = b.vertex({-0.5f, 0.0f, -0.5f}, n);
  b.quad(p0, p1, p2, p3);
  return b.mesh;
}

}  // namespace quatcam::diagram
