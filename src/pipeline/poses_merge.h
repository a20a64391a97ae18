#pragma once
// `quatcam poses --merge`: the poses files of a job's shards (or chunks) joined into the
// poses.json of the whole run.

#include <filesystem>
#include <string>
#include <vector>

#include "poses/pose_formats.h"

namespace quatcam::pipeline {

/// The poses files `inputs` (quatcam's json, as `render` writes them: poses.json or
/// poses.shard-K-of-N.json) as one sequence to be written at `output`: the frames of all,
/// in frame order (a frame given twice is taken from the later file, as a later render into
/// a folder replaces it), merged by poses::merged_sequence. Each file's "scene" is relative to
/// its own folder; it is rebased to the folder of `output` (lexically), so the result is the
/// bytes of one render into that folder when the frames' files are there. Throws InputError
/// naming the file: unreadable or not quatcam's json (as poses::read_quatcam_json), or the
/// poses of another render than the first file's (poses::sequence_mismatch, e.g. "image size
/// 64x48 there, 40x48 now"); PreconditionError for no input.
/// `file` as poses.json in `folder` names it: relative to the folder, lexically (the folder may
/// not exist yet; symbolic links are not resolved), so any working folder gives the same text;
/// `file` itself where no relative path exists. Generic ('/') form.
std::string path_from_folder(const std::filesystem::path& file, const std::filesystem::path& folder);

poses::PoseSequence merge_pose_files(const std::vector<std::filesystem::path>& inputs,
                                     const std::filesystem::path& output);

}  // namespace quatcam::pipeline
