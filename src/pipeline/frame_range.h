#pragma once
// Which frames of a timeline a run produces: the whole timeline, or a --frames range.

#include <optional>
#include <string>

#include "anim/timeline.h"

namespace quatcam::pipeline {

/// The frames to produce of a timeline of frame_count frames: all of them, [0, frame_count),
/// without `frames`; else anim::parse_frame_range(*frames, frame_count) (`A:B` end exclusive,
/// `A:`, `:B`, `A`). Throws InputError naming the text as parse_frame_range does.
anim::FrameRange selected_frames(const std::optional<std::string>& frames, int frame_count);

}  // namespace quatcam::pipeline
