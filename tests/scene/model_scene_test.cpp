// A model file as a scene: auto-framing of real models of very different sizes (every corner of
// the bounding box projects inside the image through the scene's own intrinsics), the
// turntable orbit, the model's camera and animation, and the errors of the options.

#include "scene/model_scene.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <utility>
#include <numbers>
#include <string>
#include <vector>

#include "anim/timeline.h"
#include "math/rotation.h"
#include "model/node_animation.h"
#include "scene/scene_test_support.h"
#include "support/expect_error.h"
#include "test_paths.h"

namespace quatcam::scene {
namespace {

using quatcam::test::expect_precondition_error;

namespace fs = std::filesystem;

fs::path assimp_model(const char* relative) { return fs::path(quatcam::test::kAssimpModelsDir) / relative; }
fs::path bunny() { return fs::path(quatcam::test::kGlmark2ModelsDir) / "bunny.obj"; }

/// Models from 8 mm to 1.3 km across, some far off the origin (their bounds' largest side).
struct SizedModel {
  fs::path file;
  double largest_side_m;
};
std::vector<SizedModel> models_of_very_different_sizes() {
  return {
      {assimp_model("OBJ/regr_3429812.obj"), 0.008},    // tiny, centred near (0.05, 0.96, 0.1)
      {assimp_model("Collada/sphere.dae"), 0.02},       // small sphere
      {bunny(), 2.0},                                   // the Stanford bunny
      {assimp_model("Collada/Cinema4D.dae"), 414.0},    // large scene
      {assimp_model("3DS/cubes_with_alpha.3DS"), 1282.0},  // huge
  };
}

/// Pixel (u, v) and OpenCV depth z of a world point seen by `world_from_camera` (OpenGL
/// camera frame) with `k`: OpenCV frame = OpenGL frame turned 180 degrees about X.
Eigen::Vector3d project(const math::Pose& world_from_camera, const camera::Intrinsics& k,
                        const Eigen::Vector3d& world_point) {
  const Eigen::Vector3d gl = world_from_camera.inverse() * world_point;
  const Eigen::Vector3d cv(gl.x(), -gl.y(), -gl.z());
  return {k.fx * cv.x() / cv.z() + k.cx, k.fy * cv.y() / cv.z() + k.cy, cv.z()};
}

/// Expects every corner of `box` inside the width x height image and between near and far, and
/// returns how far out the outermost corner lies: max over corners of |u - cx| / (distance from
/// cx to the image edge on that side) and the same for v. At most 1 means in view.
double expect_box_in_view(const Scene& scene, const ScenePoses& poses, const Eigen::AlignedBox3d& box,
                          int width, int height) {
  const camera::Intrinsics k = camera_intrinsics(scene, width, height);
  double reach = 0.0;
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner = box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c));
    const Eigen::Vector3d uvz = project(poses.world_from_camera, k, corner);
    EXPECT_GT(uvz.z(), scene.camera.near_m) << "corner " << c;
    EXPECT_LT(uvz.z(), scene.camera.far_m) << "corner " << c;
    EXPECT_GE(uvz.x(), -0.5) << "corner " << c << " left of the image";
    EXPECT_LE(uvz.x(), width - 0.5) << "corner " << c << " right of the image";
    EXPECT_GE(uvz.y(), -0.5) << "corner " << c << " above the image";
    EXPECT_LE(uvz.y(), height - 0.5) << "corner " << c << " below the image";
    const double du = uvz.x() - k.cx;
    const double dv = uvz.y() - k.cy;
    reach = std::max({reach, du / (width - 0.5 - k.cx), -du / (k.cx + 0.5), dv / (height - 0.5 - k.cy),
                      -dv / (k.cy + 0.5)});
  }
  return reach;
}

// Auto-framing is tight: the outermost corner reaches kFramingFill of the way to the edge,
// up to rounding (1e-9: a few rotations and divisions in double).
constexpr double kReachTol = 1e-9;

