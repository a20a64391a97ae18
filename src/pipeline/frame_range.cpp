#include "pipeline/frame_range.h"

#include <fmt/format.h>

#include <charconv>

#include "base/error.h"

namespace quatcam::pipeline {
namespace {

bool parse_int(std::string_view text, int& out) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

/// "0:24", or "0 (the only one)" for a static scene: the frames there are, for messages.
std::string frames_there_are(int frame_count) {
  return frame_count == 1 ? "0 (its only frame)" : fmt::format("0:{} (0 … {})", frame_count, frame_count - 1);
}

}  // namespace

anim::FrameRange parse_frame_range(std::string_view text, int frame_count) {
  const auto colon = text.find(':');
  anim::FrameRange range{0, frame_count};
  bool ok = true;
  if (colon == std::string_view::npos) {
    ok = parse_int(text, range.begin);
    range.end = range.begin + 1;
  } else {
    const std::string_view a = text.substr(0, colon);
    const std::string_view b = text.substr(colon + 1);
    if (!a.empty()) ok = parse_int(a, range.begin);
    if (ok && !b.empty()) ok = parse_int(b, range.end);
  }
  if (!ok) {
    throw InputError(fmt::format("--frames '{}' is not a frame range; expected A:B (end exclusive), A:, :B or A", text));
  }
  if (range.end < range.begin) {
    throw InputError(fmt::format("--frames '{}' ends before it starts: the end {} is before the start {}; "
                                 "expected A:B with A < B (end exclusive)",
                                 text, range.end, range.begin));
  }
  if (range.end == range.begin) {
    throw InputError(fmt::format("--frames '{}' is empty: the end {} is exclusive; expected A:B with A < B "
                                 "({}:{} is the frame {} alone)",
                                 text, range.end, range.begin, range.begin + 1, range.begin));
  }
  if (range.begin < 0 || range.end > frame_count) {
    throw InputError(fmt::format("--frames '{}' is outside the scene's frames {}; expected 0 <= A < B <= {}", text,
                                 frames_there_are(frame_count), frame_count));
  }
  return range;
}

anim::FrameRange selected_frames(const FrameSelection& selection, int frame_count) {
  if (selection.frames && (selection.start || selection.end)) {
    throw InputError(fmt::format("--frames {} and {} select the same thing; give --frames A:B (end exclusive) or "
                                 "--start A --end B (both inclusive), not both",
                                 *selection.frames, selection.start ? "--start" : "--end"));
  }
  if (selection.frames) return parse_frame_range(*selection.frames, frame_count);
  const int last = frame_count - 1;
  const auto check = [&](const char* option, int frame) {
    if (frame < 0 || frame > last) {
      throw InputError(fmt::format("{} {} is outside the scene's frames {}; expected 0 <= {} <= {}", option, frame,
                                   frames_there_are(frame_count), option + 2, last));
    }
  };
  const int start = selection.start.value_or(0);
  const int end = selection.end.value_or(last);
  if (selection.start && selection.end && end < start) {
    throw InputError(fmt::format("--end {} is before --start {}; expected --start A --end B with A <= B (both "
                                 "inclusive)",
                                 end, start));
  }
  if (selection.start) check("--start", start);
  if (selection.end) check("--end", end);
  return {start, end + 1};
}

anim::FrameRange selected_frames(const std::optional<std::string>& frames, int frame_count) {
  return selected_frames(FrameSelection{frames, std::nullopt, std::nullopt}, frame_count);
}

}  // namespace quatcam::pipeline
