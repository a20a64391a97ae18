#include "compare/image_compare.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <random>
#include <utility>

#include "base/error.h"
#include "image/image.h"
#include "image/png_io.h"
#include "support/expect_error.h"
#include "support/scratch_dir.h"
#include "test_paths.h"
#include "text/bitmap_font.h"

namespace quatcam::compare {
namespace {

using quatcam::test::expect_input_error;
using quatcam::test::expect_precondition_error;
using quatcam::test::kNoSourceLoc;

namespace fs = std::filesystem;

// Figures below are computed by hand in double; 1e-12 covers the rounding of a few divisions.
constexpr double kFigureTol = 1e-12;

image::Image filled(int width, int height, int channels, std::uint8_t value) {
  image::Image image(width, height, channels);
  std::fill(image.pixels.begin(), image.pixels.end(), value);
  return image;
}

image::Image random_image(std::mt19937& random, int width, int height, int channels) {
  image::Image image(width, height, channels);
  std::uniform_int_distribution<int> value(0, 255);
  for (auto& v : image.pixels) v = static_cast<std::uint8_t>(value(random));
  return image;
}

TEST(Compare, IdenticalImagesPassWithNoPsnrAndSsimOne) {
  const image::Image image = filled(16, 12, 3, 90);
  const Comparison c = compare(image, image, {});
  EXPECT_FALSE(c.size_mismatch);
  EXPECT_EQ(c.width, 16);
  EXPECT_EQ(c.height, 12);
  EXPECT_EQ(c.max_delta, 0);
  EXPECT_EQ(c.mean_delta, 0.0);
  EXPECT_EQ(c.differing_pixels, 0);
  EXPECT_EQ(c.differing_fraction, 0.0);
  EXPECT_FALSE(c.psnr.has_value());
  ASSERT_TRUE(c.ssim.has_value());
  EXPECT_NEAR(*c.ssim, 1.0, kFigureTol);
  EXPECT_TRUE(c.passed);
}

TEST(Compare, OnePixelOffByThreeHasHandComputedFigures) {
  // 4x4 RGB, one channel of one pixel off by 3: 48 samples.
  const image::Image expected = filled(4, 4, 3, 100);
  image::Image actual = expected;
  actual.row(2)[1 * 3 + 1] = 103;
  const Comparison c = compare(actual, expected, {});
  EXPECT_EQ(c.max_delta, 3);
  EXPECT_EQ(c.max_delta_16, 3 * 257);
  EXPECT_NEAR(c.mean_delta, 3.0 / 48.0, kFigureTol);
  EXPECT_EQ(c.differing_pixels, 1);
  EXPECT_NEAR(c.differing_fraction, 1.0 / 16.0, kFigureTol);
  ASSERT_TRUE(c.psnr.has_value());
  // MSE = 9 / 48 = 0.1875; PSNR = 10 log10(65025 / 0.1875) = 10 log10(346800) = 55.4008...
  EXPECT_NEAR(*c.psnr, 10.0 * std::log10(65025.0 / 0.1875), 1e-9);
  EXPECT_NEAR(*c.psnr, 55.40079, 1e-5);
  EXPECT_FALSE(c.ssim.has_value());  // 4x4 is below SSIM's 11x11 window
  EXPECT_FALSE(c.passed);             // default: no differing pixel allowed
}

TEST(Compare, ThresholdDecidesWhichPixelsDiffer) {
  const image::Image expected = filled(10, 1, 1, 50);
  image::Image actual = expected;
  // Deltas 1, 2, 3, 4 on four pixels (up and down).
  actual.pixels[0] = 51;
  actual.pixels[1] = 48;
  actual.pixels[2] = 53;
  actual.pixels[3] = 46;
  const int expected_counts[] = {4, 3, 2, 1, 0, 0};
  for (int threshold = 0; threshold <= 5; ++threshold) {
    SCOPED_TRACE(threshold);
    CompareOptions options;
    options.threshold = threshold;
    const Comparison c = compare(actual, expected, options);
    EXPECT_EQ(c.differing_pixels, expected_counts[threshold]);
    EXPECT_EQ(c.max_delta, 4);                         // figures do not depend on the threshold
    EXPECT_NEAR(c.mean_delta, 10.0 / 10.0, kFigureTol);  // (1 + 2 + 3 + 4) / 10 samples
    EXPECT_EQ(c.passed, expected_counts[threshold] == 0);
  }
}

TEST(Compare, ToleranceOptionsEachDecide) {
  const image::Image expected = filled(10, 10, 1, 0);
  image::Image actual = expected;
  for (int i = 0; i < 5; ++i) actual.pixels[static_cast<std::size_t>(i)] = 20;  // 5 of 100 differ
  // mean delta = 5 * 20 / 100 = 1
  CompareOptions options;
  options.max_differing_pixels = 5;
  EXPECT_TRUE(compare(actual, expected, options).passed);
  options.max_differing_pixels = 4;
  EXPECT_FALSE(compare(actual, expected, options).passed);

  options = {};
  options.max_differing_fraction = 0.05;
  EXPECT_TRUE(compare(actual, expected, options).passed);
  options.max_differing_fraction = 0.04;
  EXPECT_FALSE(compare(actual, expected, options).passed);

  options = {};
  options.threshold = 20;  // nothing differs, but the mean still counts
  options.max_mean_delta = 1.0;
  EXPECT_TRUE(compare(actual, expected, options).passed);
  options.max_mean_delta = 0.99;
  EXPECT_FALSE(compare(actual, expected, options).passed);

  // SSIM needs 11x11: the same change on a 12x12 image.
  const image::Image expected12 = filled(12, 12, 1, 0);
  image::Image actual12 = expected12;
  for (int i = 0; i < 5; ++i) actual12.pixels[static_cast<std::size_t>(i)] = 20;
  options = {};
  options.max_differing_pixels = 5;
  options.min_ssim = 1.0;
  EXPECT_FALSE(compare(actual12, expected12, options).passed);
  options.min_ssim = -1.0;
  EXPECT_TRUE(compare(actual12, expected12, options).passed);
}

TEST(Compare, MaxDeltaAboveThresholdExactlyWhenPixelsDiffer) {
  const unsigned seed = 20240611;
  std::mt19937 random(seed);
  std::uniform_int_distribution<int> threshold(0, 255);
  for (int round = 0; round < 200; ++round) {
    const image::Image a = random_image(random, 3, 2, 4);
    image::Image b = a;
    std::uniform_int_distribution<int> jitter(-40, 40);
    for (auto& v : b.pixels) v = static_cast<std::uint8_t>(std::clamp(v + jitter(random), 0, 255));
    CompareOptions options;
    options.threshold = threshold(random) % 50;
    const Comparison c = compare(a, b, options);
    ASSERT_EQ(c.max_delta > options.threshold, c.differing_pixels > 0)
        << "seed " << seed << " round " << round << ": " << c;
  }
}

TEST(Compare, SizeMismatchFailsWhateverTheTolerance) {
  const image::Image a = filled(8, 6, 3, 10);
  const image::Image b = filled(8, 7, 3, 10);
  CompareOptions generous;
  generous.threshold = 255;
  generous.max_differing_fraction = 1.0;
  const Comparison c = compare(a, b, generous);
  EXPECT_TRUE(c.size_mismatch);
  EXPECT_FALSE(c.passed);
  EXPECT_EQ(c.width, 8);
  EXPECT_EQ(c.height, 6);
  EXPECT_EQ(c.expected_height, 7);
  EXPECT_EQ(to_string(c), "size mismatch: actual 8x6, expected 8x7: failed");
}

TEST(Compare, DifferentChannelCountsCompareAsRgba) {
  image::Image grey(2, 1, 1);
  grey.pixels = {10, 200};
  image::Image rgb(2, 1, 3);
  rgb.pixels = {10, 10, 10, 200, 200, 200};
  const Comparison same = compare(grey, rgb, {});
  EXPECT_EQ(same.channels, 4);
  EXPECT_TRUE(same.passed);
  EXPECT_FALSE(same.psnr.has_value());

  // Alpha counts as a channel: opaque RGB against RGBA with alpha 155 on one pixel.
  image::Image rgba(2, 1, 4);
  rgba.pixels = {10, 10, 10, 255, 200, 200, 200, 155};
  const Comparison alpha = compare(rgb, rgba, {});
  EXPECT_EQ(alpha.max_delta, 100);
  EXPECT_EQ(alpha.differing_pixels, 1);
  EXPECT_NEAR(alpha.mean_delta, 100.0 / 8.0, kFigureTol);
}

TEST(Compare, SixteenBitImagesCompareWithoutRounding) {
  image::Image16 expected(4, 2, 1);
  std::fill(expected.pixels.begin(), expected.pixels.end(), std::uint16_t{30000});
  image::Image16 actual = expected;
  actual.pixels[5] = 30001;  // one 16-bit level
  const Comparison c = compare(actual, expected, {});
  EXPECT_EQ(c.max_delta_16, 1);
  EXPECT_EQ(c.max_delta, 1.0 / 257.0);  // exact: one 16-bit level, never 0 when they differ
  EXPECT_NEAR(c.mean_delta, 1.0 / 257.0 / 8.0, kFigureTol);
  EXPECT_EQ(c.differing_pixels, 1);
  ASSERT_TRUE(c.psnr.has_value());
  // MSE = (1/257)^2 / 8; PSNR = 10 log10(65025 * 8 * 66049)
  EXPECT_NEAR(*c.psnr, 10.0 * std::log10(65025.0 * 8.0 * 66049.0), 1e-9);
  EXPECT_FALSE(c.passed);

  CompareOptions one;
  one.threshold = 1;  // 1 in 0..255 units is 257 16-bit levels
  EXPECT_TRUE(compare(actual, expected, one).passed);
  // The 8-bit reading of the same pair cannot see the difference; the 16-bit one did.
  EXPECT_TRUE(compare(image::to_image8(actual), image::to_image8(expected), {}).passed);
}

// A 4x2 grey 16-bit image of 30000 with one pixel raised by `levels` 16-bit levels.
std::pair<image::Image16, image::Image16> sixteen_bit_pair(int levels) {
  image::Image16 expected(4, 2, 1);
  std::fill(expected.pixels.begin(), expected.pixels.end(), std::uint16_t{30000});
  image::Image16 actual = expected;
  actual.pixels[5] = static_cast<std::uint16_t>(30000 + levels);
  return {actual, expected};
}

TEST(Compare, SixteenBitDeltasAreExactOnTheEightBitScale) {
  // One level and 257 levels used to both report max delta 1.
  const auto [one_a, one_b] = sixteen_bit_pair(1);
  const auto [full_a, full_b] = sixteen_bit_pair(257);
  const Comparison one = compare(one_a, one_b, {});
  const Comparison full = compare(full_a, full_b, {});
  EXPECT_EQ(one.max_delta, 1.0 / 257.0);  // exactly representable as the same division
  EXPECT_EQ(full.max_delta, 1.0);
  EXPECT_EQ(full.max_delta_16, 257);
  EXPECT_NEAR(full.mean_delta, 1.0 / 8.0, kFigureTol);
  EXPECT_FALSE(one.passed);
  EXPECT_FALSE(full.passed);

  // A threshold of half an 8-bit level passes the first and fails the second.
  CompareOptions half;
  half.threshold = 0.5;
  const Comparison one_half = compare(one_a, one_b, half);
  const Comparison full_half = compare(full_a, full_b, half);
  EXPECT_TRUE(one_half.passed) << one_half;
  EXPECT_EQ(one_half.differing_pixels, 0);
  EXPECT_FALSE(full_half.passed) << full_half;
  EXPECT_EQ(full_half.differing_pixels, 1);
  EXPECT_EQ(full_half.threshold, 0.5);

  // Boundaries of 0.5 = 128.5 levels: 128 levels are within, 129 beyond.
  const auto [in_a, in_b] = sixteen_bit_pair(128);
  const auto [out_a, out_b] = sixteen_bit_pair(129);
  EXPECT_TRUE(compare(in_a, in_b, half).passed);
  EXPECT_FALSE(compare(out_a, out_b, half).passed);
}

TEST(Compare, ThresholdEqualToTheMaxDeltaPassesForEverySixteenBitDelta) {
  // Every delta 0..65535 levels: the reported max delta, given back as the threshold, passes;
  // the next double below it fails; and delta_text, read back as a threshold, passes too.
  image::Image16 expected(1, 1, 1);
  expected.pixels[0] = 0;
  image::Image16 actual = expected;
  for (int levels = 0; levels <= 65535; ++levels) {
    actual.pixels[0] = static_cast<std::uint16_t>(levels);
    CompareOptions options;
    const Comparison c = compare(actual, expected, options);
    ASSERT_EQ(c.max_delta, levels / 257.0) << levels;
    options.threshold = c.max_delta;
    ASSERT_TRUE(compare(actual, expected, options).passed) << levels;
    if (levels > 0) {
      options.threshold = std::nextafter(c.max_delta, 0.0);
      ASSERT_FALSE(compare(actual, expected, options).passed) << levels;
    }
    options.threshold = std::strtod(delta_text(c.max_delta).c_str(), nullptr);
    ASSERT_TRUE(compare(actual, expected, options).passed) << levels << ": " << delta_text(c.max_delta);
  }
}

TEST(Compare, DeltaTextIsExactForIntegersAndNeverBelowOrAmbiguous) {
  EXPECT_EQ(delta_text(0.0), "0");
  EXPECT_EQ(delta_text(3.0), "3");  // 8-bit figures read as before, no ".0"
  EXPECT_EQ(delta_text(255.0), "255");
  EXPECT_EQ(delta_text(1.0 / 257.0), "0.003891051");
  EXPECT_EQ(delta_text(100.0 + 1.0 / 257.0), "100.004");
  // 254.99610894...: six digits (254.996) and seven (254.9961) would read below it.
  EXPECT_EQ(delta_text(65534.0 / 257.0), "254.99611");
  for (int levels = 1; levels <= 65535; ++levels) {
    const double delta = levels / 257.0;
    const std::string text = delta_text(delta);
    const double back = std::strtod(text.c_str(), nullptr);
    // Never below the value, and nearer to it than to the next level: no level reads as another.
    ASSERT_GE(back, delta) << levels << ": " << text;
    ASSERT_LT(back, (levels + 1) / 257.0) << levels << ": " << text;
    ASSERT_EQ(text.find('.') == std::string::npos, levels % 257 == 0) << levels << ": " << text;
  }
  EXPECT_EQ(threshold_text(8.0), "8");
  EXPECT_EQ(threshold_text(0.5), "0.5");
  EXPECT_EQ(threshold_text(0.0039), "0.0039");
}

TEST(Compare, FractionalThresholdsReadInTheLineAndCaption) {
  const auto [a, b] = sixteen_bit_pair(1);
  CompareOptions half;
  half.threshold = 0.5;
  const Comparison c = compare(a, b, half);
  EXPECT_EQ(to_string(c),
            "4x2: 0 of 8 pixels differ (0%) beyond threshold 0.5, max delta 0.003891051, mean "
            "delta 0.0004864, PSNR 105.36 dB, SSIM n/a (below 11x11): passed");
  EXPECT_EQ(caption_lines(c),
            (std::vector<std::string>{"PASSED", "DIFFERING 0 OF 8 PX (0%) > THRESHOLD 0.5",
                                      "MAX DELTA 0.003891051  MEAN 0.0004864",
                                      "PSNR 105.36 DB  SSIM N/A"}));
}

TEST(Compare, FractionalThresholdsAreValidated) {
  CompareOptions options;
  options.threshold = 255.5;
  expect_input_error([&] { validate(options); }, kNoSourceLoc, "threshold 255.5 must be 0..255");
  options.threshold = std::nan("");
  expect_input_error([&] { validate(options); }, kNoSourceLoc, "threshold nan must be 0..255");
  options.threshold = 254.5;
  EXPECT_NO_THROW(validate(options));
  const image::Image16 a = image::to_image16(filled(2, 2, 1, 0));
  expect_precondition_error([&] { (void)diff_image(a, a, -0.25); }, "diff_image",
                            "threshold -0.25 must be 0..255");
  expect_precondition_error([&] { (void)is_antialiased(a, a, 0, 0, std::nan("")); },
                            "is_antialiased", "threshold nan must be 0..255");
}

TEST(DiffImage, FractionalThresholdDecidesAsCompareDoes) {
  // 129 levels is beyond 0.5 (128.5 levels), 128 is within: heat-coloured or dimmed grey.
  for (const int levels : {128, 129}) {
    const auto [a, b] = sixteen_bit_pair(levels);
    const image::Image diff = diff_image(a, b, 0.5);
    const std::uint8_t* changed = diff.row(1) + 1 * 3;  // pixel 5 of a 4-wide image: (1, 1)
    EXPECT_EQ(changed[0] == changed[1] && changed[1] == changed[2], levels == 128) << levels;
    CompareOptions half;
    half.threshold = 0.5;
    EXPECT_EQ(compare(a, b, half).passed, levels == 128);
  }
}

TEST(Compare, EightBitMatchesItsSixteenBitWidening) {
  std::mt19937 random(7);
  const image::Image a = random_image(random, 12, 13, 3);
  const image::Image b = random_image(random, 12, 13, 3);
  const Comparison c8 = compare(a, b, {});
  const Comparison c16 = compare(image::to_image16(a), image::to_image16(b), {});
  EXPECT_EQ(c8.max_delta, c16.max_delta);
  EXPECT_EQ(c8.mean_delta, c16.mean_delta);
  EXPECT_EQ(c8.psnr, c16.psnr);
  EXPECT_EQ(c8.ssim, c16.ssim);
}

TEST(Compare, SsimOfTwoFlatImagesMatchesTheFormula) {
  // Constant images: every window has mean a (or b) and no variance, so
  // SSIM = (2ab + C1) / (a^2 + b^2 + C1), C1 = (0.01 * 255)^2 (Wang et al. 2004).
  const image::Image a = filled(16, 11, 1, 100);
  const image::Image b = filled(16, 11, 1, 140);
  const double c1 = (0.01 * 255) * (0.01 * 255);
  const double expected = (2.0 * 100 * 140 + c1) / (100.0 * 100 + 140.0 * 140 + c1);
  const Comparison c = compare(a, b, {});
  ASSERT_TRUE(c.ssim.has_value());
  EXPECT_NEAR(*c.ssim, expected, 1e-9);  // 1e-9: window sums of 121 weighted terms
  // Symmetric, and below 1 for different images.
  EXPECT_NEAR(*compare(b, a, {}).ssim, expected, 1e-9);
  EXPECT_LT(expected, 1.0);
}

TEST(Compare, SsimMatchesADirectTwoDimensionalComputation) {
  // Two wrapped ramps, 14x12 grey: 4x2 window positions. The expected value comes from a
  // direct (non-separable) 11x11 weighted sum per window in Python double arithmetic, the
  // formula of Wang et al. 2004 with population variances, as scikit-image computes it
  // (gaussian_weights=True, use_sample_covariance=False, data_range=255).
  image::Image a(14, 12, 1);
  image::Image b(14, 12, 1);
  for (int j = 0; j < 12; ++j)
    for (int i = 0; i < 14; ++i) {
      a.row(j)[i] = static_cast<std::uint8_t>((i * 31 + j * 17) % 256);
      b.row(j)[i] = static_cast<std::uint8_t>((i * 29 + j * 19 + 7) % 256);
    }
  const Comparison c = compare(a, b, {});
  ASSERT_TRUE(c.ssim.has_value());
  EXPECT_NEAR(*c.ssim, 0.7494859116529977, 1e-12);  // 1e-12: same sums in another order
}

TEST(Compare, SsimFallsAsNoiseGrows) {
  std::mt19937 random(11);
  const image::Image base = random_image(random, 24, 24, 1);
  double previous = 1.0;
  for (const int amplitude : {2, 10, 40}) {
    image::Image noisy = base;
    std::uniform_int_distribution<int> noise(-amplitude, amplitude);
    for (auto& v : noisy.pixels) v = static_cast<std::uint8_t>(std::clamp(v + noise(random), 0, 255));
    const double ssim = *compare(noisy, base, {}).ssim;
    EXPECT_LT(ssim, previous) << amplitude;
    previous = ssim;
  }
}

TEST(Compare, MinSsimOnImagesTooSmallIsAnInputError) {
  const image::Image a = filled(10, 20, 1, 0);
  CompareOptions options;
  options.min_ssim = 0.9;
  expect_input_error([&] { (void)compare(a, a, options); }, kNoSourceLoc,
                     "SSIM needs images of at least 11x11 pixels, these are 10x20");
  EXPECT_FALSE(compare(a, a, {}).ssim.has_value());
}

TEST(Compare, BadOptionsAreRefused) {
  const image::Image a = filled(2, 2, 1, 0);
  CompareOptions options;
  options.threshold = 256;
  expect_input_error([&] { (void)validate(options); }, kNoSourceLoc,
                     "threshold 256 must be 0..255");
  expect_precondition_error([&] { (void)compare(a, a, options); }, "compare",
                            "threshold 256 must be 0..255");
  try {
    validate(options);
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "threshold 256 must be 0..255");
  }
  options = {};
  options.max_differing_fraction = 1.5;
  expect_input_error([&] { (void)validate(options); }, kNoSourceLoc,
                     "max differing fraction 1.5 must be in [0, 1]");
  options = {};
  options.max_differing_fraction = std::nan("");
  expect_input_error([&] { (void)validate(options); }, kNoSourceLoc,
                     "max differing fraction nan must be in [0, 1]");
  options = {};
  options.max_differing_pixels = -1;
  expect_input_error([&] { (void)validate(options); }, kNoSourceLoc,
                     "max differing pixels -1 must be >= 0");
  options = {};
  options.max_mean_delta = -0.5;
  expect_input_error([&] { (void)validate(options); }, kNoSourceLoc,
                     "max mean delta -0.5 must be in [0, 255]");
  EXPECT_NO_THROW(validate(CompareOptions{}));
  expect_precondition_error([&] { (void)compare(image::Image{}, a, {}); }, "compare",
                            "actual image 0x0x0 is empty");
}

TEST(Compare, ToStringReadsAsOneLine) {
  const image::Image expected = filled(4, 4, 3, 100);
  image::Image actual = expected;
  actual.pixels[0] = 103;
  EXPECT_EQ(to_string(compare(actual, expected, {})),
            "4x4: 1 of 16 pixels differ (6.25%) beyond threshold 0, max delta 3, mean delta "
            "0.0625, PSNR 55.40 dB, SSIM n/a (below 11x11): failed");
  EXPECT_EQ(to_string(compare(expected, expected, {})),
            "4x4: 0 of 16 pixels differ (0%) beyond threshold 0, max delta 0, mean delta 0, "
            "PSNR inf (identical), SSIM n/a (below 11x11): passed");
}

TEST(Compare, ToStringNeverRoundsAnImperfectSsimUpToOne) {
  const image::Image expected = filled(40, 40, 1, 100);
  image::Image actual = expected;
  actual.pixels[820] = 101;
  const Comparison c = compare(actual, expected, {});
  ASSERT_TRUE(c.ssim.has_value());
  ASSERT_LT(*c.ssim, 1.0);
  const std::string line = to_string(c);
  EXPECT_NE(line.find("SSIM 0.9999"), std::string::npos) << line;
  EXPECT_NE(to_string(compare(expected, expected, {})).find("SSIM 1:"), std::string::npos);
}

// ---- difference images ------------------------------------------------------------------------

bool is_grey(const std::uint8_t* rgb) { return rgb[0] == rgb[1] && rgb[1] == rgb[2]; }

TEST(DiffImage, UnchangedPixelsAreDimmedGreyAndChangedOnesHeatColoured) {
  image::Image expected(3, 2, 3);
  for (std::size_t i = 0; i < expected.pixels.size(); ++i)
    expected.pixels[i] = static_cast<std::uint8_t>(40 * i % 256);
  image::Image actual = expected;
  actual.row(0)[0] = static_cast<std::uint8_t>(actual.row(0)[0] + 3);  // small change at (0, 0)
  actual.row(1)[2 * 3 + 1] = expected.row(1)[2 * 3 + 1] >= 128 ? 0 : 255;  // big, >= 128 at (2, 1)
  const image::Image diff = diff_image(actual, expected, 0);
  ASSERT_EQ(diff.width, 3);
  ASSERT_EQ(diff.height, 2);
  ASSERT_EQ(diff.channels, 3);
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x) {
      const std::uint8_t* p = diff.row(y) + x * 3;
      const bool changed = (x == 0 && y == 0) || (x == 2 && y == 1);
      EXPECT_EQ(!is_grey(p), changed) << x << "," << y;
      if (!changed) {
        EXPECT_GE(p[0], 32);   // dimmed: 32 + luma / 3, so 32..117
        EXPECT_LE(p[0], 117);
      }
    }
  const std::uint8_t* small = diff.row(0);
  const std::uint8_t* big = diff.row(1) + 6;
  EXPECT_EQ(small[0], 255);
  EXPECT_EQ(small[2], 0);
  EXPECT_EQ(big[0], 255);
  EXPECT_LT(big[1], small[1]);  // the larger change is redder
}

