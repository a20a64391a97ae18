#pragma once
// Which frames of a timeline a run produces: the whole timeline, a --frames range (end
// exclusive, as Python slices), or Blender's inclusive --start / --end.

#include <optional>
#include <string>
#include <string_view>

#include "anim/timeline.h"

namespace quatcam::pipeline {

/// Parses `--frames A:B` (end exclusive; `A:` to the end, `:B` from 0, `A` the single frame A)
/// against a timeline of frame_count frames. Throws InputError naming the text: "is not a frame
/// range" unless A and B are integers; "ends before it starts" for B < A; "is empty" for
/// A = B; "is outside the scene's frames 0:N" unless 0 <= A < B <= frame_count.
anim::FrameRange parse_frame_range(std::string_view text, int frame_count);

/// The frame options of a command: `--frames A:B`, or `--start A` and/or `--end B` (Blender's
/// frame range: both inclusive, so --start 2 --end 4 is --frames 2:5). Absent: the whole
/// timeline (--start alone runs to the last frame, --end alone from frame 0).
struct FrameSelection {
  std::optional<std::string> frames;  ///< --frames A:B
  std::optional<int> start;           ///< --start A, the first frame
  std::optional<int> end;             ///< --end B, the last frame (inclusive)
  std::optional<std::string> shard;   ///< --shard K/N: the K-th of N blocks of the frames above
};

/// `--shard K/N` (0 <= K < N): the K-th of N contiguous blocks of `range`, as even as can be:
/// [b + floor(K L / N), b + floor((K + 1) L / N)) for range [b, b + L). Contiguous blocks (not
/// every N-th frame) keep each shard's frames together on disk and in its poses file; the N
/// shards of a range are that range, each frame in one. Throws InputError naming the text:
/// "is not K/N" unless K and N are integers with 0 <= K < N, and for N larger than the frames
/// of `range` (for every K alike, though some shards would have a frame: a job array then fails
/// in all its tasks), saying how many shards they make at most.
anim::FrameRange shard_range(std::string_view text, const anim::FrameRange& range);

/// The poses file of a run: "poses.json", or "poses.shard-K-of-N.json" with --shard (each
/// shard of a job in one folder has its own, so shards running at once never write the same
/// file; `quatcam poses --merge` joins them into the poses.json of the whole run).
std::string poses_file_name(const FrameSelection& selection);

/// The frames to produce of a timeline of frame_count frames: [0, frame_count) when nothing is
/// selected, parse_frame_range for --frames, else [start, end + 1). Throws InputError for
/// --frames with --start or --end ("give one of them"), for --end before --start and for a
/// frame outside 0 … frame_count − 1 (naming the option, the value and the scene's frames).
/// With --shard, the shard of that range (shard_range).
anim::FrameRange selected_frames(const FrameSelection& selection, int frame_count);

/// selected_frames of --frames alone (commands without --start / --end).
anim::FrameRange selected_frames(const std::optional<std::string>& frames, int frame_count);

}  // namespace quatcam::pipeline
