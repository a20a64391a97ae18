#include "image/png_io.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <png.h>

#include <csetjmp>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "base/error.h"
#include "compare/image_compare.h"
#include "image/image.h"
#include "support/expect_error.h"
#include "support/scratch_dir.h"
#include "test_paths.h"

namespace quatcam::image {
namespace {

using quatcam::test::expect_precondition_error;

namespace fs = std::filesystem;

std::vector<char> file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void put_bytes(const fs::path& path, const std::vector<char>& bytes) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::vector<fs::path> folder_entries(const fs::path& dir) {
  std::vector<fs::path> out;
  for (const auto& entry : fs::directory_iterator(dir)) out.push_back(entry.path().filename());
  return out;
}

// Every sample different, so a swapped row, channel or byte shows.
Image pattern8(int width, int height, int channels) {
  Image image(width, height, channels);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = static_cast<std::uint8_t>((i * 37 + 11) % 256);
  return image;
}

Image16 pattern16(int width, int height, int channels) {
  Image16 image(width, height, channels);
  for (std::size_t i = 0; i < image.pixels.size(); ++i)
    image.pixels[i] = static_cast<std::uint16_t>((i * 40503 + 4097) % 65536);
  return image;
}

// ---- an independent PNG writer, straight libpng, for formats quatcam does not write ----------

struct RawPng {
  int width = 0;
  int height = 0;
  int bit_depth = 8;
  int color_type = PNG_COLOR_TYPE_RGB;
  int interlace = PNG_INTERLACE_NONE;
  std::vector<std::uint8_t> bytes;  // packed rows as PNG stores them (16-bit big-endian)
  std::vector<png_color> palette;
  std::vector<png_byte> trns_alpha;  // palette entries' alpha
  png_color_16 trns_colour{};        // for grey / RGB
  bool has_trns_colour = false;
  std::vector<std::pair<std::string, std::string>> text_after_image;  // tEXt after IDAT
};

struct RawJob {
  const RawPng* png;
  std::FILE* file;
  png_bytepp rows;
  png_textp text;
  int text_count;
};

// Only trivially destructible objects live here, so libpng's longjmp skips no destructor.
bool write_raw_c(png_structp png, png_infop info, const RawJob* job) {
  if (setjmp(png_jmpbuf(png))) return false;
  const RawPng& raw = *job->png;
  png_init_io(png, job->file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(raw.width), static_cast<png_uint_32>(raw.height),
               raw.bit_depth, raw.color_type, raw.interlace, PNG_COMPRESSION_TYPE_DEFAULT,
               PNG_FILTER_TYPE_DEFAULT);
  if (!raw.palette.empty())
    png_set_PLTE(png, info, raw.palette.data(), static_cast<int>(raw.palette.size()));
  if (!raw.trns_alpha.empty())
    png_set_tRNS(png, info, raw.trns_alpha.data(), static_cast<int>(raw.trns_alpha.size()), nullptr);
  if (raw.has_trns_colour) png_set_tRNS(png, info, nullptr, 0, &raw.trns_colour);
  png_write_info(png, info);
  png_write_image(png, job->rows);
  if (job->text_count > 0) png_set_text(png, info, job->text, job->text_count);
  png_write_end(png, info);  // text set after png_write_info goes after the image data
  return true;
}

void write_raw_png(const fs::path& path, const RawPng& raw) {
  const std::size_t row_bytes = raw.bytes.size() / static_cast<std::size_t>(raw.height);
  std::vector<png_bytep> rows;
  for (int y = 0; y < raw.height; ++y)
    rows.push_back(const_cast<png_bytep>(raw.bytes.data() + static_cast<std::size_t>(y) * row_bytes));
  std::vector<png_text> text(raw.text_after_image.size());
  for (std::size_t i = 0; i < text.size(); ++i) {
    text[i] = png_text{};
    text[i].compression = PNG_TEXT_COMPRESSION_NONE;
    text[i].key = const_cast<char*>(raw.text_after_image[i].first.c_str());
    text[i].text = const_cast<char*>(raw.text_after_image[i].second.c_str());
    text[i].text_length = raw.text_after_image[i].second.size();
  }
  std::FILE* file = std::fopen(path.c_str(), "wb");
  ASSERT_NE(file, nullptr);
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, nullptr, nullptr, nullptr);
  png_infop info = png_create_info_struct(png);
  const RawJob job{&raw, file, rows.data(), text.data(), static_cast<int>(text.size())};
  const bool ok = write_raw_c(png, info, &job);
  png_destroy_write_struct(&png, &info);
  std::fclose(file);
  ASSERT_TRUE(ok) << "the test's own libpng writer failed";
}

// ---- round trips ------------------------------------------------------------------------------

TEST(PngIo, RoundTripsEightBitImagesOfEveryChannelCount) {
  const fs::path dir = scratch_dir();
  for (int channels = 1; channels <= 4; ++channels) {
    SCOPED_TRACE(channels);
    const Image image = pattern8(7, 5, channels);
    const fs::path path = dir / fmt::format("c{}.png", channels);
    write_png(path, image);
    EXPECT_EQ(read_png(path), image);
    EXPECT_EQ(read_png16(path), to_image16(image));  // precise reader widens exactly
  }
}

TEST(PngIo, RoundTripsSixteenBitImagesOfEveryChannelCount) {
  const fs::path dir = scratch_dir();
  for (int channels = 1; channels <= 4; ++channels) {
    SCOPED_TRACE(channels);
    const Image16 image = pattern16(6, 4, channels);
    const fs::path path = dir / fmt::format("c{}.png", channels);
    write_png(path, image);
    EXPECT_EQ(read_png16(path), image);
    EXPECT_EQ(read_png(path), to_image8(image));  // 8-bit reader rounds to nearest
  }
}

TEST(PngIo, IdenticalInputGivesByteIdenticalFiles) {
  const fs::path dir = scratch_dir();
  const Image image = pattern8(33, 17, 3);
  const std::vector<PngText> text = {{"Software", "quatcam 0.1.0"}, {"Frame", "12"}};
  write_png(dir / "a.png", image, text);
  write_png(dir / "b.png", image, text);
  const auto a = file_bytes(dir / "a.png");
  ASSERT_GT(a.size(), 8u);
  EXPECT_EQ(a, file_bytes(dir / "b.png"));
  // And no time chunk, which would make two runs differ.
  EXPECT_EQ(std::string(a.begin(), a.end()).find("tIME"), std::string::npos);
}

TEST(PngIo, TextChunksReadBackInOrder) {
  const fs::path dir = scratch_dir();
  const std::vector<PngText> text = {{"Software", "quatcam 0.1.0"},
                                     {"Scene", "scènes/démo.yaml"},  // non-ASCII -> iTXt
                                     {"Pose", "wxyz(1, 0, 0, 0)"}};
  write_png(dir / "t.png", pattern8(2, 2, 4), text);
  EXPECT_EQ(read_png_text(dir / "t.png"), text);
  write_png(dir / "none.png", pattern8(2, 2, 4));
  EXPECT_TRUE(read_png_text(dir / "none.png").empty());
}

TEST(PngIo, BadTextKeyIsAPreconditionErrorAndWritesNothing) {
  const fs::path dir = scratch_dir();
  const Image image = pattern8(2, 2, 3);
  expect_precondition_error([&] { (void)write_png(dir / "k.png", image, {{"", "x"}}); },
                            "write_png", "text key '' must be 1..79 printable ASCII characters");
  expect_precondition_error([&] { (void)write_png(dir / "k.png", image, {{" lead", "x"}}); },
                            "write_png",
                            "text key ' lead' must be 1..79 printable ASCII characters");
  expect_precondition_error(
      [&] {
        (void)write_png(dir / "k.png", image, {{std::string(80, 'k'), "x"}});
      },
      "write_png", "text key '" + std::string(80, 'k') + "' must be 1..79");
  expect_precondition_error(
      [&] {
        (void)write_png(dir / "k.png", image, {{"ok", std::string("a\0b", 3)}});
      },
      "write_png", "text value for 'ok' contains NUL");
  EXPECT_TRUE(folder_entries(dir).empty());
}

TEST(PngIo, EmptyImageIsAPreconditionError) {
  const fs::path dir = scratch_dir();
  expect_precondition_error([&] { (void)write_png(dir / "e.png", Image{}); }, "write_png",
                            "size 0x0 must be at least 1x1");
  EXPECT_TRUE(folder_entries(dir).empty());
}

// ---- atomic writing ---------------------------------------------------------------------------

TEST(PngIo, WriteIntoMissingFolderThrowsErrorAndLeavesNothing) {
  const fs::path dir = scratch_dir();
  const fs::path target = dir / "no_such_folder" / "frame_0000.png";
  try {
    write_png(target, pattern8(4, 4, 3));
    FAIL() << "no exception";
  } catch (const InputError& e) {
    FAIL() << "a disk failure is not bad input: " << e.what();
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(target.string()), std::string::npos) << what;
    EXPECT_NE(what.find("No such file or directory"), std::string::npos) << what;
  }
  EXPECT_FALSE(fs::exists(target.parent_path()));
  EXPECT_TRUE(folder_entries(dir).empty());
}

