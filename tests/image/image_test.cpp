#include "image/image.h"

#include <gtest/gtest.h>

#include <sstream>

#include "base/error.h"
#include "support/expect_error.h"

namespace quatcam::image {
namespace {

using quatcam::test::expect_precondition_error;

TEST(Image, ConstructorZeroFillsAndSizesTheBuffer) {
  const Image image(5, 3, 4);
  EXPECT_EQ(image.width, 5);
  EXPECT_EQ(image.height, 3);
  EXPECT_EQ(image.channels, 4);
  ASSERT_EQ(image.pixels.size(), 5u * 3u * 4u);
  for (const auto v : image.pixels) EXPECT_EQ(v, 0);
}

TEST(Image, RowsRunTopToBottomWithoutPadding) {
  Image image(3, 2, 3);
  EXPECT_EQ(image.row(0), image.pixels.data());
  EXPECT_EQ(image.row(1), image.pixels.data() + 9);
  image.row(1)[2 * 3 + 2] = 77;  // blue of the bottom-right pixel
  EXPECT_EQ(image.pixels.back(), 77);
}

TEST(Image, BadSizesThrowPreconditionError) {
  expect_precondition_error([&] { (void)Image(0, 4, 3); }, "Image::Image",
                            "size 0x4 must be at least 1x1");
  expect_precondition_error([&] { (void)Image(4, -1, 3); }, "Image::Image",
                            "size 4x-1 must be at least 1x1");
  expect_precondition_error([&] { (void)Image(4, 4, 0); }, "Image::Image",
                            "channels 0 must be 1..4");
  expect_precondition_error([&] { (void)Image(4, 4, 5); }, "Image::Image",
                            "channels 5 must be 1..4");
  expect_precondition_error([&] { (void)Image16(4, 4, 5); }, "Image16::Image16",
                            "channels 5 must be 1..4");
  try {
    Image(2, 2, 7);
    FAIL() << "no exception";
  } catch (const PreconditionError& e) {
    EXPECT_NE(std::string(e.what()).find("channels 7 must be 1..4"), std::string::npos) << e.what();
  }
}

TEST(Image, RowOutsideTheImageThrowsPreconditionError) {
  Image image(2, 2, 1);
  expect_precondition_error([&] { (void)image.row(2); }, "Image::row", "row 2 outside [0, 2)");
  expect_precondition_error([&] { (void)image.row(-1); }, "Image::row", "row -1 outside [0, 2)");
  const Image16 image16(2, 2, 1);
  expect_precondition_error([&] { (void)image16.row(2); }, "Image16::row", "row 2 outside [0, 2)");
}

TEST(Image, WideningIsExactAndNarrowingRoundsBack) {
  Image image(256, 1, 1);
  for (int v = 0; v < 256; ++v) image.pixels[static_cast<std::size_t>(v)] = static_cast<std::uint8_t>(v);
  const Image16 wide = to_image16(image);
  EXPECT_EQ(wide.pixels[0], 0);
  EXPECT_EQ(wide.pixels[1], 257);
  EXPECT_EQ(wide.pixels[255], 65535);
  EXPECT_EQ(to_image8(wide), image);
}

TEST(Image, NarrowingRoundsToNearest) {
  Image16 image(5, 1, 1);
  // 128 / 257 = 0.498 -> 0; 129 / 257 = 0.502 -> 1; 385 / 257 = 1.498 -> 1; 386 -> 2.
  image.pixels = {128, 129, 385, 386, 65535};
  const Image narrow = to_image8(image);
  EXPECT_EQ(narrow.pixels, (std::vector<std::uint8_t>{0, 1, 1, 2, 255}));
}

TEST(Image, ConvertChannelsExpandsGreyAndAddsOpaqueAlpha) {
  Image grey(1, 1, 1);
  grey.pixels = {90};
  EXPECT_EQ(convert_channels(grey, 4).pixels, (std::vector<std::uint8_t>{90, 90, 90, 255}));
  EXPECT_EQ(convert_channels(grey, 3).pixels, (std::vector<std::uint8_t>{90, 90, 90}));
  Image grey_alpha(1, 1, 2);
  grey_alpha.pixels = {90, 10};
  EXPECT_EQ(convert_channels(grey_alpha, 4).pixels, (std::vector<std::uint8_t>{90, 90, 90, 10}));
  Image16 grey16(1, 1, 1);
  grey16.pixels = {1234};
  EXPECT_EQ(convert_channels(grey16, 4).pixels,
            (std::vector<std::uint16_t>{1234, 1234, 1234, 65535}));
}

TEST(Image, ConvertChannelsToGreyUsesRec601Luma) {
  Image rgba(1, 1, 4);
  rgba.pixels = {200, 100, 50, 7};
  // 0.299 * 200 + 0.587 * 100 + 0.114 * 50 = 59.8 + 58.7 + 5.7 = 124.2 -> 124
  EXPECT_EQ(convert_channels(rgba, 1).pixels, (std::vector<std::uint8_t>{124}));
  EXPECT_EQ(convert_channels(rgba, 2).pixels, (std::vector<std::uint8_t>{124, 7}));
  EXPECT_EQ(convert_channels(rgba, 3).pixels, (std::vector<std::uint8_t>{200, 100, 50}));
  expect_precondition_error([&] { (void)convert_channels(rgba, 0); }, "convert_channels",
                            "channels 0 must be 1..4");
}

TEST(Image, PrintsItsSize) {
  std::ostringstream out;
  out << Image(4, 3, 2);
  EXPECT_EQ(out.str(), "Image(4x3, 2 channels)");
}

}  // namespace
}  // namespace quatcam::image
