// Texture decoding with stb_image: every input becomes 8-bit RGBA, rows top first; bytes that
// are no image and files that cannot be read are InputErrors that name them.

#include <gtest/gtest.h>

#include <array>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "base/error.h"
#include "image/png_io.h"
#include "image/texture_decode.h"
#include "support/expect_error.h"
#include "test_paths.h"

namespace quatcam::image::test {
namespace {

namespace fs = std::filesystem;

std::vector<std::uint8_t> bytes_of(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A PNG of `image` written by quatcam's own writer, read back as bytes.
std::vector<std::uint8_t> png_bytes(const Image& image, const std::string& name) {
  const fs::path file = fs::path(quatcam::test::kBinaryDir) / name;
  write_png(file, image);
  std::vector<std::uint8_t> out = bytes_of(file);
  fs::remove(file);
  return out;
}

TEST(TextureDecode, RgbaPngKeepsEveryPixelAndRowsTopFirst) {
  Image image(3, 2, 4);
  for (std::size_t i = 0; i < image.pixels.size(); ++i) image.pixels[i] = static_cast<std::uint8_t>(17 * i + 3);
  const Image decoded = decode_texture(png_bytes(image, "texture_decode_rgba.png"), "rgba.png");
  EXPECT_EQ(decoded, image);
}

TEST(TextureDecode, GreyAndRgbBecomeRgbaWithOpaqueAlpha) {
  Image grey(2, 2, 1);
  grey.pixels = {0, 80, 160, 255};
  const Image decoded = decode_texture(png_bytes(grey, "texture_decode_grey.png"), "grey.png");
  ASSERT_EQ(decoded.channels, 4);
  for (int i = 0; i < 4; ++i) {
    const std::array<std::uint8_t, 4> expected{grey.pixels[i], grey.pixels[i], grey.pixels[i], 255};
    for (int c = 0; c < 4; ++c) EXPECT_EQ(decoded.pixels[static_cast<std::size_t>(4 * i + c)], expected[static_cast<std::size_t>(c)]);
  }
}

TEST(TextureDecode, JpegOfAssimpTestModelsDecodes) {
  const Image decoded = decode_texture_file(fs::path(quatcam::test::kAssimpModelsDir) / "OBJ/SpiderTex.jpg");
  EXPECT_GT(decoded.width, 0);
  EXPECT_GT(decoded.height, 0);
  EXPECT_EQ(decoded.channels, 4);
  EXPECT_EQ(decoded.pixels[3], 255);  // JPEG has no alpha: opaque
}

TEST(TextureDecode, BytesThatAreNoImageAreAnInputErrorNamingTheSource) {
  const std::vector<std::uint8_t> text{'n', 'o', 't', ' ', 'a', 'n', ' ', 'i', 'm', 'a', 'g', 'e'};
  quatcam::test::expect_throws<InputError>([&] { decode_texture(text, "'notes.png'"); },
                                           "cannot decode texture 'notes.png': ");
  quatcam::test::expect_throws<InputError>([&] { decode_texture({}, "'empty.png'"); },
                                           "cannot decode texture 'empty.png': it is empty");
}

TEST(TextureDecode, TruncatedPngIsAnInputError) {
  Image image(16, 16, 4);
  std::vector<std::uint8_t> bytes = png_bytes(image, "texture_decode_truncated.png");
  bytes.resize(bytes.size() / 2);
  quatcam::test::expect_throws<InputError>([&] { decode_texture(bytes, "'half.png'"); },
                                           "cannot decode texture 'half.png'");
}

TEST(TextureDecode, MissingFileIsAnInputErrorNamingIt) {
  quatcam::test::expect_throws<InputError>([] { decode_texture_file("/nonexistent/logo.png"); },
                                           "cannot read texture '/nonexistent/logo.png': No such file");
}

}  // namespace
}  // namespace quatcam::image::test
