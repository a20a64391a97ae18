#include "compare/report.h"

#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "base/error.h"
#include "compare/image_compare.h"
#include "image/downscale.h"
#include "image/image.h"
#include "image/png_io.h"
#include "support/expect_error.h"
#include "support/scratch_dir.h"
#include "test_paths.h"

namespace quatcam::compare {
namespace {

using quatcam::test::expect_input_error;
using quatcam::test::expect_precondition_error;

namespace fs = std::filesystem;

ReportEntry entry(std::string name, bool passed) {
  ReportEntry e;
  e.name = std::move(name);
  e.comparison.width = 4;
  e.comparison.height = 4;
  e.comparison.expected_width = 4;
  e.comparison.expected_height = 4;
  e.comparison.passed = passed;
  return e;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(Report, OrdersFailuresFirstThenPassesEachByName) {
  const std::vector<ReportEntry> ordered =
      report_order({entry("d.png", true), entry("c.png", false), entry("a.png", true),
                    entry("b.png", false)});
  ASSERT_EQ(ordered.size(), 4u);
  EXPECT_EQ(ordered[0].name, "b.png");
  EXPECT_EQ(ordered[1].name, "c.png");
  EXPECT_EQ(ordered[2].name, "a.png");
  EXPECT_EQ(ordered[3].name, "d.png");
}

TEST(Report, HtmlRowsFollowReportOrderWithTheirThumbnails) {
  Report report;
  report.entries = {entry("pass.png", true), entry("fail.png", false)};
  const std::string html = report_html(report);
  const auto fail_at = html.find("fail.png");
  const auto pass_at = html.find("pass.png");
  ASSERT_NE(fail_at, std::string::npos);
  ASSERT_NE(pass_at, std::string::npos);
  EXPECT_LT(fail_at, pass_at);
  // The failure is row 1, so its thumbnails are 0001-*, the pass's 0002-*.
  EXPECT_LT(fail_at, html.find("src=\"0001-expected.png\""));
  EXPECT_LT(html.find("src=\"0001-diff.png\""), pass_at);
  EXPECT_LT(pass_at, html.find("src=\"0002-actual.png\""));
  EXPECT_NE(html.find("<p class=\"summary\">2 compared, 1 failed, 1 passed; 0 only in actual, 0 "
                      "only in expected</p>"),
            std::string::npos)
      << html;
}

TEST(Report, EscapesEveryName) {
  EXPECT_EQ(html_escape("a<b&\"c\".png"), "a&lt;b&amp;&quot;c&quot;.png");
  EXPECT_EQ(html_escape("it's >"), "it&#39;s &gt;");
  Report report;
  report.title = "compare <x> against y";
  report.entries = {entry("a<b&\"c\".png", false)};
  report.only_in_actual = {"<script>.png"};
  report.only_in_expected = {"e&f.png"};
  const std::string html = report_html(report);
  EXPECT_NE(html.find("a&lt;b&amp;&quot;c&quot;.png"), std::string::npos);
  EXPECT_NE(html.find("&lt;script&gt;.png"), std::string::npos);
  EXPECT_NE(html.find("e&amp;f.png"), std::string::npos);
  EXPECT_NE(html.find("compare &lt;x&gt; against y"), std::string::npos);
  EXPECT_EQ(html.find("a<b"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("<x>"), std::string::npos);
  EXPECT_NE(html.find("1 only in actual, 1 only in expected"), std::string::npos);
}

TEST(Report, IsSelfContained) {
  Report report;
  report.entries = {entry("x.png", true)};
  const std::string html = report_html(report);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_NE(html.find("<style>"), std::string::npos);
  for (const char* outside : {"http:", "https:", "<script", "<link", "//"})
    EXPECT_EQ(html.find(outside), std::string::npos) << outside;
}

TEST(Report, ShowsEveryFigure) {
  ReportEntry e = entry("f.png", false);
  Comparison& c = e.comparison;
  c.max_delta = 3;
  c.mean_delta = 0.0625;
  c.differing_pixels = 1;
  c.differing_fraction = 1.0 / 16.0;
  c.threshold = 2;
  c.psnr = 55.4012;
  c.ssim = 0.987654;
  c.ignore_antialiasing = true;
  c.antialiased_pixels = 7;
  Report report;
  report.entries = {e};
  const std::string html = report_html(report);
  for (const char* figure :
       {"size: 4x4", "max delta: 3", "mean delta: 0.0625",
        "differing pixels: 1 of 16 (6.25%) beyond threshold 2", "PSNR: 55.40 dB",
        "SSIM: 0.987654", "anti-aliased pixels ignored: 7", "FAILED"})
    EXPECT_NE(html.find(figure), std::string::npos) << figure << "\n" << html;
}

TEST(Report, ShowsSixteenBitDeltasAndFractionalThresholds) {
  ReportEntry e = entry("f16.png", true);
  e.comparison.max_delta = 1.0 / 257.0;  // one 16-bit level
  e.comparison.threshold = 0.5;
  Report report;
  report.entries = {e};
  const std::string html = report_html(report);
  for (const char* figure : {"max delta: 0.003891051", "beyond threshold 0.5"})
    EXPECT_NE(html.find(figure), std::string::npos) << figure << "\n" << html;
}

TEST(Report, ShowsIdenticalAndSizeMismatch) {
  ReportEntry same = entry("same.png", true);  // psnr and ssim empty: identical, below 11x11
  ReportEntry sizes = entry("sizes.png", false);
  sizes.comparison.size_mismatch = true;
  sizes.comparison.expected_height = 5;
  Report report;
  report.entries = {same, sizes};
  const std::string html = report_html(report);
  EXPECT_NE(html.find("PSNR: inf (identical)"), std::string::npos);
  EXPECT_NE(html.find("SSIM: n/a"), std::string::npos);
  EXPECT_NE(html.find("size mismatch: actual 4x4, expected 4x5"), std::string::npos);
  EXPECT_NE(html.find("PASSED"), std::string::npos);
  EXPECT_EQ(html.find("anti-aliased"), std::string::npos);
}

TEST(Report, ThumbnailNamesCountFromOne) {
  EXPECT_EQ(thumbnail_name(0, Thumbnail::expected), "0001-expected.png");
  EXPECT_EQ(thumbnail_name(41, Thumbnail::actual), "0042-actual.png");
  EXPECT_EQ(thumbnail_name(12344, Thumbnail::difference), "12345-diff.png");
}

TEST(Downscale, AveragesBoxesByHand) {
  // 4x2 grey, factor 2 (max width 2): blocks {10, 20, 30, 41} -> 25.25 -> 25 and
  // {0, 1, 0, 1} -> 0.5 -> 1 (halves round up).
  image::Image grey(4, 2, 1);
  grey.pixels = {10, 20, 0, 1,  //
                 30, 41, 0, 1};
  const image::Image small = image::downscale_box(grey, 2);
  ASSERT_EQ(small.width, 2);
  ASSERT_EQ(small.height, 1);
  EXPECT_EQ(small.pixels, (std::vector<std::uint8_t>{25, 1}));
}

TEST(Downscale, ClipsTheLastBlockToTheImage) {
  // 3x3 RGB, factor 2: a 2x2 block, a 2x1 and a 1x2 block and the 1x1 corner.
  image::Image rgb(3, 3, 3);
  for (int y = 0; y < 3; ++y)
    for (int x = 0; x < 3; ++x)
      for (int c = 0; c < 3; ++c)
        rgb.row(y)[x * 3 + c] = static_cast<std::uint8_t>(10 * (3 * y + x) + c);
  const image::Image small = image::downscale_box(rgb, 2);
  ASSERT_EQ(small.width, 2);
  ASSERT_EQ(small.height, 2);
  // Values 10 * (3y + x) + c: block (0,0) mean of 0, 10, 30, 40 = 20; block (1,0) of 20, 50 = 35;
  // block (0,1) of 60, 70 = 65; block (1,1) = 80; plus c in each channel.
  const std::vector<std::uint8_t> expected = {20, 21, 22, 35, 36, 37,  //
                                              65, 66, 67, 80, 81, 82};
  EXPECT_EQ(small.pixels, expected);
}

TEST(Downscale, WeighsColourByAlpha) {
  // Grey+alpha 2x1: an opaque 200 beside a transparent 0. Colour stays 200 (the transparent
  // pixel's colour does not bleed in), alpha is the mean 127.5 -> 128.
  image::Image ga(2, 1, 2);
  ga.pixels = {200, 255, 0, 0};
  EXPECT_EQ(image::downscale_box(ga, 1).pixels, (std::vector<std::uint8_t>{200, 128}));
  // Fully transparent: the plain mean of the colours.
  ga.pixels = {200, 0, 100, 0};
  EXPECT_EQ(image::downscale_box(ga, 1).pixels, (std::vector<std::uint8_t>{150, 0}));
}

TEST(Downscale, FitsTheWidthAndKeepsTheAspect) {
  for (const auto& [width, height] : {std::pair{1000, 500}, std::pair{640, 480},
                                      std::pair{257, 100}, std::pair{256, 3}, std::pair{5, 900}}) {
    const image::Image small = image::downscale_box(image::Image(width, height, 3), kThumbnailMaxWidth);
    const int f = image::downscale_factor(width, kThumbnailMaxWidth);
    EXPECT_LE(small.width, kThumbnailMaxWidth) << width;
    EXPECT_EQ(small.width, (width + f - 1) / f) << width;
    EXPECT_EQ(small.height, (height + f - 1) / f) << width;
  }
  EXPECT_EQ(image::downscale_box(image::Image(1000, 500, 3), 256).width, 250);  // f = 4
  EXPECT_EQ(image::downscale_box(image::Image(1000, 500, 3), 256).height, 125);
  image::Image small(3, 2, 1);
  small.pixels = {1, 2, 3, 4, 5, 6};
  EXPECT_EQ(image::downscale_box(small, 256), small);  // narrow enough: unchanged
}

TEST(Downscale, RefusesBadArguments) {
  expect_precondition_error([&] { (void)image::downscale_box(image::Image(), 256); }, "downscale_box",
                            "image 0x0x0 is empty");
  expect_precondition_error([&] { (void)image::downscale_box(image::Image(4, 4, 3), 0); }, "downscale_box",
                            "max_width 0 must be at least 1");
  try {
    image::downscale_factor(10, 0);
    FAIL() << "no throw";
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find("max_width 0"), std::string::npos) << e.what();
  }
}

// A report of one row written into a scratch folder: two 600x300 images one pixel apart.
struct WrittenReport {
  image::Image actual, expected;
  Report report;
  fs::path out;  // the report folder
};

WrittenReport write_one_row_report(const std::string& name) {
  const fs::path dir = image::scratch_dir();
  WrittenReport r;
  r.expected = image::Image(600, 300, 3);
  r.actual = r.expected;
  r.actual.row(10)[30] = 90;
  image::write_png(dir / "expected.png", r.expected);
  image::write_png(dir / "actual.png", r.actual);
  r.out = dir / "report";
  fs::create_directories(r.out);
  ReportEntry e;
  e.name = name;
  e.actual = dir / "actual.png";
  e.expected = dir / "expected.png";
  e.comparison = compare(r.actual, r.expected, {});
  r.report.entries = {e};
  write_report(r.out, r.report);
  return r;
}

TEST(Report, WritesThumbnailsAndIndex) {
  const WrittenReport written = write_one_row_report("a<b&\"c\".png");
  const fs::path& out = written.out;
  const Report& report = written.report;
  for (const Thumbnail kind : {Thumbnail::expected, Thumbnail::actual, Thumbnail::difference}) {
    const image::Image thumb = image::read_png(out / thumbnail_name(0, kind));
    EXPECT_EQ(thumb.width, 200) << thumbnail_name(0, kind);  // f = ceil(600 / 256) = 3
    EXPECT_EQ(thumb.height, 100) << thumbnail_name(0, kind);
  }
  EXPECT_EQ(read_text(out / "index.html"), report_html(report));
  for (const auto& file : fs::directory_iterator(out))
    EXPECT_EQ(file.path().filename().string().find(".tmp"), std::string::npos) << file.path();
}

TEST(Report, EachThumbnailLinksToItsFullSizeImage) {
  Report report;
  report.entries = {entry("pass.png", true), entry("fail.png", false)};
  const std::string html = report_html(report);
  for (const std::size_t row : {std::size_t{0}, std::size_t{1}})
    for (const Thumbnail kind : {Thumbnail::expected, Thumbnail::actual, Thumbnail::difference}) {
      const std::string link = fmt::format("<a href=\"{}\"><img src=\"{}\"",
                                           full_size_name(row, kind), thumbnail_name(row, kind));
      EXPECT_NE(html.find(link), std::string::npos) << link << "\n" << html;
    }
  EXPECT_EQ(full_size_name(0, Thumbnail::expected), "0001-expected-full.png");
  EXPECT_EQ(full_size_name(41, Thumbnail::actual), "0042-actual-full.png");
  EXPECT_EQ(full_size_name(12344, Thumbnail::difference), "12345-diff-full.png");
}

TEST(Report, WritesFullSizeImagesBesideTheThumbnails) {
  const WrittenReport written = write_one_row_report("x.png");
  const fs::path& out = written.out;
  const ReportEntry& e = written.report.entries[0];
  // The compared files themselves, byte for byte, and the difference image at full size.
  EXPECT_EQ(read_text(out / full_size_name(0, Thumbnail::expected)), read_text(e.expected));
  EXPECT_EQ(read_text(out / full_size_name(0, Thumbnail::actual)), read_text(e.actual));
  const image::Image diff = image::read_png(out / full_size_name(0, Thumbnail::difference));
  EXPECT_EQ(diff.width, 600);
  EXPECT_EQ(diff.height, 300);
  EXPECT_EQ(diff.pixels, diff_image(written.actual, written.expected, 0).pixels);
}

TEST(Report, UnreadableImageThrowsInputErrorAndWritesNoIndex) {
  const fs::path dir = image::scratch_dir();
  ReportEntry e = entry("gone.png", false);
  e.actual = dir / "gone.png";
  e.expected = dir / "gone.png";
  Report report;
  report.entries = {e};
  expect_input_error([&] { (void)write_report(dir, report); },
                     SourceLoc{(dir / "gone.png").string()}, "cannot open PNG file: No such file");
  EXPECT_FALSE(fs::exists(dir / "index.html"));
}

}  // namespace
}  // namespace quatcam::compare
