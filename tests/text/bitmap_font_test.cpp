#include "support/expect_error.h"
#include "text/bitmap_font.h"

#include <gtest/gtest.h>

#include "base/error.h"
#include "image/image.h"

namespace quatcam::text {
namespace {

using quatcam::test::expect_precondition_error;

image::Rgb pixel(const image::Image& image, int x, int y) {
  const std::uint8_t* p = image.row(y) + x * 3;
  return {p[0], p[1], p[2]};
}

// Which pixels of `image` are `colour`, as rows of '#' and '.', for comparing with a glyph.
std::string lit(const image::Image& image, const image::Rgb& colour) {
  std::string out;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) out += pixel(image, x, y) == colour ? '#' : '.';
    out += '\n';
  }
  return out;
}

constexpr image::Rgb kWhite = {255, 255, 255};

TEST(Caption, TextWidthCountsAdvancesWithoutTheLastBlankColumn) {
  EXPECT_EQ(text_width("", 1), 0);
  EXPECT_EQ(text_width("A", 1), 5);
  EXPECT_EQ(text_width("AB", 1), 11);
  EXPECT_EQ(text_width("AB", 2), 22);
}

TEST(Caption, DrawTextLightsTheGlyphPixelsOnly) {
  image::Image image(7, 8, 3);
  draw_text(image, 1, 0, "1", 1, kWhite);
  EXPECT_EQ(lit(image, kWhite),
            "...#...\n"
            "..##...\n"
            "...#...\n"
            "...#...\n"
            "...#...\n"
            "...#...\n"
            "..###..\n"
            ".......\n");
}

TEST(Caption, DrawTextScalesClipsAndFoldsCase) {
  image::Image image(4, 3, 3);
  // Row 3 of '-' (all five columns) at scale 2 covers y = -5 + 6, 7 and x = -4 .. 5.
  draw_text(image, -4, -5, "-", 2, kWhite);
  EXPECT_EQ(lit(image, kWhite), "....\n####\n####\n");
  image::Image lower(11, 7, 3);
  image::Image upper(11, 7, 3);
  draw_text(lower, 0, 0, "dx", 1, kWhite);
  draw_text(upper, 0, 0, "DX", 1, kWhite);
  EXPECT_EQ(lower, upper);
  image::Image unknown(5, 7, 3);
  image::Image question(5, 7, 3);
  draw_text(unknown, 0, 0, "~", 1, kWhite);
  draw_text(question, 0, 0, "?", 1, kWhite);
  EXPECT_EQ(unknown, question);
}

TEST(Caption, DrawTextRefusesNonRgbAndBadScale) {
  image::Image grey(4, 4, 1);
  expect_precondition_error([&] { (void)draw_text(grey, 0, 0, "A", 1, kWhite); }, "draw_text",
                            "image 4x4x1 must be non-empty RGB");
  image::Image rgb(4, 4, 3);
  expect_precondition_error([&] { (void)draw_text(rgb, 0, 0, "A", 0, kWhite); }, "draw_text",
                            "scale 0 must be >= 1");
}

TEST(Caption, WithCaptionAddsAStripBelowAndWidensForText) {
  image::Image image(12, 10, 3);
  std::fill(image.pixels.begin(), image.pixels.end(), std::uint8_t{90});
  const image::Image out = with_caption(image, {"A", "ABC"});
  EXPECT_EQ(out.width, std::max(12, text_width("ABC", 1) + 2 * kCaptionMargin));  // 25
  EXPECT_EQ(out.height, 10 + 2 * kCaptionMargin + 2 * kLineAdvance - 2);          // 34
  EXPECT_EQ(pixel(out, 11, 9), (image::Rgb{90, 90, 90}));
  EXPECT_EQ(pixel(out, 12, 0), kCaptionBackground);   // widened
  EXPECT_EQ(pixel(out, 0, 10), kCaptionBackground);   // strip
  // 'A' of line 2 starts at (margin, 10 + margin + 9): its top row is ".###.".
  EXPECT_EQ(pixel(out, kCaptionMargin + 1, 10 + kCaptionMargin + kLineAdvance), kCaptionText);
  EXPECT_EQ(pixel(out, kCaptionMargin, 10 + kCaptionMargin + kLineAdvance), kCaptionBackground);
  EXPECT_EQ(with_caption(image, {}), image);
  EXPECT_EQ(caption_scale(639), 1);
  EXPECT_EQ(caption_scale(640), 2);
}

}  // namespace
}  // namespace quatcam::text
