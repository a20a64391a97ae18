#include "pipeline/frame_range.h"

namespace quatcam::pipeline {

anim::FrameRange selected_frames(const std::optional<std::string>& frames, int frame_count) {
  return frames ? anim::parse_frame_range(*frames, frame_count) : anim::FrameRange{0, frame_count};
}

}  // namespace quatcam::pipeline