TEST(DiffImage, ThresholdKeepsSmallChangesGrey) {
  const image::Image expected = filled(2, 1, 3, 60);
  image::Image actual = expected;
  actual.pixels[0] = 62;
  EXPECT_TRUE(is_grey(diff_image(actual, expected, 2).pixels.data()));
  EXPECT_FALSE(is_grey(diff_image(actual, expected, 1).pixels.data()));
  expect_precondition_error([&] { (void)diff_image(actual, expected, 300); }, "diff_image",
                            "threshold 300 must be 0..255");
}

TEST(DiffImage, SizeMismatchShowsTheUnionWithOneSidedPixelsInMagenta) {
  const image::Image a = filled(3, 2, 3, 50);
  const image::Image b = filled(2, 3, 1, 50);
  const image::Image diff = diff_image(a, b, 0);
  ASSERT_EQ(diff.width, 3);
  ASSERT_EQ(diff.height, 3);
  EXPECT_TRUE(is_grey(diff.row(0)));  // (0, 0) is in both and equal
  const std::uint8_t* only_a = diff.row(0) + 2 * 3;
  EXPECT_EQ(std::vector<std::uint8_t>(only_a, only_a + 3), (std::vector<std::uint8_t>{255, 0, 255}));
  const std::uint8_t* only_b = diff.row(2);
  EXPECT_EQ(std::vector<std::uint8_t>(only_b, only_b + 3), (std::vector<std::uint8_t>{255, 0, 255}));
}

