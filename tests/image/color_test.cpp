#include "image/color.h"

#include <gtest/gtest.h>

#include <cmath>

namespace quatcam::image {
namespace {

// IEC 61966-2-1 breakpoints: sRGB 0.04045 and linear 0.0031308, where the straight segment
// meets the power curve.
constexpr float kSrgbBreak = 0.04045f;
constexpr float kLinearBreak = 0.0031308f;
// The two segments meet within this at the breakpoints (the standard's constants are rounded:
// the gap is about 1e-8 of a unit, a few float steps at 0.003 and 0.04).
constexpr float kSegmentGap = 2e-7f;

TEST(Color, EndsAreExact) {
  EXPECT_EQ(srgb_to_linear(0.0f), 0.0f);
  EXPECT_EQ(srgb_to_linear(1.0f), 1.0f);
  EXPECT_EQ(linear_to_srgb(0.0f), 0.0f);
  EXPECT_EQ(linear_to_srgb8(0.0f), 0);
  EXPECT_EQ(linear_to_srgb8(1.0f), 255);
}

TEST(Color, BreakpointsBelongToTheStraightSegment) {
  EXPECT_EQ(srgb_to_linear(kSrgbBreak), kSrgbBreak / 12.92f);
  EXPECT_EQ(linear_to_srgb(kLinearBreak), 12.92f * kLinearBreak);
  // Just above, the power curve continues where the straight segment ended.
  const float above_srgb = std::nextafter(kSrgbBreak, 1.0f);
  EXPECT_NEAR(srgb_to_linear(above_srgb), kSrgbBreak / 12.92f, kSegmentGap);
  const float above_linear = std::nextafter(kLinearBreak, 1.0f);
  EXPECT_NEAR(linear_to_srgb(above_linear), 12.92f * kLinearBreak, kSegmentGap);
}

TEST(Color, EveryEightBitValueRoundTripsExactly) {
  // 10/255 and 11/255 lie either side of the sRGB breakpoint: both segments are covered.
  for (int v = 0; v <= 255; ++v) {
    const float linear = srgb_to_linear(static_cast<float>(v) / 255.0f);
    EXPECT_EQ(linear_to_srgb8(linear), v) << "sRGB value " << v;
  }
}

TEST(Color, EightBitEncodingClampsToTheUnitInterval) {
  EXPECT_EQ(linear_to_srgb8(-0.5f), 0);
  EXPECT_EQ(linear_to_srgb8(2.0f), 255);
}

TEST(Color, VectorOverloadsWorkPerChannel) {
  const Eigen::Vector3f srgb(0.02f, 0.5f, 1.0f);
  const Eigen::Vector3f linear = srgb_to_linear(srgb);
  const Eigen::Vector3f back = linear_to_srgb(linear);
  const Rgb bytes = linear_to_srgb8(linear);
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(linear[c], srgb_to_linear(srgb[c]));
    EXPECT_EQ(back[c], linear_to_srgb(linear[c]));
    EXPECT_EQ(bytes[static_cast<std::size_t>(c)], linear_to_srgb8(linear[c]));
  }
  EXPECT_EQ(bytes, (Rgb{5, 128, 255}));
}

}  // namespace
}  // namespace quatcam::image
