#include "pipeline/dataset_layout.h"

#include <fmt/format.h>

#include <cmath>
#include <limits>

#include "base/error.h"
#include "math/rotation.h"
#include "pipeline/bop_layout.h"
#include "scene/pose_sequence.h"

namespace quatcam::pipeline {
namespace {

// Shortest round-trip decimal, −0 written as 0 (as poses/pose_formats.h's files).
std::string number(double value) { return fmt::format("{}", value + 0.0); }

std::int64_t timestamp_ns(double t_s) { return std::llround(t_s * 1e9); }

/// TUM RGB-D's file-name time: seconds with 6 decimals ("1305031102.175304"); quatcam's clock
/// starts at 0, so "0.050000".
std::string tum_time(double t_s) { return fmt::format("{:.6f}", t_s + 0.0); }

std::string kinds_of(Layout layout) {
  switch (layout) {
    case Layout::euroc:
    case Layout::tum_rgbd:
      return "color and depth";
    case Layout::nerfstudio:
      return "color, depth and mask";
    case Layout::bop:
      return "color and depth";
  }
  return "";
}

/// EuRoC's 4×4 matrix block of a sensor.yaml: rows, 16 numbers.
std::string yaml_matrix(const Eigen::Matrix4d& m) {
  std::string out = "  cols: 4\n  rows: 4\n  data: [";
  for (int r = 0; r < 4; ++r) {
    for (int c = 0; c < 4; ++c) {
      out += number(m(r, c));
      if (r < 3 || c < 3) out += c < 3 ? ", " : ",\n         ";
    }
  }
  return out + "]\n";
}

/// The body frame of the EuRoC layout: the camera IMU's (frame: body), else the camera's own
/// OpenGL frame (where an IMU without T_body_camera sits). Returns body_from_camera (GL).
math::Pose body_from_camera(const LayoutInput& input) {
  if (input.rig_camera) return input.rig_camera->body_from_camera;
  if (input.imu && input.imu->spec.frame == sensor::ImuFrame::body) return input.imu->spec.body_from_camera;
  return math::Pose{};
}

std::string euroc_cam_csv(const LayoutInput& input) {
  std::string out = "#timestamp [ns],filename\n";
  for (const poses::FrameRecord& frame : input.poses->frames) {
    const std::string& file = frame.file;
    const std::size_t slash = file.find_last_of('/');
    out += fmt::format("{},{}\n", timestamp_ns(frame.t_s), slash == std::string::npos ? file : file.substr(slash + 1));
  }
  return out;
}

std::string euroc_cam_yaml(const LayoutInput& input) {
  const poses::PoseSequence& poses = *input.poses;
  const camera::Intrinsics& k = poses.intrinsics;
  // T_BS: the camera sensor (OpenCV optical frame, EuRoC's camera axes) in the body frame.
  const math::Pose body_from_cv = body_from_camera(input) * math::Pose{math::gl_from_cv(), Eigen::Vector3d::Zero()};
  std::string out;
  out += "# General sensor definitions.\n";
  out += "sensor_type: camera\n";
  out += fmt::format("comment: quatcam {}, OpenCV optical frame (x right, y down, z forward); docs/datasets.md\n\n",
                     input.rig_camera ? input.rig_camera->name : "cam0");
  out += "# Sensor extrinsics wrt. the body-frame.\n";
  out += "T_BS:\n" + yaml_matrix(body_from_cv.matrix()) + "\n";
  out += "# Camera specific definitions.\n";
  out += fmt::format("rate_hz: {}\n", number(poses.fps));
  out += fmt::format("resolution: [{}, {}]\n", poses.width, poses.height);
  out += "camera_model: pinhole\n";
  out += fmt::format("intrinsics: [{}, {}, {}, {}] #fu, fv, cu, cv\n", number(k.fx), number(k.fy), number(k.cx),
                     number(k.cy));
  out += "distortion_model: radial-tangential\n";
  out += "distortion_coefficients: [0, 0, 0, 0]\n";
  return out;
}

/// One ground-truth line: timestamp, p, q (w x y z), v, gyro bias, accel bias; "nan" for a
/// velocity the path does not have at that time.
std::string euroc_state_line(double t_s, const math::Pose& world_from_body, const std::optional<Eigen::Vector3d>& v,
                             const Eigen::Vector3d& bias_w, const Eigen::Vector3d& bias_a) {
  const Eigen::Vector3d& p = world_from_body.translation;
  const Eigen::Quaterniond& q = world_from_body.rotation;  // written w, x, y, z
  const auto vel = [&](int i) { return v ? number((*v)[i]) : std::string("nan"); };
  return fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", timestamp_ns(t_s), number(p.x()),
                     number(p.y()), number(p.z()), number(q.w()), number(q.x()), number(q.y()), number(q.z()), vel(0),
                     vel(1), vel(2), number(bias_w.x()), number(bias_w.y()), number(bias_w.z()), number(bias_a.x()),
                     number(bias_a.y()), number(bias_a.z()));
}

std::string euroc_state_csv(const LayoutInput& input) {
  std::string out =
      "#timestamp, p_RS_R_x [m], p_RS_R_y [m], p_RS_R_z [m], q_RS_w [], q_RS_x [], q_RS_y [], q_RS_z [], "
      "v_RS_R_x [m s^-1], v_RS_R_y [m s^-1], v_RS_R_z [m s^-1], b_w_RS_S_x [rad s^-1], b_w_RS_S_y [rad s^-1], "
      "b_w_RS_S_z [rad s^-1], b_a_RS_S_x [m s^-2], b_a_RS_S_y [m s^-2], b_a_RS_S_z [m s^-2]\n";
  if (input.imu) {
    // At the IMU's samples: the IMU is the body, its true biases are known.
    for (const sensor::ImuSample& s : input.imu->samples) {
      out += euroc_state_line(s.t_s, s.world_from_imu, s.rates.velocity, s.gyro_bias, s.accel_bias);
    }
    return out;
  }
  // At the frames: the body is the camera's OpenGL frame, no IMU, no biases.
  for (const poses::FrameRecord& frame : input.poses->frames) {
    const scene::ScenePoses at = scene::poses_at(*input.scene, frame.t_s, scene::Derivatives::yes);
    const math::PoseRates& rates = *at.camera_rates;
    out += euroc_state_line(frame.t_s, frame.world_from_camera,
                            rates.linear_order >= 1 ? std::optional(rates.velocity) : std::nullopt,
                            Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
  }
  return out;
}

std::vector<LayoutFile> euroc_files(const LayoutInput& input) {
  const int cam = input.rig_camera ? input.rig_camera->index : 0;
  std::vector<LayoutFile> files{{fmt::format("mav0/cam{}/data.csv", cam), euroc_cam_csv(input)},
                                {fmt::format("mav0/cam{}/sensor.yaml", cam), euroc_cam_yaml(input)}};
  bool depth = false;
  for (const FrameFiles& f : input.files) depth = depth || f.count("depth") > 0;
  if (depth) {
    std::string csv = "#timestamp [ns],filename\n";
    for (std::size_t k = 0; k < input.files.size(); ++k) {
      const auto it = input.files[k].find("depth");
      if (it == input.files[k].end()) continue;
      const std::size_t slash = it->second.find_last_of('/');
      csv += fmt::format("{},{}\n", timestamp_ns(input.poses->frames[k].t_s), it->second.substr(slash + 1));
    }
    files.push_back({fmt::format("mav0/depth{}/data.csv", cam), csv});
  }
  if (input.rig_camera) return files;  // the rig's run writes the body's files
  for (LayoutFile& file : euroc_body_files(input)) files.push_back(std::move(file));
  return files;
}

/// rgb.txt / depth.txt: TUM's three comment lines, then "timestamp filename" per frame.
std::string tum_list(const LayoutInput& input, const std::string& kind, std::string_view what) {
  std::string out = fmt::format("# {}\n# file: '{}'\n# timestamp filename\n", what, input.poses->scene);
  for (std::size_t k = 0; k < input.files.size(); ++k) {
    const auto it = input.files[k].find(kind);
    if (it != input.files[k].end()) out += fmt::format("{} {}\n", tum_time(input.poses->frames[k].t_s), it->second);
  }
  return out;
}

std::vector<LayoutFile> tum_files(const LayoutInput& input) {
  std::vector<LayoutFile> files{{"rgb.txt", tum_list(input, "color", "color images")}};
  bool depth = false;
  for (const FrameFiles& f : input.files) depth = depth || f.count("depth") > 0;
  if (depth) files.push_back({"depth.txt", tum_list(input, "depth", "depth maps")});
  files.push_back({"groundtruth.txt", poses::to_tum(*input.poses)});
  return files;
}

std::vector<LayoutFile> nerfstudio_files(const LayoutInput& input) {
  poses::NerfExtras extras;
  extras.camera_model = "OPENCV";
  for (const FrameFiles& f : input.files) {
    auto& keys = extras.frame_keys.emplace_back();
    if (auto it = f.find("depth"); it != f.end()) keys.emplace_back("depth_file_path", it->second);
    if (auto it = f.find("mask"); it != f.end()) keys.emplace_back("mask_path", it->second);
  }
  return {{"transforms.json", poses::to_nerf_transforms(*input.poses, extras)}};
}

}  // namespace

std::vector<LayoutFile> euroc_body_files(const LayoutInput& input) {
  std::vector<LayoutFile> files;
  if (input.imu) {
    files.push_back({"mav0/imu0/data.csv", sensor::to_imu_csv(input.imu->samples)});
    files.push_back({"mav0/imu0/sensor.yaml", sensor::to_imu_sensor_yaml(input.imu->spec)});
  }
  files.push_back({"mav0/state_groundtruth_estimate0/data.csv", euroc_state_csv(input)});
  return files;
}

std::string_view to_string(Layout layout) {
  switch (layout) {
    case Layout::euroc:
      return "euroc";
    case Layout::tum_rgbd:
      return "tum-rgbd";
    case Layout::nerfstudio:
      return "nerfstudio";
    case Layout::bop:
      return "bop";
  }
  return "";
}

const std::vector<std::string>& layout_names() {
  static const std::vector<std::string> kNames{"euroc", "tum-rgbd", "nerfstudio", "bop"};
  return kNames;
}

std::optional<Layout> layout_named(std::string_view name) {
  for (const Layout layout : {Layout::euroc, Layout::tum_rgbd, Layout::nerfstudio, Layout::bop}) {
    if (name == to_string(layout)) return layout;
  }
  return std::nullopt;
}

std::filesystem::path layout_ground_truth_file(Layout layout, std::string_view kind, int frame, double t_s,
                                               int frame_count, int camera, int bop_scene) {
  if (kind == "depth.png") return layout_file(layout, "depth", frame, t_s, frame_count, ".png", camera, bop_scene);
  std::string color = layout_file(layout, "color", frame, t_s, frame_count, "", camera, bop_scene);
  return color + "." + std::string(kind);
}

std::string layout_file(Layout layout, std::string_view kind, int frame, double t_s, int frame_count,
                        std::string_view extension, int camera, int bop_scene) {
  if (camera != 0 && layout != Layout::euroc) {
    throw PreconditionError("layout_file", fmt::format("camera {} of a rig in layout {}", camera, to_string(layout)));
  }
  const auto refuse = [&] {
    throw InputError(fmt::format("--layout {} holds {} files, not {}", to_string(layout), kinds_of(layout), kind));
  };
  switch (layout) {
    case Layout::euroc: {
      const std::string name = fmt::format("{}{}", timestamp_ns(t_s), extension);
      if (kind == "color") return fmt::format("mav0/cam{}/data/{}", camera, name);
      if (kind == "depth") return fmt::format("mav0/depth{}/data/{}", camera, name);
      break;
    }
    case Layout::tum_rgbd: {
      const std::string name = tum_time(t_s) + std::string(extension);
      if (kind == "color") return "rgb/" + name;
      if (kind == "depth") return "depth/" + name;
      break;
    }
    case Layout::nerfstudio: {
      // scene::frame_file_name's "frame_0000.png", with the extension asked for.
      std::string name = scene::frame_file_name(frame, frame_count);
      name = name.substr(0, name.size() - 4) + std::string(extension);
      if (kind == "color") return "images/" + name;
      if (kind == "depth") return "depth/" + name;
      if (kind == "mask") return "masks/" + name;
      break;
    }
    case Layout::bop:
      if (kind == "color") return bop_image_file(bop_scene, "rgb", frame, extension);
      if (kind == "depth") return bop_image_file(bop_scene, "depth", frame, extension);
      break;
  }
  refuse();
  return "";
}

std::vector<LayoutFile> layout_index_files(Layout layout, const LayoutInput& input) {
  if (!input.poses || !input.scene) throw PreconditionError("layout_index_files", "poses or scene is null");
  if (input.files.size() != input.poses->frames.size()) {
    throw PreconditionError("layout_index_files", fmt::format("{} file lists for {} frames", input.files.size(),
                                                              input.poses->frames.size()));
  }
  for (std::size_t k = 0; k < input.files.size(); ++k) {
    if (!input.files[k].count("color")) {
      throw PreconditionError("layout_index_files", fmt::format("frame {} has no color file", input.poses->frames[k].frame));
    }
  }
  if (input.poses->projection != camera::Projection::perspective) {
    throw InputError(fmt::format("--layout {} describes pinhole cameras; the scene's camera is orthographic",
                                 to_string(layout)));
  }
  switch (layout) {
    case Layout::euroc:
      return euroc_files(input);
    case Layout::tum_rgbd:
      return tum_files(input);
    case Layout::nerfstudio:
      return nerfstudio_files(input);
    case Layout::bop:
      return bop_index_files(input);
  }
  return {};
}

}  // namespace quatcam::pipeline
