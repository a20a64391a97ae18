// The ground-truth file formats read back independently: the .npy and .flo bytes against their
// published layouts, the .exr through libopenexr's reader, the flow picture's colours.

#include <ImfChannelList.h>
#include <ImfFrameBuffer.h>
#include <ImfHeader.h>
#include <ImfInputFile.h>
#include <gtest/gtest.h>

#include <cstring>
#include <fstream>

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
