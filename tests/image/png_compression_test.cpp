// PngCompression: the names, and that every setting keeps the pixels and is deterministic.

#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>

#include <fmt/format.h>

#include "image/png_io.h"

namespace quatcam::image {
namespace {

namespace fs = std::filesystem;

/// A smooth gradient with a hard edge, like a rendered frame.
Image test_frame() {
  Image out(120, 80, 3);
  for (int y = 0; y < out.height; ++y) {
    std::uint8_t* row = out.row(y);
    for (int x = 0; x < out.width; ++x) {
      const bool inside = (x - 60) * (x - 60) + (y - 40) * (y - 40) < 900;
      row[3 * x] = static_cast<std::uint8_t>(inside ? 200 - y : 26);
      row[3 * x + 1] = static_cast<std::uint8_t>(inside ? 100 + x / 2 : 26);
      row[3 * x + 2] = static_cast<std::uint8_t>(inside ? x + y : 32);
    }
  }
  return out;
}

TEST(PngCompression, NamesRoundTripAndOthersAreRefused) {
  for (const PngCompression c : {PngCompression::fast, PngCompression::standard, PngCompression::small}) {
    EXPECT_EQ(parse_png_compression(png_compression_name(c)), c);
  }
  EXPECT_EQ(png_compression_name(PngCompression::standard), "default");
  EXPECT_EQ(parse_png_compression("standard"), std::nullopt);
  EXPECT_EQ(parse_png_compression("Fast"), std::nullopt);
  EXPECT_EQ(parse_png_compression(""), std::nullopt);
}

TEST(PngCompression, EverySettingKeepsThePixelsAndEncodePngIsWritePng) {
  std::string name = (fs::temp_directory_path() / "quatcam_png_compression_XXXXXX").string();
  const fs::path dir = mkdtemp(name.data());
  const Image frame = test_frame();
  const std::vector<PngText> text = {{"Software", "quatcam test"}};
  for (const PngCompression c : {PngCompression::fast, PngCompression::standard, PngCompression::small}) {
    const fs::path file = dir / fmt::format("{}.png", png_compression_name(c));
    write_png(file, frame, text, 300.0, c);
    EXPECT_EQ(read_png(file), frame) << png_compression_name(c);
    EXPECT_EQ(read_png_text(file), text);
    std::ifstream in(file, std::ios::binary);
    const std::string bytes{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    EXPECT_EQ(encode_png(frame, text, 300.0, c), bytes) << png_compression_name(c);
    EXPECT_EQ(encode_png(frame, text, 300.0, c), encode_png(frame, text, 300.0, c));  // deterministic
  }
  // The default is the standard setting.
  EXPECT_EQ(encode_png(frame, text), encode_png(frame, text, std::nullopt, PngCompression::standard));
  EXPECT_NE(encode_png(frame, text, std::nullopt, PngCompression::fast), encode_png(frame, text));
  fs::remove_all(dir);
}

}  // namespace
}  // namespace quatcam::image
