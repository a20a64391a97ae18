#include "pipeline/frame_range.h"

#include <fmt/format.h>

#include <charconv>
#include <optional>
#include <utility>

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

namespace {

/// K and N of "K/N", or nullopt.
std::optional<std::pair<int, int>> parse_shard(std::string_view text) {
  const std::size_t slash = text.find('/');
  if (slash == std::string_view::npos) return std::nullopt;
  const auto number = [](std::string_view part) -> std::optional<int> {
    int value = 0;
    const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
    if (part.empty() || ec != std::errc() || end != part.data() + part.size()) return std::nullopt;
    return value;
  };
  const std::optional<int> k = number(text.substr(0, slash));
  const std::optional<int> n = number(text.substr(slash + 1));
  if (!k || !n || *n < 1 || *k < 0 || *k >= *n) return std::nullopt;
  return std::pair{*k, *n};
}

/// selected_frames before --shard.
anim::FrameRange selected_frames_unsharded(const FrameSelection& selection, int frame_count) {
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

}  // namespace

anim::FrameRange shard_range(std::string_view text, const anim::FrameRange& range) {
  const std::optional<std::pair<int, int>> shard = parse_shard(text);
  if (!shard) {
    throw InputError(fmt::format("--shard '{}' is not K/N; expected whole numbers with 0 <= K < N, e.g. --shard 0/4 "
                                 "for the first of 4 shards",
                                 text));
  }
  const auto [k, n] = *shard;
  const long long length = range.end - range.begin;
  const auto bound = [&](int i) { return range.begin + static_cast<int>(length * i / n); };
  // More shards than frames would leave some without a frame: refused for every K alike, so a
  // job array fails in all its tasks, not in some.
  if (n > length) {
    throw InputError(fmt::format("--shard {}: the {} frame{} {}:{} make at most {} shard{}; expected N <= {}", text,
                                 length, length == 1 ? "" : "s", range.begin, range.end, length,
                                 length == 1 ? "" : "s", length));
  }
  return {bound(k), bound(k + 1)};
}

std::string poses_file_name(const FrameSelection& selection) {
  if (!selection.shard) return "poses.json";
  const auto shard = parse_shard(*selection.shard);
  if (!shard) return "poses.json";  // refused by shard_range before any file is named
  return fmt::format("poses.shard-{}-of-{}.json", shard->first, shard->second);
}

anim::FrameRange selected_frames(const FrameSelection& selection, int frame_count) {
  const anim::FrameRange range = selected_frames_unsharded(selection, frame_count);
  return selection.shard ? shard_range(*selection.shard, range) : range;
}

anim::FrameRange selected_frames(const std::optional<std::string>& frames, int frame_count) {
  return selected_frames(FrameSelection{frames, std::nullopt, std::nullopt, std::nullopt}, frame_count);
}

}  // namespace quatcam::pipeline
