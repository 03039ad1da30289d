// pitch Python module: the VectorEnv thread pool (thread_pool.h).
#include "tools/python/thread_pool.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <system_error>

namespace pitch::python {

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) throw std::invalid_argument("num_threads must be at least 1");
  try {
    for (int i = 1; i < threads; ++i) workers_.emplace_back([this] { work(); });
  } catch (const std::system_error& e) {
    // Thread creation refused (an address-space or process limit): stop and join the workers
    // already started, then report it, instead of terminating or waiting forever.
    {
      std::lock_guard<std::mutex> lock(mutex_);
      stop_ = true;
    }
    start_.notify_all();
    for (auto& t : workers_) t.join();
    throw std::runtime_error("num_threads=" + std::to_string(threads) + ": cannot start thread " +
                             std::to_string(workers_.size() + 1) + " (" + e.what() + ")");
  }
}

ThreadPool::~ThreadPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  start_.notify_all();
  for (auto& t : workers_) t.join();
}

void ThreadPool::blocks(int n, const std::function<void(int, int)>& fn) {
  // About 8 blocks per thread: small enough to even out, large enough that the counter is
  // touched rarely.
  const int size = std::max(1, n / (8 * threads()));
  for (;;) {
    const int begin = next_.fetch_add(size, std::memory_order_relaxed);
    if (begin >= n) return;
    fn(begin, std::min(n, begin + size));
  }
}

void ThreadPool::work() {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(int, int)>* fn = nullptr;
    int n = 0;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      fn = fn_;
      n = n_;
    }
    std::exception_ptr error;
    try {
      blocks(n, *fn);
    } catch (...) {
      error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (error && !error_) error_ = error;
      if (--pending_ == 0) done_.notify_one();
    }
  }
}

void ThreadPool::run(int n, const std::function<void(int, int)>& fn) {
  if (workers_.empty()) {
    if (n > 0) fn(0, n);
    return;
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    fn_ = &fn;
    n_ = n;
    pending_ = static_cast<int>(workers_.size());
    error_ = nullptr;
    next_.store(0, std::memory_order_relaxed);
    ++generation_;
  }
  start_.notify_all();
  std::exception_ptr error;
  try {
    blocks(n, fn);
  } catch (...) {
    error = std::current_exception();
  }
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return pending_ == 0; });
  if (!error) error = error_;
  if (error) std::rethrow_exception(error);
}

}  // namespace pitch::python