// ---- files ------------------------------------------------------------------------------------

TEST(CompareFiles, ComparesPngFilesAndWritesTheDiff) {
  const fs::path dir = image::scratch_dir();
  const image::Image expected = filled(12, 12, 3, 80);
  image::Image actual = expected;
  actual.pixels[0] = 90;
  image::write_png(dir / "actual.png", actual);
  image::write_png(dir / "expected.png", image::to_image16(expected));  // 16-bit file of the same picture
  const Comparison c = compare_files(dir / "actual.png", dir / "expected.png", {},
                                     dir / "diff.png", {{"Software", "quatcam test"}});
  EXPECT_EQ(c.max_delta, 10);
  EXPECT_EQ(c.differing_pixels, 1);
  EXPECT_FALSE(c.passed);
  // The difference image sits at the top left; the caption strip below widens it to its text.
  const image::Image diff = image::read_png(dir / "diff.png");
  EXPECT_EQ(diff, text::with_caption(diff_image(actual, expected, 0), caption_lines(c)));
  EXPECT_GE(diff.width, 12);
  EXPECT_GT(diff.height, 12);
  EXPECT_FALSE(is_grey(diff.pixels.data()));
  EXPECT_TRUE(is_grey(diff.pixels.data() + 3));
  EXPECT_EQ(image::read_png_text(dir / "diff.png"), (std::vector<image::PngText>{{"Software", "quatcam test"}}));
}

