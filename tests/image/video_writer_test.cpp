// Video out through a real ffmpeg (Debian's package, installed by scripts/setup.sh): files are
// checked with ffprobe and decoded back with ffmpeg.

#include "image/video_writer.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <optional>
#include <string>

#include "base/error.h"
#include "image/image.h"
#include "support/expect_error.h"
#include "support/scratch_dir.h"

namespace quatcam::image {
namespace {

using quatcam::test::expect_precondition_error;

namespace fs = std::filesystem;

/// Runs a shell command and returns its stdout (the test's own commands; paths are quoted).
std::string run_command(const std::string& command) {
  std::string out;
  std::FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return out;
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0) out.append(buffer, n);
  ::pclose(pipe);
  return out;
}

std::string quoted(const fs::path& path) { return "'" + path.string() + "'"; }

/// ffprobe's view of the first video stream: codec_name, width, height, r_frame_rate,
/// nb_read_frames (frames decoded, counted by ffprobe).
std::map<std::string, std::string> probe(const fs::path& file) {
  const std::string text = run_command(
      "ffprobe -v error -count_frames -select_streams v:0 -show_entries "
      "stream=codec_name,width,height,r_frame_rate,nb_read_frames -of default=noprint_wrappers=1 " +
      quoted(file) + " 2>&1");
  std::map<std::string, std::string> fields;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string::npos) end = text.size();
    const std::string line = text.substr(begin, end - begin);
    if (const std::size_t eq = line.find('='); eq != std::string::npos)
      fields[line.substr(0, eq)] = line.substr(eq + 1);
    begin = end + 1;
  }
  return fields;
}

/// Frame i of a clip: a solid colour that changes with i, plus a white square moving right.
Image test_frame(int width, int height, int channels, int i) {
  Image image(width, height, channels);
  for (int y = 0; y < height; ++y) {
    std::uint8_t* row = image.row(y);
    for (int x = 0; x < width; ++x) {
      std::uint8_t* p = row + x * channels;
      const bool square = x >= 2 * i && x < 2 * i + 6 && y >= 4 && y < 10;
      p[0] = square ? 255 : static_cast<std::uint8_t>(200 - 10 * i);
      p[1] = square ? 255 : static_cast<std::uint8_t>(40 + 10 * i);
      p[2] = square ? 255 : 60;
      if (channels == 4) p[3] = 255;
    }
  }
  return image;
}

void write_clip(const fs::path& file, const VideoSettings& settings, int frames) {
  VideoWriter writer(file, video_format_of(file), settings, find_ffmpeg());
  for (int i = 0; i < frames; ++i) writer.write_frame(test_frame(settings.width, settings.height, settings.channels, i));
  writer.finish();
  EXPECT_EQ(writer.frames_written(), frames);
}

/// Only `name` in `dir`: no temporary file left behind.
void expect_only_file(const fs::path& dir, const std::string& name) {
  std::string found;
  for (const auto& entry : fs::directory_iterator(dir)) found += entry.path().filename().string() + " ";
  EXPECT_EQ(found, name.empty() ? "" : name + " ");
}

fs::path write_script(const fs::path& dir, const std::string& name, const std::string& body) {
  const fs::path path = dir / name;
  std::ofstream(path) << "#!/bin/sh\n" << body << "\n";
  fs::permissions(path, fs::perms::owner_all);
  return path;
}

