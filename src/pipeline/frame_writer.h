#pragma once
// PNG frames encoded and written on worker threads while the next frame renders, each file put
// in place (renamed) in frame order.

#include <condition_variable>
#include <deque>
#include <filesystem>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "base/atomic_file.h"
#include "image/image.h"
#include "image/png_io.h"

namespace quatcam::pipeline {

/// A file of a frame besides its PNG (ground truth: depth, normals, ids, flow), encoded and
/// written to a temporary file on a worker thread by `encode`, put in place before the frame's
/// PNG (so a PNG on disk means its frame's other files are there too).
struct EncodedFile {
  std::filesystem::path file;
  std::function<std::string()> encode;
};

/// One frame's PNG: where it goes and what goes in it (image::encode_png's arguments), and the
/// other files of the frame. Empty pixels (0 x 0): the frame has no PNG, only `extra` files.
struct FramePng {
  std::filesystem::path file;
  image::Image pixels;
  std::vector<image::PngText> text;
  std::optional<double> dpi;
  image::PngCompression compression = image::PngCompression::standard;
  std::vector<EncodedFile> extra = {};
};

/// Seconds spent in each stage, summed over the frames (encoding over every worker thread).
struct FrameWriterTimes {
  double encode_s = 0.0;  ///< image::encode_png and the other encoders, in memory, on the worker threads
  double write_s = 0.0;   ///< writing the temporary files (worker threads) and renaming them (submitting thread)
  double wait_s = 0.0;    ///< the submitting thread waiting for a frame still being encoded
};

/// The number of encoder threads of a run that names none: the machine's cores
/// (std::thread::hardware_concurrency), at least 1. llvmpipe renders on as many threads, so
/// encoding and rendering share the cores while each waits for the other.
int default_encoder_threads();

/// Encodes frames with image::encode_png on `threads` worker threads (0: on the submitting
/// thread, in submit()), each written there to a temporary file beside its target
/// (base::AtomicFile), and puts the files in place (rename, whole or not at all) always on the
/// submitting thread and in submission order, so a file on disk means every earlier frame is on
/// disk too; the bytes never wait in memory for their frame's turn. At most max_pending()
/// frames are held at once (waiting, encoding or written but not yet in place): submit()
/// blocks while that many are, so memory does not grow with the frame count. The bytes of a
/// frame do not depend on the thread count.
class FrameWriter {
 public:
  /// Told of each frame in submission order, on the submitting thread: its index as given to
  /// submit() and the file written, or nullptr for a frame submitted without a PNG.
  using FrameDone = std::function<void(int index, const std::filesystem::path* written)>;

  /// Told of each extra file (FramePng::extra) as it is written, before its frame's FrameDone.
  using FileDone = std::function<void(const std::filesystem::path& written)>;

  /// Starts the worker threads. Throws PreconditionError for threads < 0.
  FrameWriter(int threads, FrameDone done, FileDone extra_done = {});
  /// Stops the workers; frames not yet written are dropped (encoded in memory only, they leave
  /// no file behind). Never throws.
  ~FrameWriter();
  FrameWriter(const FrameWriter&) = delete;
  FrameWriter& operator=(const FrameWriter&) = delete;

  /// Queues frame `index` (nullopt: nothing to write, e.g. a frame kept on disk; it is still
  /// reported in its turn), then writes every frame whose turn has come and whose PNG is
  /// encoded, waiting for the oldest while more than max_pending() are held. Rethrows an
  /// encoding or writing failure (quatcam::Error naming the file).
  void submit(int index, std::optional<FramePng> png);
  /// Waits for and writes every frame queued. Rethrows as submit() does.
  void finish();
  /// Waits for the oldest frame held and writes it; false when none is held. Its encoders have
  /// let go of what they captured by then (each drops its inputs before its result is ready),
  /// so a caller can reuse buffers that only that frame's encoders held. Rethrows as submit().
  bool write_oldest();

  /// The most frames held at once: 2 x threads + 1 (1 without threads).
  std::size_t max_pending() const noexcept { return max_pending_; }
  const FrameWriterTimes& times() const noexcept { return times_; }

 private:
  /// A file encoded and written to its temporary name, to be put in place in turn.
  using Written = std::unique_ptr<base::AtomicFile>;
  using Task = std::packaged_task<Written()>;
  struct Slot {
    int index;
    std::filesystem::path file;                // empty: no PNG (extras only)
    std::optional<std::future<Written>> png;  // none: nothing to write
    std::vector<std::pair<std::filesystem::path, std::future<Written>>> extra;
  };
  /// The task that encodes with `encode` and writes the bytes to `file`'s temporary file.
  Task encode_task(std::filesystem::path file, std::function<std::string()> encode);
  void queue(Task task);
  void write_front();
  void worker();

  FrameDone done_;
  FileDone extra_done_;
  std::size_t max_pending_;
  std::deque<Slot> slots_;  // submission order
  FrameWriterTimes times_;

  std::mutex mutex_;
  std::condition_variable work_ready_;
  std::deque<Task> work_;  // guarded by mutex_
  bool stopping_ = false;                              // guarded by mutex_
  std::vector<std::thread> threads_;
};

}  // namespace quatcam::pipeline
