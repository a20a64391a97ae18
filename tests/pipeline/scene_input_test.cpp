// What render and poses read: the prepared scene (overrides, --background, model-only options)
// and the pose sequence `poses` writes, whose intrinsics are those of the frames render writes.

#include "pipeline/scene_input.h"

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>
#include <numbers>
#include <fstream>

#include "camera/camera.h"
#include "image/color.h"
#include "pipeline/pipeline_test_support.h"
#include "test_paths.h"

namespace quatcam::pipeline {
namespace {

using testing_support::expect_input_error;
namespace fs = std::filesystem;

/// A scene file in a fresh folder of the test's own.
fs::path write_scene(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("quatcam_scene_input_" + name);
  fs::create_directories(dir);
  const fs::path file = dir / "scene.yaml";
  std::ofstream(file) << text;
  return file;
}

TEST(BackgroundOption, TakesHexTripletsAndTransparent) {
  EXPECT_FALSE(parse_background_option("transparent").has_value());
  const Eigen::Vector3f red = *parse_background_option("#ff0000");
  EXPECT_EQ(red, Eigen::Vector3f(1.0f, 0.0f, 0.0f));
  const Eigen::Vector3f grey = *parse_background_option("0.5,0.5,0.5");
  EXPECT_FLOAT_EQ(grey.x(), image::srgb_to_linear(0.5f));  // sRGB in, linear out
  EXPECT_EQ(*parse_background_option("#FFFFFF"), Eigen::Vector3f(1.0f, 1.0f, 1.0f));
  for (const char* bad : {"", "red", "#ff00", "#ff00zz", "1,0", "1,0,0,", "1,0,2", "0.5,x,0", ",1,1", "nan,0,0"}) {
    SCOPED_TRACE(bad);
    expect_input_error([&] { (void)parse_background_option(bad); }, {},
                       fmt::format("--background '{}': expected '#rrggbb', 'r,g,b' (sRGB, each 0…1) "
                                   "or 'transparent'",
                                   bad));
  }
}

// Issue 18, defect 3: `poses` wrote a 64x48 camera for a scene whose frames are 200x150
// (render.dpi 300). Now both come from prepare_scene.
TEST(PrepareScene, PosesDescribeTheFramesAtTheirDpiAndScale) {
  const fs::path file = write_scene("dpi", "render: {width: 64, height: 48, dpi: 300}\ncamera: {position: [0, 0, 3]}\n");
  InputOptions options;
  options.input = file.string();
  const PreparedScene prepared = prepare_scene(options);
  EXPECT_EQ(prepared.out.size.width, 200);
  EXPECT_EQ(prepared.out.size.height, 150);
  const poses::PoseSequence poses = pose_sequence_of(prepare_scene(options), FrameSelection{});
  EXPECT_EQ(poses.width, 200);
  EXPECT_EQ(poses.height, 150);
  const camera::Intrinsics expected = camera::intrinsics_from_fov_y(45.0 * std::numbers::pi / 180.0, 200, 150);
  EXPECT_DOUBLE_EQ(poses.intrinsics.fx, expected.fx);
  EXPECT_DOUBLE_EQ(poses.intrinsics.cy, expected.cy);
  options.scale = 2;  // --scale replaces the dpi: 128 x 96
  EXPECT_EQ(pose_sequence_of(prepare_scene(options), FrameSelection{}).width, 128);
}

TEST(PrepareScene, AppliesTheBackgroundAndRefusesModelOptionsForAScene) {
  const fs::path file = write_scene("background", "camera: {position: [0, 0, 3]}\n");
  InputOptions options;
  options.input = file.string();
  options.background = "transparent";
  EXPECT_TRUE(prepare_scene(options).scene.render.transparent);
  options.background = "#000000";
  const PreparedScene black = prepare_scene(options);
  EXPECT_FALSE(black.scene.render.transparent);
  EXPECT_EQ(black.scene.render.background, Eigen::Vector3f::Zero());
  options.background.reset();
  options.camera_position = Eigen::Vector3d(1.0, 2.0, 3.0);
  expect_input_error([&] { (void)prepare_scene(options); }, {},
                     fmt::format("--camera-position applies to a model file; '{}' is a scene file (.yaml, "
                                 ".yml, .json), whose camera and motion are its own",
                                 file.string()));
}

TEST(PrepareScene, PlacesAModelsCameraAsAsked) {
  InputOptions options;
  options.input = (fs::path(quatcam::test::kGlmark2ModelsDir) / "bunny.obj").string();
  options.camera_position = Eigen::Vector3d(0.0, 0.0, 4.0);
  options.width = 80;
  options.height = 60;
  const poses::PoseSequence poses = pose_sequence_of(prepare_scene(options), FrameSelection{});
  ASSERT_EQ(poses.frames.size(), 1u);
  EXPECT_EQ(poses.frames[0].world_from_camera.translation, Eigen::Vector3d(0.0, 0.0, 4.0));
  EXPECT_EQ(poses.width, 80);
}

}  // namespace
}  // namespace quatcam::pipeline
