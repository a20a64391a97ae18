#pragma once
// Whether a frame shows anything: a cheap, conservative test of each item's bounding box
// against the camera's view volume, with no GL. Used to warn about a camera that looks away
// from everything (a camera given only a position looks along -Z).

#include <functional>

#include "render/draw_list.h"

namespace quatcam::render {

/// True when some item of `list` may be visible in a width x height image: the 8 corners of its
/// mesh's box (object frame, mapped by world_from_object) are not all outside one plane of the
/// camera's clip volume (near and far included). Conservative: a box that straddles a corner
/// of the frustum counts as in view. Items with opacity 0 and empty meshes never count;
/// labels do, when their anchor is in the volume.
/// `bounds` gives a mesh's box (mesh_bounds by default): a caller that checks many frames of
/// the same meshes passes a cached one, so no frame walks every vertex again.
using MeshBounds = std::function<Eigen::AlignedBox3d(const std::shared_ptr<const Mesh>&)>;
bool anything_in_view(const DrawList& list, int width, int height, const MeshBounds& bounds = {});

}  // namespace quatcam::render