TEST(PngIo, WriteOntoADirectoryThrowsErrorAndRemovesTheTemporaryFile) {
  // Tests run as root, so permissions cannot force a failure; renaming a file onto a
  // directory fails for root too, after the temporary file has been written in full.
  const fs::path dir = scratch_dir();
  const fs::path target = dir / "taken.png";
  fs::create_directory(target);
  try {
    write_png(target, pattern8(4, 4, 3));
    FAIL() << "no exception";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find(target.string()), std::string::npos) << what;
    EXPECT_NE(what.find("Is a directory"), std::string::npos) << what;
  }
  EXPECT_EQ(folder_entries(dir), std::vector<fs::path>{"taken.png"});
  EXPECT_TRUE(fs::is_directory(target));
  EXPECT_TRUE(fs::is_empty(target));
}

TEST(PngIo, WriteReplacesAnExistingFileWhole) {
  const fs::path dir = scratch_dir();
  const fs::path target = dir / "frame.png";
  put_bytes(target, std::vector<char>(100000, 'x'));  // longer than the PNG
  const Image image = pattern8(3, 3, 3);
  write_png(target, image);
  EXPECT_EQ(read_png(target), image);
  EXPECT_EQ(folder_entries(dir), std::vector<fs::path>{"frame.png"});
}

