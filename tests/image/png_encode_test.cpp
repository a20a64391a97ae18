// The PNG writer (image/detail/png_encode.h): every filter and bit depth decodes to the input
// with libpng, and the chunks around the image data are the ones libpng writes.

#include "image/detail/png_encode.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <libdeflate.h>
#include <png.h>

#include <algorithm>
#include <csetjmp>
#include <set>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "image/png_io.h"
#include "support/scratch_dir.h"

namespace quatcam::image {
namespace {

namespace fs = std::filesystem;
using detail::PngEncoding;
using detail::PngFilter;

/// A smooth gradient, a hard-edged disc with some noise, and a strip of noise of four values
/// (many ties between Paeth's predictors), so that every filter has work to do.
Image16 test_picture(int width, int height, int channels) {
  Image16 out(width, height, channels);
  std::uint32_t noise = 12345;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      const bool disc = (x - width / 2) * (x - width / 2) + (y - height / 2) * (y - height / 2) < width * height / 8;
      for (int c = 0; c < channels; ++c) {
        noise = noise * 1664525u + 1013904223u;
        const int smooth = 300 * x + 170 * y + 9000 * c;
        const int value = x < width / 4 ? static_cast<int>(noise >> 30) * 257
                          : disc        ? 40000 - 50 * y + static_cast<int>(noise >> 28)
                                        : smooth;
        out.pixels[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) *
                       static_cast<std::size_t>(channels) +
                   static_cast<std::size_t>(c)] = static_cast<std::uint16_t>(value & 0xffff);
      }
    }
  }
  return out;
}

/// The rows as the PNG stores them: bytes, or 16-bit samples big-endian.
std::vector<std::uint8_t> png_rows(const Image16& image, int bit_depth) {
  std::vector<std::uint8_t> out;
  for (const std::uint16_t v : image.pixels) {
    if (bit_depth == 16) out.push_back(static_cast<std::uint8_t>(v >> 8));
    out.push_back(static_cast<std::uint8_t>(v & 0xff));
  }
  return out;
}

void put_file(const fs::path& path, const std::string& bytes) {
  std::ofstream(path, std::ios::binary) << bytes;
}

struct Chunk {
  std::string type;
  std::string bytes;  // length, type, data and CRC, as in the file
};

std::vector<Chunk> chunks(const std::string& png) {
  std::vector<Chunk> out;
  std::size_t at = 8;
  while (at + 12 <= png.size()) {
    const auto b = [&](std::size_t i) { return static_cast<std::uint32_t>(static_cast<unsigned char>(png[at + i])); };
    const std::size_t length = (b(0) << 24) | (b(1) << 16) | (b(2) << 8) | b(3);
    out.push_back({png.substr(at + 4, 4), png.substr(at, 12 + length)});
    at += 12 + length;
  }
  return out;
}

// ---- the reference: straight libpng, as png_io.cpp wrote PNGs before libdeflate -------------

struct LibpngJob {
  int width, height, bit_depth, color_type;
  png_bytepp rows;
  png_textp text;
  int text_count;
  png_uint_32 pixels_per_metre;
  std::string* out;
};

void append_bytes(png_structp png, png_bytep data, std::size_t length) {
  static_cast<std::string*>(png_get_io_ptr(png))->append(reinterpret_cast<const char*>(data), length);
}
void no_flush(png_structp) {}

// Only trivially destructible objects live here, so libpng's longjmp skips no destructor.
bool write_libpng_c(png_structp png, png_infop info, const LibpngJob* job) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_set_write_fn(png, job->out, append_bytes, no_flush);
  png_set_IHDR(png, info, static_cast<png_uint_32>(job->width), static_cast<png_uint_32>(job->height), job->bit_depth,
               job->color_type, PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  if (job->text_count > 0) png_set_text(png, info, job->text, job->text_count);
  if (job->pixels_per_metre > 0)
    png_set_pHYs(png, info, job->pixels_per_metre, job->pixels_per_metre, PNG_RESOLUTION_METER);
  png_write_info(png, info);
  png_write_image(png, job->rows);
  png_write_end(png, nullptr);
  return true;
}

