#pragma once
// The frames of a scene: their file names and every frame's poses, computed by the one
// function of time (poses_at) that rendering uses too, so renders and pose files agree.

#include <string>
#include <vector>

#include "anim/timeline.h"
#include "poses/pose_formats.h"
#include "scene/scene.h"

namespace quatcam::scene {

/// "frame_0000.png": zero-padded to at least four digits, more when frame_count - 1 needs them.
std::string frame_file_name(int frame, int frame_count);

/// poses_at for each frame [range.begin, range.end) of `timeline`, at t_i = frame_time(i), in
/// frame order: the one pose pass of a run, whose results are drawn and recorded (with their
/// derivatives for Derivatives::yes).
/// Throws InputError as poses_at does (a look-at target reached by its viewer).
std::vector<ScenePoses> frame_poses(const Scene& scene, const anim::Timeline& timeline,
                                    const anim::FrameRange& range,
                                    Derivatives derivatives = Derivatives::no);

/// The pose record of the frames [range.begin, range.end) for an image of width x height, from
/// their poses already computed (`poses[k]` is frame range.begin + k, as frame_poses gives);
/// poses with rates give records with rates.
/// Throws PreconditionError unless poses.size() equals the range's length.
poses::PoseSequence pose_sequence(const Scene& scene, const anim::Timeline& timeline,
                           const anim::FrameRange& range, const std::vector<ScenePoses>& poses,
                           int width, int height);

/// The same, computing the poses: pose_sequence(scene, timeline, range,
/// frame_poses(scene, timeline, range, derivatives), width, height).
poses::PoseSequence pose_sequence(const Scene& scene, const anim::Timeline& timeline,
                           const anim::FrameRange& range, int width, int height,
                           Derivatives derivatives = Derivatives::no);

}  // namespace quatcam::scene
