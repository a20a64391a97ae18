// The ground-truth file formats read back independently: the .npy and .flo bytes against their
// published layouts, the .exr through libopenexr's reader (the C++ Imf::InputFile for the pixels,
// OpenEXRCore for the chunk table), the flow picture's colours.

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <openexr.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <limits>
#include <random>

#include "base/error.h"
#include "image/ground_truth_files.h"
#include "support/scratch_dir.h"

namespace quatcam::image {
namespace {

TEST(GroundTruthFiles, NpyHasTheVersion1HeaderAndLittleEndianFloats) {
  const std::vector<float> values = {1.5f, -2.0f, 0.0f, 3.25f, 4.0f, 5.0f};
  const std::string npy = encode_npy(values, 3, 2, 1);
  ASSERT_EQ(npy.substr(0, 8), std::string("\x93NUMPY\x01\x00", 8));
  const std::size_t header_len = static_cast<unsigned char>(npy[8]) | static_cast<unsigned char>(npy[9]) << 8;
  EXPECT_EQ((10 + header_len) % 64, 0u);
  const std::string header = npy.substr(10, header_len);
  EXPECT_EQ(header.rfind("{'descr': '<f4', 'fortran_order': False, 'shape': (2, 3), }", 0), 0u) << header;
  EXPECT_EQ(header.back(), '\n');
  ASSERT_EQ(npy.size(), 10 + header_len + values.size() * 4);
  float back[6];
  std::memcpy(back, npy.data() + 10 + header_len, sizeof back);
  for (int i = 0; i < 6; ++i) EXPECT_EQ(back[i], values[static_cast<std::size_t>(i)]);
  EXPECT_NE(encode_npy(values, 1, 2, 3).find("'shape': (2, 1, 3)"), std::string::npos);
  EXPECT_THROW((void)encode_npy(values, 4, 2, 1), PreconditionError);
}

TEST(GroundTruthFiles, FloIsMiddleburysLayout) {
  const std::vector<float> flow = {1.0f, 2.0f, -3.0f, 4.5f};
  const std::string flo = encode_flo(flow, 2, 1);
  ASSERT_EQ(flo.size(), 12u + 16u);
  EXPECT_EQ(flo.substr(0, 4), "PIEH");  // 202021.25 as a little-endian float
  std::int32_t w = 0, h = 0;
  std::memcpy(&w, flo.data() + 4, 4);
  std::memcpy(&h, flo.data() + 8, 4);
  EXPECT_EQ(w, 2);
  EXPECT_EQ(h, 1);
  float v[4];
  std::memcpy(v, flo.data() + 12, 16);
  EXPECT_EQ(v[2], -3.0f);
  EXPECT_EQ(v[3], 4.5f);
}

class ExrCompressions : public testing::TestWithParam<ExrCompression> {};

TEST_P(ExrCompressions, ExrReadsBackWithLibopenexrsReaderBitForBit) {
  const int w = 5, h = 3;
  std::vector<float> values(static_cast<std::size_t>(w * h * 3));
  for (std::size_t i = 0; i < values.size(); ++i) values[i] = 0.001f * static_cast<float>(i * i) - 0.37f;
  const std::string exr = encode_exr(values, w, h, {"R", "G", "B"}, GetParam());
  EXPECT_EQ(exr, encode_exr(values, w, h, {"R", "G", "B"}, GetParam()));  // the same bytes every time
  const std::filesystem::path file = scratch_dir() / "n.exr";
  std::ofstream(file, std::ios::binary) << exr;
  Imf::InputFile in(file.c_str());
  EXPECT_EQ(in.header().compression(), GetParam() == ExrCompression::zip ? Imf::ZIP_COMPRESSION : Imf::NO_COMPRESSION);
  const Imath::Box2i window = in.header().dataWindow();
  ASSERT_EQ(window.max.x - window.min.x + 1, w);
  ASSERT_EQ(window.max.y - window.min.y + 1, h);
  std::vector<float> back(values.size(), -99.0f);
  Imf::FrameBuffer frame;
  const char* names[3] = {"R", "G", "B"};
  for (int c = 0; c < 3; ++c) {
    ASSERT_NE(in.header().channels().findChannel(names[c]), nullptr);
    EXPECT_EQ(in.header().channels().findChannel(names[c])->type, Imf::FLOAT);
    frame.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(back.data() + c), 12, 12 * w));
  }
  in.setFrameBuffer(frame);
  in.readPixels(window.min.y, window.max.y);
  EXPECT_EQ(back, values);
}