TEST(ModelScene, AutoFramingKeepsModelsOfVeryDifferentSizesInView) {
  struct Size {
    int width, height;
  };
  for (const SizedModel& m : models_of_very_different_sizes()) {
    for (const Size size : {Size{640, 480}, Size{240, 480}, Size{1000, 200}, Size{64, 64}}) {
      SCOPED_TRACE(m.file.string() + " at " + std::to_string(size.width) + "x" + std::to_string(size.height));
      ModelSceneOptions options;
      options.width = size.width;
      options.height = size.height;
      const Scene scene = scene_from_model(m.file, options);
      ASSERT_EQ(scene.objects.size(), 1u);
      const model::Model& model = *scene.models.at(m.file);
      EXPECT_NEAR(model.bounds.sizes().maxCoeff(), m.largest_side_m, 0.01 * m.largest_side_m);
      EXPECT_FALSE(scene.camera.from_model.has_value());
      EXPECT_NEAR(expect_box_in_view(scene, poses_at(scene, 0.0), model.bounds, size.width, size.height),
                  kFramingFill, kReachTol);
      EXPECT_EQ(timeline(scene).frame_count, 1);
    }
  }
}

TEST(ModelScene, AutoFramingLooksAtTheCentreFromTheThreeQuarterView) {
  const Scene scene = scene_from_model(bunny(), {});
  const model::Model& model = *scene.models.at(bunny());
  const Eigen::Vector3d centre = model.bounds.center();
  const math::Pose& camera = scene.camera.world_from_camera;
  const Eigen::Vector3d offset = camera.translation - centre;
  constexpr double kTol = 1e-9;  // a few operations in double on values near 1
  EXPECT_NEAR(std::atan2(offset.x(), offset.z()) * 180.0 / std::numbers::pi, kFramingAzimuthDeg, kTol);
  EXPECT_NEAR(std::asin(offset.y() / offset.norm()) * 180.0 / std::numbers::pi, kFramingElevationDeg, kTol);
  // The optical axis (camera -Z) passes through the centre, and image up has no sideways tilt.
  const Eigen::Vector3d view = camera.rotation * Eigen::Vector3d(0, 0, -1);
  EXPECT_NEAR((view - (-offset.normalized())).norm(), 0.0, kTol);
  const Eigen::Vector3d right = camera.rotation * Eigen::Vector3d::UnitX();
  EXPECT_NEAR(right.y(), 0.0, kTol);
  EXPECT_EQ(scene.camera.fov_y_deg, kDefaultFovYDeg);
  EXPECT_EQ(scene.render.width, kDefaultWidth);
  EXPECT_EQ(scene.render.fps, kDefaultFps);
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].name, "bunny");
}

TEST(ModelScene, FrameBoundsIsTheClosestDistanceThatKeepsTheMargin) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -2, -3), Eigen::Vector3d(1, 2, 3));
  for (const auto& [width, height] : {std::pair{200, 100}, std::pair{100, 200}}) {
    SCOPED_TRACE(std::to_string(width) + "x" + std::to_string(height));
    const camera::Intrinsics k = camera::intrinsics_from_fov_y(std::numbers::pi / 3.0, width, height);
    const Framing f = frame_bounds(box, k, width, height, {});
    EXPECT_NEAR(f.radius_m, std::sqrt(14.0), 1e-12);
    // The outermost corner sits exactly at kFramingFill of the way to an edge: any nearer and
    // it would leave the margin.
    double reach = 0.0;
    double depth_min = 1e300, depth_max = 0.0;
    for (int c = 0; c < 8; ++c) {
      const Eigen::Vector3d uvz = project(f.world_from_camera, k, box.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c)));
      reach = std::max({reach, std::abs(uvz.x() - k.cx) / (k.cx + 0.5), std::abs(uvz.y() - k.cy) / (k.cy + 0.5)});
      depth_min = std::min(depth_min, uvz.z());
      depth_max = std::max(depth_max, uvz.z());
    }
    EXPECT_NEAR(reach, kFramingFill, kReachTol);
    EXPECT_NEAR(f.near_m, depth_min / 2.0, 1e-9);
    EXPECT_NEAR(f.far_m, 2.0 * depth_max, 1e-9);
    EXPECT_NEAR((f.world_from_camera.translation - box.center()).norm(), f.distance_m, 1e-9);
  }
}

