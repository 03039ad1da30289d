// pitch Python module, a fixed thread pool for VectorEnv: run(n, fn) calls fn(begin, end) on
// T contiguous chunks of [0, n) at once (the calling thread takes chunk 0) and returns when all
// are done. Workers persist between calls, so a call costs two wake-ups, not thread creation.
#pragma once

#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <mutex>
#include <thread>
#include <vector>

namespace pitch::python {

/// A pool of threads - 1 workers plus the caller.
class ThreadPool {
 public:
  /// threads >= 1 (std::invalid_argument otherwise).
  explicit ThreadPool(int threads);
  ~ThreadPool();
  ThreadPool(const ThreadPool&) = delete;
  ThreadPool& operator=(const ThreadPool&) = delete;

  /// Threads, the caller included.
  int threads() const { return static_cast<int>(workers_.size()) + 1; }
  /// Calls fn(begin, end) over chunks of [0, n); rethrows the first exception a chunk threw.
  void run(int n, const std::function<void(int, int)>& fn);

 private:
  void work(int index);
  void chunk(int index, int n, const std::function<void(int, int)>& fn);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int, int)>* fn_ = nullptr;
  int n_ = 0;
  std::uint64_t generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace pitch::python