TEST(CompareFiles, MissingFileIsAnInputErrorNamingIt) {
  const fs::path dir = image::scratch_dir();
  image::write_png(dir / "a.png", filled(2, 2, 1, 0));
  try {
    compare_files(dir / "a.png", dir / "missing.png", {});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, (dir / "missing.png").string());
  }
}

// 12x12 RGB: black left of column `edge`, white from it on.
image::Image edge_image(int edge) {
  image::Image image(12, 12, 3);
  for (int y = 0; y < 12; ++y)
    for (int x = edge; x < 12; ++x)
      for (int ch = 0; ch < 3; ++ch) image.row(y)[x * 3 + ch] = 255;
  return image;
}

void set_rgb(image::Image& image, int x, int y, std::uint8_t r, std::uint8_t g, std::uint8_t b) {
  image.row(y)[x * 3] = r;
  image.row(y)[x * 3 + 1] = g;
  image.row(y)[x * 3 + 2] = b;
}

TEST(Antialiasing, OnePixelEdgeShiftIsIgnoredAndReported) {
  const image::Image expected = edge_image(6);
  const image::Image actual = edge_image(7);  // column 6 turned black: 12 pixels differ by 255
  const Comparison strict = compare(actual, expected, {});
  EXPECT_EQ(strict.differing_pixels, 12);
  EXPECT_EQ(strict.antialiased_pixels, 0);
  EXPECT_FALSE(strict.passed);

  CompareOptions options;
  options.ignore_antialiasing = true;
  const Comparison c = compare(actual, expected, options);
  EXPECT_EQ(c.differing_pixels, 0);
  EXPECT_EQ(c.antialiased_pixels, 12);
  EXPECT_EQ(c.differing_fraction, 0.0);
  EXPECT_EQ(c.max_delta, 255);                          // the figures still cover every pixel
  EXPECT_NEAR(c.mean_delta, 12.0 * 255 / 144, kFigureTol);  // 12 of 144 pixels, all channels 255
  EXPECT_TRUE(c.passed);
  EXPECT_NE(to_string(c).find("beyond threshold 0, 12 anti-aliased pixels ignored"),
            std::string::npos)
      << to_string(c);
}

