#include "image/video_writer.h"

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string_view>
#include <system_error>
#include <utility>

#include "base/atomic_file.h"
#include "base/error.h"
#include "base/interrupt.h"

namespace quatcam::image {

const char* const kInstallFfmpegHint = "install ffmpeg: sudo apt-get install -y ffmpeg";

namespace {

namespace fs = std::filesystem;

std::string errno_text(int error) { return std::generic_category().message(error); }

// How much of ffmpeg's stderr is kept for an error message: its last lines say what failed.
constexpr std::size_t kStderrKeptBytes = 16 * 1024;

bool is_executable_file(const fs::path& path) {
  struct stat st {};
  return ::stat(path.c_str(), &st) == 0 && S_ISREG(st.st_mode) && ::access(path.c_str(), X_OK) == 0;
}

/// `name` looked up on PATH as execvp does (an empty entry is the current folder).
std::optional<fs::path> find_on_path(const std::string& name) {
  const char* path_env = std::getenv("PATH");
  const std::string path = path_env ? path_env : "/usr/local/bin:/usr/bin:/bin";
  std::size_t begin = 0;
  while (begin <= path.size()) {
    const std::size_t end = std::min(path.find(':', begin), path.size());
    const std::string dir = path.substr(begin, end - begin);
    const fs::path candidate = (dir.empty() ? fs::path(".") : fs::path(dir)) / name;
    if (is_executable_file(candidate)) return candidate;
    begin = end + 1;
  }
  return std::nullopt;
}

/// ffmpeg's stderr folded into one line: lines joined by "; ", blanks dropped, trimmed.
std::string one_line(std::string_view text) {
  std::string out;
  std::size_t begin = 0;
  while (begin < text.size()) {
    std::size_t end = text.find_first_of("\r\n", begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.front()))) line.remove_prefix(1);
    while (!line.empty() && std::isspace(static_cast<unsigned char>(line.back()))) line.remove_suffix(1);
    if (!line.empty()) {
      if (!out.empty()) out += "; ";
      out += line;
    }
    begin = end + 1;
  }
  return out;
}

/// Blocks SIGPIPE for the calling thread while it lives, so that writing to a pipe whose reader
/// has gone fails with EPIPE instead of killing the process; a SIGPIPE raised meanwhile is
/// consumed before the old mask is restored (the technique of git's run-command).
class SigpipeBlock {
 public:
  SigpipeBlock() {
    sigemptyset(&pipe_set_);
    sigaddset(&pipe_set_, SIGPIPE);
    sigset_t pending;
    sigpending(&pending);
    was_pending_ = sigismember(&pending, SIGPIPE) == 1;
    pthread_sigmask(SIG_BLOCK, &pipe_set_, &old_mask_);
  }
  SigpipeBlock(const SigpipeBlock&) = delete;
  SigpipeBlock& operator=(const SigpipeBlock&) = delete;
  ~SigpipeBlock() {
    sigset_t pending;
    sigpending(&pending);
    if (!was_pending_ && sigismember(&pending, SIGPIPE) == 1) {
      const timespec no_wait{0, 0};
      while (sigtimedwait(&pipe_set_, nullptr, &no_wait) == -1 && errno == EINTR) {
      }
    }
    pthread_sigmask(SIG_SETMASK, &old_mask_, nullptr);
  }

 private:
  sigset_t pipe_set_{};
  sigset_t old_mask_{};
  bool was_pending_ = false;
};

void close_fd(int& fd) {
  if (fd >= 0) ::close(fd);
  fd = -1;
}

std::string fps_text(double fps) { return fmt::format("{}", fps); }

}  // namespace

VideoFormat video_format_of(const fs::path& file) {
  std::string ext = file.extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext == ".mp4") return VideoFormat::mp4;
  if (ext == ".webm") return VideoFormat::webm;
  if (ext == ".gif") return VideoFormat::gif;
  throw InputError(fmt::format("'{}': unknown video format '{}'; expected .mp4, .webm or .gif",
                               file.string(), file.extension().string()));
}

const char* to_string(VideoFormat format) {
  switch (format) {
    case VideoFormat::mp4: return "mp4";
    case VideoFormat::webm: return "webm";
    case VideoFormat::gif: return "gif";
  }
  return "?";
}

