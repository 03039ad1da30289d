// pitch Python module, a fixed thread pool for VectorEnv: run(n, fn) calls fn(begin, end) on
// contiguous blocks of [0, n) on T threads at once (the calling thread is one of them) and
// returns when all are done. Thread t owns the t-th of T equal shares of [0, n) and takes blocks
// from the front of its own share first, so from call to call the same thread steps the same
// environments and finds their state in its core's cache (an environment that moved between
// cores cost about 0.5 us more per step: a fifth of a continuous-mode decision); a thread whose
// share is done takes blocks from the back of the others' shares, so one thread's slow
// environments (an episode's reset, a long macro-action) do not leave the other idle, and the
// environments it takes over are the same few from call to call (64 continuous envs on 2
// threads: 2.3% of environment steps changed thread, against 8.5% when the other share's next
// block was taken). Blocks shrink towards a share's end (guided), so the last thread waits
// for at most one environment's step. Each index is in exactly one block, so the results do
// not depend on which thread ran it. Workers persist between calls.
//
// Hand-over without the kernel where it can: a call publishes its work by bumping an atomic
// generation and the caller waits for an atomic count of unfinished workers. A waiting thread
// (a worker done with a call, the caller done with its blocks) polls for up to kSpinMicros
// (calibrated to pause instructions at construction) before it sleeps (std::atomic::wait, a
// futex). A batch loop calls run() again within a few microseconds, so the worker is still
// awake: on this 2-vCPU virtual machine the futex wake-up and sleep of the condition-variable
// pool cost 0.5-0.9 us of CPU per continuous-mode decision on 2 threads (perf: try_to_wake_up
// and futex waits, 10% of the process's samples) and 20-30 us of wall time per call, and a late
// worker left its share to the caller, which stepped those environments on the wrong core.
// Polling adapts: a wait that polling did not end halves the next wait's polling (down to
// 1/32), one that it ended restores it, and every 32nd wait polls the whole time; so a caller
// that comes back late (a long policy update between steps) or a loaded machine (where the
// thread waited for is not running, and polling would take the core it needs) costs little more
// than the sleep alone. A pool of more threads than the machine has hardware threads does not
// poll.
#pragma once

#include <atomic>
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
  /// How long a waiting thread polls before it sleeps, in microseconds.
  static constexpr int kSpinMicros = 50;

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
  /// One thread's share of [0, n): the indices no thread has taken yet, [begin, end), packed
  /// as begin << 32 | end. The owner takes blocks from the front, another thread from the back:
  /// the environments a faster thread takes over are then the same ones from call to call (the
  /// share's last), and stay in that thread's cache, instead of whichever the owner was about
  /// to step.
  struct alignas(64) Share {
    std::atomic<std::uint64_t> range{0};
  };

  void work(int self);
  /// Thread `self`'s part of the call: its own share's blocks, then the others'.
  void blocks(int self, const std::function<void(int, int)>& fn);
  /// Takes a block of `share` (from the back if `back`) into [begin, end); false if none is
  /// left.
  bool take(Share& share, bool back, int& begin, int& end) const;
  /// One waiting site's polling budget (above).
  struct Backoff {
    int shift = 0;  ///< polls spin_ >> shift times
    std::uint32_t waits = 0;
  };
  /// Returns once `value` differs from `old`: polls (as `backoff` says), then sleeps on it.
  template <typename T>
  T await_change(const std::atomic<T>& value, T old, Backoff& backoff) const;

  std::vector<std::thread> workers_;
  const std::function<void(int, int)>* fn_ = nullptr;
  int block_ = 1;              ///< indices per block
  std::vector<Share> shares_;  ///< one per thread, the caller's first
  int spin_ = 0;               ///< polls in kSpinMicros
  Backoff caller_;             ///< the caller's wait for the workers
  bool stop_ = false;          ///< published by the generation's bump
  /// Bumped by run() (and the destructor) to start the workers; on its own cache line, as is
  /// pending_, so neither shares a line with what the threads write while they work.
  alignas(64) std::atomic<std::uint32_t> generation_{0};
  alignas(64) std::atomic<int> pending_{0};  ///< workers not yet done with this call
  alignas(64) std::mutex error_mutex_;
  std::exception_ptr error_;
};

}  // namespace pitch::python