INSTANTIATE_TEST_SUITE_P(GroundTruthFiles, ExrCompressions, testing::Values(ExrCompression::zip, ExrCompression::none),
                         [](const testing::TestParamInfo<ExrCompression>& param_info) {
                           return std::string(param_info.param == ExrCompression::zip ? "zip" : "none");
                         });

/// An .exr file read back by libopenexr's C++ reader: the compression, the size and the
/// `names` channels as 32-bit float bit patterns, interleaved in that order.
struct ExrBack {
  Imf::Compression compression = Imf::NUM_COMPRESSION_METHODS;
  int width = 0, height = 0;
  std::vector<std::uint32_t> bits;
};

ExrBack read_exr(const std::filesystem::path& file, const std::vector<std::string>& names) {
  Imf::InputFile in(file.c_str());
  ExrBack back;
  back.compression = in.header().compression();
  const Imath::Box2i window = in.header().dataWindow();
  back.width = window.max.x - window.min.x + 1;
  back.height = window.max.y - window.min.y + 1;
  const std::size_t n = names.size();
  back.bits.assign(static_cast<std::size_t>(back.width * back.height) * n, 0xdeadbeefu);
  Imf::FrameBuffer frame;
  for (std::size_t c = 0; c < n; ++c) {
    const Imf::Channel* channel = in.header().channels().findChannel(names[c]);
    EXPECT_NE(channel, nullptr) << names[c];
    if (channel) {
      EXPECT_EQ(channel->type, Imf::FLOAT) << names[c];
    }
    frame.insert(names[c], Imf::Slice(Imf::FLOAT, reinterpret_cast<char*>(back.bits.data() + c), 4 * n,
                                      4 * n * static_cast<std::size_t>(back.width)));
  }
  in.setFrameBuffer(frame);
  in.readPixels(window.min.y, window.max.y);
  return back;
}

std::vector<std::uint32_t> bits_of(const std::vector<float>& values) {
  std::vector<std::uint32_t> bits(values.size());
  std::memcpy(bits.data(), values.data(), values.size() * 4);
  return bits;
}

/// The chunk table as OpenEXRCore reads it: per chunk (first scanline, lines) whether it is
/// stored uncompressed (packed size = unpacked size).
std::vector<bool> stored_chunks(const std::filesystem::path& file) {
  exr_context_t ctxt = nullptr;
  EXPECT_EQ(exr_start_read(&ctxt, file.c_str(), nullptr), EXR_ERR_SUCCESS);
  std::vector<bool> stored;
  int chunks = 0;
  EXPECT_EQ(exr_get_chunk_count(ctxt, 0, &chunks), EXR_ERR_SUCCESS);
  exr_attr_box2i_t window;
  EXPECT_EQ(exr_get_data_window(ctxt, 0, &window), EXR_ERR_SUCCESS);
  int lines = 0;
  EXPECT_EQ(exr_get_scanlines_per_chunk(ctxt, 0, &lines), EXR_ERR_SUCCESS);
  for (int i = 0; i < chunks; ++i) {
    exr_chunk_info_t chunk;
    EXPECT_EQ(exr_read_scanline_chunk_info(ctxt, 0, window.min.y + i * lines, &chunk), EXR_ERR_SUCCESS);
    EXPECT_LE(chunk.packed_size, chunk.unpacked_size);
    stored.push_back(chunk.packed_size == chunk.unpacked_size);
  }
  exr_finish(&ctxt);
  return stored;
}