// ---- bad files --------------------------------------------------------------------------------

// Expects read_png to throw InputError whose location is the file and whose message has `part`.
void expect_input_error(const fs::path& path, const std::string& part) {
  for (int reader = 0; reader < 3; ++reader) {
    SCOPED_TRACE(reader);
    try {
      if (reader == 0) read_png(path);
      if (reader == 1) read_png16(path);
      if (reader == 2) read_png_text(path);
      ADD_FAILURE() << "no exception for " << path;
    } catch (const InputError& e) {
      EXPECT_EQ(e.loc().file, path.string());
      const std::string what = e.what();
      EXPECT_EQ(what.rfind(path.string() + ": ", 0), 0u) << what;
      EXPECT_NE(what.find(part), std::string::npos) << what;
    }
  }
}

TEST(PngIo, MissingFileIsAnInputErrorNamingIt) {
  expect_input_error(scratch_dir() / "missing.png", "No such file or directory");
}

TEST(PngIo, DirectoryIsAnInputError) {
  expect_input_error(scratch_dir(), "Is a directory");
}

TEST(PngIo, FileThatIsNotAPngIsAnInputError) {
  const fs::path dir = scratch_dir();
  put_bytes(dir / "text.png", {'h', 'e', 'l', 'l', 'o', ' ', 'w', 'o', 'r', 'l', 'd', '\n'});
  expect_input_error(dir / "text.png", "not a PNG file");
  put_bytes(dir / "empty.png", {});
  expect_input_error(dir / "empty.png", "empty");
}

TEST(PngIo, TruncatedPngIsAnInputErrorNamingTheFile) {
  const fs::path dir = scratch_dir();
  write_png(dir / "whole.png", pattern8(40, 30, 3), {{"Software", "quatcam"}});
  const std::vector<char> whole = file_bytes(dir / "whole.png");
  // Inside the header, inside the image data, and just before IEND's end.
  for (const std::size_t keep : {std::size_t{20}, whole.size() / 2, whole.size() - 20}) {
    SCOPED_TRACE(keep);
    const fs::path cut = dir / fmt::format("cut_{}.png", keep);
    put_bytes(cut, std::vector<char>(whole.begin(), whole.begin() + static_cast<long>(keep)));
    expect_input_error(cut, "corrupt PNG");
  }
}

// Found by the png fuzz target: a 93-byte file whose second tEXt chunk declares 704,643,152
// bytes made libpng allocate and fill 690 MB (9 s) before it failed on the short read.
TEST(PngIo, ChunkLongerThanTheFileIsRefusedBeforeLibpngAllocatesIt) {
  const fs::path finding = fs::path(test::kSourceDir) / "tests/fuzz/corpus/png/finding_text_chunk_claims_2gb.png";
  expect_input_error(finding, "corrupt PNG: chunk 'tEXt' at byte 68 declares 704643152 bytes, but the file ends 17 bytes after it");
}

