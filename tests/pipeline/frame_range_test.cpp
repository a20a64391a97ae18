// The frames a run produces (--frames), and the one pose pass whose poses are drawn and
// recorded (scene::frame_poses feeding scene::pose_sequence).

#include "pipeline/frame_range.h"

#include <gtest/gtest.h>

#include "pipeline/pipeline_test_support.h"
#include "scene/pose_sequence.h"
#include "scene/scene.h"

namespace quatcam::pipeline {
namespace {

using testing_support::expect_input_error;

TEST(SelectedFrames, WithoutFramesIsTheWholeTimeline) {
  const anim::FrameRange range = selected_frames(std::nullopt, 24);
  EXPECT_EQ(range.begin, 0);
  EXPECT_EQ(range.end, 24);
}

TEST(SelectedFrames, ParsesEveryForm) {
  const auto expect_range = [](const char* text, int begin, int end) {
    const anim::FrameRange range = selected_frames(std::string(text), 24);
    EXPECT_EQ(range.begin, begin) << text;
    EXPECT_EQ(range.end, end) << text;
  };
  expect_range("2:5", 2, 5);
  expect_range("20:", 20, 24);
  expect_range(":3", 0, 3);
  expect_range("7", 7, 8);
}

TEST(SelectedFrames, RangeOutsideTheTimelineNamesTheTextAndTheFrames) {
  expect_input_error([] { (void)selected_frames(std::string("5:30"), 24); }, {},
                     "--frames '5:30' is outside the scene's frames 0:24 (or empty); expected 0 <= A < B <= 24");
  expect_input_error([] { (void)selected_frames(std::string("3:3"), 24); }, {},
                     "--frames '3:3' is outside the scene's frames 0:24 (or empty); expected 0 <= A < B <= 24");
}

TEST(SelectedFrames, TextThatIsNoRangeSaysWhatIsExpected) {
  expect_input_error([] { (void)selected_frames(std::string("a:b"), 24); }, {},
                     "--frames 'a:b' is not a frame range; expected A:B (end exclusive), A:, :B or A");
}

const char* const kMovingScene = R"(
render: {fps: 4, duration: 2}
camera:
  keyframes:
    - {t: 0, position: [0, 1, 5]}
    - {t: 2, position: [4, 1, 1]}
objects:
  - name: box
    primitive: cube
    keyframes:
      - {t: 0, position: [0, 0, 0]}
      - {t: 2, position: [0, 2, 0]}
)";

TEST(PosePass, FramePosesAreThePosesAtEachFramesTime) {
  const scene::Scene scene = scene::parse_scene(kMovingScene, "scene.yaml");
  const anim::Timeline timeline = scene::timeline(scene);
  const anim::FrameRange range = selected_frames(std::string("2:6"), timeline.frame_count);
  const std::vector<scene::ScenePoses> poses = scene::frame_poses(scene, timeline, range);
  ASSERT_EQ(poses.size(), 4u);
  for (int frame = range.begin; frame < range.end; ++frame) {
    const scene::ScenePoses& at = poses[static_cast<std::size_t>(frame - range.begin)];
    const scene::ScenePoses expected = scene::poses_at(scene, anim::frame_time(timeline, frame));
    // The one function of time, bit for bit.
    EXPECT_EQ(at.t_s, expected.t_s);
    EXPECT_EQ(at.world_from_camera.translation, expected.world_from_camera.translation);
    EXPECT_EQ(at.world_from_camera.rotation.coeffs(), expected.world_from_camera.rotation.coeffs());
    EXPECT_EQ(at.world_from_object.at(0).translation, expected.world_from_object.at(0).translation);
  }
}

TEST(PosePass, RecordFromThePosesEqualsTheRecordComputedAlone) {
  const scene::Scene scene = scene::parse_scene(kMovingScene, "scene.yaml");
  const anim::Timeline timeline = scene::timeline(scene);
  const anim::FrameRange range{1, 5};
  const poses::PoseSequence alone = scene::pose_sequence(scene, timeline, range, 64, 48);
  const poses::PoseSequence from_poses =
      scene::pose_sequence(scene, timeline, range, scene::frame_poses(scene, timeline, range), 64, 48);
  EXPECT_EQ(poses::to_quatcam_json(from_poses), poses::to_quatcam_json(alone));
  ASSERT_EQ(from_poses.frames.size(), 4u);
  EXPECT_EQ(from_poses.frames.front().frame, 1);
  EXPECT_EQ(from_poses.frames.front().file, "frame_0001.png");
}

TEST(PosePass, PosesOfAnotherLengthAreAPreconditionError) {
  const scene::Scene scene = scene::parse_scene(kMovingScene, "scene.yaml");
  const anim::Timeline timeline = scene::timeline(scene);
  const std::vector<scene::ScenePoses> two = scene::frame_poses(scene, timeline, {0, 2});
  try {
    (void)scene::pose_sequence(scene, timeline, {0, 3}, two, 64, 48);
    ADD_FAILURE() << "expected PreconditionError";
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find("2 frame poses for the frames 0:3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace quatcam::pipeline
