// FrameWriter: frames encoded on worker threads, written in submission order, bounded.

#include "pipeline/frame_writer.h"

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <stdlib.h>

#include <filesystem>
#include <fstream>
#include <future>
#include <iterator>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "base/error.h"
#include "image/png_io.h"

namespace quatcam::pipeline {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path;
  TempDir() {
    std::string name = (fs::temp_directory_path() / "quatcam_frame_writer_XXXXXX").string();
    path = mkdtemp(name.data());
  }
  ~TempDir() { fs::remove_all(path); }
};

std::string file_bytes(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// A noisy image (slow to compress, so that later frames can finish before earlier ones).
image::Image noise_image(unsigned seed, int width = 96, int height = 64) {
  image::Image out(width, height, 3);
  std::mt19937 random(seed);
  for (auto& v : out.pixels) v = static_cast<std::uint8_t>(random() & 0xff);
  return out;
}

TEST(FrameWriter, WritesInSubmissionOrderTheBytesOfWritePngForAnyThreadCount) {
  constexpr int kFrames = 12;
  const TempDir reference;
  for (int i = 0; i < kFrames; ++i) {
    image::write_png(reference.path / fmt::format("{}.png", i), noise_image(static_cast<unsigned>(i)),
                     {{"quatcam:frame", std::to_string(i)}}, 96.0);
  }
  for (const int threads : {0, 1, 3, 8}) {
    const TempDir dir;
    std::vector<int> order;
    FrameWriter writer(threads, [&](int index, const fs::path* file) {
      order.push_back(index);
      // A frame reported is on disk, whole, and so is every one before it.
      if (file) {
        EXPECT_TRUE(fs::exists(*file)) << *file;
      }
    });
    for (int i = 0; i < kFrames; ++i) {
      if (i == 5) {
        writer.submit(i, std::nullopt);  // e.g. kept on disk: reported in its turn, nothing written
        continue;
      }
      writer.submit(i, FramePng{dir.path / fmt::format("{}.png", i), noise_image(static_cast<unsigned>(i)),
                                {{"quatcam:frame", std::to_string(i)}}, 96.0, image::PngCompression::standard});
    }
    writer.finish();
    std::vector<int> expected(kFrames);
    for (int i = 0; i < kFrames; ++i) expected[static_cast<std::size_t>(i)] = i;
    EXPECT_EQ(order, expected) << threads << " threads";
    for (int i = 0; i < kFrames; ++i) {
      const fs::path file = dir.path / fmt::format("{}.png", i);
      if (i == 5) {
        EXPECT_FALSE(fs::exists(file));
        continue;
      }
      EXPECT_EQ(file_bytes(file), file_bytes(reference.path / fmt::format("{}.png", i)))
          << "frame " << i << ", " << threads << " threads";
    }
  }
}

TEST(FrameWriter, HoldsAtMostMaxPendingFramesNotYetReported) {
  for (const int threads : {0, 1, 2, 4}) {
    const TempDir dir;
    int submitted = 0;
    int reported = 0;
    FrameWriter writer(threads, [&](int, const fs::path*) { ++reported; });
    EXPECT_EQ(writer.max_pending(), threads == 0 ? 1u : 2u * static_cast<unsigned>(threads) + 1u);
    for (int i = 0; i < 40; ++i) {
      writer.submit(i, FramePng{dir.path / fmt::format("{}.png", i), noise_image(static_cast<unsigned>(i)), {}, {},
                                image::PngCompression::fast});
      ++submitted;
      // What is held after submit(): the frames submitted and not yet reported.
      EXPECT_LE(static_cast<std::size_t>(submitted - reported), writer.max_pending()) << threads << " threads";
    }
    writer.finish();
    EXPECT_EQ(reported, 40);
  }
}

TEST(FrameWriter, WriteOldestWritesTheFirstFrameHeldAndItsEncodersLetGoOfTheirInputs) {
  for (const int threads : {0, 2}) {
    const TempDir dir;
    std::vector<int> order;
    FrameWriter writer(threads, [&](int index, const fs::path*) { order.push_back(index); });
    std::vector<std::shared_ptr<int>> inputs;
    // With threads, the encoders wait for `go`: the three frames are still held after submit().
    std::promise<void> go;
    const std::shared_future<void> started = go.get_future().share();
    if (threads == 0) go.set_value();
    for (int i = 0; i < 3; ++i) {
      inputs.push_back(std::make_shared<int>(i));
      FramePng png{dir.path / fmt::format("{}.png", i), noise_image(static_cast<unsigned>(i)), {}, {},
                   image::PngCompression::fast};
      png.extra.push_back({dir.path / fmt::format("{}.txt", i), [input = inputs.back(), started] {
                             started.wait();
                             return std::to_string(*input);
                           }});
      writer.submit(i, std::move(png));
    }
    const std::size_t before = order.size();
    if (threads > 0) {
      EXPECT_EQ(before, 0u);
      go.set_value();
    }
    if (before < 3) {
      ASSERT_TRUE(writer.write_oldest());
      ASSERT_EQ(order.size(), before + 1);
      EXPECT_EQ(order.back(), static_cast<int>(before));
      // Written, its encoder's captures are gone: the caller holds the only reference.
      EXPECT_EQ(inputs[before].use_count(), 1) << threads << " threads";
      EXPECT_EQ(file_bytes(dir.path / fmt::format("{}.txt", before)), std::to_string(before));
    }
    writer.finish();
    EXPECT_FALSE(writer.write_oldest());
    EXPECT_EQ(order, (std::vector<int>{0, 1, 2}));
  }
}

TEST(FrameWriter, AFailedWriteIsRethrownNamingTheFile) {
  const TempDir dir;
  FrameWriter writer(2, [](int, const fs::path*) {});
  const fs::path missing = dir.path / "no_such_folder" / "0.png";
  try {
    writer.submit(0, FramePng{missing, noise_image(1), {}, {}, image::PngCompression::fast});
    writer.finish();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(missing.string()), std::string::npos) << e.what();
  }
}

TEST(FrameWriter, NegativeThreadsIsAPreconditionError) {
  EXPECT_THROW(FrameWriter(-1, [](int, const fs::path*) {}), PreconditionError);
}

}  // namespace
}  // namespace quatcam::pipeline
