#include "pipeline/ground_truth_output.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <memory>
#include <vector>
#include <nlohmann/json.hpp>

#include "base/error.h"
#include "image/ground_truth_files.h"
#include "image/png_io.h"

namespace quatcam::pipeline {
namespace {

using Json = nlohmann::ordered_json;
using scene::Output;

/// The largest value a 16-bit PNG holds.
constexpr double kMax16 = 65535.0;

/// The ground-truth PNGs are data, written at the speed of the passes: zlib level 4 and the Sub
/// filter (render.png.compression's `fast`), whatever the frames' setting.
constexpr image::PngCompression kPngCompression = image::PngCompression::fast;

std::string png16(const std::vector<std::uint16_t>& ids, int width, int height) {
  image::Image16 out(width, height, 1);
  std::copy(ids.begin(), ids.end(), out.pixels.begin());
  return image::encode_png(out, {}, std::nullopt, kPngCompression);
}

double tidy(double v) { return v + 0.0; }

/// A depth's value in the 16-bit depth picture: round(depth × scale), 0 (none) beyond 65535.
/// round(y) = floor(y + 0.5) for the y >= 0 kept, and floor is the truncation of x = y + 0.5 in
/// [0, 65536): no libm call, and loops over it vectorise (NaN fails both tests: 0).
std::uint16_t depth_png_value(float depth, double scale) {
  const double x = double(depth) * scale + 0.5;
  return x >= 0.0 && x < kMax16 + 1.0 ? static_cast<std::uint16_t>(static_cast<int>(x)) : 0;
}

Json box_json(const render::PixelBox& box) {
  if (box.pixels == 0) return Json::array({-1, -1, -1, -1});
  return Json::array({box.u_min, box.v_min, box.u_max - box.u_min + 1, box.v_max - box.v_min + 1});
}

}  // namespace

std::vector<std::string> ground_truth_kinds(const scene::GroundTruthSettings& s) {
  std::vector<std::string> kinds;
  const auto floats = [&](const char* what) {
    kinds.push_back(fmt::format("{}.png", what));
    if (s.exr) kinds.push_back(fmt::format("{}.exr", what));
    if (s.npy) kinds.push_back(fmt::format("{}.npy", what));
  };
  if (s.has(Output::depth)) floats("depth");
  if (s.has(Output::normal)) floats("normal");
  if (s.has(Output::instance)) kinds.emplace_back("instance.png");
  if (s.has(Output::klass)) kinds.emplace_back("class.png");
  if (s.has(Output::flow) && s.flow_forward) {
    kinds.emplace_back("flow.flo");
    kinds.emplace_back("flow.png");
  }
  if (s.has(Output::flow) && s.flow_backward) {
    kinds.emplace_back("flow_backward.flo");
    kinds.emplace_back("flow_backward.png");
  }
  return kinds;
}

render::GroundTruthRequest ground_truth_request(const scene::GroundTruthSettings& s) {
  render::GroundTruthRequest request;
  request.ray_depth = s.depth_ray;
  request.world_normals = s.world_normals;
  request.normals = s.has(Output::normal);
  request.classes = s.has(Output::klass);
  request.flow = s.has(Output::flow) && s.flow_forward;
  request.coverage = s.objects;
  return request;
}

std::vector<EncodedFile> ground_truth_files(const scene::GroundTruthSettings& settings,
                                            std::shared_ptr<const render::GroundTruthImage> image,
                                            const std::function<std::filesystem::path(std::string_view kind)>& path_of) {
  std::vector<EncodedFile> files;
  const int w = image->width;
  const int h = image->height;
  const scene::GroundTruthSettings s = settings;
  const image::ExrCompression exr = s.exr_uncompressed ? image::ExrCompression::none : image::ExrCompression::zip;
  const auto pixels = static_cast<std::size_t>(w) * static_cast<std::size_t>(h);
  if (image->depth.size() != pixels || image->instance.size() != pixels ||
      (s.has(Output::normal) && image->normal.size() != 3 * pixels) ||
      (s.has(Output::klass) && image->klass.size() != pixels)) {
    throw PreconditionError("ground_truth_files", "the image lacks what the settings' outputs need (see ground_truth_request)");
  }
  for (const std::string& kind : ground_truth_kinds(settings)) {
    std::function<std::string()> encode;
    if (kind == "depth.png") {
      encode = [image, s, w, h] {
        image::Image16 out(w, h, 1);
        const std::vector<float>& depth = image->depth;
        for (std::size_t p = 0; p < depth.size(); ++p) out.pixels[p] = depth_png_value(depth[p], s.depth_scale);
        return image::encode_png(out, {}, std::nullopt, kPngCompression);
      };
    } else if (kind == "depth.exr") {
      encode = [image, w, h, exr] { return image::encode_exr(image->depth, w, h, {"Z"}, exr); };
    } else if (kind == "depth.npy") {
      encode = [image, w, h] { return image::encode_npy(image->depth, w, h, 1); };
    } else if (kind == "normal.png") {
      encode = [image, w, h] {
        image::Image out(w, h, 3);
        const std::vector<float>& n = image->normal;
        // round(x) = floor(x + 0.5), the truncation, for the x >= 0 of the clamp: no libm call.
        for (std::size_t i = 0; i < n.size(); ++i)
          out.pixels[i] = static_cast<std::uint8_t>(static_cast<int>(std::clamp(n[i] * 0.5f + 0.5f, 0.0f, 1.0f) * 255.0f + 0.5f));
        for (std::size_t p = 0; p < image->depth.size(); ++p) {  // the background is 0
          if (image->instance[p] == 0 && image->depth[p] == 0.0f) out.pixels[3 * p] = out.pixels[3 * p + 1] = out.pixels[3 * p + 2] = 0;
        }
        return image::encode_png(out, {}, std::nullopt, kPngCompression);
      };
    } else if (kind == "normal.exr") {
      encode = [image, w, h, exr] { return image::encode_exr(image->normal, w, h, {"R", "G", "B"}, exr); };
    } else if (kind == "normal.npy") {
      encode = [image, w, h] { return image::encode_npy(image->normal, w, h, 3); };
    } else if (kind == "instance.png") {
      encode = [image, w, h] { return png16(image->instance, w, h); };
    } else if (kind == "class.png") {
      encode = [image, w, h] { return png16(image->klass, w, h); };
    } else if (kind == "flow.flo") {
      encode = [image, w, h] { return image::encode_flo(image->flow, w, h); };
    } else if (kind == "flow_backward.flo") {
      encode = [image, w, h] { return image::encode_flo(image->flow_backward, w, h); };
    } else if (kind == "flow_backward.png") {
      encode = [image, w, h] {
        return image::encode_png(image::flow_picture(image->flow_backward, w, h), {}, std::nullopt, kPngCompression);
      };
    } else {
      encode = [image, w, h] { return image::encode_png(image::flow_picture(image->flow, w, h), {}, std::nullopt, kPngCompression); };
    }
    files.push_back({path_of(kind), std::move(encode)});
  }
  return files;
}

std::string binary_mask_png(int width, int height, const std::function<bool(std::size_t pixel)>& on) {
  image::Image out(width, height, 1);
  for (std::size_t p = 0; p < out.pixels.size(); ++p) out.pixels[p] = on(p) ? 255 : 0;
  return image::encode_png(out, {}, std::nullopt, kPngCompression);
}

std::string sequence_ground_truth_json(const scene::Scene& scene) {
  const scene::GroundTruthSettings& s = scene.render.ground_truth;
  Json out = Json::object();
  Json outputs = Json::array();
  for (Output o : s.outputs) outputs.push_back(std::string(scene::output_name(o)));
  out["outputs"] = outputs;
  out["files"] = ground_truth_kinds(s);
  out["depth"] = s.depth_ray ? "ray" : "z";
  out["depth_scale"] = tidy(s.depth_scale);
  out["normals"] = s.world_normals ? "world" : "camera";
  Json instances = Json::array();
  for (const scene::Instance& inst : scene.instances) {
    Json i = Json::object();
    i["id"] = inst.id;
    i["object"] = scene.objects[inst.object].name;
    i["node"] = inst.node ? Json(inst.node_name) : Json(nullptr);
    i["mesh"] = inst.part ? Json(inst.mesh_name) : Json(nullptr);
    i["class"] = scene.classes[static_cast<std::size_t>(inst.class_id - 1)];
    i["class_id"] = inst.class_id;
    instances.push_back(std::move(i));
  }
  out["instances"] = std::move(instances);
  Json classes = Json::array();
  for (std::size_t c = 0; c < scene.classes.size(); ++c) classes.push_back(Json::object({{"id", c + 1}, {"name", scene.classes[c]}}));
  out["classes"] = std::move(classes);
  out["conventions"] = Json::object({
      {"depth", "metres; z along the optical axis of the OpenCV camera frame (or the distance along the ray: \"ray\"); "
                "0 where no surface is; .depth.png holds round(depth * depth_scale), 0 also beyond 65535"},
      {"normals", "unit vectors in the OpenCV camera frame (x right, y down, z forward) or the world frame, turned "
                  "towards the camera; 0 where no surface is; .normal.png holds round((n * 0.5 + 0.5) * 255)"},
      {"ids", "16-bit PNGs; 0 = background; instance and class ids as listed here"},
      {"flow", "pixels (du, dv) from this frame to the next, OpenCV pixel convention; Middlebury .flo; 1e10 = unknown "
               "(background, or behind the next camera)"},
      {"objects", "per frame and instance: pose of the object in the OpenCV camera frame (camera_from_object; "
                  "cam_R_m2c row-major, cam_t_m2c in mm as BOP); boxes [u, v, width, height] in pixels, [-1, -1, -1, -1] "
                  "when empty; bbox_obj and px_count_all from the instance drawn alone, px_count_valid those of its pixels whose .depth.png value is not 0; visib_fract = px_count_visib / "
                  "px_count_all (0 when it covers no pixel)"},
  });
  return out.dump();
}

std::string frame_ground_truth_json(const scene::Scene& scene, const math::Pose& world_from_camera,
                                    const std::vector<math::Pose>& world_from_instance,
                                    const render::GroundTruthImage& image) {
  // The OpenCV camera frame is quatcam's (OpenGL) camera frame turned 180 degrees about X.
  const Eigen::Isometry3d cv_from_gl(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix());
  const Eigen::Isometry3d cv_from_world = cv_from_gl * world_from_camera.isometry().inverse();
  // Ids are 16-bit: one box per possible id, indexed directly (no lookup a pixel).
  std::vector<render::PixelBox> visible(65536);
  for (int v = 0; v < image.height; ++v) {
    const std::uint16_t* row = image.instance.data() + image.index(0, v);
    for (int u = 0; u < image.width;) {  // by runs of one id: a row has few
      const std::uint16_t id = row[u];
      int end = u + 1;
      while (end < image.width && row[end] == id) ++end;
      if (id != 0) visible[id].add_run(u, end - 1, v);
      u = end;
    }
  }
  std::map<std::uint32_t, render::PixelBox> all;
  // BOP's px_count_valid: pixels of the whole silhouette where the depth picture is not 0.
  std::map<std::uint32_t, long long> valid;
  for (const render::InstanceCoverage& c : image.coverage) {
    all[c.id] = c.box;
    long long& n = valid[c.id];
    if (c.box.pixels == 0) continue;
    const double scale = scene.render.ground_truth.depth_scale;
    for (int v = c.box.v_min; v <= c.box.v_max; ++v) {
      const std::size_t row = image.index(0, v);
      int row_count = 0;  // branch-free, vectorised
      for (int u = c.box.u_min; u <= c.box.u_max; ++u)
        row_count += (c.mask[row + u] != 0) & (depth_png_value(image.depth[row + u], scale) != 0);
      n += row_count;
    }
  }
  Json objects = Json::array();
  for (std::size_t k = 0; k < scene.instances.size(); ++k) {
    const scene::Instance& inst = scene.instances[k];
    const auto id = static_cast<std::uint32_t>(inst.id);
    const Eigen::Isometry3d m2c = cv_from_world * world_from_instance[k].isometry();
    Eigen::Quaterniond q(m2c.rotation());
    q.normalize();
    if (q.w() < 0.0) q.coeffs() *= -1.0;  // w >= 0: one of the two equal quaternions, always the same
    const Eigen::Matrix3d r = m2c.rotation();
    const Eigen::Vector3d t = m2c.translation();
    const render::PixelBox vis = id < visible.size() ? visible[id] : render::PixelBox{};
    const render::PixelBox whole = all.count(id) ? all[id] : render::PixelBox{};
    Json o = Json::object();
    o["id"] = inst.id;
    o["object"] = scene.objects[inst.object].name;
    o["camera_from_object"] = Json::object(
        {{"position", Json::array({tidy(t.x()), tidy(t.y()), tidy(t.z())})},
         {"orientation", Json::object({{"w", tidy(q.w())}, {"x", tidy(q.x())}, {"y", tidy(q.y())}, {"z", tidy(q.z())}})}});
    Json rows = Json::array();
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) rows.push_back(tidy(r(i, j)));
    o["cam_R_m2c"] = std::move(rows);
    o["cam_t_m2c"] = Json::array({tidy(1000.0 * t.x()), tidy(1000.0 * t.y()), tidy(1000.0 * t.z())});
    o["bbox_obj"] = box_json(whole);
    o["bbox_visib"] = box_json(vis);
    o["px_count_all"] = whole.pixels;
    o["px_count_valid"] = valid.count(id) ? valid[id] : 0;
    o["px_count_visib"] = vis.pixels;
    o["visib_fract"] = whole.pixels > 0 ? tidy(static_cast<double>(vis.pixels) / static_cast<double>(whole.pixels)) : 0.0;
    objects.push_back(std::move(o));
  }
  return Json::object({{"objects", std::move(objects)}}).dump();
}

}  // namespace quatcam::pipeline