/// Sets an environment variable for one scope, restoring the old value.
class ScopedEnv {
 public:
  ScopedEnv(const char* name, const char* value) : name_(name) {
    if (const char* old = std::getenv(name)) old_ = old;
    ::setenv(name, value, 1);
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

TEST(VideoWriter, WritesMp4WithEveryFrameSizeAndFps) {
  const fs::path dir = scratch_dir();
  write_clip(dir / "clip.mp4", {64, 48, 3, 24.0}, 10);
  const auto info = probe(dir / "clip.mp4");
  EXPECT_EQ(info.at("codec_name"), "h264");
  EXPECT_EQ(info.at("width"), "64");
  EXPECT_EQ(info.at("height"), "48");
  EXPECT_EQ(info.at("r_frame_rate"), "24/1");
  EXPECT_EQ(info.at("nb_read_frames"), "10");
  expect_only_file(dir, "clip.mp4");
}

TEST(VideoWriter, WritesWebmOfOddSizeFromRgbaFrames) {
  const fs::path dir = scratch_dir();
  write_clip(dir / "clip.webm", {33, 25, 4, 30.0}, 6);
  const auto info = probe(dir / "clip.webm");
  EXPECT_EQ(info.at("codec_name"), "vp9");
  EXPECT_EQ(info.at("width"), "33");
  EXPECT_EQ(info.at("height"), "25");
  EXPECT_EQ(info.at("r_frame_rate"), "30/1");
  EXPECT_EQ(info.at("nb_read_frames"), "6");
  expect_only_file(dir, "clip.webm");
}

TEST(VideoWriter, WritesGifWithExactDelaysAtTenFps) {
  const fs::path dir = scratch_dir();
  write_clip(dir / "clip.GIF", {40, 30, 3, 10.0}, 8);  // the extension is case-insensitive
  const auto info = probe(dir / "clip.GIF");
  EXPECT_EQ(info.at("codec_name"), "gif");
  EXPECT_EQ(info.at("width"), "40");
  EXPECT_EQ(info.at("height"), "30");
  EXPECT_EQ(info.at("r_frame_rate"), "10/1");  // 10 hundredths of a second per frame, exact
  EXPECT_EQ(info.at("nb_read_frames"), "8");
  expect_only_file(dir, "clip.GIF");
}

TEST(VideoWriter, Mp4DecodesBackToTheFramesColours) {
  const fs::path dir = scratch_dir();
  write_clip(dir / "clip.mp4", {64, 48, 3, 24.0}, 4);
  // Frame 3 decoded to RGB: the background colour (170, 70, 60) at a pixel far from the square.
  const std::string rgb = run_command("ffmpeg -v error -i " + quoted(dir / "clip.mp4") +
                                      " -vf 'select=eq(n\\,3)' -frames:v 1 -f rawvideo -pix_fmt rgb24 -");
  ASSERT_EQ(rgb.size(), 64u * 48u * 3u);
  const std::size_t at = (40u * 64u + 50u) * 3u;
  const int expected[3] = {170, 70, 60};
  // 6 levels: 8-bit limited-range YUV 4:2:0 and CRF 18 round a flat colour by a few levels.
  for (int c = 0; c < 3; ++c)
    EXPECT_NEAR(static_cast<unsigned char>(rgb[at + static_cast<std::size_t>(c)]), expected[c], 6) << "channel " << c;
}

TEST(VideoWriter, NamesWithSpacesAndColonsWork) {
  const fs::path dir = scratch_dir() / "a folder";
  fs::create_directories(dir);
  write_clip(dir / "my clip: take 1.mp4", {32, 32, 3, 12.0}, 3);
  EXPECT_EQ(probe(dir / "my clip: take 1.mp4").at("nb_read_frames"), "3");
  expect_only_file(dir, "my clip: take 1.mp4");
}

TEST(VideoWriter, ReplacesAnExistingFileOnlyOnSuccess) {
  const fs::path dir = scratch_dir();
  std::ofstream(dir / "clip.mp4") << "old";
  {
    VideoWriter writer(dir / "clip.mp4", VideoFormat::mp4, {32, 32, 3, 24.0}, find_ffmpeg());
    writer.write_frame(test_frame(32, 32, 3, 0));
    // destroyed without finish(): the old file stays, the temporary file goes
  }
  std::ifstream in(dir / "clip.mp4");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, "old");
  expect_only_file(dir, "clip.mp4");
  write_clip(dir / "clip.mp4", {32, 32, 3, 24.0}, 2);
  EXPECT_EQ(probe(dir / "clip.mp4").at("nb_read_frames"), "2");
}

TEST(VideoWriter, OddSizeMp4IsAnInputErrorNamingTheFile) {
  const fs::path dir = scratch_dir();
  try {
    VideoWriter writer(dir / "odd.mp4", VideoFormat::mp4, {33, 24, 3, 24.0}, find_ffmpeg());
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("odd.mp4"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("even width and height"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("33x24"), std::string::npos) << e.what();
  }
  expect_only_file(dir, "");
}

TEST(VideoWriter, UnknownExtensionIsAnInputError) {
  for (const char* name : {"clip.avi", "clip", "clip.png"}) {
    try {
      video_format_of(name);
      FAIL() << name;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("expected .mp4, .webm or .gif"), std::string::npos) << e.what();
    }
  }
  EXPECT_EQ(video_format_of("a/b.WebM"), VideoFormat::webm);
}

TEST(VideoWriter, MissingFfmpegSaysHowToInstallIt) {
  {
    const ScopedEnv env("QUATCAM_FFMPEG", "/nonexistent/ffmpeg");
    try {
      find_ffmpeg();
      FAIL() << "no error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("/nonexistent/ffmpeg"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("sudo apt-get install -y ffmpeg"), std::string::npos) << e.what();
    }
  }
  {
    const ScopedEnv no_ffmpeg_env("QUATCAM_FFMPEG", "");
    const ScopedEnv path("PATH", scratch_dir().c_str());  // an empty folder: no ffmpeg on PATH
    try {
      find_ffmpeg();
      FAIL() << "no error";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("not on PATH"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("sudo apt-get install -y ffmpeg"), std::string::npos) << e.what();
    }
  }
  {
    const ScopedEnv env("QUATCAM_FFMPEG", "ffmpeg");  // a bare name is looked up on PATH
    EXPECT_EQ(find_ffmpeg().filename(), "ffmpeg");
  }
}

TEST(VideoWriter, FailingFfmpegReportsItsExitStatusAndStderrWithoutSigpipe) {
  const fs::path dir = scratch_dir();
  // Exits at once without reading: writes then fail with EPIPE (SIGPIPE would kill the test).
  const fs::path fake = write_script(dir, "fake-ffmpeg", "echo 'Unknown encoder libfoo' >&2\necho 'second line' >&2\nexit 3");
  try {
    VideoWriter writer(dir / "clip.mp4", VideoFormat::mp4, {256, 256, 3, 24.0}, fake);
    for (int i = 0; i < 20; ++i) writer.write_frame(test_frame(256, 256, 3, i));
    writer.finish();
    FAIL() << "no error";
  } catch (const Error& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("ffmpeg failed"), std::string::npos) << what;
    EXPECT_NE(what.find("clip.mp4"), std::string::npos) << what;
    EXPECT_NE(what.find("exit status 3"), std::string::npos) << what;
    EXPECT_NE(what.find("Unknown encoder libfoo; second line"), std::string::npos) << what;
  }
  expect_only_file(dir, "fake-ffmpeg");
}