TEST(Antialiasing, ChangedColourIsCountedOnAnEdgeAndOffIt) {
  const image::Image expected = edge_image(6);
  image::Image actual = expected;
  set_rgb(actual, 3, 4, 255, 0, 0);  // inside the black half: red matches no neighbour
  set_rgb(actual, 6, 8, 255, 0, 0);  // on the edge: red is neither the black nor the white
  CompareOptions options;
  options.ignore_antialiasing = true;
  const Comparison c = compare(actual, expected, options);
  EXPECT_EQ(c.differing_pixels, 2);
  EXPECT_EQ(c.antialiased_pixels, 0);
  EXPECT_FALSE(c.passed);
}

TEST(Antialiasing, ShiftAndChangeTogetherAreToldApart) {
  const image::Image expected = edge_image(6);
  image::Image actual = edge_image(7);
  set_rgb(actual, 2, 2, 0, 0, 255);  // a blue pixel in the black half
  CompareOptions options;
  options.ignore_antialiasing = true;
  const Comparison c = compare(actual, expected, options);
  EXPECT_EQ(c.differing_pixels, 1);
  EXPECT_EQ(c.antialiased_pixels, 12);
  EXPECT_NEAR(c.differing_fraction, 1.0 / 144, kFigureTol);
  EXPECT_FALSE(c.passed);
  options.max_differing_pixels = 1;
  EXPECT_TRUE(compare(actual, expected, options).passed);
}

