#pragma once
// The frames of a scene: their file names and every frame's poses, computed by the one
// function of time (poses_at) that rendering uses too, so renders and pose files agree.

#include <string>

#include "anim/timeline.h"
#include "poses/pose_formats.h"
#include "scene/scene.h"

namespace quatcam::scene {

/// "frame_0000.png": zero-padded to at least four digits, more when frame_count - 1 needs them.
std::string frame_file_name(int frame, int frame_count);

/// Poses of the frames [range.begin, range.end) of `timeline` for an image of width x height.
/// Throws InputError as poses_at does (a look-at target reached by its viewer).
PoseSequence pose_sequence(const Scene& scene, const anim::Timeline& timeline,
                           const anim::FrameRange& range, int width, int height);

}  // namespace quatcam::scene
