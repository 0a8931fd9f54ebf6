// Indexed worker threads (see indexed_workers.h).
#include "studies/indexed_workers.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace sideswipe::studies {

void RunIndexed(int n, int threads, const std::function<void(int, core::Trajectory&)>& task,
                const std::function<void(int, int)>& progress) {
  if (n <= 0) return;
  if (threads <= 1 && !progress) {
    core::Trajectory scratch;
    for (int i = 0; i < n; ++i) task(i, scratch);
    return;
  }
  std::atomic<int> next{0};
  std::atomic<int> done{0};
  std::atomic<bool> failed{false};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto worker = [&]() {
    core::Trajectory scratch;
    while (true) {
      const int i = next.fetch_add(1);
      if (i >= n) break;
      try {
        task(i, scratch);
      } catch (...) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        failed.store(true);
        next.store(n);
      }
      done.fetch_add(1);
    }
  };
  std::vector<std::thread> pool;
  for (int t = 0; t < std::max(1, std::min(threads, n)); ++t) pool.emplace_back(worker);
  if (progress) {
    while (done.load() < n && !failed.load()) {
      progress(done.load(), n);
      std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  }
  for (std::thread& t : pool) t.join();
  if (failure) std::rethrow_exception(failure);
  if (progress) progress(n, n);
}

}  // namespace sideswipe::studies
