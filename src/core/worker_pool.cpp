#include "core/worker_pool.hpp"

#include <algorithm>

namespace codrive::core {

WorkerPool::WorkerPool(int threads) {
  const int helpers = std::max(0, threads - 1);
  helpers_.reserve(helpers);
  for (int t = 1; t <= helpers; ++t) helpers_.emplace_back([this, t] { helperLoop(t); });
}

WorkerPool::~WorkerPool() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    stop_ = true;
  }
  wake_.notify_all();
  for (auto& h : helpers_) h.join();
}

void WorkerPool::work(int thread) {
  for (int i0 = next_.fetch_add(chunk_, std::memory_order_relaxed); i0 < n_;
       i0 = next_.fetch_add(chunk_, std::memory_order_relaxed)) {
    const int end = std::min(n_, i0 + chunk_);
    for (int i = i0; i < end; ++i) call_(body_, i, thread);
    done_.fetch_add(end - i0, std::memory_order_release);  // publishes the chunk's outputs
  }
}

void WorkerPool::run(int n, int chunk, Call call, const void* body) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    call_ = call, body_ = body, n_ = n, chunk_ = chunk;
    next_.store(0, std::memory_order_relaxed);
    done_.store(0, std::memory_order_relaxed);
    ++loop_;
    open_ = true;
  }
  wake_.notify_all();
  work(0);
  // Only chunks a helper has claimed remain: each is running, so this wait is one chunk long.
  while (done_.load(std::memory_order_acquire) < n) std::this_thread::yield();
  {
    std::lock_guard<std::mutex> lock(mutex_);
    open_ = false;  // a helper that wakes from now on sleeps again
  }
  // A helper that joined leaves after one more (failed) claim; then the loop's state may change.
  while (inside_.load(std::memory_order_acquire) > 0) std::this_thread::yield();
}

void WorkerPool::helperLoop(int thread) {
  long seen = 0;
  for (;;) {
    {
      std::unique_lock<std::mutex> lock(mutex_);
      wake_.wait(lock, [&] { return stop_ || (open_ && loop_ != seen); });
      if (stop_) return;
      seen = loop_;
      inside_.fetch_add(1, std::memory_order_relaxed);  // under the lock: the caller sees it
    }
    work(thread);
    inside_.fetch_sub(1, std::memory_order_release);
  }
}

}  // namespace codrive::core