TEST(Antialiasing, IsAntialiasedNeedsAnEdgeAndAMatchBothWays) {
  const image::Image16 expected = image::to_image16(edge_image(6));
  const image::Image16 shifted = image::to_image16(edge_image(7));
  EXPECT_TRUE(is_antialiased(shifted, expected, 6, 0, 0));   // corner row: 5 neighbours suffice
  EXPECT_TRUE(is_antialiased(shifted, expected, 6, 11, 0));
  image::Image changed = edge_image(6);
  set_rgb(changed, 6, 5, 128, 128, 128);  // grey on the edge: no neighbour is grey
  EXPECT_FALSE(is_antialiased(image::to_image16(changed), expected, 6, 5, 0));
  // With a threshold of 128 the grey is within reach of both black and white.
  EXPECT_TRUE(is_antialiased(image::to_image16(changed), expected, 6, 5, 128));
}

TEST(Antialiasing, IsAntialiasedRefusesMismatchedImagesAndOutsidePixels) {
  const image::Image16 a = image::to_image16(edge_image(6));
  const image::Image16 small = image::to_image16(filled(4, 4, 3, 0));
  expect_precondition_error([&] { (void)is_antialiased(a, small, 0, 0, 0); }, "is_antialiased",
                            "images 12x12x3 and 4x4x3 differ in size or channels");
  expect_precondition_error([&] { (void)is_antialiased(a, a, 12, 0, 0); }, "is_antialiased",
                            "pixel (12, 0) outside 12x12");
  expect_precondition_error([&] { (void)is_antialiased(a, a, 0, -1, 0); }, "is_antialiased",
                            "pixel (0, -1) outside 12x12");
  expect_precondition_error([&] { (void)is_antialiased(a, a, 0, 0, 256); }, "is_antialiased",
                            "threshold 256 must be 0..255");
}