/// Floats of every kind in pixels (u, v) of `channels`: a smooth field beside a background of
/// zeros (what depth and normals look like), the edge values at fixed places, and the rows
/// from 16 on (the second ZIP chunk) random bits, which do not compress.
std::vector<float> awkward_values(int width, int height, int channels) {
  std::vector<float> values(static_cast<std::size_t>(width * height * channels));
  std::mt19937 random(20261221);  // a fixed seed: the same file every run
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) {
      for (int c = 0; c < channels; ++c) {
        float& x = values[static_cast<std::size_t>((v * width + u) * channels + c)];
        if (v >= 16) {
          x = std::bit_cast<float>(static_cast<std::uint32_t>(random()));
        } else {
          x = u < width / 2 ? 0.0f : 1.5f + 0.01f * static_cast<float>(u + 3 * v) - 0.3f * static_cast<float>(c);
        }
      }
    }
  }
  const float edges[] = {0.0f, -0.0f, -2.75f, std::numeric_limits<float>::denorm_min(), 1e-40f,
                         std::numeric_limits<float>::infinity(), -std::numeric_limits<float>::infinity(),
                         std::bit_cast<float>(0x7fc01234u), std::bit_cast<float>(0xff800001u),  // NaN payloads
                         std::numeric_limits<float>::max()};
  for (std::size_t i = 0; i < std::size(edges) && i < values.size(); ++i) values[values.size() / 2 - i] = edges[i];
  values.front() = std::bit_cast<float>(0x7f800001u);  // a signalling NaN
  values.back() = -1e-39f;  // a negative denormal
  return values;
}

struct ExrCase {
  int width, height;
  std::vector<std::string> names;
  ExrCompression compression;
};

void PrintTo(const ExrCase& c, std::ostream* os) {
  *os << fmt::format("{}x{} {} {}", c.width, c.height, fmt::join(c.names, ","), c.compression == ExrCompression::zip ? "zip" : "none");
}

class ExrAwkwardSizes : public testing::TestWithParam<ExrCase> {};

TEST_P(ExrAwkwardSizes, ReadBackBitForBitWithTheRightCompressionAndChunks) {
  const ExrCase& param = GetParam();
  const int channels = static_cast<int>(param.names.size());
  const std::vector<float> values = awkward_values(param.width, param.height, channels);
  const std::string exr = encode_exr(values, param.width, param.height, param.names, param.compression);
  EXPECT_EQ(exr, encode_exr(values, param.width, param.height, param.names, param.compression));
  const std::filesystem::path file = scratch_dir() / "awkward.exr";
  std::ofstream(file, std::ios::binary) << exr;
  const ExrBack back = read_exr(file, param.names);
  const bool zip = param.compression == ExrCompression::zip;
  EXPECT_EQ(back.compression, zip ? Imf::ZIP_COMPRESSION : Imf::NO_COMPRESSION);
  EXPECT_EQ(back.width, param.width);
  EXPECT_EQ(back.height, param.height);
  EXPECT_EQ(back.bits, bits_of(values));  // NaN payloads, signed zeros and denormals included
  const std::vector<bool> stored = stored_chunks(file);
  if (zip) {
    // 16 scanlines a chunk: the smooth first one deflates, the random bits after it are stored.
    ASSERT_EQ(stored.size(), static_cast<std::size_t>((param.height + 15) / 16));
    if (param.width * channels * 4 * 16 >= 256) {
      EXPECT_FALSE(stored.front()) << "a smooth chunk did not deflate";
    }
    if (stored.size() > 1) {
      EXPECT_TRUE(stored.back()) << "random bits deflated to fewer bytes";
    }
  } else {
    EXPECT_EQ(stored, std::vector<bool>(static_cast<std::size_t>(param.height), true));
  }
}

INSTANTIATE_TEST_SUITE_P(
    GroundTruthFiles, ExrAwkwardSizes,
    testing::Values(ExrCase{37, 23, {"Z"}, ExrCompression::zip}, ExrCase{37, 23, {"R", "G", "B"}, ExrCompression::zip},
                    ExrCase{1, 23, {"R", "G", "B"}, ExrCompression::zip}, ExrCase{1, 1, {"Z"}, ExrCompression::zip},
                    ExrCase{64, 16, {"Z"}, ExrCompression::zip}, ExrCase{37, 23, {"R", "G", "B"}, ExrCompression::none}),
    [](const testing::TestParamInfo<ExrCase>& param_info) {
      const ExrCase& c = param_info.param;
      return fmt::format("{}x{}x{}_{}", c.width, c.height, c.names.size(), c.compression == ExrCompression::zip ? "zip" : "none");
    });