fs::path find_ffmpeg() {
  const char* env = std::getenv("QUATCAM_FFMPEG");
  if (env && *env) {
    const std::string named = env;
    if (named.find('/') != std::string::npos) {
      if (is_executable_file(named)) return named;
      throw Error(fmt::format("--video needs ffmpeg; QUATCAM_FFMPEG is '{}', which is not an "
                              "executable file; {} (or set QUATCAM_FFMPEG to its path)",
                              named, kInstallFfmpegHint));
    }
    if (auto found = find_on_path(named)) return *found;
    throw Error(fmt::format("--video needs ffmpeg; QUATCAM_FFMPEG is '{}', which is not on "
                            "PATH; {} (or set QUATCAM_FFMPEG to its path)",
                            named, kInstallFfmpegHint));
  }
  if (auto found = find_on_path("ffmpeg")) return *found;
  throw Error(fmt::format("--video needs ffmpeg, which is not on PATH; {} (or set "
                          "QUATCAM_FFMPEG to its path)",
                          kInstallFfmpegHint));
}

void check_video_settings(const fs::path& file, VideoFormat format, const VideoSettings& settings) {
  if (settings.width < 1 || settings.height < 1 || (settings.channels != 3 && settings.channels != 4) ||
      !std::isfinite(settings.fps) || settings.fps <= 0.0) {
    throw PreconditionError("check_video_settings",
                            fmt::format("frames {}x{} with {} channels at {} fps; expected sizes "
                                        ">= 1, 3 or 4 channels, a positive finite fps",
                                        settings.width, settings.height, settings.channels,
                                        settings.fps));
  }
  if (format == VideoFormat::mp4 && (settings.width % 2 != 0 || settings.height % 2 != 0)) {
    throw InputError(fmt::format("'{}': H.264 in .mp4 (yuv420p) needs an even width and height; "
                                 "the frames are {}x{}; give an even --width and --height, or "
                                 "write .webm or .gif",
                                 file.string(), settings.width, settings.height));
  }
}

std::vector<std::string> ffmpeg_arguments(VideoFormat format, const VideoSettings& settings,
                                          const fs::path& output_file) {
  std::vector<std::string> args = {
      "-hide_banner", "-nostdin", "-loglevel", "error",
      // The input: raw 8-bit frames, rows top to bottom, as image::Image holds them.
      "-f", "rawvideo", "-pix_fmt", settings.channels == 4 ? "rgba" : "rgb24",
      "-video_size", fmt::format("{}x{}", settings.width, settings.height),
      "-framerate", fps_text(settings.fps), "-i", "pipe:0"};
  const bool alpha = settings.channels == 4;
  switch (format) {
    case VideoFormat::mp4:
      // The frames are sRGB: convert with the BT.709 matrix to limited range and say so in the
      // stream, so players do not guess BT.601 for small videos.
      args.insert(args.end(),
                  {"-vf", "scale=out_color_matrix=bt709:out_range=limited,format=yuv420p",
                   "-c:v", "libx264", "-preset", "medium", "-crf", "18", "-colorspace", "bt709",
                   "-color_primaries", "bt709", "-color_trc", "iec61966-2-1", "-color_range",
                   "tv", "-movflags", "+faststart", "-f", "mp4"});
      break;
    case VideoFormat::webm:
      args.insert(args.end(),
                  {"-vf",
                   alpha ? std::string("format=yuva420p")
                         : std::string("scale=out_color_matrix=bt709:out_range=limited,format=yuv420p"),
                   "-c:v", "libvpx-vp9", "-crf", "32", "-b:v", "0", "-row-mt", "1", "-deadline",
                   "good", "-cpu-used", "4", "-colorspace", "bt709", "-color_primaries", "bt709",
                   "-color_trc", "iec61966-2-1", "-color_range", "tv", "-f", "webm"});
      break;
    case VideoFormat::gif:
      // One palette for the whole clip, made from every frame and applied in the same graph.
      args.insert(args.end(),
                  {"-vf",
                   "split[frames][copy];[copy]palettegen=stats_mode=diff:reserve_transparent=" +
                       std::string(alpha ? "1" : "0") +
                       "[palette];[frames][palette]paletteuse=dither=bayer:bayer_scale=5:"
                       "diff_mode=rectangle",
                   "-loop", "0", "-f", "gif"});
      break;
  }
  // "file:" keeps a name with a colon from being read as a protocol ("a:b.mp4").
  args.insert(args.end(), {"-y", "file:" + output_file.string()});
  return args;
}

