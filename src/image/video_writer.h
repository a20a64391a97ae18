#pragma once
// Video files (.mp4, .webm, .gif) encoded by an ffmpeg child process (Debian's `ffmpeg`
// package): raw frames are piped to its stdin as they are produced, no temporary frame files.
// The video is written whole or not at all, like the PNGs (CONVENTIONS: "Output files are
// written whole or not at all"): ffmpeg writes a temporary file in the target's folder, which is
// renamed over the target once ffmpeg has exited successfully.

#include <sys/types.h>

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "image/image.h"

namespace quatcam::base {
class AtomicFile;
}  // namespace quatcam::base

namespace quatcam::image {

/// The containers and codecs quatcam writes, chosen by the file's extension.
///   mp4   H.264 (libx264, CRF 18, preset medium), yuv420p, BT.709 tags, "faststart" (the index
///         first, for web players); needs an even width and height; no alpha (an RGBA frame's
///         alpha is dropped, its colour values kept);
///   webm  VP9 (libvpx-vp9, constant quality CRF 32), yuv420p, or yuva420p for RGBA frames
///         (alpha kept); any size;
///   gif   one 256-colour palette for the whole clip (palettegen / paletteuse in one filter
///         graph, Bayer dithering), looping forever; RGBA frames keep 1-bit transparency (alpha
///         below 128 is transparent). GIF stores frame delays in 1/100 s: 10, 20, 25, 50 fps are
///         exact, others alternate delays so that the clip's length stays right (24 fps: 4 and
///         5 hundredths).
enum class VideoFormat { mp4, webm, gif };

/// The format named by the extension of `file`, case-insensitively: .mp4, .webm, .gif.
/// Throws InputError "'FILE': unknown video format '.avi'; expected .mp4, .webm or .gif" (also
/// for no extension).
VideoFormat video_format_of(const std::filesystem::path& file);

/// "mp4", "webm", "gif".
const char* to_string(VideoFormat format);

/// The text that tells a user how to get ffmpeg: "install ffmpeg: sudo apt-get install -y ffmpeg".
extern const char* const kInstallFfmpegHint;

/// The ffmpeg executable to run. The environment variable QUATCAM_FFMPEG, when set and not
/// empty, names it (a path, or a bare name looked up on PATH); otherwise "ffmpeg" is looked up
/// on PATH (an empty PATH entry means the current folder, as for execvp). The result is a path
/// to an executable regular file.
/// Throws quatcam::Error when there is none, e.g. "--video needs ffmpeg, which is not on PATH;
/// install ffmpeg: sudo apt-get install -y ffmpeg" or "QUATCAM_FFMPEG is '/x/ffmpeg', which is
/// not an executable file; install ffmpeg: ...".
std::filesystem::path find_ffmpeg();

/// What the frames of a video are.
struct VideoSettings {
  int width = 0;
  int height = 0;
  int channels = 3;   ///< 3 RGB or 4 RGBA (straight alpha), 8 bits, as Image holds them
  double fps = 24.0;  ///< frames per second, positive and finite
};

/// Throws InputError naming `file` when `format` cannot hold frames of `settings`: an odd
/// width or height for mp4 ("H.264 in .mp4 (yuv420p) needs an even width and height; the
/// frames are 321x240; ..."). Throws PreconditionError for sizes below 1, channels other than 3
/// or 4, or an fps that is not positive and finite.
void check_video_settings(const std::filesystem::path& file, VideoFormat format,
                          const VideoSettings& settings);

/// The ffmpeg arguments (argv[1..], without the program) that encode raw frames of `settings`
/// read from stdin into `output_file` in `format`. Shown by --verbose and used by VideoWriter.
std::vector<std::string> ffmpeg_arguments(VideoFormat format, const VideoSettings& settings,
                                          const std::filesystem::path& output_file);

/// Encodes frames into a video file by piping them to ffmpeg.
///
/// The constructor starts ffmpeg with posix_spawn (no shell: any file name works, spaces
/// included) on a temporary file ".NAME.tmp-XXXXXXXXXXXXXXXX" in the target's folder;
/// write_frame() sends one frame down ffmpeg's stdin while collecting its stderr (no deadlock
/// however much ffmpeg says); finish() closes the pipe, waits for ffmpeg and, when it exited
/// with status 0, renames the temporary file over the target. A writer destroyed without a
/// successful finish() kills ffmpeg and removes the temporary file: the target is never left
/// half-written. SIGPIPE is blocked for the calling thread while writing to the pipe, so an
/// ffmpeg that dies early is reported as an error, never kills this process. ffmpeg runs in its
/// own process group (Ctrl-C on a terminal reaches quatcam only) and is registered with
/// base/interrupt.h, so a stop at once kills it before its temporary file is removed; a stop
/// asked while write_frame() or finish() waits on ffmpeg ends the wait with base::Interrupted.
/// Not copyable.
class VideoWriter {
 public:
  /// Checks `settings` (check_video_settings), creates the temporary file and starts `ffmpeg`.
  /// Throws InputError as check_video_settings does, quatcam::Error when the temporary file
  /// cannot be created or ffmpeg cannot be started (with the errno text and the install hint).
  VideoWriter(std::filesystem::path target, VideoFormat format, const VideoSettings& settings,
              const std::filesystem::path& ffmpeg);
  VideoWriter(const VideoWriter&) = delete;
  VideoWriter& operator=(const VideoWriter&) = delete;
  /// Kills and reaps ffmpeg unless finish() succeeded, removes the temporary file. Never throws.
  ~VideoWriter();

  /// Sends one frame. Throws PreconditionError when its size or channels differ from the
  /// settings, or after finish(); base::Interrupted when a stop is asked meanwhile;
  /// quatcam::Error "ffmpeg failed while encoding 'FILE' (exit
  /// status N): ITS STDERR" when ffmpeg has stopped reading (it exited or crashed).
  void write_frame(const Image& frame);

  /// Ends the video: closes ffmpeg's stdin, waits for it, and renames the temporary file to the
  /// target. Throws base::Interrupted when a stop is asked meanwhile, quatcam::Error with
  /// ffmpeg's exit status or signal and its stderr when it
  /// failed, or when the rename fails; PreconditionError before any frame or when called twice.
  void finish();

  int frames_written() const noexcept { return frames_; }
  const std::filesystem::path& target() const noexcept;

 private:
  /// Reads what ffmpeg has written to stderr so far (non-blocking), keeping the last 16 KiB.
  void drain_stderr();
  /// Waits for ffmpeg to exit (reading the rest of its stderr) and returns the wait status.
  /// Throws base::Interrupted when a stop is asked meanwhile (base/interrupt.h).
  int wait_for_exit();
  /// Waits for ffmpeg to end, reaps it and forgets its pid; returns the wait status (-1: unknown).
  int reap() noexcept;
  /// Throws base::Interrupted when `interrupt_events` (poll's revents of base::interrupt_fd())
  /// are set and a stop was asked.
  void throw_if_interrupted(short interrupt_events) const;
  /// quatcam::Error describing a failed ffmpeg from its wait status and stderr.
  [[noreturn]] void throw_failure(int wait_status, const char* when);

  std::unique_ptr<base::AtomicFile> file_;
  VideoSettings settings_;
  pid_t pid_ = -1;
  int stdin_fd_ = -1;   // write end of ffmpeg's stdin
  int stderr_fd_ = -1;  // read end of ffmpeg's stderr
  std::string stderr_text_;
  int frames_ = 0;
  bool finished_ = false;
};

}  // namespace quatcam::image
