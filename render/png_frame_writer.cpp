// PNG frames on worker threads (see png_frame_writer.h).
#include "render/png_frame_writer.h"

#include <algorithm>

#include "render/png_io.h"

namespace sideswipe::render {

PngFrameWriter::PngFrameWriter(int threads, int compression_level)
    : compression_level_(compression_level),
      capacity_(2 * static_cast<std::size_t>(std::max(threads, 1))) {
  for (int i = 0; i < std::max(threads, 1); ++i) workers_.emplace_back([this] { Work(); });
}

PngFrameWriter::~PngFrameWriter() {
  {
    std::unique_lock lock(mutex_);
    stopping_ = true;
  }
  changed_.notify_all();
  for (std::thread& t : workers_) t.join();
}

void PngFrameWriter::ThrowIfFailed() {
  if (failure_) std::rethrow_exception(std::exchange(failure_, nullptr));
}

void PngFrameWriter::Write(const std::filesystem::path& path, Image image) {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return queue_.size() < capacity_ || failure_; });
  ThrowIfFailed();
  queue_.emplace_back(path, std::move(image));
  lock.unlock();
  changed_.notify_all();
}

void PngFrameWriter::Finish() {
  std::unique_lock lock(mutex_);
  changed_.wait(lock, [this] { return (queue_.empty() && busy_ == 0) || failure_; });
  ThrowIfFailed();
}

void PngFrameWriter::Work() {
  std::unique_lock lock(mutex_);
  for (;;) {
    changed_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
    if (queue_.empty()) return;  // stopping with nothing left
    auto [path, image] = std::move(queue_.front());
    queue_.pop_front();
    ++busy_;
    lock.unlock();
    changed_.notify_all();
    std::exception_ptr error;
    try {
      WritePng(path, image, compression_level_);
    } catch (...) {
      error = std::current_exception();
    }
    lock.lock();
    --busy_;
    if (error && !failure_) failure_ = error;
    changed_.notify_all();
  }
}

}  // namespace sideswipe::render
