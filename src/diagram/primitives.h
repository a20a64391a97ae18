#pragma once
// Built-in meshes, each centred on its origin and one unit across, with outward normals and
// counter-clockwise front faces:
//   cube      edges of length 1 along the axes;
//   sphere    diameter 1 (64 x 32 segments);
//   cylinder  diameter 1, height 1 along +Y, capped;
//   cone      base diameter 1 at y = -0.5, apex at y = +0.5, capped;
//   plane     1 x 1 in the XZ plane, facing +Y.

#include <memory>
#include <string_view>

#include "render/draw_list.h"

namespace quatcam::diagram {

std::shared_ptr<const render::Mesh> make_cube();
std::shared_ptr<const render::Mesh> make_sphere(int segments = 64, int rings = 32);
std::shared_ptr<const render::Mesh> make_cylinder(int segments = 64);
std::shared_ptr<const render::Mesh> make_cone(int segments = 64);
std::shared_ptr<const render::Mesh> make_plane();

}  // namespace quatcam::diagram
