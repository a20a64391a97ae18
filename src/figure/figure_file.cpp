#include "figure/figure_file.h"

#include <fmt/format.h>

#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <numbers>
#include <algorithm>
#include <vector>

#include "anim/timeline.h"
#include "diagram/figure_geometry.h"
#include "document/values.h"
#include "document/yaml_reader.h"
#include "image/color.h"
#include "math/rotation.h"
#include "poses/camera_path.h"
#include "poses/trajectory.h"

namespace quatcam::figure {
namespace {

using document::Map;
using document::Value;

std::string read_text(const std::filesystem::path& file, const char* what) {
  const std::string name = file.string();
  std::error_code ec;
  if (!std::filesystem::exists(file, ec)) throw InputError(SourceLoc{name, 0, 0}, fmt::format("cannot read {}: no such file", what));
  if (std::filesystem::is_directory(file, ec)) throw InputError(SourceLoc{name, 0, 0}, fmt::format("cannot read {}: it is a directory", what));
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(SourceLoc{name, 0, 0}, fmt::format("cannot read {}: {}", what, std::strerror(errno)));
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

double size_in(const Value& v, const char* what, double lo, double hi) {
  const double x = v.as_double(what);
  if (!(x >= lo && x <= hi)) v.fail(fmt::format("{} {} is outside {}…{}", what, x, lo, hi));
  return x;
}

}  // namespace

Figure parse_figure(const std::string& text, const std::filesystem::path& file) {
  const std::string file_name = file.string();
  const YAML::Node root = document::load_document(text, file_name, "malformed YAML/JSON");
  const Value doc(root, &file_name);
  if (doc.is_null()) throw InputError(SourceLoc{file_name, 1, 1}, "figure file is empty; expected a mapping with figure and views");
  const Map map(doc, "the figure file", {"figure", "views", "definitions"});
  Figure figure;
  figure.file = file;
  if (auto f = map.find("figure")) {
    const Map fm(*f, "figure", {"title", "columns", "gap", "caption_size", "title_size", "background"});
    if (auto v = fm.find("title")) figure.title = v->as_string("title");
    if (auto v = fm.find("columns")) {
      figure.columns = v->as_int("columns");
      if (figure.columns < 1 || figure.columns > 16) v->fail(fmt::format("columns {} is outside 1…16", figure.columns));
    }
    if (auto v = fm.find("gap")) {
      figure.gap_px = v->as_int("gap");
      if (figure.gap_px < 0 || figure.gap_px > 1000) v->fail(fmt::format("gap {} is outside 0…1000 pixels", figure.gap_px));
    }
    if (auto v = fm.find("caption_size")) figure.caption_size_px = size_in(*v, "caption_size", 4.0, 400.0);
    if (auto v = fm.find("title_size")) figure.title_size_px = size_in(*v, "title_size", 4.0, 400.0);
    if (auto v = fm.find("background")) {
      // parse_color gives linear RGB; the layout works in sRGB bytes.
      figure.background = image::linear_to_srgb8(document::parse_color(*v, "background"));
    }
  }
  const Value views = map.require("views");
  const std::vector<Value> items = views.as_sequence("views");
  if (items.empty()) views.fail("views is empty; expected at least one view");
  const std::filesystem::path dir = file.parent_path();
  for (const Value& item : items) {
    const Map vm(item, "view", {"scene", "caption"});
    FigureView view;
    view.loc = item.loc();
    if (auto c = vm.find("caption")) view.caption = c->as_string("caption");
    const Value scene_value = vm.require("scene");
    if (scene_value.is_scalar()) {
      const std::string path = scene_value.as_string("scene");
      if (path.empty()) scene_value.fail("scene path is empty");
      view.scene = scene::load_scene(dir / path);
    } else if (scene_value.is_map()) {
      // Inline: read in place, so its errors name this file's lines.
      view.scene = scene::parse_scene_value(scene_value, file);
    } else {
      scene_value.fail(fmt::format("scene is {}; expected a scene file's path or an inline scene (a mapping)",
                                   scene_value.describe()));
    }
    figure.views.push_back(std::move(view));
  }
  return figure;
}

Figure load_figure(const std::filesystem::path& file) { return parse_figure(read_text(file, "figure file"), file); }

CardCamera read_card_camera(const std::filesystem::path& file, int frame) {
  const std::string name = file.string();
  const std::string ext = file.extension().string();
  CardCamera card;
  if (frame < 0) throw InputError(fmt::format("--frame {} must not be negative", frame));
  if (ext == ".yaml" || ext == ".yml") {
    const scene::Scene scene = scene::load_scene(file);
    const anim::Timeline tl = scene::timeline(scene);
    if (frame >= tl.frame_count) {
      throw InputError(SourceLoc{name, 0, 0}, fmt::format("frame {} is beyond the scene's {} frame(s)", frame, tl.frame_count));
    }
    const double t_s = anim::frame_time(tl, frame);
    card.world_from_camera = scene::poses_at(scene, t_s).world_from_camera;
    card.width = scene.render.width;
    card.height = scene.render.height;
    card.intrinsics = scene::camera_intrinsics(scene, card.width, card.height);
    card.source = fmt::format("{}, frame {} (t = {:g} s)", file.filename().string(), frame, t_s);
    card.normalisations = scene.normalisations;
    return card;
  }
  card.intrinsics_known = false;
  card.intrinsics = camera::intrinsics_from_fov_y(45.0 * std::numbers::pi / 180.0, card.width, card.height);
  const poses::CameraPath path = poses::read_camera_path(file);
  if (static_cast<std::size_t>(frame) >= path.samples.size()) {
    throw InputError(SourceLoc{name, 0, 0}, fmt::format("frame {} is beyond the file's {} pose(s)", frame, path.samples.size()));
  }
  const poses::CameraSample& s = path.samples[static_cast<std::size_t>(frame)];
  card.world_from_camera = s.world_from_camera;
  card.normalisations = path.normalisations;
  card.source = path.has_times ? fmt::format("{} ({}), frame {} (t = {:g} s)", file.filename().string(), path.format, s.frame, s.time_s)
                               : fmt::format("{} (COLMAP), image {}", file.filename().string(), s.frame);
  return card;
}

CardView card_view(const CardCamera& camera, double depth_m, const Eigen::Vector3d& world_axes_at, double fov_y_deg,
                   double aspect) {
  const Eigen::Quaterniond& q = camera.world_from_camera.rotation;
  const Eigen::Vector3d gl_x = math::rotate(q, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d gl_y = math::rotate(q, Eigen::Vector3d::UnitY());
  const Eigen::Vector3d gl_z = math::rotate(q, Eigen::Vector3d::UnitZ());
  const diagram::CameraCard card = diagram::camera_card(camera.world_from_camera, camera.intrinsics, camera.width, camera.height, depth_m);
  // What the card draws (camera_card element): the frustum's apex and corners, the OpenGL axes
  // (0.55 depth), the OpenCV ones (1.25 times longer) and the world axes (0.6 depth).
  std::vector<Eigen::Vector3d> points{card.centre};
  for (const Eigen::Vector3d& corner : card.corners) points.push_back(corner);
  for (std::size_t i = 0; i < 3; ++i) {
    points.push_back(card.centre + 0.55 * depth_m * card.gl_axes[i]);
    points.push_back(card.centre + 0.6875 * depth_m * card.cv_axes[i]);
    points.push_back(world_axes_at + 0.6 * depth_m * Eigen::Vector3d::Unit(static_cast<int>(i)));
  }
  points.push_back(world_axes_at);
  // The viewer looks from behind, right of and above the camera, its up the camera's up.
  const Eigen::Vector3d back = (1.0 * gl_z + 1.1 * gl_x + 0.75 * gl_y).normalized();
  const Eigen::Vector3d right = gl_y.cross(back).normalized();
  const Eigen::Vector3d up = back.cross(right);
  const double tan_y = std::tan(0.5 * fov_y_deg * std::numbers::pi / 180.0), tan_x = aspect * tan_y;
  Eigen::Vector3d target = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) target += p / static_cast<double>(points.size());
  double distance = 1.0;
  // Distance so that every point lies within kFill of the half-width and half-height, then the
  // target moved to the middle of what is seen; a few rounds settle both.
  for (int round = 0; round < 4; ++round) {
    distance = 0.0;
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector3d d = p - target;
      const double along = d.dot(back);  // towards the viewer
      distance = std::max({distance, along + std::abs(d.dot(right)) / (kCardFill * tan_x),
                           along + std::abs(d.dot(up)) / (kCardFill * tan_y)});
    }
    double lo_x = 1e300, hi_x = -1e300, lo_y = 1e300, hi_y = -1e300;
    for (const Eigen::Vector3d& p : points) {
      const Eigen::Vector3d d = p - target;
      const double depth = distance - d.dot(back);
      lo_x = std::min(lo_x, d.dot(right) / depth);
      hi_x = std::max(hi_x, d.dot(right) / depth);
      lo_y = std::min(lo_y, d.dot(up) / depth);
      hi_y = std::max(hi_y, d.dot(up) / depth);
    }
    target += distance * (0.5 * (lo_x + hi_x) * right + 0.5 * (lo_y + hi_y) * up);
  }
  return {target + distance * back, target};
}

Figure convention_card_figure(const CardCamera& camera) {
  const Eigen::Quaterniond& q = camera.world_from_camera.rotation;
  const Eigen::Vector3d c = camera.world_from_camera.translation;
  const Eigen::Vector3d gl_x = math::rotate(q, Eigen::Vector3d::UnitX());
  const Eigen::Vector3d gl_y = math::rotate(q, Eigen::Vector3d::UnitY());
  const Eigen::Vector3d gl_z = math::rotate(q, Eigen::Vector3d::UnitZ());
  constexpr double kDepth = 1.0;  // the frustum is drawn 1 m deep
  // World axes at the origin when it is near enough to be in the picture, else beside the
  // camera, left of it and a little up, clear of its OpenGL z axis (then they show the world's
  // directions only).
  const bool axes_beside = c.norm() > 2.5 * kDepth;
  const Eigen::Vector3d axes_at =
      axes_beside ? Eigen::Vector3d(c - 1.1 * kDepth * gl_x + 0.25 * kDepth * gl_y + 0.3 * kDepth * gl_z)
                  : Eigen::Vector3d::Zero();
  const CardView viewer = card_view(camera, kDepth, axes_at, kCardFovYDeg, 1024.0 / 768.0);
  scene::CardSceneSpec spec;
  spec.file = "card";
  spec.fov_y_deg = kCardFovYDeg;
  spec.viewer = math::Pose{math::look_at(viewer.eye, viewer.target, gl_y), viewer.eye};
  spec.card.world_from_camera = camera.world_from_camera;
  spec.card.intrinsics = camera.intrinsics;
  spec.card.width = camera.width;
  spec.card.height = camera.height;
  spec.card.depth_m = kDepth;
  if (axes_beside) spec.card.world_axes_at = axes_at;
  Figure figure;
  figure.file = "card";
  figure.columns = 1;
  // The source names a file: its _ ^ { } \ are literal, not text markup (text/font.h).
  std::string source;
  for (const char ch : camera.source) {
    if (ch == '_' || ch == '^' || ch == '{' || ch == '}' || ch == '\\') source += '\\';
    source += ch;
  }
  figure.title = fmt::format("Camera conventions of {}", source);
  FigureView view;
  view.scene = scene::card_scene(spec);
  view.caption = std::string("OpenGL (glTF, quatcam): x right, y up, looks along −z.   OpenCV (COLMAP): x right, "
                             "y down, looks along +z.   Pixels (u, v): u right, v down, (0, 0) the top-left pixel.") +
                 (camera.intrinsics_known ? "" : "   The pose file holds no intrinsics: 45° vertical field of view at 640×480 assumed.");
  figure.views.push_back(std::move(view));
  return figure;
}

}  // namespace quatcam::figure
