// The parts of a render run that need no GL: the progress line.

#include "pipeline/render_job.h"

#include <gtest/gtest.h>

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

}  // namespace
}  // namespace quatcam::pipeline
