#include "render/view_check.h"

#include <array>

namespace quatcam::render {
namespace {

/// Whether the clip-space points are all outside one of the six planes -w <= x, y, z <= w.
template <std::size_t N>
bool all_outside_one_plane(const std::array<Eigen::Vector4d, N>& clip) {
  for (int axis = 0; axis < 3; ++axis) {
    for (const double side : {-1.0, 1.0}) {
      bool all_out = true;
      for (const Eigen::Vector4d& p : clip) all_out = all_out && side * p[axis] > p.w();
      if (all_out) return true;
    }
  }
  return false;
}

}  // namespace

bool anything_in_view(const DrawList& list, int width, int height, const MeshBounds& bounds) {
  const Eigen::Matrix4d clip_from_world =
      camera::clip_from_camera(list.camera, width, height) * list.camera.world_from_camera.inverse().matrix();
  for (const DrawItem& item : list.items) {
    if (!item.mesh || item.mesh->positions.empty() || item.material.opacity <= 0.0f) continue;
    const Eigen::AlignedBox3d box = bounds ? bounds(item.mesh) : mesh_bounds(*item.mesh);
    const Eigen::Matrix4d clip_from_object = clip_from_world * item.world_from_object.matrix();
    std::array<Eigen::Vector4d, 8> clip;
    for (std::size_t c = 0; c < 8; ++c) {
      clip[c] = clip_from_object * box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)).homogeneous();
    }
    if (!all_outside_one_plane(clip)) return true;
  }
  for (const Label& label : list.labels) {
    if (label.text.empty()) continue;
    const std::array<Eigen::Vector4d, 1> clip{clip_from_world * label.anchor_world.homogeneous()};
    if (!all_outside_one_plane(clip)) return true;
  }
  return false;
}

}  // namespace quatcam::render
