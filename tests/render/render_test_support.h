#pragma once
// Shared by the render module's tests: the one OSMesa context of the test program and a square.

#include <Eigen/Core>
#include <cstdlib>
#include <memory>

#include "render/context.h"
#include "render/draw_list.h"

namespace quatcam::render::test {

/// One context for the whole program: contexts are cheap but not free. The backend is
/// QUATCAM_BACKEND's (or auto's); made current again on each use, as a test may have made a
/// context of its own since.
inline Context& context() {
  static Context instance(ContextOptions{choose_backend(std::nullopt, std::getenv("QUATCAM_BACKEND")), ""});
  instance.make_current();
  return instance;
}

/// A square of half-size `half` in the plane z = `z` of the frame it is placed in, facing +Z,
/// two counter-clockwise triangles (0, 1, 2) and (0, 2, 3) from the corner (-half, -half).
inline std::shared_ptr<Mesh> square(float half, float z) {
  auto mesh = std::make_shared<Mesh>();
  mesh->name = "square";
  mesh->positions = {{-half, -half, z}, {half, -half, z}, {half, half, z}, {-half, half, z}};
  mesh->normals.assign(4, Eigen::Vector3f::UnitZ());
  mesh->indices = {0, 1, 2, 0, 2, 3};
  return mesh;
}

}  // namespace quatcam::render::test