TEST(ModelScene, FrameBoundsRefusesABoxWithoutExtent) {
  const camera::Intrinsics k = camera::intrinsics_from_fov_y(1.0, 64, 64);
  test::expect_input_error([&] { frame_bounds(Eigen::AlignedBox3d(), k, 64, 64, {"m.obj", 0, 0}); }, 0, 0,
                           "empty or not finite", "m.obj");
  const Eigen::AlignedBox3d point(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 2, 3));
  test::expect_input_error([&] { frame_bounds(point, k, 64, 64, {"m.obj", 0, 0}); }, 0, 0,
                           "single point", "m.obj");
}

TEST(ModelScene, TurntableOrbitsTheCentreOnceInNFrames) {
  const fs::path file = assimp_model("PLY/Wuson.ply");
  ModelSceneOptions options;
  options.turntable_frames = 12;
  const Scene scene = scene_from_model(file, options);
  const anim::Timeline tl = timeline(scene);
  ASSERT_EQ(tl.frame_count, 12);  // frame 12 would be frame 0 again
  EXPECT_EQ(tl.fps, 24.0);
  const model::Model& model = *scene.models.at(file);
  const Eigen::Vector3d centre = model.bounds.center();
  const math::Pose start = poses_at(scene, 0.0).world_from_camera;
  constexpr double kTol = 1e-9;  // ScLERP of a quarter turn in double, on coordinates near 1
  // The start view looks at the centre from the three-quarter direction (farther back than the
  // fixed view, which only has to fit one view of the box).
  const Scene fixed = scene_from_model(file, {});
  EXPECT_NEAR(((start.translation - centre).normalized() - (fixed.camera.world_from_camera.translation - centre).normalized()).norm(), 0.0, kTol);
  EXPECT_GE((start.translation - centre).norm(), (fixed.camera.world_from_camera.translation - centre).norm() - kTol);
  double reach = 0.0;  // of the outermost corner over all frames
  for (int i = 0; i <= 12; ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const double t_s = i / tl.fps;  // frame_time, and t = 12 / fps for the frame after the last
    const ScenePoses poses = poses_at(scene, t_s);
    // The start pose turned by 30 i degrees about the vertical axis through the centre
    // (counter-clockwise seen from above).
    const Eigen::Quaterniond turn = math::from_axis_angle(Eigen::Vector3d::UnitY(), i * std::numbers::pi / 6.0);
    const Eigen::Vector3d expected = centre + turn * (start.translation - centre);
    EXPECT_NEAR((poses.world_from_camera.translation - expected).norm(), 0.0, kTol);
    test::expect_same_rotation(poses.world_from_camera.rotation, turn * start.rotation, kTol);
    EXPECT_NEAR((poses.world_from_camera.translation - centre).norm(), (start.translation - centre).norm(), kTol);
    if (i < 12) reach = std::max(reach, expect_box_in_view(scene, poses, model.bounds, scene.render.width, scene.render.height));
  }
  EXPECT_NEAR(reach, kFramingFill, kReachTol);  // the tightest frame touches the margin
}

TEST(ModelScene, TurntableTakesTheFpsAndRefusesBadCounts) {
  ModelSceneOptions options;
  options.turntable_frames = 30;
  options.fps = 10.0;
  const Scene scene = scene_from_model(bunny(), options);
  EXPECT_EQ(timeline(scene).frame_count, 30);
  EXPECT_EQ(timeline(scene).fps, 10.0);
  for (const int n : {0, -3, kMaxTurntableFrames + 1}) {
    options.turntable_frames = n;
    try {
      scene_from_model(bunny(), options);
      FAIL() << n;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("--turntable " + std::to_string(n) + " is outside 1…86400"),
                std::string::npos) << e.what();
    }
  }
}