std::string libpng_file(int width, int height, int channels, int bit_depth, std::vector<std::uint8_t>& bytes,
                        const std::vector<PngText>& text, png_uint_32 pixels_per_metre) {
  static constexpr int kColorTypes[] = {PNG_COLOR_TYPE_GRAY, PNG_COLOR_TYPE_GRAY_ALPHA, PNG_COLOR_TYPE_RGB,
                                        PNG_COLOR_TYPE_RGB_ALPHA};
  const std::size_t row_bytes = bytes.size() / static_cast<std::size_t>(height);
  std::vector<png_bytep> rows;
  for (int y = 0; y < height; ++y) rows.push_back(bytes.data() + static_cast<std::size_t>(y) * row_bytes);
  std::vector<png_text> chunks(text.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    std::memset(&chunks[i], 0, sizeof chunks[i]);
    const bool ascii = std::all_of(text[i].value.begin(), text[i].value.end(),
                                   [](char c) { return static_cast<unsigned char>(c) < 0x80; });
    chunks[i].compression = ascii ? PNG_TEXT_COMPRESSION_NONE : PNG_ITXT_COMPRESSION_NONE;
    chunks[i].key = const_cast<char*>(text[i].key.c_str());
    chunks[i].text = const_cast<char*>(text[i].value.c_str());
    chunks[i].text_length = text[i].value.size();
  }
  std::string out;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  const LibpngJob job{width, height, bit_depth, kColorTypes[channels - 1], rows.data(), chunks.data(),
                      static_cast<int>(chunks.size()), pixels_per_metre, &out};
  const bool ok = write_libpng_c(png, info, &job);
  png_destroy_write_struct(&png, &info);
  EXPECT_TRUE(ok) << "the test's own libpng writer failed";
  return out;
}

// ---- tests -------------------------------------------------------------------------------------

TEST(PngEncode, EveryFilterChannelCountAndBitDepthDecodesWithLibpngToTheInput) {
  const fs::path dir = scratch_dir();
  const std::vector<PngEncoding> encodings = {
      {6, false, PngFilter::none}, {6, false, PngFilter::sub},   {6, false, PngFilter::up},
      {6, false, PngFilter::average}, {6, false, PngFilter::paeth}, {1, true, PngFilter::up},
      {12, true, PngFilter::up}};
  for (const int bit_depth : {8, 16}) {
    for (int channels = 1; channels <= 4; ++channels) {
      Image16 picture = test_picture(37, 23, channels);  // odd sizes: rows of every length mod 16
      if (bit_depth == 8)
        for (std::uint16_t& v : picture.pixels) v = static_cast<std::uint16_t>((v & 0xff) * 257);
      const std::vector<std::uint8_t> rows = png_rows(picture, bit_depth);
      for (const PngEncoding& encoding : encodings) {
        const std::string what = fmt::format("{}-bit, {} channels, filter {}{}, level {}", bit_depth, channels,
                                             static_cast<int>(encoding.filter), encoding.adaptive ? " adaptive" : "",
                                             encoding.libdeflate_level);
        const fs::path file = dir / "f.png";
        put_file(file, detail::encode_png_file(picture.width, picture.height, channels, bit_depth, rows.data(), {}, 0,
                                               encoding));
        EXPECT_EQ(read_png16(file), picture) << what;
      }
    }
  }
}

TEST(PngEncode, AnIncompressibleImageIsEncodedWhole) {
  // Noise deflates to more than the first buffer's eighth of the input: the second try.
  Image picture(256, 64, 3);
  std::uint32_t noise = 99;
  for (std::uint8_t& v : picture.pixels) {
    noise = noise * 1664525u + 1013904223u;
    v = static_cast<std::uint8_t>(noise >> 24);
  }
  const fs::path file = scratch_dir() / "noise.png";
  const std::string png = encode_png(picture);
  EXPECT_GT(png.size(), picture.pixels.size());  // stored, not compressed
  put_file(file, png);
  EXPECT_EQ(read_png(file), picture);
}

/// The filter-type byte of each row: the IDAT data inflated (libdeflate's decompressor).
std::vector<int> row_filters(const std::string& png, std::size_t row_bytes, std::size_t height) {
  std::string idat;
  for (const Chunk& c : chunks(png))
    if (c.type == "IDAT") idat += c.bytes.substr(8, c.bytes.size() - 12);
  std::vector<std::uint8_t> raw((row_bytes + 1) * height);
  libdeflate_decompressor* inflater = libdeflate_alloc_decompressor();
  std::size_t got = 0;
  const libdeflate_result result =
      libdeflate_zlib_decompress(inflater, idat.data(), idat.size(), raw.data(), raw.size(), &got);
  libdeflate_free_decompressor(inflater);
  EXPECT_EQ(result, LIBDEFLATE_SUCCESS);
  EXPECT_EQ(got, raw.size());
  std::vector<int> out;
  for (std::size_t y = 0; y < height; ++y) out.push_back(raw[y * (row_bytes + 1)]);
  return out;
}

