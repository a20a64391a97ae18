// The frames a run produces (--frames), and the one pose pass whose poses are drawn and
// recorded (scene::frame_poses feeding scene::pose_sequence).

#include "pipeline/frame_range.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <algorithm>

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
                     "--frames '5:30' is outside the scene's frames 0:24 (0 … 23); expected 0 <= A < B <= 24");
  expect_input_error([] { (void)selected_frames(std::string("-1:3"), 24); }, {},
                     "--frames '-1:3' is outside the scene's frames 0:24 (0 … 23); expected 0 <= A < B <= 24");
  expect_input_error([] { (void)selected_frames(std::string("1"), 1); }, {},
                     "--frames '1' is outside the scene's frames 0 (its only frame); expected 0 <= A < B <= 1");
}

TEST(SelectedFrames, EndBeforeStartSaysSo) {
  // Issue 18: "--frames 10:5 should say that the end is before the start" (it said "outside").
  expect_input_error([] { (void)selected_frames(std::string("10:5"), 24); }, {},
                     "--frames '10:5' ends before it starts: the end 5 is before the start 10; expected A:B with A < B "
                     "(end exclusive)");
  expect_input_error([] { (void)selected_frames(std::string("30:5"), 24); }, {},
                     "--frames '30:5' ends before it starts: the end 5 is before the start 30; expected A:B with A < B "
                     "(end exclusive)");
}

TEST(SelectedFrames, EmptyRangeSaysTheEndIsExclusive) {
  expect_input_error([] { (void)selected_frames(std::string("3:3"), 24); }, {},
                     "--frames '3:3' is empty: the end 3 is exclusive; expected A:B with A < B (3:4 is the frame 3 alone)");
}

TEST(SelectedFrames, TextThatIsNoRangeSaysWhatIsExpected) {
  expect_input_error([] { (void)selected_frames(std::string("a:b"), 24); }, {},
                     "--frames 'a:b' is not a frame range; expected A:B (end exclusive), A:, :B or A");
}

TEST(SelectedFrames, StartAndEndAreInclusiveAsInBlender) {
  const auto expect_range = [](std::optional<int> start, std::optional<int> end, int begin, int stop) {
    const anim::FrameRange range = selected_frames(FrameSelection{std::nullopt, start, end, std::nullopt}, 24);
    EXPECT_EQ(range.begin, begin);
    EXPECT_EQ(range.end, stop);
  };
  expect_range(2, 4, 2, 5);
  expect_range(7, 7, 7, 8);
  expect_range(20, std::nullopt, 20, 24);
  expect_range(std::nullopt, 3, 0, 4);
  expect_range(std::nullopt, std::nullopt, 0, 24);
  expect_range(0, 23, 0, 24);
}

TEST(SelectedFrames, StartAndEndOutOfOrderOrOutsideAreRefused) {
  expect_input_error([] { (void)selected_frames(FrameSelection{std::nullopt, 10, 5, std::nullopt}, 24); }, {},
                     "--end 5 is before --start 10; expected --start A --end B with A <= B (both inclusive)");
  expect_input_error([] { (void)selected_frames(FrameSelection{std::nullopt, std::nullopt, 24, std::nullopt}, 24); }, {},
                     "--end 24 is outside the scene's frames 0:24 (0 … 23); expected 0 <= end <= 23");
  expect_input_error([] { (void)selected_frames(FrameSelection{std::nullopt, -1, std::nullopt, std::nullopt}, 24); }, {},
                     "--start -1 is outside the scene's frames 0:24 (0 … 23); expected 0 <= start <= 23");
}

TEST(SelectedFrames, FramesWithStartOrEndIsRefused) {
  expect_input_error([] { (void)selected_frames(FrameSelection{std::string("0:2"), 1, std::nullopt, std::nullopt}, 24); }, {},
                     "--frames 0:2 and --start select the same thing; give --frames A:B (end exclusive) or --start A "
                     "--end B (both inclusive), not both");
  expect_input_error([] { (void)selected_frames(FrameSelection{std::string("0:2"), std::nullopt, 1, std::nullopt}, 24); }, {},
                     "--frames 0:2 and --end select the same thing; give --frames A:B (end exclusive) or --start A "
                     "--end B (both inclusive), not both");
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

TEST(ShardRange, TheShardsOfARangeAreContiguousBlocksThatCoverIt) {
  for (const anim::FrameRange range : {anim::FrameRange{0, 4}, anim::FrameRange{3, 10}, anim::FrameRange{0, 120}}) {
    const int length = range.end - range.begin;
    for (int n = 1; n <= std::min(length, 13); ++n) {
      int next = range.begin;
      for (int k = 0; k < n; ++k) {
        const anim::FrameRange shard = shard_range(fmt::format("{}/{}", k, n), range);
        EXPECT_EQ(shard.begin, next) << k << "/" << n;  // contiguous, in order, no gap or overlap
        EXPECT_GE(shard.end - shard.begin, length / n);  // as even as can be
        EXPECT_LE(shard.end - shard.begin, length / n + 1);
        next = shard.end;
      }
      EXPECT_EQ(next, range.end) << n << " shards";
    }
  }
  EXPECT_EQ(selected_frames(FrameSelection{std::string("2:6"), std::nullopt, std::nullopt, std::string("1/2")}, 10).begin, 4);
  EXPECT_EQ(poses_file_name(FrameSelection{std::nullopt, std::nullopt, std::nullopt, std::string("1/2")}),
            "poses.shard-1-of-2.json");
  EXPECT_EQ(poses_file_name(FrameSelection{}), "poses.json");
}

TEST(ShardRange, RefusesWhatIsNotKOfNAndMoreShardsThanFrames) {
  for (const char* text : {"2/2", "-1/2", "1", "a/2", "1/0", "1/2/3", "", "0/ 2"}) {
    expect_input_error([&] { (void)shard_range(text, {0, 4}); }, {},
                       fmt::format("--shard '{}' is not K/N; expected whole numbers with 0 <= K < N, e.g. --shard 0/4 "
                                   "for the first of 4 shards",
                                   text));
  }
  expect_input_error([] { (void)shard_range("0/5", {0, 4}); }, {},
                     "--shard 0/5: the 4 frames 0:4 make at most 4 shards; expected N <= 4");
}

}  // namespace
}  // namespace quatcam::pipeline