TEST(VideoWriter, FfmpegFailingAtTheEndIsReportedByFinish) {
  const fs::path dir = scratch_dir();
  const fs::path fake = write_script(dir, "fake-ffmpeg", "cat >/dev/null\necho 'disk full' >&2\nexit 1");
  VideoWriter writer(dir / "clip.gif", VideoFormat::gif, {16, 16, 3, 24.0}, fake);
  writer.write_frame(test_frame(16, 16, 3, 0));
  try {
    writer.finish();
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("exit status 1): disk full"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "clip.gif"));
}

TEST(VideoWriter, MuchOutputOnStderrDoesNotDeadlock) {
  const fs::path dir = scratch_dir();
  // 1 MB on stderr before reading stdin: far more than a pipe holds (64 KiB). Unless the writer
  // drains stderr while it feeds stdin, both processes wait for each other forever.
  const fs::path fake = write_script(dir, "chatty-ffmpeg", "head -c 1000000 /dev/zero | tr '\\0' x >&2\ncat >/dev/null\nexit 0");
  VideoWriter writer(dir / "clip.webm", VideoFormat::webm, {256, 256, 3, 24.0}, fake);
  for (int i = 0; i < 4; ++i) writer.write_frame(test_frame(256, 256, 3, i));
  writer.finish();
  EXPECT_EQ(writer.frames_written(), 4);
}

TEST(VideoWriter, FrameOfAnotherSizeIsAPreconditionError) {
  const fs::path dir = scratch_dir();
  VideoWriter writer(dir / "clip.mp4", VideoFormat::mp4, {32, 32, 3, 24.0}, find_ffmpeg());
  expect_precondition_error([&] { (void)writer.write_frame(test_frame(32, 30, 3, 0)); },
                            "VideoWriter::write_frame",
                            "frame 32x30 with 3 channels; the video is 32x32 with 3");
  expect_precondition_error([&] { (void)writer.write_frame(test_frame(32, 32, 4, 0)); },
                            "VideoWriter::write_frame",
                            "frame 32x32 with 4 channels; the video is 32x32 with 3");
  expect_precondition_error([&] { (void)writer.finish(); }, "VideoWriter::finish",
                            "no frame was written");  // no frame yet
}

TEST(VideoWriter, ArgumentsChooseTheCodecPerFormat) {
  const auto joined = [](VideoFormat f, int channels) {
    std::string s;
    for (const std::string& a : ffmpeg_arguments(f, {64, 48, channels, 25.0}, "out/x.tmp")) s += a + " ";
    return s;
  };
  EXPECT_NE(joined(VideoFormat::mp4, 3).find("-c:v libx264"), std::string::npos);
  EXPECT_NE(joined(VideoFormat::mp4, 3).find("-pix_fmt rgb24 -video_size 64x48 -framerate 25 -i pipe:0"), std::string::npos);
  EXPECT_NE(joined(VideoFormat::webm, 4).find("-pix_fmt rgba"), std::string::npos);
  EXPECT_NE(joined(VideoFormat::webm, 4).find("format=yuva420p"), std::string::npos);
  EXPECT_NE(joined(VideoFormat::webm, 3).find("-c:v libvpx-vp9"), std::string::npos);
  EXPECT_NE(joined(VideoFormat::gif, 3).find("palettegen"), std::string::npos);
  EXPECT_NE(joined(VideoFormat::gif, 3).find("-y file:out/x.tmp"), std::string::npos);
}

}  // namespace
}  // namespace quatcam::image
