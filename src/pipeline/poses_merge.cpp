#include "pipeline/poses_merge.h"

#include <fmt/format.h>

#include <optional>

#include "base/error.h"

namespace quatcam::pipeline {
namespace {

namespace fs = std::filesystem;

/// The folder a file lies in, absolute and lexically normal ("." for a bare name).
fs::path folder_of(const fs::path& file) {
  return fs::absolute(file.has_parent_path() ? file.parent_path() : fs::path(".")).lexically_normal();
}

/// `scene` (relative to from_folder, or absolute) as render would write it into to_folder.
std::string rebased_scene(const std::string& scene, const fs::path& from_folder, const fs::path& to_folder) {
  if (scene.empty()) return scene;
  return path_from_folder((from_folder / fs::path(scene)).lexically_normal(), to_folder);
}

}  // namespace

std::string path_from_folder(const fs::path& file, const fs::path& folder) {
  const fs::path relative =
      fs::absolute(file).lexically_normal().lexically_relative(fs::absolute(folder).lexically_normal());
  return (relative.empty() ? file : relative).generic_string();
}

poses::PoseSequence merge_pose_files(const std::vector<fs::path>& inputs, const fs::path& output) {
  if (inputs.empty()) throw PreconditionError("merge_pose_files", "no poses file to merge");
  const fs::path to_folder = folder_of(output);
  std::optional<poses::PoseSequence> merged;
  for (const fs::path& input : inputs) {
    poses::PoseSequence part = poses::read_quatcam_json(input);
    part.scene = rebased_scene(part.scene, folder_of(input), to_folder);
    if (!merged) {
      merged = std::move(part);
      continue;
    }
    const std::string mismatch = poses::sequence_mismatch(*merged, part);
    if (!mismatch.empty()) {
      throw InputError(SourceLoc{input.string()},
                       fmt::format("holds the poses of another render than {} ({}); expected the shards of one job",
                                   inputs.front().string(), mismatch));
    }
    merged = poses::merged_sequence(*merged, part);
  }
  return *merged;
}

}  // namespace quatcam::pipeline
