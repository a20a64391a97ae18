// The parts of a render run that need no GL: the progress line, the line of an interrupted run.

#include "pipeline/render_job.h"

#include <gtest/gtest.h>
#include <signal.h>

#include "base/error.h"

namespace quatcam::pipeline {
namespace {

TEST(ProgressLine, CountsWithTheGlobalFrameNumberAndThisRunsShare) {
  // Frames 10:13: the second done, 1 s in: 2 frames/s, one frame left at 0.5 s a frame.
  EXPECT_EQ(progress_line(11, 2, 3, 1.0), "quatcam: frame 11 (2/3), 2.0 frames/s, 0.5 s left");
  EXPECT_EQ(progress_line(12, 3, 3, 1.5), "quatcam: frame 12 (3/3), 2.0 frames/s, done in 1.5 s");
  // No time measured yet (a coarse clock): no rate, no estimate, no division by zero.
  EXPECT_EQ(progress_line(0, 1, 4, 0.0), "quatcam: frame 0 (1/4), 0.0 frames/s, 0.0 s left");
}

TEST(ProgressLine, DoneOutsideOneToTotalIsAPreconditionError) {
  EXPECT_THROW((void)progress_line(0, 0, 3, 1.0), PreconditionError);
  EXPECT_THROW((void)progress_line(0, 4, 3, 1.0), PreconditionError);
}

TEST(InterruptionLine, SaysTheFramesDoneWhatPosesJsonListsAndHowToResume) {
  InterruptedRender run{SIGINT, 12, 120, 11, "out/poses.json", 12, std::nullopt};
  EXPECT_EQ(interruption_line(run),
            "interrupted by SIGINT after frame 11: 12 of 120 frames done, out/poses.json lists them; "
            "the same command with --no-overwrite renders the rest");
  // Frames of earlier runs (a --frames 100:120 run into the folder before), and a video.
  run = {SIGTERM, 1, 10, 40, "o/poses.json", 21, "v.mp4"};
  EXPECT_EQ(interruption_line(run),
            "interrupted by SIGTERM after frame 40: 1 of 10 frames done, o/poses.json lists them and 20 frames of "
            "earlier runs; v.mp4 not written; the same command with --no-overwrite renders the rest");
  run.frames_listed = 2;
  EXPECT_NE(interruption_line(run).find("lists them and 1 frame of earlier runs;"), std::string::npos);
  // Every frame done, stopped while ffmpeg finished the video: nothing left to render.
  run = {SIGINT, 4, 4, 3, "o/poses.json", 4, "v.gif"};
  EXPECT_EQ(interruption_line(run),
            "interrupted by SIGINT after frame 3: 4 of 4 frames done, o/poses.json lists them; v.gif not written");
  run = {SIGINT, 0, 4, 0, "o/poses.json", 0, std::nullopt};
  EXPECT_EQ(interruption_line(run), "interrupted by SIGINT before a frame was done: nothing written");
}

}  // namespace
}  // namespace quatcam::pipeline
