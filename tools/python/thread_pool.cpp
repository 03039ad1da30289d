// pitch Python module: the VectorEnv thread pool (thread_pool.h).
#include "tools/python/thread_pool.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <system_error>

namespace pitch::python {

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) throw std::invalid_argument("num_threads must be at least 1");
  shares_ = std::vector<Share>(static_cast<std::size_t>(threads));
  try {
    for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { work(i); });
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

void ThreadPool::blocks(int self, const std::function<void(int, int)>& fn) {
  const int threads = static_cast<int>(shares_.size());
  for (int k = 0; k < threads; ++k) {
    Share& share = shares_[static_cast<std::size_t>((self + k) % threads)];
    for (;;) {
      const int begin = share.next.fetch_add(block_, std::memory_order_relaxed);
      if (begin >= share.end) break;
      fn(begin, std::min(share.end, begin + block_));
    }
  }
}

void ThreadPool::work(int self) {
  std::uint64_t seen = 0;
  for (;;) {
    const std::function<void(int, int)>* fn = nullptr;
    {
      std::unique_lock<std::mutex> lock(mutex_);
      start_.wait(lock, [&] { return stop_ || generation_ != seen; });
      if (stop_) return;
      seen = generation_;
      fn = fn_;
    }
    std::exception_ptr error;
    try {
      blocks(self, *fn);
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
    // About 8 blocks per thread: small enough to even out, large enough that the counters are
    // touched rarely.
    const int threads = this->threads();
    block_ = std::max(1, n / (8 * threads));
    for (int t = 0; t < threads; ++t) {
      Share& share = shares_[static_cast<std::size_t>(t)];
      share.next.store(static_cast<int>(static_cast<std::int64_t>(n) * t / threads),
                       std::memory_order_relaxed);
      share.end = static_cast<int>(static_cast<std::int64_t>(n) * (t + 1) / threads);
    }
    pending_ = static_cast<int>(workers_.size());
    error_ = nullptr;
    ++generation_;
  }
  start_.notify_all();
  std::exception_ptr error;
  try {
    blocks(0, fn);
  } catch (...) {
    error = std::current_exception();
  }
  std::unique_lock<std::mutex> lock(mutex_);
  done_.wait(lock, [&] { return pending_ == 0; });
  if (!error) error = error_;
  if (error) std::rethrow_exception(error);
}

}  // namespace pitch::python
