// PNG frames written on worker threads: the caller hands over a rendered frame and draws the next
// while the workers compress it (zlib is the slow part of a frame folder). The queue holds at
// most two frames a worker, so memory stays bounded. Each file is written whole or not at all
// (png_io.h). The first failure is kept and thrown by the next Write or by Finish.
#pragma once

#include <condition_variable>
#include <deque>
#include <exception>
#include <filesystem>
#include <mutex>
#include <thread>
#include <utility>
#include <vector>

#include "render/image.h"

namespace sideswipe::render {

class PngFrameWriter {
 public:
  /// `threads` workers (at least 1), zlib `compression_level` 0-9 (png_io.h).
  PngFrameWriter(int threads, int compression_level);
  /// Waits for the queued frames (errors are dropped here; call Finish to see them).
  ~PngFrameWriter();
  PngFrameWriter(const PngFrameWriter&) = delete;
  PngFrameWriter& operator=(const PngFrameWriter&) = delete;

  /// Queues `image` for `path`, waiting while the queue is full.
  void Write(const std::filesystem::path& path, Image image);
  /// Waits until every queued frame is written; throws the first failure.
  void Finish();

 private:
  void Work();
  void ThrowIfFailed();

  int compression_level_;
  std::size_t capacity_;
  std::mutex mutex_;
  std::condition_variable changed_;
  std::deque<std::pair<std::filesystem::path, Image>> queue_;
  int busy_ = 0;
  bool stopping_ = false;
  std::exception_ptr failure_;
  std::vector<std::thread> workers_;
};

}  // namespace sideswipe::render
