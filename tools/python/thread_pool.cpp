// pitch Python module: the VectorEnv thread pool (thread_pool.h).
#include "tools/python/thread_pool.h"

#include <algorithm>
#include <chrono>
#include <stdexcept>
#include <string>
#include <system_error>

namespace pitch::python {
namespace {

/// One poll's pause: tells the core this is a spin-wait (x86's PAUSE), so the waiting thread
/// neither floods the memory system nor slows its sibling.
inline void cpu_relax() {
#if defined(__x86_64__) || defined(__i386__)
  __builtin_ia32_pause();
#elif defined(__aarch64__)
  asm volatile("yield");
#else
  std::atomic_signal_fence(std::memory_order_seq_cst);
#endif
}

/// Polls in `micros` microseconds: the fastest of a few timed runs of 1000 pauses (a run the
/// scheduler interrupted would count too few).
int calibrated_polls(int micros) {
  constexpr int kPolls = 1000;
  double fastest = 1e9;  // microseconds per kPolls
  for (int run = 0; run < 5; ++run) {
    const auto start = std::chrono::steady_clock::now();
    for (int i = 0; i < kPolls; ++i) cpu_relax();
    fastest = std::min(
        fastest, std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - start)
                     .count());
  }
  return static_cast<int>(std::clamp(micros * kPolls / std::max(fastest, 1e-3), 1.0, 1e7));
}

/// A share's range [begin, end) as one word.
std::uint64_t pack(int begin, int end) {
  return static_cast<std::uint64_t>(static_cast<std::uint32_t>(begin)) << 32 |
         static_cast<std::uint32_t>(end);
}

}  // namespace

ThreadPool::ThreadPool(int threads) {
  if (threads < 1) throw std::invalid_argument("num_threads must be at least 1");
  shares_ = std::vector<Share>(static_cast<std::size_t>(threads));
  // More threads than the machine runs at once: a waiting thread's polling would take the core
  // of a thread it waits for, so it sleeps at once, as a condition variable's would.
  const unsigned cores = std::thread::hardware_concurrency();
  if (threads > 1 && (cores == 0 || static_cast<unsigned>(threads) <= cores))
    spin_ = calibrated_polls(kSpinMicros);
  try {
    for (int i = 1; i < threads; ++i) workers_.emplace_back([this, i] { work(i); });
  } catch (const std::system_error& e) {
    // Thread creation refused (an address-space or process limit): stop and join the workers
    // already started, then report it, instead of terminating or waiting forever.
    stop_ = true;
    generation_.fetch_add(1, std::memory_order_release);
    generation_.notify_all();
    for (auto& t : workers_) t.join();
    throw std::runtime_error("num_threads=" + std::to_string(threads) + ": cannot start thread " +
                             std::to_string(workers_.size() + 1) + " (" + e.what() + ")");
  }
}

ThreadPool::~ThreadPool() {
  stop_ = true;
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  for (auto& t : workers_) t.join();
}

template <typename T>
T ThreadPool::await_change(const std::atomic<T>& value, T old, Backoff& backoff) const {
  constexpr int kMaxShift = 5;     // poll at least 1/32 of the time
  constexpr int kProbeEvery = 32;  // waits
  const int polls = ++backoff.waits % kProbeEvery == 0 ? spin_ : spin_ >> backoff.shift;
  for (int i = 0; i < polls; ++i) {
    const T now = value.load(std::memory_order_acquire);
    if (now != old) {
      backoff.shift = 0;
      return now;
    }
    cpu_relax();
  }
  backoff.shift = std::min(backoff.shift + 1, kMaxShift);
  for (;;) {
    value.wait(old, std::memory_order_acquire);
    const T now = value.load(std::memory_order_acquire);
    if (now != old) return now;
  }
}

bool ThreadPool::take(Share& share, bool back, int& begin, int& end) const {
  const int threads = static_cast<int>(shares_.size());
  std::uint64_t range = share.range.load(std::memory_order_relaxed);
  for (;;) {
    const auto first = static_cast<int>(range >> 32);
    const auto last = static_cast<int>(range & 0xffffffffU);
    if (first >= last) return false;
    // Guided: a block is at most block_ and at most 1/(2 threads) of what is left of the
    // share, so the last blocks are single indices and the other thread waits at the end for
    // at most one of them.
    const int size = std::clamp((last - first) / (2 * threads), 1, block_);
    begin = back ? last - size : first;
    end = begin + size;
    const std::uint64_t rest = back ? pack(first, begin) : pack(end, last);
    if (share.range.compare_exchange_weak(range, rest, std::memory_order_relaxed)) return true;
  }
}

void ThreadPool::blocks(int self, const std::function<void(int, int)>& fn) {
  const int threads = static_cast<int>(shares_.size());
  for (int k = 0; k < threads; ++k) {
    Share& share = shares_[static_cast<std::size_t>((self + k) % threads)];
    for (int begin = 0, end = 0; take(share, k != 0, begin, end);) fn(begin, end);
  }
}

void ThreadPool::work(int self) {
  std::uint32_t seen = 0;
  Backoff backoff;
  for (;;) {
    // The bump's release makes fn_, block_, the shares and stop_ written before it visible.
    seen = await_change(generation_, seen, backoff);
    if (stop_) return;
    try {
      blocks(self, *fn_);
    } catch (...) {
      std::lock_guard<std::mutex> lock(error_mutex_);
      if (!error_) error_ = std::current_exception();
    }
    // Release: this thread's writes (its environments, their outputs) reach the caller.
    if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) pending_.notify_one();
  }
}

void ThreadPool::run(int n, const std::function<void(int, int)>& fn) {
  if (workers_.empty()) {
    if (n > 0) fn(0, n);
    return;
  }
  fn_ = &fn;
  // Blocks of at most about n / (8 threads) (4 environments of 64 on 2 threads), shrinking
  // towards a share's end (blocks()): the counters are touched rarely, and the last blocks,
  // which the other thread may wait for, are short.
  const int threads = this->threads();
  block_ = std::max(1, n / (8 * threads));
  for (int t = 0; t < threads; ++t)
    shares_[static_cast<std::size_t>(t)].range.store(
        pack(static_cast<int>(static_cast<std::int64_t>(n) * t / threads),
             static_cast<int>(static_cast<std::int64_t>(n) * (t + 1) / threads)),
        std::memory_order_relaxed);
  error_ = nullptr;
  pending_.store(static_cast<int>(workers_.size()), std::memory_order_relaxed);
  generation_.fetch_add(1, std::memory_order_release);
  generation_.notify_all();
  std::exception_ptr error;
  try {
    blocks(0, fn);
  } catch (...) {
    error = std::current_exception();
  }
  for (int left = pending_.load(std::memory_order_acquire); left != 0;)
    left = await_change(pending_, left, caller_);
  if (!error) error = error_;
  if (error) std::rethrow_exception(error);
}

}  // namespace pitch::python
