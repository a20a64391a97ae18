#include "scene/pose_sequence.h"

#include <fmt/format.h>

#include <algorithm>

namespace quatcam::scene {

std::string frame_file_name(int frame, int frame_count) {
  const int digits = std::max(4, static_cast<int>(std::to_string(std::max(frame_count - 1, 0)).size()));
  return fmt::format("frame_{:0{}}.png", frame, digits);
}

PoseSequence pose_sequence(const Scene& scene, const anim::Timeline& timeline,
                           const anim::FrameRange& range, int width, int height) {
  PoseSequence sequence;
  sequence.width = width;
  sequence.height = height;
  sequence.fps = timeline.fps;
  sequence.intrinsics = camera_intrinsics(scene, width, height);
  sequence.projection = scene.camera.projection;
  sequence.ortho_height_m = scene.camera.ortho_height_m;
  for (int frame = range.begin; frame < range.end; ++frame) {
    const double t_s = anim::frame_time(timeline, frame);
    const FramePoses poses = poses_at(scene, t_s);
    FramePose out;
    out.frame = frame;
    out.time_s = t_s;
    out.file = frame_file_name(frame, timeline.frame_count);
    out.world_from_camera = poses.world_from_camera;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      out.objects.push_back({scene.objects[i].name, poses.world_from_object[i], poses.scale[i]});
    }
    sequence.frames.push_back(std::move(out));
  }
  return sequence;
}

}  // namespace quatcam::scene
