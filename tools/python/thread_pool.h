// pitch Python module, a fixed thread pool for VectorEnv: run(n, fn) calls fn(begin, end) on
// contiguous blocks of [0, n) on T threads at once (the calling thread is one of them) and
// returns when all are done. Threads take the next block from a shared counter, so one thread's
// slow environments (an episode's reset, a long macro-action) do not leave the other idle; each
// index is in exactly one block, so the results do not depend on which thread ran it. Workers
// persist between calls, so a call costs two wake-ups, not thread creation.
#pragma once

#include <atomic>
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
  /// Calls fn(begin, end) over blocks of [0, n); rethrows the first exception a block threw.
  void run(int n, const std::function<void(int, int)>& fn);

 private:
  void work();
  void blocks(int n, const std::function<void(int, int)>& fn);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int, int)>* fn_ = nullptr;
  int n_ = 0;
  std::atomic<int> next_{0};  ///< the first index no thread has taken yet
  std::uint64_t generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace pitch::python
