#include "pipeline/bop_layout.h"

#include <fmt/format.h>

#include <nlohmann/json.hpp>

#include "base/error.h"
#include "math/pose.h"
#include "pipeline/ground_truth_output.h"

namespace quatcam::pipeline {
namespace {

using Json = nlohmann::ordered_json;

Json rows_of(const Eigen::Matrix3d& r) {
  Json out = Json::array();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) out.push_back(r(i, j) + 0.0);
  return out;
}

Json parsed_record(const poses::FrameRecord& frame) {
  if (frame.ground_truth.empty()) {
    throw PreconditionError("bop_index_files", fmt::format("frame {} has no ground-truth record", frame.frame));
  }
  return Json::parse(frame.ground_truth);
}

/// A BOP file's text: an object of image ids, one line per image (as the BOP toolkit's files).
std::string by_image(const Json& images) {
  std::string out = "{";
  for (auto it = images.begin(); it != images.end(); ++it) {
    out += fmt::format("{}\n  \"{}\": {}", it == images.begin() ? "" : ",", it.key(), it.value().dump());
  }
  return out + "\n}\n";
}

}  // namespace

std::string bop_scene_folder(int scene_id) { return fmt::format("{:06d}", scene_id); }

std::string bop_image_file(int scene_id, std::string_view folder, int im_id, std::string_view extension) {
  return fmt::format("{}/{}/{:06d}{}", bop_scene_folder(scene_id), folder, im_id, extension);
}

std::string bop_mask_file(int scene_id, bool visible, int im_id, int gt_id) {
  return fmt::format("{}/{}/{:06d}_{:06d}.png", bop_scene_folder(scene_id), visible ? "mask_visib" : "mask", im_id, gt_id);
}

std::vector<std::string> bop_mask_folders(int scene_id) {
  return {bop_scene_folder(scene_id) + "/mask", bop_scene_folder(scene_id) + "/mask_visib"};
}

double bop_depth_scale(double depth_scale_per_metre) { return 1000.0 / depth_scale_per_metre; }

std::vector<EncodedFile> bop_mask_files(const scene::Scene& scene, std::shared_ptr<const render::GroundTruthImage> image,
                                        int scene_id, int im_id, const std::filesystem::path& folder) {
  std::vector<EncodedFile> files;
  const int w = image->width;
  const int h = image->height;
  for (std::size_t k = 0; k < scene.instances.size(); ++k) {
    const auto id = static_cast<std::uint32_t>(scene.instances[k].id);
    const int gt_id = static_cast<int>(k);
    files.push_back({folder / bop_mask_file(scene_id, false, im_id, gt_id), [image, id, w, h] {
                       // Its whole silhouette; none where it is not drawn at all.
                       for (const render::InstanceCoverage& c : image->coverage) {
                         if (c.id == id) return binary_mask_png(w, h, [&](std::size_t p) { return c.mask[p] != 0; });
                       }
                       return binary_mask_png(w, h, [](std::size_t) { return false; });
                     }});
    files.push_back({folder / bop_mask_file(scene_id, true, im_id, gt_id), [image, id, w, h] {
                       return binary_mask_png(w, h, [&](std::size_t p) { return image->instance[p] == id; });
                     }});
  }
  return files;
}

std::vector<LayoutFile> bop_index_files(const LayoutInput& input) {
  const poses::PoseSequence& poses = *input.poses;
  const camera::Intrinsics& k = poses.intrinsics;
  const double depth_scale = bop_depth_scale(input.scene->render.ground_truth.depth_scale);
  Json camera = Json::object();
  Json gt = Json::object();
  Json info = Json::object();
  for (const poses::FrameRecord& frame : poses.frames) {
    const std::string im = std::to_string(frame.frame);
    // cam_R_w2c, cam_t_w2c: the world in the OpenCV camera frame, t in mm.
    const math::Pose world_from_cv = frame.world_from_camera * math::Pose{math::gl_from_cv(), Eigen::Vector3d::Zero()};
    const Eigen::Isometry3d cv_from_world = world_from_cv.isometry().inverse();
    const Eigen::Vector3d t = 1000.0 * cv_from_world.translation();
    camera[im] = Json::object({{"cam_K", Json::array({k.fx, 0.0, k.cx, 0.0, k.fy, k.cy, 0.0, 0.0, 1.0})},
                               {"depth_scale", depth_scale},
                               {"cam_R_w2c", rows_of(cv_from_world.rotation())},
                               {"cam_t_w2c", Json::array({t.x() + 0.0, t.y() + 0.0, t.z() + 0.0})}});
    Json objects = Json::array();
    Json infos = Json::array();
    const Json record = parsed_record(frame);
    for (const Json& o : record.at("objects")) {
      objects.push_back(Json::object({{"cam_R_m2c", o.at("cam_R_m2c")}, {"cam_t_m2c", o.at("cam_t_m2c")},
                                      {"obj_id", o.at("id")}}));
      Json i = Json::object();
      for (const char* key : {"bbox_obj", "bbox_visib", "px_count_all", "px_count_valid", "px_count_visib", "visib_fract"})
        i[key] = o.at(key);
      infos.push_back(std::move(i));
    }
    gt[im] = std::move(objects);
    info[im] = std::move(infos);
  }
  const std::string scene = bop_scene_folder(input.bop_scene_id);
  return {{scene + "/scene_camera.json", by_image(camera)},
          {scene + "/scene_gt.json", by_image(gt)},
          {scene + "/scene_gt_info.json", by_image(info)}};
}

}  // namespace quatcam::pipeline
