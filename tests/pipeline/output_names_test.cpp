// `render -o`: a folder or a Blender / ffmpeg file name pattern, and --start-number.

#include "pipeline/output_names.h"

#include <gtest/gtest.h>

#include "pipeline/pipeline_test_support.h"

namespace quatcam::pipeline {
namespace {

using testing_support::expect_input_error;

TEST(OutputNames, AFolderGivesFrameNamesWithAtLeastFourDigits) {
  const OutputNames names = parse_output_names("out/run");
  EXPECT_FALSE(names.pattern);
  EXPECT_EQ(names.folder, "out/run");
  EXPECT_EQ(output_file_name(names, 7, 24), "frame_0007.png");
  EXPECT_EQ(output_file_name(names, 12345, 20000), "frame_12345.png");
}

TEST(OutputNames, BlenderHashesArePaddedToTheirCount) {
  const OutputNames names = parse_output_names("out/shot_###.png");
  EXPECT_TRUE(names.pattern);
  EXPECT_EQ(names.folder, "out");
  EXPECT_EQ(output_file_name(names, 7, 24), "shot_007.png");
  EXPECT_EQ(output_file_name(names, 1234, 2000), "shot_1234.png");  // wider, never cut
  EXPECT_EQ(output_file_name(parse_output_names("#.png"), 3, 24), "3.png");
  EXPECT_EQ(parse_output_names("#.png").folder, ".");
}

TEST(OutputNames, FfmpegConversionsAndPercentSigns) {
  EXPECT_EQ(output_file_name(parse_output_names("o/f_%04d.png"), 11, 24), "f_0011.png");
  EXPECT_EQ(output_file_name(parse_output_names("o/f_%d.png"), 11, 24), "f_11.png");
  EXPECT_EQ(output_file_name(parse_output_names("o/100%%_%02d.PNG"), 3, 24), "100%_03.PNG");
  // The folder part is literal: '#' and '%' there are no pattern.
  const OutputNames names = parse_output_names("take#2 50%/f_##.png");
  EXPECT_EQ(names.folder, "take#2 50%");
  EXPECT_EQ(output_file_name(names, 5, 24), "f_05.png");
}

TEST(OutputNames, StartNumberOffsetsTheNumberInTheName) {
  EXPECT_EQ(output_file_name(parse_output_names("o/f_####.png", 1), 0, 24), "f_0001.png");
  EXPECT_EQ(output_file_name(parse_output_names("o", 1), 9, 10), "frame_0010.png");
  EXPECT_EQ(output_file_name(parse_output_names("o", 100), 9999, 10000), "frame_10099.png");
}

TEST(OutputNames, ANameWithoutANumberIsTheFileOfAOneFrameJob) {
  const OutputNames names = parse_output_names("out/still.png", 5);
  EXPECT_TRUE(names.single_file);
  EXPECT_EQ(names.folder, "out");
  EXPECT_EQ(output_file_name(names, 0, 1), "still.png");
  EXPECT_EQ(output_file_name(parse_output_names("Shot.PNG"), 3, 10), "Shot.PNG");
  check_frame_count(names, "out/still.png", 1);  // no throw
  EXPECT_FALSE(parse_output_names("out/f_####.png").single_file);
  EXPECT_FALSE(parse_output_names("out").single_file);
}

TEST(OutputNames, BadPatternsSayWhatIsExpected) {
  const std::string expected =
      "; expected a folder, or a file name pattern such as frame_####.png (Blender) or frame_%04d.png (ffmpeg)";
  expect_input_error([] { check_frame_count(parse_output_names("out/still.png"), "out/still.png", 24); }, {},
                     "-o 'out/still.png' names one file, but the job renders 24 frames: a name needs a place for "
                     "the frame number ('#' or %d)" +
                         expected);
  expect_input_error([] { (void)parse_output_names("out/f_####.jpg"); }, {},
                     "-o 'out/f_####.jpg' is a file name pattern (it holds '#' or '%') that does not end in .png" +
                         expected);
  expect_input_error([] { (void)parse_output_names("out/f_##_##.png"); }, {},
                     "-o 'out/f_##_##.png' holds two frame numbers" + expected);
  expect_input_error([] { (void)parse_output_names("out/f_%d_##.png"); }, {},
                     "-o 'out/f_%d_##.png' holds two frame numbers" + expected);
  expect_input_error([] { (void)parse_output_names("out/f_%s.png"); }, {},
                     "-o 'out/f_%s.png' holds '%' at character 3 that is not %d, %0Nd (N 1…9) or %%" + expected);
}

TEST(OutputNames, EmptyOutputAndStartNumberOutOfRange) {
  expect_input_error([] { (void)parse_output_names(""); }, {},
                     "output (-o) is empty; expected a folder or a file name pattern");
  expect_input_error([] { (void)parse_output_names("o", -1); }, {}, "--start-number -1 is outside 0…10000000");
}

}  // namespace
}  // namespace quatcam::pipeline
