#pragma once
// Which frames exist and when each is shown. Frame i is shown at t_i = start + i / fps
// (CONVENTIONS.md, "Time and frames").

#include <optional>

namespace quatcam::anim {

struct Timeline {
  double start_s = 0.0;
  double fps = 24.0;
  int frame_count = 1;
};

/// A timeline of `duration_s` seconds at `fps`: the frames whose times t_i = start + i / fps
/// fall before start + duration, i.e. ceil(duration * fps) frames (5 s at 24 fps: 120 frames,
/// the last at 4.958 s). Without a duration (a static scene) one frame at start.
/// Throws PreconditionError for fps or duration that are not positive and finite, or a frame
/// count beyond 10 million (23 hours at 120 fps).
Timeline make_timeline(double fps, std::optional<double> duration_s, double start_s = 0.0);

/// t_i = start + i / fps. Throws PreconditionError for i outside [0, frame_count).
double frame_time(const Timeline& timeline, int frame);

/// The frames [begin, end) of a timeline to produce (pipeline/frame_range.h reads them from
/// the command line).
struct FrameRange {
  int begin = 0;
  int end = 0;  ///< exclusive
};

}  // namespace quatcam::anim
