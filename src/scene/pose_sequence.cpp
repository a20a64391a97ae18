#include "scene/pose_sequence.h"

#include <fmt/format.h>

#include <algorithm>

namespace quatcam::scene {

std::string frame_file_name(int frame, int frame_count) {
  const int digits = std::max(4, static_cast<int>(std::to_string(std::max(frame_count - 1, 0)).size()));
  return fmt::format("frame_{:0{}}.png", frame, digits);
}

std::vector<ScenePoses> frame_poses(const Scene& scene, const anim::Timeline& timeline,
                                    const anim::FrameRange& range, Derivatives derivatives) {
  std::vector<ScenePoses> poses;
  poses.reserve(static_cast<std::size_t>(std::max(range.end - range.begin, 0)));
  for (int frame = range.begin; frame < range.end; ++frame) {
    poses.push_back(poses_at(scene, anim::frame_time(timeline, frame), derivatives));
  }
  return poses;
}

poses::PoseSequence pose_sequence(const Scene& scene, const anim::Timeline& timeline,
                           const anim::FrameRange& range, const std::vector<ScenePoses>& poses,
                           int width, int height) {
  if (static_cast<long long>(poses.size()) != static_cast<long long>(range.end) - range.begin) {
    throw PreconditionError("pose_sequence", fmt::format("{} frame poses for the frames {}:{}",
                                                         poses.size(), range.begin, range.end));
  }
  poses::PoseSequence sequence;
  sequence.width = width;
  sequence.height = height;
  sequence.fps = timeline.fps;
  sequence.intrinsics = camera_intrinsics(scene, width, height);
  sequence.projection = scene.camera.projection;
  sequence.ortho_height_m = scene.camera.ortho_height_m;
  for (int frame = range.begin; frame < range.end; ++frame) {
    const ScenePoses& at = poses[static_cast<std::size_t>(frame - range.begin)];
    poses::FrameRecord out;
    out.frame = frame;
    out.t_s = at.t_s;
    out.file = frame_file_name(frame, timeline.frame_count);
    out.world_from_camera = at.world_from_camera;
    out.camera_rates = at.camera_rates;
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      std::optional<math::PoseRates> rates;
      if (at.camera_rates) rates = at.object_rates[i];
      out.objects.push_back({scene.objects[i].name, at.world_from_object[i], at.scale[i], rates});
    }
    sequence.frames.push_back(std::move(out));
  }
  return sequence;
}

poses::PoseSequence pose_sequence(const Scene& scene, const anim::Timeline& timeline,
                           const anim::FrameRange& range, int width, int height,
                           Derivatives derivatives) {
  return pose_sequence(scene, timeline, range, frame_poses(scene, timeline, range, derivatives), width, height);
}

}  // namespace quatcam::scene
