#include "pipeline/view_warning.h"

#include <fmt/format.h>

#include "render/view_check.h"

namespace quatcam::pipeline {

void EmptyViewLog::check(int frame, const render::DrawList& list, int width, int height) {
  ++checked_;
  // Meshes are shared between frames: each box is computed once, not once a frame.
  const auto bounds = [this](const std::shared_ptr<const render::Mesh>& mesh) {
    CachedBounds& cached = bounds_[mesh.get()];
    if (cached.mesh.lock() != mesh) cached = {mesh, render::mesh_bounds(*mesh)};
    return cached.box;
  };
  if (render::anything_in_view(list, width, height, bounds)) return;
  if (frames_.empty()) first_camera_ = list.camera;
  frames_.push_back(frame);
}

std::string EmptyViewLog::message(const std::string& source) const {
  if (frames_.empty()) return "";
  // Runs of consecutive frames as "a–b".
  std::string runs;
  for (std::size_t i = 0; i < frames_.size();) {
    std::size_t j = i;
    while (j + 1 < frames_.size() && frames_[j + 1] == frames_[j] + 1) ++j;
    if (!runs.empty()) runs += ", ";
    runs += j == i ? fmt::format("{}", frames_[i]) : fmt::format("{}–{}", frames_[i], frames_[j]);
    i = j + 1;
  }
  const Eigen::Vector3d eye = first_camera_.world_from_camera.translation();
  const Eigen::Vector3d view = first_camera_.world_from_camera.rotation() * -Eigen::Vector3d::UnitZ();
  const std::string which = checked_ == 1 ? "the frame" : fmt::format("frame{} {} ({} of {})", frames_.size() == 1 ? "" : "s", runs, frames_.size(), checked_);
  return fmt::format("{}: nothing is in the camera's view in {}; at frame {} it is at [{:.4g}, {:.4g}, {:.4g}] "
                     "looking along [{:.4g}, {:.4g}, {:.4g}]: give the camera an orientation, e.g. "
                     "orientation: {{look_at: [0, 0, 0]}}",
                     source, which, frames_.front(), eye.x(), eye.y(), eye.z(), view.x() + 0.0, view.y() + 0.0, view.z() + 0.0);
}

}  // namespace quatcam::pipeline
