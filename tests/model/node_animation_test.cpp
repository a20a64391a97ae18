// Animations and cameras stored in model files: the glTF sampler rules (LINEAR slerp, STEP,
// CUBICSPLINE Hermite) against references computed here from the values that
// tests/data/gltf/make_gltf.py writes, the node hierarchy, the glTF camera fields that assimp
// 5.2.5 gets wrong, and the scene keys `animation:` and `camera: {from_model}`.

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>

#include "base/error.h"
#include "model/model.h"
#include "model/node_animation.h"
#include "scene/scene.h"
#include "scene/scene_test_support.h"
#include "support/expect_error.h"
#include "test_paths.h"

namespace quatcam::model::test {
namespace {

using namespace quatcam::scene::test;  // parse, expect_scene_error, expect_same_rotation, ...

using quatcam::test::expect_precondition_error;

namespace fs = std::filesystem;

const fs::path kAssimp = quatcam::test::kAssimpModelsDir;
const fs::path kGltf = fs::path(quatcam::test::kTestDataDir) / "gltf" / "animated_rotations.gltf";
const SourceLoc kLoc{"scene.yaml", 3, 12};

// The file stores 32-bit floats; the references below are built from the same float-rounded
// numbers, so what remains is double rounding in slerp/Hermite and one normalisation: 1e-9.
constexpr double kSampleTolerance = 1e-9;
// Values compared with the decimal numbers of a JSON file, read by the file as floats.
constexpr double kFloatTolerance = 1e-6;

double f32(double x) { return static_cast<double>(static_cast<float>(x)); }

/// xyzw of a turn by angle about axis, as make_gltf.py computes it, rounded to float.
Eigen::Vector4d axis_angle_xyzw(Eigen::Vector3d axis, double angle) {
  axis.normalize();
  const double s = std::sin(angle / 2);
  return Eigen::Vector4d(f32(axis.x() * s), f32(axis.y() * s), f32(axis.z() * s), f32(std::cos(angle / 2)));
}

const double kTimes[3] = {0.0, 0.5, 2.0};
Eigen::Vector4d key(int k) {
  switch (k) {
    case 0: return axis_angle_xyzw({0, 1, 0}, 0.0);
    case 1: return axis_angle_xyzw({0, 1, 0}, 1.2);
    default: return axis_angle_xyzw({1, 0, 1}, 2.5);
  }
}
Eigen::Vector4d in_tangent(int k) {
  const Eigen::Vector4d a[3] = {{0.0, 0.0, 0.0, 0.0}, {0.1, 0.4, -0.2, 0.05}, {0.3, -0.1, 0.2, -0.1}};
  return a[k].unaryExpr([](double x) { return f32(x); });
}
Eigen::Vector4d out_tangent(int k) {
  const Eigen::Vector4d b[3] = {{0.2, 0.5, 0.0, -0.1}, {-0.3, 0.2, 0.1, 0.0}, {0.0, 0.0, 0.0, 0.0}};
  return b[k].unaryExpr([](double x) { return f32(x); });
}

Eigen::Quaterniond from_xyzw(const Eigen::Vector4d& v) { return Eigen::Quaterniond(v(3), v(0), v(1), v(2)); }

/// The segment of t: k with t_k <= t < t_{k+1} and s in [0, 1); clamped outside.
struct Where {
  int k;
  double s;
  bool inside;
};
Where where(double t) {
  if (t <= kTimes[0]) return {0, 0.0, false};
  if (t >= kTimes[2]) return {2, 0.0, false};
  const int k = t < kTimes[1] ? 0 : 1;
  return {k, (t - kTimes[k]) / (kTimes[k + 1] - kTimes[k]), true};
}

/// The keys as the channel holds them (x, y, z, w), checked against kKeys by the test first.
using Keys = std::vector<Eigen::Vector4d>;

/// glTF 2.0 Appendix C, LINEAR rotation: slerp(v_k, v_{k+1}, s) the textbook way (acos of the
/// dot product, shorter arc), independent of math::slerp.
Eigen::Quaterniond reference_linear(const Keys& keys, double t) {
  const Where w = where(t);
  if (!w.inside) return from_xyzw(keys[w.k]);
  const Eigen::Vector4d a = keys[w.k];
  Eigen::Vector4d b = keys[w.k + 1];
  double d = a.dot(b);
  if (d < 0) {
    b = -b;
    d = -d;
  }
  const double theta = std::acos(std::min(d, 1.0));
  const Eigen::Vector4d q = theta < 1e-12 ? a : Eigen::Vector4d((std::sin((1 - w.s) * theta) * a + std::sin(w.s * theta) * b) / std::sin(theta));
  return from_xyzw(q);
}
Eigen::Quaterniond reference_step(const Keys& keys, double t) { return from_xyzw(keys[where(t).k]); }
/// CUBICSPLINE: p = (2s³−3s²+1) v_k + (s³−2s²+s) m_k + (−2s³+3s²) v_{k+1} + (s³−s²) m_{k+1},
/// m_k = b_k (t_{k+1} − t_k), m_{k+1} = a_{k+1} (t_{k+1} − t_k), normalised.
Eigen::Quaterniond reference_cubic(const Keys& keys, double t) {
  const Where w = where(t);
  if (!w.inside) return from_xyzw(keys[w.k]);
  const double dt = kTimes[w.k + 1] - kTimes[w.k];
  const double s = w.s, s2 = s * s, s3 = s2 * s;
  const Eigen::Vector4d p = (2 * s3 - 3 * s2 + 1) * keys[w.k] + (s3 - 2 * s2 + s) * dt * out_tangent(w.k) +
                            (-2 * s3 + 3 * s2) * keys[w.k + 1] + (s3 - s2) * dt * in_tangent(w.k + 1);
  return from_xyzw(p.normalized());
}

/// Assimp's reading of every channel: slerp between the values, tangents and modes dropped.
Eigen::Quaterniond assimp_linear(const Keys& keys, double t) { return reference_linear(keys, t); }

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return 2 * std::acos(std::min(1.0, std::abs(a.normalized().dot(b.normalized()))));
}

std::size_t node_named(const Model& model, const std::string& name) {
  for (std::size_t i = 0; i < model.nodes.size(); ++i) {
    if (model.nodes[i].name == name) return i;
  }
  ADD_FAILURE() << "no node " << name;
  return 0;
}

Eigen::Quaterniond rotation_of(const Eigen::Affine3d& a) { return Eigen::Quaterniond(a.rotation()); }

TEST(ModelAnimation, KeepsTheNodeHierarchyParentsFirst) {
  const auto model = load_model(kGltf, kLoc);
  ASSERT_EQ(model->nodes.size(), 8u);  // ROOT plus the file's seven nodes
  EXPECT_FALSE(model->nodes[0].parent);
  for (std::size_t i = 1; i < model->nodes.size(); ++i) {
    ASSERT_TRUE(model->nodes[i].parent);
    EXPECT_LT(*model->nodes[i].parent, i);
  }
  EXPECT_EQ(*model->nodes[node_named(*model, "hand")].parent, node_named(*model, "arm"));
  EXPECT_EQ(*model->nodes[node_named(*model, "eye")].parent, node_named(*model, "arm"));
  ASSERT_EQ(model->parts.size(), 4u);
  EXPECT_EQ(model->parts[3].node, node_named(*model, "hand"));
}

TEST(ModelAnimation, ReadsTheSamplerModesAndTangentsThatAssimpDrops) {
  const auto model = load_model(kGltf, kLoc);
  ASSERT_EQ(model->animations.size(), 2u);
  const ModelAnimation& spin = model->animations[0];
  EXPECT_EQ(spin.name, "spin");
  EXPECT_DOUBLE_EQ(spin.duration_s, 2.0);  // seconds, not assimp's milliseconds
  auto channel_of = [&](const std::string& node) -> const NodeChannel& {
    for (const NodeChannel& c : spin.channels) {
      if (c.node == node_named(*model, node)) return c;
    }
    throw std::runtime_error("no channel of " + node);
  };
  EXPECT_EQ(channel_of("linear_node").rotation->interpolation, anim::KeyInterpolation::linear);
  EXPECT_EQ(channel_of("step_node").rotation->interpolation, anim::KeyInterpolation::step);
  const auto& cubic = *channel_of("cubic_node").rotation;
  EXPECT_EQ(cubic.interpolation, anim::KeyInterpolation::cubic_spline);
  ASSERT_EQ(cubic.in_tangents.size(), 3u);
  for (int k = 0; k < 3; ++k) {
    scene::test::expect_near_vector(cubic.in_tangents[k].coeffs(), in_tangent(k), 0.0);   // coeffs() is x, y, z, w
    scene::test::expect_near_vector(cubic.out_tangents[k].coeffs(), out_tangent(k), 0.0);
  }
  // Only the file's own channels: assimp's made-up one-key translation/scale keys are not there.
  EXPECT_FALSE(channel_of("linear_node").translation);
  EXPECT_TRUE(channel_of("arm").translation);
  EXPECT_FALSE(channel_of("arm").rotation);
}

TEST(ModelAnimation, SamplesRotationsByTheGltfRules) {
  const auto model = load_model(kGltf, kLoc);
  const ModelAnimation& spin = model->animations[0];
  const std::size_t linear = node_named(*model, "linear_node"), step = node_named(*model, "step_node"),
                    cubic = node_named(*model, "cubic_node");
  // The keys as stored: the file's floats (make_gltf.py's values), normalised on reading.
  // 1e-7: float rounding of the file (2^-24 relative) plus the normalisation.
  Keys keys;
  for (const NodeChannel& c : spin.channels) {
    if (c.node != linear) continue;
    for (int k = 0; k < 3; ++k) {
      scene::test::expect_near_vector(c.rotation->values[k].coeffs(), key(k), 1e-7);  // coeffs() is x, y, z, w
      keys.push_back(c.rotation->values[k].coeffs());
    }
  }
  ASSERT_EQ(keys.size(), 3u);
  double assimp_step_error = 0.0, assimp_cubic_error = 0.0;
  for (int i = -10; i <= 230; ++i) {  // -0.1 s … 2.3 s in steps of 10 ms, keys included
    const double t = i / 100.0;
    SCOPED_TRACE(fmt::format("t = {} s", t));
    const std::vector<Eigen::Affine3d> nodes = model_from_nodes(*model, &spin, t);
    expect_same_rotation(rotation_of(nodes[linear]), reference_linear(keys, t), kSampleTolerance);
    expect_same_rotation(rotation_of(nodes[step]), reference_step(keys, t), kSampleTolerance);
    expect_same_rotation(rotation_of(nodes[cubic]), reference_cubic(keys, t), kSampleTolerance);
    assimp_step_error = std::max(assimp_step_error, angle_between(assimp_linear(keys, t), reference_step(keys, t)));
    assimp_cubic_error = std::max(assimp_cubic_error, angle_between(assimp_linear(keys, t), reference_cubic(keys, t)));
  }
  // The three rules differ: the test would notice one played as another. Printed as a measure of
  // what assimp 5.2.5's LINEAR-for-everything gets wrong on this file.
  std::printf("assimp (all LINEAR) vs glTF: STEP off by up to %.2f deg, CUBICSPLINE by up to %.2f deg\n",
              assimp_step_error * 180 / std::numbers::pi, assimp_cubic_error * 180 / std::numbers::pi);
  EXPECT_GT(assimp_step_error, 0.5);
  EXPECT_GT(assimp_cubic_error, 0.05);
}

TEST(ModelAnimation, ChildrenFollowTheirAnimatedParent) {
  const auto model = load_model(kGltf, kLoc);
  const ModelAnimation& spin = model->animations[0];
  const std::size_t arm = node_named(*model, "arm"), hand = node_named(*model, "hand");
  for (double t : {0.0, 0.25, 1.0, 2.0, 3.0}) {
    const std::vector<Eigen::Affine3d> nodes = model_from_nodes(*model, &spin, t);
    // arm: LINEAR translation (0,0,0) -> (1,0.5,0) at 0.5 s -> (-0.5,2,1) at 2 s; hand at
    // (0,0,0.5) in it, scaled 2.
    Eigen::Vector3d arm_at;
    if (t <= 0.5) arm_at = (t / 0.5) * Eigen::Vector3d(1, 0.5, 0);
    else if (t < 2.0) arm_at = Eigen::Vector3d(1, 0.5, 0) + (t - 0.5) / 1.5 * (Eigen::Vector3d(-0.5, 2, 1) - Eigen::Vector3d(1, 0.5, 0));
    else arm_at = Eigen::Vector3d(-0.5, 2, 1);
    scene::test::expect_near_vector(nodes[arm].translation(), arm_at, kFloatTolerance);
    scene::test::expect_near_vector(nodes[hand].translation(), arm_at + Eigen::Vector3d(0, 0, 0.5), kFloatTolerance);
    scene::test::expect_near_vector(nodes[hand].linear().diagonal(), Eigen::Vector3d(2, 2, 2), kFloatTolerance);
    const auto parts = part_transforms(*model, nodes);
    scene::test::expect_near_vector(parts[3].translation(), nodes[hand].translation(), 0.0);
  }
  // At rest (no animation) the arm keeps its own translation (0, -2, 0).
  scene::test::expect_near_vector(model_from_nodes(*model, nullptr, 0.0)[arm].translation(), Eigen::Vector3d(0, -2, 0), 0.0);
}

TEST(ModelAnimation, AnimationTimeLoopsOrClamps) {
  ModelAnimation a;
  a.duration_s = 2.0;
  EXPECT_DOUBLE_EQ(animation_time(a, 1.5, 1.0, false), 1.5);
  EXPECT_DOUBLE_EQ(animation_time(a, 5.0, 1.0, false), 2.0);
  EXPECT_DOUBLE_EQ(animation_time(a, -1.0, 1.0, false), 0.0);
  EXPECT_DOUBLE_EQ(animation_time(a, 5.0, 1.0, true), 1.0);
  EXPECT_DOUBLE_EQ(animation_time(a, 2.0, 1.0, true), 0.0);
  EXPECT_DOUBLE_EQ(animation_time(a, 1.5, 2.0, true), 1.0);
  EXPECT_DOUBLE_EQ(animation_time(a, -0.5, 1.0, true), 1.5);
  expect_precondition_error([&] { (void)animation_time(a, 1.0, 0.0, false); }, "animation_time",
                            "speed must be positive and finite, got 0");
}

TEST(ModelCamera, GltfCameraFieldsComeFromTheFile) {
  const auto model = load_model(kGltf, kLoc);
  ASSERT_EQ(model->cameras.size(), 2u);
  const ModelCamera& main = model->cameras[0];
  EXPECT_EQ(main.name, "main_cam");  // assimp calls it after its node, 'eye'
  EXPECT_EQ(main.node_name, "eye");
  EXPECT_NEAR(main.fov_y_rad, 0.6, kFloatTolerance);
  EXPECT_NEAR(main.aspect, 1.5, kFloatTolerance);
  EXPECT_NEAR(main.near_m, 0.05, kFloatTolerance);
  ASSERT_TRUE(main.far_m);
  EXPECT_NEAR(*main.far_m, 50.0, kFloatTolerance);
  const ModelCamera& side = model->cameras[1];
  EXPECT_EQ(side.name, "side_cam");
  EXPECT_NEAR(side.fov_y_rad, 0.9, kFloatTolerance);
  EXPECT_EQ(side.aspect, 0.0);
  EXPECT_FALSE(side.far_m);
  // The camera sits at its node, once: arm at t = 0 is at (0,0,0), eye at (0.5, 1, 6) in it.
  const auto nodes = model_from_nodes(*model, &model->animations[0], 0.0);
  const Eigen::Affine3d model_from_camera = camera_transform(*model, 0, nodes);
  scene::test::expect_near_vector(model_from_camera.translation(), Eigen::Vector3d(0.5, 1.0, 6.0), kFloatTolerance);
  expect_same_rotation(rotation_of(model_from_camera), from_xyzw(axis_angle_xyzw({1, 0, 0}, -0.3)), kFloatTolerance);
  // ... and follows the arm.
  const auto later = model_from_nodes(*model, &model->animations[0], 2.0);
  scene::test::expect_near_vector(camera_transform(*model, 0, later).translation(), Eigen::Vector3d(0.0, 3.0, 7.0), kFloatTolerance);
}

TEST(ModelCamera, RecordsWhatAssimpGotWrong) {
  const auto model = load_model(kGltf, kLoc);
  auto find = [&](const std::string& what) -> const ModelCorrection* {
    for (const ModelCorrection& c : model->corrections) {
      if (c.what == what) return &c;
    }
    return nullptr;
  };
  for (const ModelCorrection& c : model->corrections) std::printf("%s: assimp %s, file %s\n", c.what.c_str(), c.assimp.c_str(), c.corrected.c_str());
  const ModelCorrection* fov = find("camera 'main_cam' fov_y_deg");
  ASSERT_NE(fov, nullptr);
  // assimp: hfov = yfov * aspect = 0.9 rad, read back as fov_y = 2 atan(tan(0.45) / 1.5).
  EXPECT_NEAR(std::stod(fov->assimp), 2 * std::atan(std::tan(0.45) / 1.5) * 180 / std::numbers::pi, 1e-4);
  EXPECT_NEAR(std::stod(fov->corrected), 0.6 * 180 / std::numbers::pi, 1e-4);
  const ModelCorrection* position = find("camera 'main_cam' position in the model (rest)");
  ASSERT_NE(position, nullptr);
  // assimp: mPosition = the eye's translation (0.5, 1, 6), applied again inside the eye node
  // (turned -0.3 rad about x): arm (0,-2,0) + t + R t; the file: arm + t.
  const Eigen::Vector3d t(0.5, 1, 6);
  const Eigen::Vector3d doubled = Eigen::Vector3d(0, -2, 0) + t + Eigen::AngleAxisd(-0.3, Eigen::Vector3d::UnitX()) * t;
  EXPECT_EQ(position->assimp, fmt::format("[{:.6g}, {:.6g}, {:.6g}]", doubled.x(), doubled.y(), doubled.z()));
  EXPECT_EQ(position->corrected, "[0.5, -1, 6]");
  EXPECT_NE(find("animation 'spin' node 'step_node' rotation"), nullptr);
  EXPECT_NE(find("animation 'spin' node 'cubic_node' rotation"), nullptr);
  EXPECT_EQ(find("animation 'spin' node 'linear_node' rotation"), nullptr);
  EXPECT_EQ(find("camera 'side_cam' fov_y_deg"), nullptr);  // no aspect: assimp's hfov is yfov
}

TEST(ModelCamera, TheCamerasModelMatchesItsGltfJson) {
  const fs::path file = kAssimp / "glTF2/cameras/Cameras.gltf";
  std::ifstream in(file);
  const nlohmann::json doc = nlohmann::json::parse(in);
  const auto model = load_model(file, kLoc);
  ASSERT_EQ(model->cameras.size(), doc.at("cameras").size());
  const auto nodes = model_from_nodes(*model, nullptr, 0.0);
  for (std::size_t g = 0; g < doc.at("nodes").size(); ++g) {
    const nlohmann::json& node = doc.at("nodes").at(g);
    if (!node.contains("camera")) continue;
    const std::size_t c = node.at("camera").get<std::size_t>();
    const nlohmann::json& camera = doc.at("cameras").at(c);
    const ModelCamera& ours = model->cameras[c];
    SCOPED_TRACE(fmt::format("camera {}", c));
    EXPECT_EQ(ours.name, fmt::format("nodes[{}]", g));  // unnamed: assimp's name of its node
    const std::string type = camera.at("type").get<std::string>();
    EXPECT_EQ(ours.orthographic, type == "orthographic");
    const nlohmann::json& p = camera.at(type);
    EXPECT_NEAR(ours.near_m, p.at("znear").get<double>(), kFloatTolerance);
    EXPECT_NEAR(ours.far_m.value_or(-1), p.at("zfar").get<double>(), kFloatTolerance);
    if (type == "perspective") {
      EXPECT_NEAR(ours.fov_y_rad, p.at("yfov").get<double>(), kFloatTolerance);
      EXPECT_NEAR(ours.aspect, p.at("aspectRatio").get<double>(), kFloatTolerance);
    }
    const std::vector<double> t = node.at("translation").get<std::vector<double>>();
    scene::test::expect_near_vector(camera_transform(*model, c, nodes).translation(), Eigen::Vector3d(t[0], t[1], t[2]), kFloatTolerance);
  }
}

TEST(ModelCamera, ColladaCamerasKeepAssimpsValues) {
  // duck.dae: <yfov>37.8492</yfov> degrees, <aspect_ratio>1.5</aspect_ratio>, znear 1, zfar
  // 10000; assimp 5.2.5 reads Collada cameras right (full horizontal angle), nothing corrected.
  const auto model = load_model(kAssimp / "Collada/duck.dae", kLoc);
  ASSERT_EQ(model->cameras.size(), 1u);
  EXPECT_TRUE(model->corrections.empty());
  EXPECT_NEAR(model->cameras[0].fov_y_rad * 180 / std::numbers::pi, 37.8492, 1e-4);
  EXPECT_NEAR(model->cameras[0].aspect, 1.5, 1e-6);
  EXPECT_EQ(model->nodes[model->cameras[0].node].name, model->cameras[0].node_name);
}

// ---- scene keys ------------------------------------------------------------------------------

std::string gltf_scene(const std::string& object_extra, const std::string& camera = "") {
  return fmt::format("{}objects:\n  - name: rig\n    model: {}\n{}", camera, kGltf.string(), object_extra);
}

TEST(SceneAnimation, PlaysAModelAnimationByNameOrIndex) {
  const scene::Scene by_name = scene::test::parse(gltf_scene("    animation: nudge\n"));
  ASSERT_TRUE(by_name.objects[0].animation);
  EXPECT_EQ(by_name.objects[0].animation->index, 1u);
  const scene::Scene by_index = scene::test::parse(gltf_scene("    animation: {index: 0, speed: 2, loop: true}\n"));
  EXPECT_EQ(by_index.objects[0].animation->index, 0u);
  EXPECT_EQ(by_index.objects[0].animation->speed, 2.0);
  EXPECT_TRUE(by_index.objects[0].animation->loop);
  // The timeline counts the animation: 2 s at speed 2 is 1 s of scene time.
  EXPECT_EQ(scene::timeline(by_index).frame_count, anim::make_timeline(scene::kDefaultFps, 1.0).frame_count);
  EXPECT_TRUE(scene::is_animated(by_index));
  const scene::ScenePoses poses = scene::poses_at(by_index, 1.25);
  ASSERT_TRUE(poses.animation_t_s[0]);
  EXPECT_DOUBLE_EQ(*poses.animation_t_s[0], 0.5);  // 2.5 s wrapped into [0, 2)
}

TEST(SceneAnimation, DrawsThePartsAtTheirAnimatedNodes) {
  const scene::Scene scene = scene::test::parse(gltf_scene("    animation: spin\n    position: [0, 0, -3]\n"));
  const Model& model = *scene.models.begin()->second;
  const render::DrawList list = scene::build_draw_list(scene, scene::poses_at(scene, 1.0), 64, 48);
  const auto nodes = model_from_nodes(model, &model.animations[0], 1.0);
  ASSERT_EQ(list.items.size(), model.parts.size());
  for (std::size_t p = 0; p < model.parts.size(); ++p) {
    const Eigen::Affine3d expected = Eigen::Translation3d(0, 0, -3) * nodes[model.parts[p].node];
    EXPECT_TRUE(list.items[p].world_from_object.matrix().isApprox(expected.matrix(), 1e-12)) << "part " << p;
  }
}

TEST(SceneAnimation, ErrorsNameTheAnimationsThatExist) {
  const std::string unknown = gltf_scene("    animation: spinn\n");
  scene::test::expect_scene_error_at(unknown, "spinn", "has no animation 'spinn' (animations: 0 'spin', 1 'nudge')");
  scene::test::expect_scene_error_at(gltf_scene("    animation: 7\n"), "7\n", "has no animation 7 (animations: 0 'spin', 1 'nudge')");
  scene::test::expect_scene_error_at(gltf_scene("    animation: {name: spin, index: 0}\n"), "{name", "both name and index");
  scene::test::expect_scene_error_at(gltf_scene("    animation: {name: spin, speed: 0}\n"), "0}", "speed must be positive");
  scene::test::expect_scene_error_at("objects:\n  - primitive: cube\n    animation: spin\n", "spin", "has no model");
  const std::string morph = fmt::format("objects:\n  - model: {}\n    animation: 0\n",
                                        (kAssimp / "glTF2/glTF-Sample-Models/AnimatedMorphCube-glTF/AnimatedMorphCube.gltf").string());
  scene::test::expect_scene_error_at(morph, "0\n", "not skinning or morph targets");
}

TEST(SceneModelCamera, PoseFollowsTheObjectAndItsAnimation) {
  const std::string text = gltf_scene("    animation: spin\n    position: [1, 2, 3]\n    orientation: {axis: [0, 1, 0], angle_deg: 90}\n",
                                      "camera: {from_model: rig, name: main_cam}\n");
  const scene::Scene scene = scene::test::parse(text);
  ASSERT_TRUE(scene.camera.from_model);
  EXPECT_NEAR(*scene.camera.fov_y_deg, 0.6 * 180 / std::numbers::pi, 1e-4);
  EXPECT_NEAR(scene.camera.near_m, 0.05, kFloatTolerance);
  EXPECT_NEAR(scene.camera.far_m, 50.0, kFloatTolerance);
  const Model& model = *scene.models.begin()->second;
  for (double t : {0.0, 0.7, 2.0}) {
    const scene::ScenePoses poses = scene::poses_at(scene, t);
    const Eigen::Affine3d expected = poses.world_from_object[0].isometry() *
                                     camera_transform(model, 0, model_from_nodes(model, &model.animations[0], t));
    scene::test::expect_near_vector(poses.world_from_camera.translation, expected.translation(), 1e-12);
    expect_same_rotation(poses.world_from_camera.rotation, rotation_of(expected), 1e-12);
  }
  // The first camera when no name is given; side_cam by name, far kept at the scene's 100 m.
  EXPECT_EQ(scene::test::parse(gltf_scene("", "camera: {from_model: rig}\n")).camera.from_model->camera, 0u);
  const scene::Scene side = scene::test::parse(gltf_scene("", "camera: {from_model: rig, name: side_cam}\n"));
  EXPECT_EQ(side.camera.from_model->camera, 1u);
  EXPECT_EQ(side.camera.far_m, 100.0);
}

TEST(SceneModelCamera, ErrorsNameTheCamerasThatExist) {
  scene::test::expect_scene_error_at(gltf_scene("", "camera: {from_model: rig, name: nope}\n"), "nope", "no camera 'nope' (cameras: 'main_cam', 'side_cam')");
  scene::test::expect_scene_error_at(gltf_scene("", "camera: {from_model: rog}\n"), "rog", "names no object (objects with a model: rig)");
  scene::test::expect_scene_error_at(gltf_scene("", "camera: {from_model: rig, fov_y_deg: 40}\n"), "40", "'fov_y_deg' cannot be combined");
  scene::test::expect_scene_error_at(gltf_scene("", "camera: {name: main_cam}\n"), "main_cam", "needs from_model");
  const std::string ortho = fmt::format("camera: {{from_model: m, name: 'nodes[2]'}}\nobjects:\n  - name: m\n    model: {}\n",
                                        (kAssimp / "glTF2/cameras/Cameras.gltf").string());
  scene::test::expect_scene_error_at(ortho, "'nodes[2]'", "orthographic");
}

}  // namespace
}  // namespace quatcam::model::test
