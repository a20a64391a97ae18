#include "anim/timeline.h"

#include <cmath>
#include <string>

#include "base/error.h"

namespace quatcam::anim {

Timeline make_timeline(double fps, std::optional<double> duration_s, double start_s) {
  if (!(std::isfinite(fps) && fps > 0.0)) {
    throw PreconditionError("make_timeline", "fps = " + std::to_string(fps) + " is not positive");
  }
  Timeline timeline{start_s, fps, 1};
  if (duration_s) {
    if (!(std::isfinite(*duration_s) && *duration_s > 0.0)) {
      throw PreconditionError("make_timeline", "duration = " + std::to_string(*duration_s));
    }
    // 1e-9 absorbs rounding of duration * fps (5.0 * 24 must give 120 frames, not 121).
    const double frames = std::ceil(*duration_s * fps - 1e-9);
    if (frames > 1e7) {
      throw PreconditionError("make_timeline", std::to_string(frames) + " frames exceed 10 million");
    }
    timeline.frame_count = std::max(1, static_cast<int>(frames));
  }
  return timeline;
}

double frame_time(const Timeline& timeline, int frame) {
  if (frame < 0 || frame >= timeline.frame_count) {
    throw PreconditionError("frame_time", "frame " + std::to_string(frame) + " outside [0, " +
                                              std::to_string(timeline.frame_count) + ")");
  }
  return timeline.start_s + frame / timeline.fps;
}

}  // namespace quatcam::anim