TEST(PngIo, CorruptImageDataIsAnInputErrorWithLibpngsMessage) {
  const fs::path dir = scratch_dir();
  write_png(dir / "good.png", pattern8(40, 30, 3));
  std::vector<char> bytes = file_bytes(dir / "good.png");
  const std::string as_text(bytes.begin(), bytes.end());
  const std::size_t idat = as_text.find("IDAT");
  ASSERT_NE(idat, std::string::npos);
  bytes[idat + 10] = static_cast<char>(bytes[idat + 10] ^ 0x5a);  // inside the compressed data
  put_bytes(dir / "bad.png", bytes);
  expect_input_error(dir / "bad.png", "IDAT");  // libpng: "IDAT: CRC error"
}

// ---- formats that only other programs write ---------------------------------------------------

TEST(PngIo, ReadsPaletteAsRgbAndPaletteWithTransparencyAsRgba) {
  const fs::path dir = scratch_dir();
  RawPng raw;
  raw.width = 4;
  raw.height = 1;
  raw.bit_depth = 2;  // four entries, packed four pixels to a byte
  raw.color_type = PNG_COLOR_TYPE_PALETTE;
  raw.palette = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {10, 20, 30}};
  raw.bytes = {0b00'01'10'11};  // entries 0, 1, 2, 3
  write_raw_png(dir / "palette.png", raw);
  const Image rgb = read_png(dir / "palette.png");
  EXPECT_EQ(rgb.channels, 3);
  EXPECT_EQ(rgb.pixels,
            (std::vector<std::uint8_t>{255, 0, 0, 0, 255, 0, 0, 0, 255, 10, 20, 30}));
  EXPECT_EQ(read_png16(dir / "palette.png"), to_image16(rgb));

  raw.trns_alpha = {0, 128};  // entries 2 and 3 stay opaque
  write_raw_png(dir / "palette_trns.png", raw);
  const Image rgba = read_png(dir / "palette_trns.png");
  EXPECT_EQ(rgba.channels, 4);
  EXPECT_EQ(rgba.pixels, (std::vector<std::uint8_t>{255, 0, 0, 0, 0, 255, 0, 128, 0, 0, 255, 255,
                                                    10, 20, 30, 255}));
}

// Issue 6: a palette PNG and an RGB PNG of the same picture are the same image to compare,
// and one changed palette entry is seen in every pixel that uses it.
TEST(PngIo, PaletteAndRgbFilesOfOnePictureCompareEqual) {
  const fs::path dir = scratch_dir();
  RawPng palette;
  palette.width = 4;
  palette.height = 2;
  palette.bit_depth = 8;
  palette.color_type = PNG_COLOR_TYPE_PALETTE;
  palette.palette = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {10, 20, 30}};
  palette.bytes = {0, 1, 2, 3, 3, 2, 1, 0};
  write_raw_png(dir / "palette.png", palette);
  Image rgb(4, 2, 3);
  const std::uint8_t colours[4][3] = {{255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {10, 20, 30}};
  for (std::size_t i = 0; i < palette.bytes.size(); ++i) {
    for (std::size_t c = 0; c < 3; ++c) rgb.pixels[3 * i + c] = colours[palette.bytes[i]][c];
  }
  write_png(dir / "rgb.png", rgb);
  const compare::Comparison same = compare::compare_files(dir / "palette.png", dir / "rgb.png", compare::CompareOptions{});
  EXPECT_TRUE(same.passed);
  EXPECT_EQ(same.max_delta, 0);
  EXPECT_FALSE(same.psnr.has_value());

  palette.palette[3] = {13, 20, 30};  // entry 3 (two pixels) off by 3 in red
  write_raw_png(dir / "palette_changed.png", palette);
  const compare::Comparison changed = compare::compare_files(dir / "palette_changed.png", dir / "rgb.png", compare::CompareOptions{});
  EXPECT_FALSE(changed.passed);
  EXPECT_EQ(changed.max_delta, 3);
  EXPECT_EQ(changed.differing_pixels, 2);
  EXPECT_DOUBLE_EQ(changed.mean_delta, 2.0 * 3.0 / 24.0);  // two samples of 24 differ by 3
}

