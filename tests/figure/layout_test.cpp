// The figure layout: grid sizes, centring and caption placement.

#include "figure/layout.h"

#include <gtest/gtest.h>

#include "base/error.h"
#include "support/expect_error.h"

namespace quatcam::figure {
namespace {

using quatcam::test::expect_precondition_error;

TEST(FigureLayout, GridOfTwoColumnsWithCaptionsAndTitle) {
  FigureStyle style;
  style.columns = 2;
  style.gap_px = 20;
  style.caption_size_px = 20;
  style.title_size_px = 30;
  style.title = "T";
  const FigureLayout l = layout_figure(text::default_font(), {{300, 200}, {200, 100}, {300, 150}},
                                       {"one", "two", ""}, style);
  ASSERT_EQ(l.cells.size(), 3u);
  // columns: 300 (max of 300, 300) and 200; margins 20, gap 20
  EXPECT_EQ(l.width, 20 + 300 + 20 + 200 + 20);
  const int title_h = 48;   // ceil(1.6 * 30)
  const int caption_h = 36;  // ceil(0.5 * 20 + 1.3 * 20)
  EXPECT_EQ(l.cells[0].y, 20 + title_h);
  EXPECT_EQ(l.cells[0].height, 200 + caption_h);  // the row's tallest view plus its caption
  EXPECT_EQ(l.cells[2].y, l.cells[0].y + l.cells[0].height + 20);
  EXPECT_EQ(l.cells[2].height, 150);  // no caption in that row
  EXPECT_EQ(l.height, 20 + title_h + (200 + caption_h) + 20 + 150 + 20);
  // A narrower view is centred in its column; captions sit below their view.
  EXPECT_EQ(l.cells[1].x, 20 + 300 + 20);
  EXPECT_EQ(l.cells[1].view_x, l.cells[1].x);
  ASSERT_EQ(l.cells[0].caption_lines.size(), 1u);
  EXPECT_GT(l.cells[0].caption_baselines[0], l.cells[0].view_y + 200);
  EXPECT_LT(l.cells[0].caption_baselines[0], l.cells[0].y + l.cells[0].height);
  EXPECT_TRUE(l.cells[2].caption_lines.empty());
}

TEST(FigureLayout, LongCaptionsWrapToTheCellWidth) {
  const std::string caption = "a long caption that cannot possibly fit on one line of a narrow view";
  const std::vector<std::string> lines = wrap_text(text::default_font(), caption, 20, 160);
  ASSERT_GT(lines.size(), 2u);
  for (const std::string& line : lines) {
    EXPECT_LE(text::measure_markup(text::default_font(), line, 20).width_px, 160.0) << line;
  }
  FigureStyle style;
  style.columns = 1;
  const FigureLayout l = layout_figure(text::default_font(), {{160, 100}}, {caption}, style);
  EXPECT_EQ(l.cells[0].caption_lines, lines);
  EXPECT_GE(l.cells[0].height, 100 + static_cast<int>(lines.size()) * 26);
}

TEST(ComposeFigure, CopiesViewsOntoTheBackgroundAndDrawsCaptions) {
  image::Image red(40, 30, 3);
  for (std::size_t i = 0; i < red.pixels.size(); i += 3) red.pixels[i] = 255;
  FigureStyle style;
  style.columns = 1;
  style.gap_px = 16;
  const image::Image out = compose_figure(text::default_font(), {red}, {"Caption"}, style);
  const FigureLayout l = layout_figure(text::default_font(), {{40, 30}}, {"Caption"}, style);
  ASSERT_EQ(out.width, l.width);
  ASSERT_EQ(out.height, l.height);
  const auto px = [&](int x, int y) { return out.row(y)[x * 3 + 1]; };  // green channel
  EXPECT_EQ(px(l.cells[0].view_x + 5, l.cells[0].view_y + 5), 0);  // inside the red view
  EXPECT_EQ(out.row(2)[6], 255);                                   // background: white
  // Some caption pixel is dark.
  int darkest = 255;
  for (int y = l.cells[0].view_y + 30; y < out.height; ++y) {
    for (int x = 0; x < out.width; ++x) darkest = std::min<int>(darkest, out.row(y)[x * 3]);
  }
  EXPECT_LT(darkest, 100);
  expect_precondition_error([&] { (void)compose_figure(text::default_font(), {}, {}, style); },
                            "layout_figure", "0 views, 0 captions");
  expect_precondition_error([&] { (void)compose_figure(text::default_font(), {red}, {"a", "b"}, style); },
                            "layout_figure", "1 views, 2 captions");
}

}  // namespace
}  // namespace quatcam::figure
