#pragma once
// `render --layout bop`: one scene of a BOP dataset (the BOP toolkit's format, docs/datasets.md):
//   <scene>/rgb/<im>.png, <scene>/depth/<im>.png (16-bit, depth in mm = value × depth_scale),
//   <scene>/mask/<im>_<gt>.png (an object's whole silhouette, drawn alone), <scene>/mask_visib/
//   <im>_<gt>.png (its visible pixels), 8-bit 0/255, and <scene>/scene_camera.json,
//   scene_gt.json, scene_gt_info.json; <scene> = the scene id with 6 digits, <im> = the frame
//   number with 6 digits, <gt> = the instance's index in the scene's instances (scene_gt's order).
// The per-object numbers are those of poses.json's frame records (frame_ground_truth_json), read
// back from them: a --frames chunk's index files list every frame of the folder.

#include <filesystem>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "pipeline/dataset_layout.h"
#include "pipeline/frame_writer.h"
#include "render/ground_truth.h"
#include "scene/scene.h"

namespace quatcam::pipeline {

/// BOP's scene folder: the id with 6 digits ("000000"). --bop-scene-id takes 0 … 999999.
std::string bop_scene_folder(int scene_id);

/// A frame's image of BOP folder `folder` ("rgb", "depth"): "<scene>/<folder>/<im:06d><extension>".
std::string bop_image_file(int scene_id, std::string_view folder, int im_id, std::string_view extension);

/// A mask of instance index gt_id in image im_id: "<scene>/mask/<im:06d>_<gt:06d>.png", or
/// mask_visib/ with `visible`.
std::string bop_mask_file(int scene_id, bool visible, int im_id, int gt_id);

/// The folders a BOP scene's frames need beside rgb/ and depth/: mask/ and mask_visib/.
std::vector<std::string> bop_mask_folders(int scene_id);

/// BOP's depth_scale (mm per unit of the depth picture) of quatcam's render.depth_scale (units
/// per metre): 1000 / depth_scale.
double bop_depth_scale(double depth_scale_per_metre);

/// The mask and mask_visib files of frame im_id, relative to `folder`, one pair per scene
/// instance in scene order; `image` has coverage (GroundTruthRequest::coverage).
std::vector<EncodedFile> bop_mask_files(const scene::Scene& scene, std::shared_ptr<const render::GroundTruthImage> image,
                                        int scene_id, int im_id, const std::filesystem::path& folder);

/// scene_camera.json, scene_gt.json and scene_gt_info.json of the folder's record (input.poses,
/// whose frames carry frame_ground_truth_json's records). Throws PreconditionError for a frame
/// without a ground-truth record.
std::vector<LayoutFile> bop_index_files(const LayoutInput& input);

}  // namespace quatcam::pipeline