TEST(ModelScene, TurntableWithAnAnimationKeepsTheMovingModelInView) {
  // animated_rotations.gltf: a triangle whose nodes 'spin' for 2 s; with --animation it loops
  // during the orbit, and the framing covers the box over the whole animation.
  const fs::path file = fs::path(quatcam::test::kTestDataDir) / "gltf" / "animated_rotations.gltf";
  ModelSceneOptions options;
  options.turntable_frames = 16;
  options.animation = "spin";
  const Scene scene = scene_from_model(file, options);
  ASSERT_TRUE(scene.objects[0].animation.has_value());
  EXPECT_TRUE(scene.objects[0].animation->loop);
  EXPECT_FALSE(scene.camera.from_model.has_value());  // a turntable is always auto-framed
  const model::Model& model = *scene.models.at(file);
  const model::ModelAnimation& spin = model.animations[scene.objects[0].animation->index];
  EXPECT_EQ(spin.name, "spin");
  const anim::Timeline tl = timeline(scene);
  ASSERT_EQ(tl.frame_count, 16);
  for (int i = 0; i < tl.frame_count; ++i) {
    SCOPED_TRACE("frame " + std::to_string(i));
    const ScenePoses poses = poses_at(scene, anim::frame_time(tl, i));
    ASSERT_TRUE(poses.animation_t_s[0].has_value());
    // The triangle's corners where the animation has moved them at this frame.
    const std::vector<Eigen::Affine3d> parts = model::part_transforms(model, model::model_from_nodes(model, &spin, *poses.animation_t_s[0]));
    Eigen::AlignedBox3d now;
    for (std::size_t p = 0; p < model.parts.size(); ++p)
      for (const Eigen::Vector3f& v : model.parts[p].mesh->positions) now.extend(parts[p] * v.cast<double>());
    EXPECT_LE(expect_box_in_view(scene, poses, now, scene.render.width, scene.render.height), 1.0);
  }
}

TEST(ModelScene, FramingPreconditions) {
  const Eigen::AlignedBox3d box(Eigen::Vector3d(-1, -1, -1), Eigen::Vector3d(1, 1, 1));
  camera::Intrinsics k = camera::intrinsics_from_fov_y(1.0, 64, 64);
  expect_precondition_error([&] { (void)frame_bounds(box, k, 64, 64, {}, 0); }, "frame_bounds",
                            "for 64x64, 0 orbit frames");
  k.cx = 70.0;  // principal point right of the image
  expect_precondition_error([&] { (void)frame_bounds(box, k, 64, 64, {}); }, "frame_bounds",
                            "cx 70 cy 31.5 for 64x64");
  const Scene scene = scene_from_model(fs::path(quatcam::test::kTestDataDir) / "gltf" / "animated_rotations.gltf", {});
  const model::Model& model = *scene.models.begin()->second;
  expect_precondition_error([&] { (void)animated_bounds(model, &model.animations[0], 0); },
                            "animated_bounds", "samples 0; expected >= 1");
  EXPECT_EQ(animated_bounds(model, nullptr).min(), model.bounds.min());
}

TEST(ModelScene, ModelFileErrorsNameTheFile) {
  test::expect_input_error([] { scene_from_model("no/such/model.glb", {}); }, 0, 0, "", "no/such/model.glb");
  ModelSceneOptions options;
  options.animation = "walk";
  test::expect_input_error([&] { scene_from_model(bunny(), options); }, 0, 0,
                           "--animation 'walk': the model has no animation of that name; its animations: none",
                           bunny().string());
  options = {};
  options.camera = "main";
  test::expect_input_error([&] { scene_from_model(bunny(), options); }, 0, 0,
                           "--camera 'main': the model has no camera of that name; its cameras: none",
                           bunny().string());
  options.turntable_frames = 8;
  test::expect_input_error([&] { scene_from_model(bunny(), options); }, 0, 0,
                           "--camera and --turntable both place the camera", bunny().string());
}