TEST(PngEncode, FixedFiltersFilterEveryRowAndAdaptiveFilteringChoosesPerRow) {
  // Rows that favour different filters: a ramp along the row (Sub leaves a constant), a copy
  // of the row above (Up leaves zeros), noise.
  Image16 picture(64, 48, 3);
  std::uint32_t noise = 777;
  for (int y = 0; y < 48; ++y) {
    for (int i = 0; i < 64 * 3; ++i) {
      noise = noise * 1664525u + 1013904223u;
      std::uint16_t& v = picture.pixels[static_cast<std::size_t>(y * 64 * 3 + i)];
      if (y % 3 == 0) v = static_cast<std::uint16_t>((2 * i + 91 * y) & 0xff);
      if (y % 3 == 1) v = picture.pixels[static_cast<std::size_t>((y - 1) * 64 * 3 + i)];
      if (y % 3 == 2) v = static_cast<std::uint16_t>(noise >> 24);
    }
  }
  const std::vector<std::uint8_t> rows = png_rows(picture, 8);
  const auto filters = [&](const PngEncoding& e) {
    return row_filters(detail::encode_png_file(64, 48, 3, 8, rows.data(), {}, 0, e), 64 * 3, 48);
  };
  for (const PngFilter f : {PngFilter::none, PngFilter::sub, PngFilter::up, PngFilter::average, PngFilter::paeth}) {
    EXPECT_EQ(filters({6, false, f}), std::vector<int>(48, static_cast<int>(f)));
  }
  const std::vector<int> adaptive = filters({6, true, PngFilter::up});
  EXPECT_EQ(adaptive[1], 2) << "a copy of the row above: Up";
  EXPECT_EQ(adaptive[3], 1) << "a ramp along the row: Sub";
  EXPECT_GE(std::set<int>(adaptive.begin(), adaptive.end()).size(), 2u) << "one filter for every row";
  EXPECT_EQ(filters(detail::png_encoding(PngCompression::small)), adaptive);  // small filters adaptively
  EXPECT_EQ(filters(detail::png_encoding(PngCompression::standard)), std::vector<int>(48, 2));  // Up
  EXPECT_EQ(filters(detail::png_encoding(PngCompression::fast)), std::vector<int>(48, 2));
}

TEST(PngEncode, ChunksBesidesTheImageDataAreTheOnesLibpngWrites) {
  const std::vector<PngText> text = {{"Software", "quatcam 0.1.0"},
                                     {"quatcam:scene", "/tmp/scène.yaml"},  // UTF-8: iTXt
                                     {"Empty", ""}};
  for (const int bit_depth : {8, 16}) {
    for (int channels = 1; channels <= 4; ++channels) {
      for (const png_uint_32 pixels_per_metre : {0u, 11811u}) {
        const Image16 picture = test_picture(20, 10, channels);
        std::vector<std::uint8_t> rows = png_rows(picture, bit_depth);
        const std::string ours = detail::encode_png_file(20, 10, channels, bit_depth, rows.data(), text,
                                                         pixels_per_metre, detail::png_encoding(PngCompression::standard));
        const std::string theirs = libpng_file(20, 10, channels, bit_depth, rows, text, pixels_per_metre);
        ASSERT_EQ(ours.substr(0, 8), theirs.substr(0, 8));
        std::vector<Chunk> a = chunks(ours), b = chunks(theirs);
        std::erase_if(a, [](const Chunk& c) { return c.type == "IDAT"; });
        std::erase_if(b, [](const Chunk& c) { return c.type == "IDAT"; });
        ASSERT_EQ(a.size(), b.size()) << bit_depth << "-bit, " << channels << " channels";
        for (std::size_t i = 0; i < a.size(); ++i) {
          EXPECT_EQ(a[i].type, b[i].type) << "chunk " << i;
          EXPECT_EQ(a[i].bytes, b[i].bytes) << "chunk " << i << " (" << a[i].type << "), " << bit_depth << "-bit, "
                                            << channels << " channels, pHYs " << pixels_per_metre;
        }
      }
    }
  }
}

}  // namespace
}  // namespace quatcam::image