TEST(GroundTruthFiles, ExrBytesDoNotDependOnWhatWasEncodedBefore) {
  // The deflater's state is per call: a file encoded after others (other sizes, other data, on
  // the same thread, as the frame writer's threads do) has the bytes it has alone.
  const std::vector<float> a = awkward_values(37, 23, 3);
  const std::vector<float> b = awkward_values(64, 16, 4);
  const std::string alone = encode_exr(a, 37, 23, {"R", "G", "B"}, ExrCompression::zip);
  for (int i = 0; i < 3; ++i) {
    (void)encode_exr(std::span<const float>(b).first(64 * 16), 64, 16, 1, {"Z"}, ExrCompression::none);
    (void)encode_exr(b, 64, 16, 4, {"R", "G", "B"}, ExrCompression::zip);
    EXPECT_EQ(encode_exr(a, 37, 23, {"R", "G", "B"}, ExrCompression::zip), alone) << i;
  }
}

TEST(GroundTruthFiles, ExrOfStridedPixelsWritesTheFirstChannelsAsPackedOnesDo) {
  const int w = 37, h = 23;
  const std::vector<float> packed = awkward_values(w, h, 3);
  std::vector<float> rgba(static_cast<std::size_t>(w * h * 4), std::bit_cast<float>(0x7fc0abcdu));
  for (std::size_t p = 0; p < static_cast<std::size_t>(w * h); ++p) {
    for (std::size_t c = 0; c < 3; ++c) rgba[4 * p + c] = packed[3 * p + c];
  }
  const std::vector<std::string> rgb = {"R", "G", "B"};
  for (const ExrCompression compression : {ExrCompression::zip, ExrCompression::none}) {
    const std::string exr = encode_exr(rgba, w, h, 4, rgb, compression);
    EXPECT_EQ(exr, encode_exr(packed, w, h, rgb, compression));  // the 4th float of a pixel is not written
    const std::filesystem::path file = scratch_dir() / "strided.exr";
    std::ofstream(file, std::ios::binary) << exr;
    EXPECT_EQ(read_exr(file, rgb).bits, bits_of(packed));
  }
  EXPECT_THROW((void)encode_exr(rgba, w, h, 2, rgb), PreconditionError);  // a stride below the channels
  EXPECT_THROW((void)encode_exr(std::span<const float>(rgba).first(rgba.size() - 1), w, h, 4, rgb), PreconditionError);
}

TEST(GroundTruthFiles, ExrErrorsOfOpenExrCoreBecomeOneMessage) {
  const std::vector<float> values(2 * 3 * 2, 1.0f);
  try {
    (void)encode_exr(values, 2, 3, {"R", "R"});
    FAIL() << "two channels of one name were written";
  } catch (const PreconditionError&) {
    FAIL() << "not a precondition: libopenexr refuses the name";
  } catch (const Error& e) {
    EXPECT_THAT(e.what(), testing::StartsWith("cannot encode OpenEXR: ")) << e.what();
    EXPECT_THAT(e.what(), testing::HasSubstr("'R'")) << e.what();
  }
}

TEST(GroundTruthFiles, FlowPictureIsWhiteAtRestBlackWhereUnknownAndSaturatedAtTheLargest) {
  const std::vector<float> flow = {0.0f, 0.0f, 1e10f, 1e10f, 3.0f, 0.0f, -3.0f, 0.0f};
  double largest = 0.0;
  const Image picture = flow_picture(flow, 4, 1, &largest);
  EXPECT_EQ(largest, 3.0);
  const std::uint8_t* p = picture.row(0);
  EXPECT_EQ(p[0], 255);
  EXPECT_EQ(p[1], 255);
  EXPECT_EQ(p[2], 255);
  EXPECT_EQ(p[3] | p[4] | p[5], 0);
  // Middlebury's wheel at full length: flow to the right is red (the wheel's first hue), to the
  // left the hue half way round (cyan-blue: index 27 of 55, (0, 209, 255)).
  EXPECT_EQ(p[6], 255);
  EXPECT_EQ(p[7], 0);
  EXPECT_EQ(p[8], 0);
  EXPECT_EQ(p[9], 0);
  EXPECT_EQ(p[10], 209);
  EXPECT_EQ(p[11], 255);
}

}  // namespace
}  // namespace quatcam::image
