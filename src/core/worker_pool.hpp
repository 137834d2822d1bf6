#pragma once
// A persistent pool for short stage-parallel loops inside a real-time tick (MPC-Curv's
// linearisation: 40 stages of a few microseconds each). Starting threads per loop would cost
// about as much as the loop; these helpers sleep between loops and are woken for each.
//
// The caller works too, and the items are claimed from a shared counter (one at a time, or in
// chunks for loops of many short items), so the loop never waits for a helper that has not woken
// yet (a busy core): at worst the caller runs every item itself, and it only ever waits for the
// items a helper has already claimed. body(i, thread) runs once for each i; `thread` (0 = the
// caller, 1.. the helpers) selects per-thread scratch. Results are deterministic when
// body(i, .) writes only item i's outputs.
#include <algorithm>
#include <atomic>
#include <condition_variable>
#include <mutex>
#include <thread>
#include <vector>

namespace codrive::core {

class WorkerPool {
 public:
  /// `threads` >= 1 counts the caller: threads - 1 helpers are started.
  explicit WorkerPool(int threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  int threads() const { return static_cast<int>(helpers_.size()) + 1; }

  /// body(i, thread) for i in [0, n), claimed `chunk` items at a time; returns when all have
  /// run. Not reentrant: one loop at a time, from one calling thread. body must not throw (on a
  /// helper that ends the program).
  template <class Body>
  void forEach(int n, const Body& body, int chunk = 1) {
    chunk = std::max(1, chunk);
    if (helpers_.empty() || n <= chunk) {
      for (int i = 0; i < n; ++i) body(i, 0);
      return;
    }
    run(n, chunk, [](const void* b, int i, int thread) { (*static_cast<const Body*>(b))(i, thread); }, &body);
  }

 private:
  using Call = void (*)(const void* body, int i, int thread);
  void run(int n, int chunk, Call call, const void* body);
  void helperLoop(int thread);
  /// Claims and runs chunks of the open loop until none is left.
  void work(int thread);

  std::vector<std::thread> helpers_;
  std::mutex mutex_;
  std::condition_variable wake_;
  // The open loop, written by the caller under mutex_ while no helper is inside a loop.
  Call call_ = nullptr;
  const void* body_ = nullptr;
  int n_ = 0, chunk_ = 1;
  long loop_ = 0;      // the open loop's number (0: none yet)
  bool open_ = false;  // helpers may join the loop
  bool stop_ = false;
  std::atomic<int> next_{0};    // the next unclaimed item
  std::atomic<int> done_{0};    // items finished
  std::atomic<int> inside_{0};  // helpers inside the loop
};

}  // namespace codrive::core