TEST(PngIo, ReadsSixteenBitGreyAndRgbaExactlyAndRoundsThemToEightBits) {
  const fs::path dir = scratch_dir();
  RawPng grey;
  grey.width = 3;
  grey.height = 1;
  grey.bit_depth = 16;
  grey.color_type = PNG_COLOR_TYPE_GRAY;
  grey.bytes = {0x12, 0x34, 0x00, 0x80, 0xff, 0xff};  // 4660, 128, 65535
  write_raw_png(dir / "grey16.png", grey);
  const Image16 g16 = read_png16(dir / "grey16.png");
  EXPECT_EQ(g16.channels, 1);
  EXPECT_EQ(g16.pixels, (std::vector<std::uint16_t>{4660, 128, 65535}));
  // 4660 / 257 = 18.13 -> 18; 128 / 257 = 0.498 -> 0
  EXPECT_EQ(read_png(dir / "grey16.png").pixels, (std::vector<std::uint8_t>{18, 0, 255}));

  RawPng rgba;
  rgba.width = 1;
  rgba.height = 1;
  rgba.bit_depth = 16;
  rgba.color_type = PNG_COLOR_TYPE_RGB_ALPHA;
  rgba.bytes = {0x00, 0x01, 0x01, 0x01, 0x80, 0x00, 0xab, 0xcd};
  write_raw_png(dir / "rgba16.png", rgba);
  const Image16 c16 = read_png16(dir / "rgba16.png");
  EXPECT_EQ(c16.channels, 4);
  EXPECT_EQ(c16.pixels, (std::vector<std::uint16_t>{1, 257, 32768, 0xabcd}));
  // 1 -> 0, 257 -> 1, 32768 / 257 = 127.5 -> 128 (half-way never happens exactly), 43981 -> 171
  EXPECT_EQ(read_png(dir / "rgba16.png").pixels, (std::vector<std::uint8_t>{0, 1, 128, 171}));
}

TEST(PngIo, ReadsLowBitDepthGreyScaledToFullRange) {
  const fs::path dir = scratch_dir();
  RawPng raw;
  raw.width = 8;
  raw.height = 1;
  raw.bit_depth = 1;
  raw.color_type = PNG_COLOR_TYPE_GRAY;
  raw.bytes = {0b1010'0001};
  write_raw_png(dir / "grey1.png", raw);
  const Image image = read_png(dir / "grey1.png");
  EXPECT_EQ(image.channels, 1);
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{255, 0, 255, 0, 0, 0, 0, 255}));
}

TEST(PngIo, TransparencyKeyOnGreyAddsAnAlphaChannel) {
  const fs::path dir = scratch_dir();
  RawPng raw;
  raw.width = 2;
  raw.height = 1;
  raw.color_type = PNG_COLOR_TYPE_GRAY;
  raw.bytes = {7, 200};
  raw.trns_colour.gray = 7;
  raw.has_trns_colour = true;
  write_raw_png(dir / "grey_trns.png", raw);
  const Image image = read_png(dir / "grey_trns.png");
  EXPECT_EQ(image.channels, 2);
  EXPECT_EQ(image.pixels, (std::vector<std::uint8_t>{7, 0, 200, 255}));
}

TEST(PngIo, ReadsInterlacedImages) {
  const fs::path dir = scratch_dir();
  const Image image = pattern8(13, 11, 3);
  RawPng raw;
  raw.width = image.width;
  raw.height = image.height;
  raw.color_type = PNG_COLOR_TYPE_RGB;
  raw.interlace = PNG_INTERLACE_ADAM7;
  raw.bytes = image.pixels;
  write_raw_png(dir / "adam7.png", raw);
  EXPECT_EQ(read_png(dir / "adam7.png"), image);
}

TEST(PngIo, ReadsTextAfterTheImageDataAndLatin1AsUtf8) {
  const fs::path dir = scratch_dir();
  RawPng raw;
  raw.width = 1;
  raw.height = 1;
  raw.color_type = PNG_COLOR_TYPE_GRAY;
  raw.bytes = {0};
  raw.text_after_image = {{"Comment", "caf\xe9"}};  // Latin-1 e acute
  write_raw_png(dir / "late_text.png", raw);
  EXPECT_EQ(read_png_text(dir / "late_text.png"),
            (std::vector<PngText>{{"Comment", "caf\xc3\xa9"}}));
}

}  // namespace
}  // namespace quatcam::image