// F3D's camera options: the camera sits where it is put and looks at the target with the up
// given; a target alone moves the auto-framed camera with it; the box's corners lie between the
// near and far planes.
TEST(ModelScene, APlacedCameraLooksAtTheTargetFromThePosition) {
  ModelSceneOptions options;
  options.camera_position = Eigen::Vector3d(3.0, 2.0, 4.0);
  options.camera_target = Eigen::Vector3d(0.0, 0.5, 0.0);
  const Scene scene = scene_from_model(bunny(), options);
  const math::Pose& pose = scene.camera.world_from_camera;
  constexpr double kTol = 1e-12;
  EXPECT_NEAR((pose.translation - *options.camera_position).norm(), 0.0, kTol);
  test::expect_same_rotation(pose.rotation, math::look_at(*options.camera_position, *options.camera_target, Eigen::Vector3d::UnitY()), kTol);
  EXPECT_EQ(*scene.camera.fov_y_deg, kDefaultFovYDeg);
  const model::Model& model = *scene.models.at(bunny());
  for (int c = 0; c < 8; ++c) {
    const Eigen::Vector3d corner = model.bounds.corner(static_cast<Eigen::AlignedBox3d::CornerType>(c));
    const double depth = -(pose.inverse() * corner).z();
    EXPECT_GT(depth, scene.camera.near_m) << "corner " << c;
    EXPECT_LT(depth, scene.camera.far_m) << "corner " << c;
  }

  // The target alone: the auto-framed camera moved by target - centre, still looking at it.
  ModelSceneOptions target_only;
  target_only.camera_target = model.bounds.center() + Eigen::Vector3d(0.25, 0.0, 0.0);
  target_only.fov_y_deg = 30.0;
  const Scene moved = scene_from_model(bunny(), target_only);
  ModelSceneOptions fov_only;
  fov_only.fov_y_deg = 30.0;
  const Scene framed = scene_from_model(bunny(), fov_only);
  EXPECT_EQ(*framed.camera.fov_y_deg, 30.0);
  EXPECT_NEAR((moved.camera.world_from_camera.translation - framed.camera.world_from_camera.translation -
               Eigen::Vector3d(0.25, 0.0, 0.0)).norm(), 0.0, kTol);
  test::expect_same_rotation(moved.camera.world_from_camera.rotation, framed.camera.world_from_camera.rotation, 1e-9);

  // --up turns the camera about its view axis: the image's up is +X made perpendicular to the view.
  options.camera_up = Eigen::Vector3d(1.0, 0.0, 0.0);
  const Scene rolled = scene_from_model(bunny(), options);
  const Eigen::Vector3d image_up = rolled.camera.world_from_camera.rotation * Eigen::Vector3d::UnitY();
  const Eigen::Vector3d view = (*options.camera_target - *options.camera_position).normalized();
  const Eigen::Vector3d expected_up = (Eigen::Vector3d::UnitX() - Eigen::Vector3d::UnitX().dot(view) * view).normalized();
  EXPECT_NEAR((image_up - expected_up).norm(), 0.0, kTol) << image_up.transpose();
}

TEST(ModelScene, APlacedCameraRefusesWhatPlacesNoCamera) {
  ModelSceneOptions options;
  options.camera_position = Eigen::Vector3d(1.0, 1.0, 1.0);
  options.camera_target = Eigen::Vector3d(1.0, 1.0, 1.0);
  test::expect_input_error([&] { scene_from_model(bunny(), options); }, 0, 0,
                           "place no camera: the target must differ from the position", bunny().string());
  options.camera_target = Eigen::Vector3d(1.0, 5.0, 1.0);  // straight up: up along the view
  test::expect_input_error([&] { scene_from_model(bunny(), options); }, 0, 0, "up must not point along the view",
                           bunny().string());
  options.camera_target.reset();
  options.turntable_frames = 8;
  test::expect_input_error([&] { scene_from_model(bunny(), options); }, 0, 0,
                           "--turntable and --camera-position/--camera-target/--up all place the camera", "");
  options.turntable_frames.reset();
  options.camera = "main";
  test::expect_input_error([&] { scene_from_model(bunny(), options); }, 0, 0,
                           "--camera and --camera-position/--camera-target/--up all place the camera", "");
  for (const double fov : {0.0, 180.0, -5.0, std::nan("")}) {
    ModelSceneOptions bad_fov;
    bad_fov.fov_y_deg = fov;
    test::expect_input_error([&] { scene_from_model(bunny(), bad_fov); }, 0, 0, "is outside (0, 180) degrees", "");
  }
}

TEST(ModelScene, SceneFilesAreToldFromModelsByExtension) {
  for (const char* scene : {"a.yaml", "dir/B.YML", "c.json", "d.Json"}) EXPECT_TRUE(is_scene_file(scene)) << scene;
  for (const char* model : {"m.gltf", "m.glb", "m.obj", "m.fbx", "m.dae", "m", "m.yaml.glb"})
    EXPECT_FALSE(is_scene_file(model)) << model;
}

}  // namespace
}  // namespace quatcam::scene
