// pitch Python module, a fixed thread pool for VectorEnv: run(n, fn) calls fn(begin, end) on
// contiguous blocks of [0, n) on T threads at once (the calling thread is one of them) and
// returns when all are done. Thread t owns the t-th of T equal shares of [0, n) and takes blocks
// from its own share first, so from call to call the same thread steps the same environments
// and finds their state in its core's cache (an environment that moved between cores cost
// about 0.5 us more per step: a fifth of a continuous-mode decision); a thread whose share is
// done takes the remaining blocks of the others' shares, so one thread's slow environments (an
// episode's reset, a long macro-action) or a late wake-up do not leave the other idle. Each index
// is in exactly one block, so the results do not depend on which thread ran it. Workers persist
// between calls, so a call costs two wake-ups, not thread creation.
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
  /// One thread's share of [0, n): the next index no thread has taken yet, and its end.
  struct alignas(64) Share {
    std::atomic<int> next{0};
    int end = 0;
  };

  void work(int self);
  /// Thread `self`'s part of the call: its own share's blocks, then the others'.
  void blocks(int self, const std::function<void(int, int)>& fn);

  std::vector<std::thread> workers_;
  std::mutex mutex_;
  std::condition_variable start_, done_;
  const std::function<void(int, int)>* fn_ = nullptr;
  int block_ = 1;              ///< indices per block
  std::vector<Share> shares_;  ///< one per thread, the caller's first
  std::uint64_t generation_ = 0;
  int pending_ = 0;
  bool stop_ = false;
  std::exception_ptr error_;
};

}  // namespace pitch::python
