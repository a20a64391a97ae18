#include "pipeline/frame_writer.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>

#include "base/atomic_file.h"
#include "base/error.h"

namespace quatcam::pipeline {
namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

}  // namespace

int default_encoder_threads() {
  return std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
}

FrameWriter::FrameWriter(int threads, FrameDone done)
    : done_(std::move(done)), max_pending_(threads > 0 ? 2 * static_cast<std::size_t>(threads) + 1 : 1) {
  if (threads < 0) throw PreconditionError("FrameWriter", fmt::format("threads = {} is negative", threads));
  threads_.reserve(static_cast<std::size_t>(threads));
  for (int i = 0; i < threads; ++i) threads_.emplace_back([this] { worker(); });
}

FrameWriter::~FrameWriter() {
  {
    const std::lock_guard lock(mutex_);
    stopping_ = true;
    work_.clear();  // their futures report broken promises, which nobody reads any more
  }
  work_ready_.notify_all();
  for (std::thread& thread : threads_) thread.join();
}

void FrameWriter::worker() {
  for (;;) {
    std::packaged_task<std::string()> task;
    {
      std::unique_lock lock(mutex_);
      work_ready_.wait(lock, [this] { return stopping_ || !work_.empty(); });
      if (stopping_) return;
      task = std::move(work_.front());
      work_.pop_front();
    }
    task();  // an exception is stored in the future, rethrown where the frame is written
  }
}

void FrameWriter::submit(int index, std::optional<FramePng> png) {
  Slot slot{index, {}, std::nullopt};
  if (png) {
    slot.file = png->file;
    // The task measures itself and adds its time to times_.encode_s atomically (encoders run at
    // once); times() is read after finish(), whose future.get() calls order those additions.
    auto encode = [this, frame = std::move(*png)]() mutable {
      const auto start = Clock::now();
      std::string bytes = image::encode_png(frame.pixels, frame.text, frame.dpi, frame.compression);
      frame.pixels = image::Image();  // the pixels go as soon as they are encoded
      const double seconds = seconds_since(start);
      std::atomic_ref<double>(times_.encode_s).fetch_add(seconds);
      return bytes;
    };
    std::packaged_task<std::string()> task(std::move(encode));
    slot.png = task.get_future();
    if (threads_.empty()) {
      task();
    } else {
      {
        const std::lock_guard lock(mutex_);
        work_.push_back(std::move(task));
      }
      work_ready_.notify_one();
    }
  }
  slots_.push_back(std::move(slot));
  // Frames whose turn has come and that are encoded go now; the oldest is waited for only
  // while too many are held.
  while (!slots_.empty()) {
    const Slot& front = slots_.front();
    const bool ready = !front.png || front.png->wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    if (!ready && slots_.size() <= max_pending_) break;
    write_front();
  }
}

void FrameWriter::finish() {
  while (!slots_.empty()) write_front();
}

void FrameWriter::write_front() {
  Slot slot = std::move(slots_.front());
  slots_.pop_front();
  if (!slot.png) {
    done_(slot.index, nullptr);
    return;
  }
  const auto waited = Clock::now();
  slot.png->wait();
  times_.wait_s += seconds_since(waited);
  const std::string bytes = slot.png->get();  // rethrows the encoder's exception
  const auto start = Clock::now();
  base::write_file_atomic(slot.file, bytes);
  times_.write_s += seconds_since(start);
  done_(slot.index, &slot.file);
}

}  // namespace quatcam::pipeline