TEST(Antialiasing, DiffImagePaintsIgnoredPixelsBlue) {
  const image::Image diff = diff_image(edge_image(7), edge_image(6), 0, true);
  const std::uint8_t* p = diff.row(3) + 6 * 3;
  EXPECT_EQ(p[0], 0);
  EXPECT_EQ(p[1], 128);
  EXPECT_EQ(p[2], 255);
  const image::Image plain = diff_image(edge_image(7), edge_image(6), 0);
  EXPECT_EQ(plain.row(3)[6 * 3], 255);  // heat-coloured without the option
}

TEST(Caption, LinesStateTheFigures) {
  const image::Image expected = filled(4, 4, 3, 100);
  image::Image actual = expected;
  actual.row(2)[1 * 3 + 1] = 103;
  const Comparison c = compare(actual, expected, {});
  EXPECT_EQ(caption_lines(c),
            (std::vector<std::string>{"FAILED", "DIFFERING 1 OF 16 PX (6.25%) > THRESHOLD 0",
                                      "MAX DELTA 3  MEAN 0.0625", "PSNR 55.40 DB  SSIM N/A"}));
  const Comparison mismatch = compare(filled(8, 6, 1, 0), filled(8, 7, 1, 0), {});
  EXPECT_EQ(caption_lines(mismatch),
            (std::vector<std::string>{"FAILED", "SIZE MISMATCH: ACTUAL 8X6, EXPECTED 8X7"}));
}

TEST(SideBySide, ShowsExpectedActualAndDifferenceInPanels) {
  const image::Image expected = filled(12, 12, 3, 80);
  image::Image actual = expected;
  set_rgb(actual, 0, 0, 200, 10, 20);
  const image::Image diff = diff_image(actual, expected, 0);
  const image::Image out = side_by_side(image::to_image16(actual), image::to_image16(expected), diff);
  const int label_h = 2 * text::kCaptionMargin + text::kGlyphHeight;  // scale 1 below 640 pixels
  EXPECT_EQ(out.width, 3 * 12 + 2 * 4);
  EXPECT_EQ(out.height, label_h + 12);
  const auto pixel = [&](int x, int y) {
    const std::uint8_t* p = out.row(y) + x * 3;
    return image::Rgb{p[0], p[1], p[2]};
  };
  EXPECT_EQ(pixel(0, label_h), (image::Rgb{80, 80, 80}));        // expected, top left
  EXPECT_EQ(pixel(16, label_h), (image::Rgb{200, 10, 20}));      // actual, top left
  EXPECT_EQ(pixel(32, label_h), (image::Rgb{diff.pixels[0], diff.pixels[1], diff.pixels[2]}));
  EXPECT_EQ(pixel(12, label_h), text::kCaptionBackground);      // the gap
  const image::Image captioned = side_by_side(image::to_image16(actual), image::to_image16(expected), diff, {"X"});
  EXPECT_EQ(captioned, text::with_caption(out, {"X"}));
}

