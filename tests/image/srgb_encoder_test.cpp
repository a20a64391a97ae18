#include "image/srgb_encoder.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

#include "image/color.h"

namespace quatcam::image {
namespace {

// Every float of [0, 1], compared with the powf/lroundf encoding it replaces: exhaustively on
// the power segment (0.0031308, 1], about 70 million floats, where powf's rounding could in
// principle break monotonicity; on the straight segment [0, 0.0031308] (the other billion
// floats), linear_to_srgb8 is lround(fl(fl(12.92 x) 255)), a chain of correctly rounded
// multiplications by positive constants and a rounding, each monotone, so it is a monotone
// step function whose steps the bisection finds exactly: there every float within 65536 of
// each step and every 61st float in between is compared.
TEST(Srgb8Encoder, EqualsLinearToSrgb8ForEveryFloatOfZeroToOne) {
  const Srgb8Encoder& encoder = Srgb8Encoder::instance();
  const std::uint32_t one = std::bit_cast<std::uint32_t>(1.0f);
  const std::uint32_t segment = std::bit_cast<std::uint32_t>(0.0031308f);  // last float of the straight segment
  std::uint64_t mismatches = 0;
  std::uint32_t first_mismatch = 0;
  const auto check = [&](std::uint32_t bits) {
    const float x = std::bit_cast<float>(bits);
    if (encoder.encode(x) != linear_to_srgb8(x) && mismatches++ == 0) first_mismatch = bits;
  };
  for (std::uint32_t bits = segment + 1; bits <= one; ++bits) check(bits);
  std::uint32_t previous_bits = 0;
  std::uint8_t previous = linear_to_srgb8(0.0f);
  for (std::uint32_t bits = 0; bits <= segment; bits += 61) {
    const std::uint8_t v = linear_to_srgb8(std::bit_cast<float>(bits));
    if (v != previous) {  // a step lies in (previous_bits, bits]: every float around it
      const std::uint32_t from = previous_bits > 65536 ? previous_bits - 65536 : 0;
      for (std::uint32_t b = from; b <= std::min(bits + 65536, segment); ++b) check(b);
    }
    check(bits);
    previous = v;
    previous_bits = bits;
  }
  EXPECT_EQ(mismatches, 0u) << "first at " << std::bit_cast<float>(first_mismatch) << " (bits 0x" << std::hex
                            << first_mismatch << ")";
}

TEST(Srgb8Encoder, EqualsLinearToSrgb8OutsideZeroToOne) {
  const Srgb8Encoder& encoder = Srgb8Encoder::instance();
  const float specials[] = {-0.0f,
                            -1e-30f,
                            -0.5f,
                            -1.0f,
                            std::nextafter(1.0f, 2.0f),
                            1.5f,
                            65504.0f,
                            std::numeric_limits<float>::max(),
                            std::numeric_limits<float>::infinity(),
                            -std::numeric_limits<float>::infinity(),
                            std::numeric_limits<float>::quiet_NaN(),
                            -std::numeric_limits<float>::quiet_NaN()};
  for (const float x : specials) EXPECT_EQ(encoder.encode(x), linear_to_srgb8(x)) << x;
}

// The renderer's RGBA16F samples: all 65536 half patterns (negatives, infinities, NaN included).
TEST(Srgb8Encoder, EncodeHalfEqualsLinearToSrgb8OfEveryHalf) {
  const Srgb8Encoder& encoder = Srgb8Encoder::instance();
  for (std::uint32_t h = 0; h < 65536; ++h) {
    const auto half = static_cast<std::uint16_t>(h);
    ASSERT_EQ(encoder.encode_half(half), linear_to_srgb8(half_to_float(half))) << "half 0x" << std::hex << h;
    ASSERT_EQ(encoder.encode_half(half), encoder.encode(half_to_float(half))) << "half 0x" << std::hex << h;
  }
}

// binary16: value (-1)^s 2^(e-15) (1 + m/1024) for 1 <= e <= 30, (-1)^s 2^-24 m for e = 0.
TEST(HalfToFloat, IsExactForEveryHalf) {
  for (std::uint32_t h = 0; h < 65536; ++h) {
    const int sign = (h >> 15) != 0 ? -1 : 1;
    const int e = static_cast<int>((h >> 10) & 0x1f);
    const int m = static_cast<int>(h & 0x3ff);
    const float got = half_to_float(static_cast<std::uint16_t>(h));
    if (e == 31) {
      EXPECT_EQ(std::isnan(got), m != 0) << std::hex << h;
      if (m == 0) {
        EXPECT_EQ(got, static_cast<float>(sign) * std::numeric_limits<float>::infinity()) << std::hex << h;
      }
      continue;
    }
    const double expected = e == 0 ? sign * std::ldexp(m, -24) : sign * std::ldexp(1024 + m, e - 25);
    ASSERT_EQ(static_cast<double>(got), expected) << "half 0x" << std::hex << h;
    ASSERT_EQ(std::signbit(got), sign < 0) << "half 0x" << std::hex << h;
  }
}

TEST(HalfToFloat, KnownPatterns) {
  EXPECT_EQ(half_to_float(0x3c00), 1.0f);
  EXPECT_EQ(half_to_float(0xc000), -2.0f);
  EXPECT_EQ(half_to_float(0x7bff), 65504.0f);
  EXPECT_EQ(half_to_float(0x0001), std::ldexp(1.0f, -24));
  EXPECT_EQ(half_to_float(0x3555), 0.333251953125f);
}

}  // namespace
}  // namespace quatcam::image