VideoWriter::VideoWriter(fs::path target, VideoFormat format, const VideoSettings& settings,
                         const fs::path& ffmpeg)
    : settings_(settings) {
  check_video_settings(target, format, settings);
  file_ = std::make_unique<base::AtomicFile>(std::move(target));
  // ffmpeg writes the temporary file by name; our own empty FILE* on it is only the guard that
  // AtomicFile removes on failure and renames on commit.
  const std::vector<std::string> args = ffmpeg_arguments(format, settings, file_->temp_path());

  int in_pipe[2] = {-1, -1};
  int err_pipe[2] = {-1, -1};
  // O_CLOEXEC: ffmpeg must hold only its own ends, else it never sees end of input.
  if (::pipe2(in_pipe, O_CLOEXEC) != 0 || ::pipe2(err_pipe, O_CLOEXEC) != 0) {
    const int error = errno;
    for (int fd : {in_pipe[0], in_pipe[1], err_pipe[0], err_pipe[1]}) {
      if (fd >= 0) ::close(fd);
    }
    throw Error(fmt::format("cannot write '{}': cannot create a pipe to ffmpeg: {}",
                            file_->target().string(), errno_text(error)));
  }

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_adddup2(&actions, in_pipe[0], STDIN_FILENO);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_adddup2(&actions, err_pipe[1], STDERR_FILENO);
  posix_spawnattr_t attr;
  posix_spawnattr_init(&attr);
  // ffmpeg starts with default signal handling and nothing blocked, whatever this process does
  // (main blocks SIGINT and SIGTERM and ignores SIGXFSZ, base/interrupt.h).
  sigset_t none, defaults;
  sigemptyset(&none);
  sigemptyset(&defaults);
  for (const int signal_number : {SIGPIPE, SIGXFSZ, SIGINT, SIGTERM}) sigaddset(&defaults, signal_number);
  posix_spawnattr_setsigmask(&attr, &none);
  posix_spawnattr_setsigdefault(&attr, &defaults);
  // Its own process group: Ctrl-C on a terminal reaches quatcam only, which stops after the
  // current frame and then kills ffmpeg itself (an ffmpeg that got the SIGINT too would end the
  // video early and be reported as a failure).
  posix_spawnattr_setpgroup(&attr, 0);
  posix_spawnattr_setflags(&attr, POSIX_SPAWN_SETSIGMASK | POSIX_SPAWN_SETSIGDEF | POSIX_SPAWN_SETPGROUP);

  std::vector<char*> argv;
  const std::string program = ffmpeg.string();
  argv.push_back(const_cast<char*>(program.c_str()));
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  int spawned = 0;
  {
    // Started and registered under one lock: a second Ctrl-C kills every ffmpeg that runs.
    const base::CleanupLock held;
    spawned = ::posix_spawnp(&pid_, program.c_str(), &actions, &attr, argv.data(), environ);
    if (spawned == 0) base::register_child_process(held, pid_);
  }
  posix_spawn_file_actions_destroy(&actions);
  posix_spawnattr_destroy(&attr);
  ::close(in_pipe[0]);
  ::close(err_pipe[1]);
  stdin_fd_ = in_pipe[1];
  stderr_fd_ = err_pipe[0];
  if (spawned != 0) {
    pid_ = -1;
    close_fd(stdin_fd_);
    close_fd(stderr_fd_);
    throw Error(fmt::format("cannot write '{}': cannot start ffmpeg '{}': {}; {}",
                            file_->target().string(), program, errno_text(spawned),
                            kInstallFfmpegHint));
  }
  // Non-blocking both ways: write_frame() alternates between feeding stdin and draining stderr.
  ::fcntl(stdin_fd_, F_SETFL, ::fcntl(stdin_fd_, F_GETFL) | O_NONBLOCK);
  ::fcntl(stderr_fd_, F_SETFL, ::fcntl(stderr_fd_, F_GETFL) | O_NONBLOCK);
}

VideoWriter::~VideoWriter() {
  close_fd(stdin_fd_);
  if (pid_ > 0) {
    ::kill(pid_, SIGKILL);  // not finished: the partial video is discarded anyway
    (void)reap();
  }
  close_fd(stderr_fd_);
  // file_'s destructor removes the temporary file unless it was committed.
}

const fs::path& VideoWriter::target() const noexcept { return file_->target(); }

void VideoWriter::drain_stderr() {
  char buffer[4096];
  while (stderr_fd_ >= 0) {
    const ssize_t n = ::read(stderr_fd_, buffer, sizeof buffer);
    if (n > 0) {
      stderr_text_.append(buffer, static_cast<std::size_t>(n));
      if (stderr_text_.size() > kStderrKeptBytes)
        stderr_text_.erase(0, stderr_text_.size() - kStderrKeptBytes);
      continue;
    }
    if (n == 0) {
      close_fd(stderr_fd_);  // ffmpeg closed it (it is exiting)
    } else if (errno == EINTR) {
      continue;
    }
    return;  // EAGAIN: nothing more for now
  }
}

int VideoWriter::reap() noexcept {
  // Waits without reaping, then reaps and forgets ffmpeg under the cleanup lock: its pid is never
  // registered after it could be reused, and the lock is not held while ffmpeg takes its time.
  siginfo_t info{};
  while (::waitid(P_PID, static_cast<id_t>(pid_), &info, WEXITED | WNOWAIT) == -1 && errno == EINTR) {
  }
  int status = 0;
  {
    const base::CleanupLock held;
    while (::waitpid(pid_, &status, 0) == -1) {
      if (errno != EINTR) {
        status = -1;
        break;
      }
    }
    base::forget_child_process(held, pid_);
  }
  pid_ = -1;
  return status;
}

