// Which frames exist and when each is shown: t_i = start + i / fps (CONVENTIONS.md).

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>
#include <string>

#include "anim/timeline.h"
#include "base/error.h"

namespace quatcam::anim {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

template <typename F>
void expect_precondition_error(F&& f, const std::string& function, const std::string& detail) {
  try {
    f();
  } catch (const PreconditionError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("precondition of " + function + " failed"), std::string::npos) << what;
    EXPECT_NE(what.find(detail), std::string::npos) << what << " lacks " << detail;
    return;
  } catch (const std::exception& e) {
    ADD_FAILURE() << "expected quatcam::PreconditionError, got: " << e.what();
    return;
  }
  ADD_FAILURE() << "expected quatcam::PreconditionError, nothing was thrown";
}

TEST(Timeline, StaticSceneIsOneFrameAtStart) {
  const Timeline timeline = make_timeline(24.0, std::nullopt);
  EXPECT_EQ(timeline.frame_count, 1);
  EXPECT_EQ(timeline.fps, 24.0);
  EXPECT_EQ(timeline.start_s, 0.0);
  EXPECT_EQ(frame_time(timeline, 0), 0.0);
  EXPECT_EQ(frame_time(make_timeline(30.0, std::nullopt, 1.25), 0), 1.25);
}

TEST(Timeline, FiveSecondsAt24FpsIs120Frames) {
  const Timeline timeline = make_timeline(24.0, 5.0);
  EXPECT_EQ(timeline.frame_count, 120);
  EXPECT_EQ(frame_time(timeline, 0), 0.0);
  EXPECT_EQ(frame_time(timeline, 119), 119.0 / 24.0);  // 4.958 s, before the end at 5 s
  EXPECT_LT(frame_time(timeline, 119), 5.0);
}

TEST(Timeline, OneSecondAt30FpsIs30Frames) {
  const Timeline timeline = make_timeline(30.0, 1.0);
  EXPECT_EQ(timeline.frame_count, 30);
  EXPECT_EQ(frame_time(timeline, 29), 29.0 / 30.0);
}

TEST(Timeline, WholeFrameCountsDoNotGainAFrameFromRounding) {
  // duration * fps is a whole number in exact arithmetic but may round just above it in double.
  EXPECT_EQ(make_timeline(30.0, 0.1).frame_count, 3);
  EXPECT_EQ(make_timeline(60.0, 0.7).frame_count, 42);
  EXPECT_EQ(make_timeline(29.97, 10.01).frame_count, 300);  // 299.9997 rounds up to 300
  EXPECT_EQ(make_timeline(25.0, 2.0).frame_count, 50);
}

TEST(Timeline, FractionalDurationsRoundUp) {
  // The frames whose times fall before the end: ceil(duration * fps).
  EXPECT_EQ(make_timeline(24.0, 1.01).frame_count, 25);  // 24.24 frames: the 25th starts at 1.0 s
  EXPECT_EQ(make_timeline(30.0, 0.5).frame_count, 15);
  EXPECT_EQ(make_timeline(24.0, 0.01).frame_count, 1);  // shorter than one frame: still one
  EXPECT_EQ(make_timeline(10.0, 0.25).frame_count, 3);
  const Timeline timeline = make_timeline(24.0, 1.01);
  EXPECT_LT(frame_time(timeline, timeline.frame_count - 1), 1.01);
}

TEST(Timeline, FrameTimeIsStartPlusIndexOverFps) {
  const Timeline timeline = make_timeline(25.0, 4.0, 2.0);
  EXPECT_EQ(timeline.frame_count, 100);
  EXPECT_EQ(timeline.start_s, 2.0);
  for (int i = 0; i < timeline.frame_count; ++i) {
    EXPECT_EQ(frame_time(timeline, i), 2.0 + i / 25.0) << "frame " << i;
  }
  // Negative starts are allowed (a clip that begins before t = 0).
  EXPECT_EQ(frame_time(make_timeline(10.0, 1.0, -0.5), 5), 0.0);
}

TEST(Timeline, FrameTimesIncreaseByOneOverFps) {
  const Timeline timeline = make_timeline(24.0, 10.0);
  for (int i = 1; i < timeline.frame_count; ++i) {
    // Two divisions and one subtraction in double, each within half an ulp of ~10 s.
    EXPECT_NEAR(frame_time(timeline, i) - frame_time(timeline, i - 1), 1.0 / 24.0, 1e-14) << i;
  }
}

TEST(TimelinePrecondition, FpsMustBePositiveAndFinite) {
  for (const double fps : {0.0, -24.0, kNan, kInf, -kInf}) {
    SCOPED_TRACE(fps);
    expect_precondition_error([&] { (void)make_timeline(fps, 1.0); }, "make_timeline", "fps =");
    expect_precondition_error([&] { (void)make_timeline(fps, std::nullopt); }, "make_timeline", "fps =");
  }
}

TEST(TimelinePrecondition, DurationMustBePositiveAndFinite) {
  for (const double duration : {0.0, -1.0, kNan, kInf}) {
    SCOPED_TRACE(duration);
    expect_precondition_error([&] { (void)make_timeline(24.0, duration); }, "make_timeline", "duration =");
  }
}

TEST(TimelinePrecondition, MoreThanTenMillionFramesIsRefused) {
  expect_precondition_error([] { (void)make_timeline(120.0, 1e6); }, "make_timeline", "exceed 10 million");
  expect_precondition_error([] { (void)make_timeline(1e300, 1e300); }, "make_timeline", "exceed 10 million");
  // Ten million frames exactly are accepted, one more is not.
  EXPECT_EQ(make_timeline(100.0, 100'000.0).frame_count, 10'000'000);
  expect_precondition_error([] { (void)make_timeline(100.0, 100'000.01); }, "make_timeline",
                            "exceed 10 million");
}

TEST(TimelinePrecondition, FrameIndexMustBeInRange) {
  const Timeline timeline = make_timeline(24.0, 5.0);
  expect_precondition_error([&] { (void)frame_time(timeline, -1); }, "frame_time", "frame -1 outside [0, 120)");
  expect_precondition_error([&] { (void)frame_time(timeline, 120); }, "frame_time", "frame 120 outside [0, 120)");
  const Timeline still = make_timeline(24.0, std::nullopt);
  expect_precondition_error([&] { (void)frame_time(still, 1); }, "frame_time", "frame 1 outside [0, 1)");
}

}  // namespace
}  // namespace quatcam::anim
