#pragma once
// The warning for frames that show nothing: a camera looking away from every object (a camera
// given only a position looks along -Z) renders the background alone, which is never what the
// author meant, yet it is not an error (a fly-through may pass through empty sky).

#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "render/draw_list.h"

namespace quatcam::pipeline {

/// Collects the frames whose draw list has nothing in view (render::anything_in_view).
class EmptyViewLog {
 public:
  /// Notes `frame` (its global number) when nothing of `list` is in view at width x height.
  void check(int frame, const render::DrawList& list, int width, int height);
  bool empty() const { return frames_.empty(); }
  /// One line (no "quatcam: warning: " prefix, no newline): "SOURCE: nothing is in the camera's
  /// view in frames 0–3, 7 (5 of 8 checked); at frame 0 it is at [x, y, z] looking along
  /// [dx, dy, dz]: give the camera an orientation, e.g. orientation: {look_at: [0, 0, 0]}"
  /// ("in the frame" when one frame was checked). "" when empty().
  std::string message(const std::string& source) const;

 private:
  /// Each mesh's box, computed once; the weak pointer tells a mesh from a later one at the same
  /// address (a mesh made for one frame only).
  struct CachedBounds {
    std::weak_ptr<const render::Mesh> mesh;
    Eigen::AlignedBox3d box;
  };
  std::unordered_map<const render::Mesh*, CachedBounds> bounds_;
  std::vector<int> frames_;
  int checked_ = 0;  // frames check() was given
  camera::Camera first_camera_;  // at the first empty frame
};

}  // namespace quatcam::pipeline