TEST(SideBySide, GreyAndAlphaAreShownAsRgbOverMidGrey) {
  image::Image16 grey_alpha(1, 1, 2);
  grey_alpha.pixels = {200 * 257, 0};  // fully transparent
  image::Image16 grey(1, 1, 1);
  grey.pixels = {50 * 257};
  const image::Image out = side_by_side(grey_alpha, grey, diff_image(grey_alpha, grey, 0));
  const int label_h = 2 * text::kCaptionMargin + text::kGlyphHeight;
  EXPECT_EQ(out.width, 3 + 2 * 4);          // panels as wide as the images; labels clipped
  EXPECT_EQ(out.row(label_h)[0], 50);       // expected grey 50
  EXPECT_EQ(out.row(label_h)[5 * 3], 128);  // actual at x = 1 + 4: transparent over mid grey
}

TEST(CompareFiles, WritesSideBySideWithCaption) {
  const fs::path dir = image::scratch_dir();
  const image::Image expected = edge_image(6);
  const image::Image actual = edge_image(7);
  image::write_png(dir / "actual.png", actual);
  image::write_png(dir / "expected.png", expected);
  CompareOptions options;
  options.ignore_antialiasing = true;
  const Comparison c = compare_files(dir / "actual.png", dir / "expected.png", options,
                                     dir / "diff.png", {}, dir / "sbs.png");
  EXPECT_TRUE(c.passed);
  const image::Image diff = diff_image(actual, expected, 0, true);
  EXPECT_EQ(image::read_png(dir / "sbs.png"),
            side_by_side(image::to_image16(actual), image::to_image16(expected), diff, caption_lines(c)));
  EXPECT_EQ(image::read_png(dir / "diff.png"), text::with_caption(diff, caption_lines(c)));
}

TEST(CompareDirectories, ListsEveryFileAndThoseOnOneSide) {
  const fs::path dir = image::scratch_dir();
  fs::create_directories(dir / "a" / "sub");
  fs::create_directories(dir / "b" / "sub");
  const image::Image base = filled(4, 4, 3, 10);
  image::Image changed = base;
  changed.pixels[0] = 20;
  image::write_png(dir / "a" / "same.png", base);
  image::write_png(dir / "b" / "same.png", base);
  image::write_png(dir / "a" / "sub" / "changed.png", changed);
  image::write_png(dir / "b" / "sub" / "changed.png", base);
  image::write_png(dir / "a" / "only_a.PNG", base);
  image::write_png(dir / "b" / "only_b.png", base);
  std::ofstream(dir / "a" / "notes.txt") << "not an image";

  const DirectoryComparison d =
      compare_directories(dir / "a", dir / "b", {}, dir / "diffs", dir / "sbs");
  ASSERT_EQ(d.files.size(), 2u);
  EXPECT_EQ(d.files[0].name, "same.png");
  EXPECT_TRUE(d.files[0].comparison.passed);
  EXPECT_EQ(d.files[1].name, "sub/changed.png");
  EXPECT_EQ(d.files[1].comparison.differing_pixels, 1);
  EXPECT_EQ(d.only_in_actual, (std::vector<std::string>{"only_a.PNG"}));
  EXPECT_EQ(d.only_in_expected, (std::vector<std::string>{"only_b.png"}));
  EXPECT_FALSE(d.passed);
  EXPECT_EQ(summary(d), "2 compared: 1 passed, 1 failed; 1 only in actual, 1 only in expected: failed");
  EXPECT_TRUE(fs::exists(dir / "diffs" / "sub" / "changed.png"));
  EXPECT_TRUE(fs::exists(dir / "sbs" / "sub" / "changed.png"));
  EXPECT_FALSE(fs::exists(dir / "diffs" / "same.png"));  // images only for failures
}

TEST(CompareDirectories, PassesWhenEveryFileMatches) {
  const fs::path dir = image::scratch_dir();
  fs::create_directories(dir / "a");
  fs::create_directories(dir / "b");
  image::write_png(dir / "a" / "x.png", filled(3, 3, 1, 7));
  image::write_png(dir / "b" / "x.png", filled(3, 3, 1, 7));
  const DirectoryComparison d = compare_directories(dir / "a", dir / "b", {});
  EXPECT_TRUE(d.passed);
  EXPECT_EQ(summary(d), "1 compared: 1 passed, 0 failed; 0 only in actual, 0 only in expected: passed");
}

TEST(CompareDirectories, MissingFolderIsAnInputErrorNamingIt) {
  const fs::path dir = image::scratch_dir();
  try {
    compare_directories(dir, dir / "nope", {});
    FAIL() << "no exception";
  } catch (const InputError& e) {
    EXPECT_EQ(e.loc().file, (dir / "nope").string());
    EXPECT_EQ(e.message(), "not a folder (or does not exist)");
  }
}

}  // namespace
}  // namespace quatcam::compare
