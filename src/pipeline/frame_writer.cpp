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

FrameWriter::FrameWriter(int threads, FrameDone done, FileDone extra_done)
    : done_(std::move(done)), extra_done_(std::move(extra_done)), max_pending_(threads > 0 ? 2 * static_cast<std::size_t>(threads) + 1 : 1) {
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
    Task task;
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

FrameWriter::Task FrameWriter::encode_task(std::filesystem::path file, std::function<std::string()> encode) {
  return Task([this, file = std::move(file), encode = std::move(encode)]() mutable {
    const auto start = Clock::now();
    std::string bytes = encode();
    encode = nullptr;  // its inputs go before the result is ready (write_oldest)
    const auto encoded = Clock::now();
    std::atomic_ref<double>(times_.encode_s).fetch_add(std::chrono::duration<double>(encoded - start).count());
    auto out = std::make_unique<base::AtomicFile>(file);
    out->write(bytes);
    std::atomic_ref<double>(times_.write_s).fetch_add(seconds_since(encoded));
    return out;
  });
}

void FrameWriter::queue(Task task) {
  if (threads_.empty()) {
    task();
    return;
  }
  {
    const std::lock_guard lock(mutex_);
    work_.push_back(std::move(task));
  }
  work_ready_.notify_one();
}

void FrameWriter::submit(int index, std::optional<FramePng> png) {
  Slot slot{index, {}, std::nullopt, {}};
  if (png) {
    for (EncodedFile& extra : png->extra) {
      Task task = encode_task(extra.file, std::move(extra.encode));
      slot.extra.emplace_back(std::move(extra.file), task.get_future());
      queue(std::move(task));
    }
    png->extra.clear();
  }
  if (png && png->pixels.width == 0) png.reset();  // extras only
  if (png) {
    slot.file = png->file;
    // The pixels go as soon as they are encoded (with the task's function).
    Task task = encode_task(slot.file, [frame = std::move(*png)] {
      return image::encode_png(frame.pixels, frame.text, frame.dpi, frame.compression);
    });
    slot.png = task.get_future();
    queue(std::move(task));
  }
  slots_.push_back(std::move(slot));
  // Frames whose turn has come and that are encoded go now; the oldest is waited for only
  // while too many are held.
  while (!slots_.empty()) {
    const Slot& front = slots_.front();
    bool ready = !front.png || front.png->wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    for (const auto& extra : front.extra) ready = ready && extra.second.wait_for(std::chrono::seconds(0)) == std::future_status::ready;
    if (!ready && slots_.size() <= max_pending_) break;
    write_front();
  }
}

void FrameWriter::finish() {
  while (!slots_.empty()) write_front();
}

bool FrameWriter::write_oldest() {
  if (slots_.empty()) return false;
  write_front();
  return true;
}

void FrameWriter::write_front() {
  Slot slot = std::move(slots_.front());
  slots_.pop_front();
  // The extras first, the PNG last: a frame whose PNG is on disk has its other files there too.
  const auto write = [this](std::future<Written>& future) {
    const auto waited = Clock::now();
    future.wait();
    times_.wait_s += seconds_since(waited);
    const Written file = future.get();  // rethrows the encoder's or the write's exception
    const auto start = Clock::now();
    file->commit();
    std::atomic_ref<double>(times_.write_s).fetch_add(seconds_since(start));
  };
  for (auto& [file, future] : slot.extra) {
    write(future);
    if (extra_done_) extra_done_(file);
  }
  if (slot.png) write(*slot.png);
  done_(slot.index, slot.png ? &slot.file : nullptr);
}

}  // namespace quatcam::pipeline
