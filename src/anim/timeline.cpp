#include "anim/timeline.h"

#include <charconv>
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

namespace quatcam::anim {
namespace {

bool parse_int(std::string_view text, int& out) {
  if (text.empty()) return false;
  const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), out);
  return ec == std::errc() && end == text.data() + text.size();
}

}  // namespace

FrameRange parse_frame_range(std::string_view text, int frame_count) {
  const std::string shown(text);
  const auto colon = text.find(':');
  FrameRange range{0, frame_count};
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
    throw InputError("--frames '" + shown + "' is not a frame range; expected A:B (end exclusive), A:, :B or A");
  }
  if (range.begin < 0 || range.end > frame_count || range.begin >= range.end) {
    throw InputError("--frames '" + shown + "' is outside the scene's frames 0:" +
                     std::to_string(frame_count) + " (or empty); expected 0 <= A < B <= " +
                     std::to_string(frame_count));
  }
  return range;
}

}  // namespace quatcam::anim
