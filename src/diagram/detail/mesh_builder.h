#pragma once
// Building a render::Mesh vertex by vertex: the part shared by the primitive meshes
// (diagram/primitives.cpp) and the diagram shapes (diagram/shapes.cpp).

#include <Eigen/Core>

#include <cstdint>
#include <memory>
#include <optional>

#include "render/draw_list.h"

namespace quatcam::diagram::detail {

/// Appends vertices and triangles to `mesh`. Triangles are counter-clockwise seen from the
/// front (the side the normals point to).
struct MeshBuilder {
  std::shared_ptr<render::Mesh> mesh = std::make_shared<render::Mesh>();
  /// Vertex colour of what is added now; nullopt adds no colour (every vertex of a mesh must
  /// then be added without one).
  std::optional<Eigen::Vector4f> color;

  /// Appends a vertex at `p` with normal n/|n| (float arithmetic); returns its index.
  std::uint32_t vertex(const Eigen::Vector3f& p, const Eigen::Vector3f& n) { return add(p, n.normalized()); }
  /// Appends a vertex at `p` with `unit_normal` stored as given (and `color` when set); returns
  /// its index.
  std::uint32_t add(const Eigen::Vector3f& p, const Eigen::Vector3f& unit_normal) {
    mesh->positions.push_back(p);
    mesh->normals.push_back(unit_normal);
    if (color) mesh->colors.push_back(*color);
    return static_cast<std::uint32_t>(mesh->positions.size() - 1);
  }
  void triangle(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    mesh->indices.insert(mesh->indices.end(), {a, b, c});
  }
  /// Quad a b c d counter-clockwise seen from the front.
  void quad(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) {
    triangle(a, b, c);
    triangle(a, c, d);
  }
};

}  // namespace quatcam::diagram::detail