void VideoWriter::throw_if_interrupted(short interrupt_events) const {
  if (interrupt_events == 0) return;
  if (const int signal_number = base::interrupt_signal()) throw base::Interrupted(signal_number);
}

int VideoWriter::wait_for_exit() {
  // Reads ffmpeg's stderr until it closes it at exit; a stop asked meanwhile (Ctrl-C) ends the
  // wait: the caller's destructor then kills ffmpeg and removes the temporary file.
  while (stderr_fd_ >= 0) {
    pollfd fds[2] = {{stderr_fd_, POLLIN, 0}, {base::interrupt_fd(), POLLIN, 0}};
    const int ready = ::poll(fds, fds[1].fd >= 0 ? 2 : 1, -1);
    if (ready < 0) {
      if (errno == EINTR) continue;
      break;  // cannot wait on the pipe: waitpid below still tells how ffmpeg ended
    }
    throw_if_interrupted(fds[1].revents);
    if (fds[0].revents & (POLLIN | POLLHUP | POLLERR)) drain_stderr();
  }
  return reap();
}

void VideoWriter::throw_failure(int wait_status, const char* when) {
  std::string how;
  if (wait_status == -1) {
    how = "its exit status is unknown";
  } else if (WIFEXITED(wait_status)) {
    how = fmt::format("exit status {}", WEXITSTATUS(wait_status));
  } else if (WIFSIGNALED(wait_status)) {
    how = fmt::format("killed by signal {} ({})", WTERMSIG(wait_status), ::strsignal(WTERMSIG(wait_status)));
  } else {
    how = fmt::format("wait status {}", wait_status);
  }
  const std::string said = one_line(stderr_text_);
  throw Error(fmt::format("ffmpeg failed {} '{}' ({}){}{}", when, file_->target().string(), how,
                          said.empty() ? "" : ": ", said));
}

void VideoWriter::write_frame(const Image& frame) {
  if (finished_ || pid_ <= 0)
    throw PreconditionError("VideoWriter::write_frame", "the video was already finished or has failed");
  if (frame.width != settings_.width || frame.height != settings_.height ||
      frame.channels != settings_.channels) {
    throw PreconditionError("VideoWriter::write_frame",
                            fmt::format("frame {}x{} with {} channels; the video is {}x{} with {}",
                                        frame.width, frame.height, frame.channels, settings_.width,
                                        settings_.height, settings_.channels));
  }
  const SigpipeBlock no_sigpipe;
  const std::uint8_t* data = frame.pixels.data();
  std::size_t left = frame.pixels.size();
  while (left > 0) {
    // ffmpeg may take long to read a frame (a slow codec): a stop asked meanwhile ends the wait.
    pollfd fds[3] = {{stdin_fd_, POLLOUT, 0}, {base::interrupt_fd(), POLLIN, 0}, {stderr_fd_, POLLIN, 0}};
    const int ready = ::poll(fds, stderr_fd_ >= 0 ? 3 : 2, -1);
    if (ready < 0) {
      if (errno == EINTR) continue;
      throw Error(fmt::format("cannot write '{}': poll on the pipe to ffmpeg: {}",
                              file_->target().string(), errno_text(errno)));
    }
    throw_if_interrupted(fds[1].revents);
    if (stderr_fd_ >= 0 && (fds[2].revents & (POLLIN | POLLHUP))) drain_stderr();
    if (fds[0].revents & (POLLOUT | POLLERR | POLLHUP)) {
      const ssize_t n = ::write(stdin_fd_, data, left);
      if (n > 0) {
        data += n;
        left -= static_cast<std::size_t>(n);
      } else if (n < 0 && errno != EAGAIN && errno != EINTR) {
        const int error = errno;
        close_fd(stdin_fd_);
        if (error == EPIPE) throw_failure(wait_for_exit(), "while encoding");
        throw Error(fmt::format("cannot write '{}': writing to ffmpeg: {}",
                                file_->target().string(), errno_text(error)));
      }
    }
  }
  ++frames_;
}

void VideoWriter::finish() {
  if (finished_ || pid_ <= 0)
    throw PreconditionError("VideoWriter::finish", "called twice or after a failure");
  if (frames_ == 0) throw PreconditionError("VideoWriter::finish", "no frame was written");
  close_fd(stdin_fd_);  // end of input: ffmpeg writes the trailer and exits
  const int status = wait_for_exit();
  if (status == -1 || !WIFEXITED(status) || WEXITSTATUS(status) != 0)
    throw_failure(status, "to encode");
  file_->commit();
  finished_ = true;
}

}  // namespace quatcam::image
