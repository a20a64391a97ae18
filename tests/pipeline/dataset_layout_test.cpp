// The dataset layouts' file names and index files (the render job writes them; the CLI tests
// read whole datasets back with an independent reader). Depth and mask files are listed when a
// frame has them, before the renderer writes such files.

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "pipeline/dataset_layout.h"
#include "pipeline/pipeline_test_support.h"
#include "scene/pose_sequence.h"
#include "scene/scene.h"

namespace quatcam::pipeline {
namespace {

TEST(DatasetLayout, NamesEachKindOfFrameFileAsTheFormatDoes) {
  EXPECT_EQ(layout_file(Layout::euroc, "color", 1, 0.05, 20), "mav0/cam0/data/50000000.png");
  EXPECT_EQ(layout_file(Layout::euroc, "depth", 1, 0.05, 20), "mav0/depth0/data/50000000.png");
  EXPECT_EQ(layout_file(Layout::tum_rgbd, "color", 3, 0.15, 20), "rgb/0.150000.png");
  EXPECT_EQ(layout_file(Layout::tum_rgbd, "depth", 3, 0.15, 20), "depth/0.150000.png");
  EXPECT_EQ(layout_file(Layout::nerfstudio, "color", 7, 0.35, 20), "images/frame_0007.png");
  EXPECT_EQ(layout_file(Layout::nerfstudio, "mask", 7, 0.35, 20000), "masks/frame_00007.png");
  EXPECT_EQ(layout_file(Layout::nerfstudio, "depth", 7, 0.35, 20, ".exr"), "depth/frame_0007.exr");
  testing_support::expect_input_error([] { (void)layout_file(Layout::tum_rgbd, "normal", 0, 0.0, 1); }, SourceLoc{},
                                      "--layout tum-rgbd holds color and depth files, not normal");
  EXPECT_EQ(layout_file(Layout::bop, "color", 7, 0.35, 20), "000000/rgb/000007.png");
  EXPECT_EQ(layout_file(Layout::bop, "depth", 7, 0.35, 20, ".png", 0, 12), "000012/depth/000007.png");
  EXPECT_EQ(layout_ground_truth_file(Layout::bop, "normal.png", 7, 0.35, 20, 0, 12), "000012/rgb/000007.normal.png");
  EXPECT_EQ(layout_named("tum-rgbd"), Layout::tum_rgbd);
  EXPECT_EQ(layout_named("bop"), Layout::bop);
  EXPECT_FALSE(layout_named("kitti"));
}

/// Three frames of a camera moving along +x, the files of each as the layout names them, depth
/// for the first two only.
struct Fixture {
  scene::Scene scene = scene::parse_scene(
      "render: {width: 64, height: 48, fps: 10, duration: 0.3}\n"
      "camera:\n"
      "  interpolation: bspline\n"
      "  keyframes: [{t: -1, position: [-1, 0, 4]}, {t: 0, position: [0, 0, 4]}, {t: 1, position: [1, 0, 4]}]\n",
      "scene.yaml");
  poses::PoseSequence poses;
  LayoutInput input;
  explicit Fixture(Layout layout) {
    const anim::Timeline timeline = scene::timeline(scene);
    poses = scene::pose_sequence(scene, timeline, {0, 3}, 64, 48);
    poses.scene = "scene.yaml";  // as the render job records it
    for (poses::FrameRecord& f : poses.frames) {
      f.file = layout_file(layout, "color", f.frame, f.t_s, 3);
      FrameFiles files{{"color", f.file}};
      if (f.frame < 2) files["depth"] = layout_file(layout, "depth", f.frame, f.t_s, 3);
      input.files.push_back(files);
    }
    input.scene = &scene;
    input.poses = &poses;
  }
};

TEST(DatasetLayout, TumListsDepthMapsWhereWritten) {
  Fixture fx(Layout::tum_rgbd);
  const std::vector<LayoutFile> files = layout_index_files(Layout::tum_rgbd, fx.input);
  ASSERT_EQ(files.size(), 3u);
  EXPECT_EQ(files[0].path, "rgb.txt");
  EXPECT_EQ(files[1].path, "depth.txt");
  EXPECT_EQ(files[1].text,
            "# depth maps\n# file: 'scene.yaml'\n# timestamp filename\n"
            "0.000000 depth/0.000000.png\n0.100000 depth/0.100000.png\n");
  EXPECT_EQ(files[2].path, "groundtruth.txt");
  EXPECT_EQ(files[2].text, poses::to_tum(fx.poses));  // the one TUM writer
}

TEST(DatasetLayout, NerfstudioNamesDepthFilesPerFrame) {
  Fixture fx(Layout::nerfstudio);
  const std::vector<LayoutFile> files = layout_index_files(Layout::nerfstudio, fx.input);
  ASSERT_EQ(files.size(), 1u);
  const nlohmann::json meta = nlohmann::json::parse(files[0].text);
  EXPECT_EQ(meta["camera_model"], "OPENCV");
  EXPECT_EQ(meta["frames"][0]["depth_file_path"], "depth/frame_0000.png");
  EXPECT_EQ(meta["frames"][1]["file_path"], "images/frame_0001.png");
  EXPECT_FALSE(meta["frames"][2].contains("depth_file_path"));
}

TEST(DatasetLayout, EurocGroundTruthAtTheFramesWithoutAnImu) {
  Fixture fx(Layout::euroc);
  const std::vector<LayoutFile> files = layout_index_files(Layout::euroc, fx.input);
  ASSERT_EQ(files.size(), 4u);  // cam0 data.csv and sensor.yaml, depth0 data.csv, ground truth
  EXPECT_EQ(files[0].text, "#timestamp [ns],filename\n0,0.png\n100000000,100000000.png\n200000000,200000000.png\n");
  EXPECT_EQ(files[2].path, "mav0/depth0/data.csv");
  EXPECT_EQ(files[3].path, "mav0/state_groundtruth_estimate0/data.csv");
  // Frame 1 at t = 0.1: a uniform B-spline through collinear, evenly spaced keys moves at 1 m/s
  // along +x; identity orientation written w, x, y, z; no biases without an IMU.
  const std::string& truth = files[3].text;
  const std::size_t line = truth.find("\n100000000,");
  ASSERT_NE(line, std::string::npos) << truth;
  std::vector<double> fields;
  std::string rest = truth.substr(line + 1, truth.find('\n', line + 1) - line - 1);
  for (std::size_t comma; (comma = rest.find(',')) != std::string::npos; rest = rest.substr(comma + 1)) {
    fields.push_back(std::stod(rest.substr(0, comma)));
  }
  fields.push_back(std::stod(rest));
  const std::vector<double> expected{1e8, 0.1, 0, 4, 1, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0};
  ASSERT_EQ(fields.size(), expected.size());
  for (std::size_t i = 0; i < expected.size(); ++i) EXPECT_NEAR(fields[i], expected[i], 1e-12) << "column " << i;
}

TEST(DatasetLayout, RefusesFileListsThatDoNotMatchTheFrames) {
  Fixture fx(Layout::tum_rgbd);
  fx.input.files.pop_back();
  EXPECT_THROW((void)layout_index_files(Layout::tum_rgbd, fx.input), PreconditionError);
}

}  // namespace
}  // namespace quatcam::pipeline
