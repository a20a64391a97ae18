#include "support/expect_error.h"
#include "text/font.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <optional>

#include "base/error.h"
#include "image/image.h"
#include "support/scratch_dir.h"

namespace quatcam::text {
namespace {

using quatcam::test::expect_input_error;
using quatcam::test::expect_precondition_error;
using quatcam::test::kNoSourceLoc;

using ::testing::HasSubstr;

/// Ink bounding box: pixels whose red channel differs from the background's by more than
/// kInk (a fifth of the range: clear coverage, not anti-aliasing fringe).
constexpr int kInk = 50;
struct Box {
  int x0 = 1 << 30, y0 = 1 << 30, x1 = -1, y1 = -1;  // inclusive
  int count = 0;
  bool empty() const { return count == 0; }
};

Box ink_box(const image::Image& image, std::uint8_t background, int from_x = 0, int to_x = 1 << 30) {
  Box box;
  for (int y = 0; y < image.height; ++y) {
    for (int x = from_x; x < std::min(to_x, image.width); ++x) {
      const int v = image.row(y)[x * image.channels];
      if (std::abs(v - background) <= kInk) continue;
      box.x0 = std::min(box.x0, x);
      box.y0 = std::min(box.y0, y);
      box.x1 = std::max(box.x1, x);
      box.y1 = std::max(box.y1, y);
      ++box.count;
    }
  }
  return box;
}

image::Image filled(int width, int height, int channels, std::uint8_t value) {
  image::Image image(width, height, channels);
  std::fill(image.pixels.begin(), image.pixels.end(), value);
  return image;
}

TextStyle black(double size_px) {
  TextStyle style;
  style.size_px = size_px;
  style.color = {0, 0, 0};
  return style;
}

std::u32string u32(const char32_t* s) { return std::u32string(s); }

TEST(TextMarkup, PlainTextIsOneRun) {
  EXPECT_EQ(parse_markup("q = w + xi"), (std::vector<TextRun>{{u32(U"q = w + xi"), TextRun::Shift::none}}));
  EXPECT_TRUE(parse_markup("").empty());
}

TEST(TextMarkup, UnderscoreRunsOverLettersAndDigitsOrBraces) {
  const std::vector<TextRun> expected{{u32(U"v"), TextRun::Shift::none},
                                      {u32(U"rot"), TextRun::Shift::subscript}};
  EXPECT_EQ(parse_markup("v_rot"), expected);
  EXPECT_EQ(parse_markup("v_{rot}"), expected);
  EXPECT_EQ(parse_markup("θ_1 + θ_2"),
            (std::vector<TextRun>{{u32(U"θ"), TextRun::Shift::none},
                                  {u32(U"1"), TextRun::Shift::subscript},
                                  {u32(U" + θ"), TextRun::Shift::none},
                                  {u32(U"2"), TextRun::Shift::subscript}}));
  EXPECT_EQ(parse_markup("ω_xα×b"),  // a Greek letter continues the run, × ends it
            (std::vector<TextRun>{{u32(U"ω"), TextRun::Shift::none},
                                  {u32(U"xα"), TextRun::Shift::subscript},
                                  {u32(U"×b"), TextRun::Shift::none}}));
}

TEST(TextMarkup, CaretMakesSuperscriptsAndEscapesAreLiteral) {
  EXPECT_EQ(parse_markup("q^{-1}"), (std::vector<TextRun>{{u32(U"q"), TextRun::Shift::none},
                                                          {u32(U"-1"), TextRun::Shift::superscript}}));
  EXPECT_EQ(parse_markup(R"(a\_b \^ \{\} \\)"),
            (std::vector<TextRun>{{u32(U"a_b ^ {} \\"), TextRun::Shift::none}}));
  EXPECT_EQ(parse_markup(R"(x_{a\}b})"), (std::vector<TextRun>{{u32(U"x"), TextRun::Shift::none},
                                                               {u32(U"a}b"), TextRun::Shift::subscript}}));
}

TEST(TextMarkup, MalformedMarkupNamesTheByteAndTheFix) {
  const auto message = [](std::string_view text) {
    try {
      parse_markup(text);
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_THAT(message("v_"), HasSubstr("at byte 1: '_' must be followed by letters, digits or {...}"));
  EXPECT_THAT(message("q^-1"), HasSubstr("at byte 1: '^' must be followed"));
  EXPECT_THAT(message("v_ x"), HasSubstr("write \\_ for a literal '_'"));
  EXPECT_THAT(message("v_{rot"), HasSubstr("'_{' without a closing '}'"));
  EXPECT_THAT(message("v_{a_b}"), HasSubstr("at byte 4: '_' inside {...}"));
  EXPECT_THAT(message("a}b"), HasSubstr("at byte 1: a bare '}'"));
  EXPECT_THAT(message("a{"), HasSubstr("a bare '{'"));
  EXPECT_THAT(message(R"(a\q)"), HasSubstr("a backslash must be followed by one of"));
  EXPECT_THAT(message("a\xff"), HasSubstr("at byte 1: malformed UTF-8 (byte 0xff)"));
  EXPECT_THAT(message("a\xce"), HasSubstr("truncated sequence"));
  EXPECT_THAT(message("\xc0\x80"), HasSubstr("invalid code point"));  // overlong NUL
  EXPECT_THAT(message("\xed\xa0\x80"), HasSubstr("invalid code point U+D800"));  // surrogate
}

TEST(TextFont, MissingOrBrokenFontFileIsAnErrorNamingThePath) {
  try {
    Font font("/nonexistent/quatcam/NoSuchFont.ttf");
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot open font file '/nonexistent/quatcam/NoSuchFont.ttf': no such file"));
  }
  const std::filesystem::path not_a_font = image::scratch_dir() / "not_a_font.ttf";
  std::ofstream(not_a_font) << "this is text, not a font\n";
  try {
    Font font(not_a_font);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), HasSubstr("cannot load font file '" + not_a_font.string() + "': FreeType error"));
  }
}

TEST(TextFont, DejaVuHasTheMathCharactersAndLacksCjk) {
  const Font& font = default_font();
  for (char32_t c : std::u32string(U"θαβγψφωΩ×·°±∥⊥→′")) {
    EXPECT_TRUE(font.has_glyph(c)) << "U+" << std::hex << static_cast<std::uint32_t>(c);
  }
  EXPECT_FALSE(font.has_glyph(U'中'));
  try {
    measure_markup(font, "a中", 16.0);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("has no glyph for U+4E2D"));
  }
}

TEST(TextMeasure, BoxScalesWithSizeAndUsesTheFontsAscenderAndDescender) {
  const Font& font = default_font();
  const TextBox a = measure_markup(font, "Hxg", 20.0);
  const TextBox b = measure_markup(font, "Hxg", 40.0);
  constexpr double kAdvanceRounding = 1e-3;  // advances are 16.16 fixed point per glyph
  EXPECT_NEAR(b.width_px, 2.0 * a.width_px, kAdvanceRounding);
  EXPECT_GT(a.width_px, 20.0);  // three glyphs of about 0.6 em
  // DejaVu Sans: ascender 1901, descender -483 of 2048 units per em.
  EXPECT_NEAR(a.ascent_px, 20.0 * 1901.0 / 2048.0, 1e-9);
  EXPECT_NEAR(a.descent_px, 20.0 * 483.0 / 2048.0, 1e-9);
  // A subscript drops below the descender's depth: 0.2 em + 0.7 x 0.236 em = 0.365 em.
  const TextBox sub = measure_markup(font, "v_y", 20.0);
  EXPECT_NEAR(sub.descent_px, 20.0 * (kSubscriptDropEm + kScriptScale * 483.0 / 2048.0), 1e-9);
  expect_precondition_error([&] { (void)measure_markup(font, "x", 0.0); }, "measure_markup",
                            "size_px 0 must be positive");
}

TEST(TextDraw, GlyphPixelsLieInTheLayoutBoxAtTheOrigin) {
  const Font& font = default_font();
  image::Image image = filled(120, 60, 3, 255);
  const double x = 20.0, y = 40.0;
  draw_markup(image, font, "Hg", x, y, black(24.0));
  const TextBox layout = measure_markup(font, "Hg", 24.0);
  const Box ink = ink_box(image, 255);
  ASSERT_FALSE(ink.empty());
  constexpr int kFringe = 1;  // anti-aliased edge pixels and the half-pixel centre convention
  EXPECT_GE(ink.x0, x - kFringe);
  EXPECT_LE(ink.x1, x + layout.width_px + kFringe);
  EXPECT_GE(ink.y0, y - layout.ascent_px - kFringe);
  EXPECT_LE(ink.y1, y + layout.descent_px + kFringe);
  // H's cap height is 0.729 em above the baseline and g descends about 0.2 em below it.
  EXPECT_NEAR(ink.y0, y - 0.729 * 24.0, 1.5);
  EXPECT_GT(ink.y1, y + 3.0);
  // The text is dark where it is solid: the darkest pixel is black.
  EXPECT_EQ(*std::min_element(image.pixels.begin(), image.pixels.end()), 0);
}

TEST(TextDraw, OutlineSurroundsTheGlyphs) {
  const Font& font = default_font();
  TextStyle style = black(30.0);
  style.outline_px = 3.0;
  style.outline_color = {255, 255, 255};
  image::Image plain = filled(60, 50, 3, 128);
  draw_markup(plain, font, "I", 20.0, 40.0, black(30.0));
  image::Image outlined = filled(60, 50, 3, 128);
  draw_markup(outlined, font, "I", 20.0, 40.0, style);
  const Box stem = ink_box(plain, 128);
  ASSERT_FALSE(stem.empty());
  // The fill is the same; the outline is white, 3 pixels wide, on every side of the stem.
  const int mid = (stem.y0 + stem.y1) / 2;
  const auto red = [](const image::Image& image, int x, int y) { return int{image.row(y)[x * 3]}; };
  EXPECT_EQ(red(outlined, (stem.x0 + stem.x1) / 2, mid), 0);
  // Two pixels out from the last clearly inked pixel the fill's fringe is gone (one pixel out
  // it may still hold up to 40 % coverage, see kInk) and the outline is solid.
  const int centre_x = (stem.x0 + stem.x1) / 2;
  EXPECT_EQ(red(plain, stem.x0 - 2, mid), 128);
  EXPECT_GE(red(outlined, stem.x0 - 2, mid), 250);
  EXPECT_GE(red(outlined, stem.x1 + 2, mid), 250);
  EXPECT_GE(red(outlined, centre_x, stem.y0 - 2), 250);
  EXPECT_GE(red(outlined, centre_x, stem.y1 + 2), 250);
  EXPECT_GT(red(outlined, centre_x, stem.y0 - 1), red(plain, centre_x, stem.y0 - 1));
  // ... and stops after it: 5 pixels out, the background is untouched.
  EXPECT_EQ(red(outlined, stem.x0 - 5, mid), 128);
  EXPECT_EQ(red(outlined, stem.x1 + 5, mid), 128);
}

TEST(TextDraw, SubscriptIsLowerAndSmaller) {
  const Font& font = default_font();
  image::Image image = filled(120, 80, 3, 255);
  const double x = 10.0, y = 50.0, size = 40.0;
  draw_markup(image, font, "x_x", x, y, black(size));
  const int split = static_cast<int>(x + measure_markup(font, "x", size).width_px);
  const Box main = ink_box(image, 255, 0, split);
  const Box sub = ink_box(image, 255, split);
  ASSERT_FALSE(main.empty());
  ASSERT_FALSE(sub.empty());
  const double main_height = main.y1 - main.y0 + 1;
  const double sub_height = sub.y1 - sub.y0 + 1;
  EXPECT_NEAR(sub_height / main_height, kScriptScale, 0.1);  // whole pixels of a ~22 px glyph
  EXPECT_NEAR(sub.y1 - main.y1, kSubscriptDropEm * size, 1.5);  // both sit on their baselines
  // A superscript is raised instead.
  image::Image sup = filled(120, 80, 3, 255);
  draw_markup(sup, font, "x^x", x, y, black(size));
  const Box raised = ink_box(sup, 255, split);
  EXPECT_NEAR(main.y1 - raised.y1, kSuperscriptRiseEm * size, 1.5);
}

TEST(TextDraw, GreekLettersDrawDistinctGlyphs) {
  const Font& font = default_font();
  std::vector<image::Image> glyphs;
  for (const char* letter : {"θ", "α", "β", "γ", "ψ", "φ", "×", "·"}) {
    image::Image image = filled(40, 40, 3, 255);
    draw_markup(image, font, letter, 8.0, 30.0, black(24.0));
    EXPECT_FALSE(ink_box(image, 255).empty()) << letter;
    for (const image::Image& other : glyphs) EXPECT_NE(image, other) << letter;  // not one box for all
    glyphs.push_back(image);
  }
}

TEST(TextDraw, ClipsAtTheImageEdgesAndIgnoresFarOffText) {
  const Font& font = default_font();
  image::Image image = filled(30, 20, 3, 255);
  TextStyle style = black(24.0);
  style.outline_px = 2.0;
  draw_markup(image, font, "WWWW", -10.0, 22.0, style);  // past the left, right and bottom edges
  const Box ink = ink_box(image, 255);
  EXPECT_EQ(ink.x0, 0);
  EXPECT_EQ(ink.x1, 29);
  image::Image untouched = filled(30, 20, 3, 255);
  draw_markup(untouched, font, "far", 1e12, -1e12, style);
  draw_markup(untouched, font, "far", -500.0, 10.0, style);
  EXPECT_EQ(untouched, filled(30, 20, 3, 255));
}

TEST(TextDraw, CompositesOverWithStraightAlphaAndOpacity) {
  const Font& font = default_font();
  // RGB at opacity 0.5: a fully covered pixel is the mean of text and background.
  image::Image rgb = filled(60, 60, 3, 255);
  TextStyle half = black(48.0);
  half.opacity = 0.5;
  draw_markup(rgb, font, "I", 20.0, 50.0, half);
  EXPECT_EQ(*std::min_element(rgb.pixels.begin(), rgb.pixels.end()), 128);  // round(127.5)
  // RGBA over a transparent image: full coverage gives the text colour at alpha = opacity.
  image::Image rgba(60, 60, 4);
  TextStyle red = half;
  red.color = {200, 10, 20};
  draw_markup(rgba, font, "I", 20.0, 50.0, red);
  int max_alpha = 0;
  for (int y = 0; y < rgba.height; ++y) {
    for (int x = 0; x < rgba.width; ++x) {
      const std::uint8_t* p = rgba.row(y) + 4 * x;
      if (p[3] == 0) continue;
      max_alpha = std::max<int>(max_alpha, p[3]);
      EXPECT_EQ(p[0], 200);  // straight alpha: the colour does not fade with coverage
      EXPECT_EQ(p[1], 10);
      EXPECT_EQ(p[2], 20);
    }
  }
  EXPECT_EQ(max_alpha, 128);
  // Over an opaque RGBA pixel alpha stays 255.
  image::Image opaque = filled(60, 60, 4, 255);
  draw_markup(opaque, font, "I", 20.0, 50.0, red);
  for (std::size_t i = 3; i < opaque.pixels.size(); i += 4) ASSERT_EQ(opaque.pixels[i], 255);
}

TEST(TextDraw, RejectsOtherChannelCountsAndBadStyles) {
  const Font& font = default_font();
  image::Image grey(10, 10, 1);
  expect_precondition_error([&] { (void)draw_markup(grey, font, "a", 1, 8, black(8.0)); },
                            "draw_markup", "image has 1 channels; expected 3 or 4");
  image::Image rgb(10, 10, 3);
  TextStyle style = black(8.0);
  style.outline_px = -1.0;
  expect_precondition_error([&] { (void)draw_markup(rgb, font, "a", 1, 8, style); }, "draw_markup",
                            "outline_px -1 must be >= 0");
  style = black(8.0);
  style.opacity = 1.5;
  expect_precondition_error([&] { (void)draw_markup(rgb, font, "a", 1, 8, style); }, "draw_markup",
                            "opacity 1.5 within [0, 1]");
  expect_input_error([&] { (void)draw_markup(rgb, font, "a_", 1, 8, black(8.0)); }, kNoSourceLoc,
                     "text 'a_': at byte 1: '_' must be followed by letters, digits or {...}");
}

}  // namespace
}  // namespace quatcam::text
