// The stage-parallel pool: every item runs exactly once, on a valid thread, loop after loop,
// a loop with a busy or absent helper still completes, and destruction stops the helpers.
#include "core/worker_pool.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <iterator>
#include <memory>
#include <thread>
#include <vector>

namespace codrive::core {
namespace {

TEST(WorkerPool, EveryItemRunsOnceOnAValidThreadInEveryLoop) {
  WorkerPool pool(2);
  ASSERT_EQ(pool.threads(), 2);
  for (int loop = 0; loop < 2000; ++loop) {
    const int n = 1 + loop % 57;
    std::vector<int> runs(n, 0), thread_of(n, -1);
    pool.forEach(n, [&](int i, int thread) {
      ++runs[i];  // item i is claimed once: no two threads write the same entry
      thread_of[i] = thread;
    });
    for (int i = 0; i < n; ++i) {
      ASSERT_EQ(runs[i], 1) << "loop " << loop << ", item " << i;
      ASSERT_GE(thread_of[i], 0);
      ASSERT_LT(thread_of[i], 2);
    }
  }
}

TEST(WorkerPool, EveryItemRunsOnceWhenClaimedInChunks) {
  WorkerPool pool(2);
  for (int loop = 0; loop < 2000; ++loop) {
    const int n = 1 + loop % 57, chunk = 1 + loop % 7;  // chunks that do and do not divide n
    std::vector<int> runs(n, 0);
    pool.forEach(n, [&](int i, int) { ++runs[i]; }, chunk);
    for (int i = 0; i < n; ++i) ASSERT_EQ(runs[i], 1) << "loop " << loop << ", chunk " << chunk << ", item " << i;
  }
}

TEST(WorkerPool, TheHelperTakesItemsOfALongLoop) {
  WorkerPool pool(2);
  std::atomic<int> by_helper{0};
  // half a second of items: time for the helper to wake even on a loaded machine
  pool.forEach(500, [&](int, int thread) {
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
    if (thread == 1) ++by_helper;
  });
  EXPECT_GT(by_helper.load(), 0);
}

TEST(WorkerPool, ASingleThreadRunsInOrderOnTheCaller) {
  WorkerPool pool(1);
  std::vector<int> order;
  pool.forEach(5, [&](int i, int thread) {
    EXPECT_EQ(thread, 0);
    order.push_back(i);
  });
  EXPECT_EQ(order, (std::vector<int>{0, 1, 2, 3, 4}));
  pool.forEach(0, [&](int, int) { ADD_FAILURE() << "no item to run"; });
}

/// This process's threads (Linux: one entry each in /proc/self/task).
int threadCount() {
  const std::filesystem::directory_iterator tasks("/proc/self/task");
  return static_cast<int>(std::distance(begin(tasks), end(tasks)));
}

/// The thread count once it is `n`, or after 1 s: a joined thread leaves /proc a moment after
/// its join returned.
int threadCountSettledAt(int n) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(1);
  int now = threadCount();
  for (; now != n && std::chrono::steady_clock::now() < until; now = threadCount())
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  return now;
}

TEST(WorkerPool, DestroysCleanlyWithIdleHelpers) {
  const int before = threadCount();
  for (int i = 0; i < 50; ++i) {
    const bool used = i % 2;  // else destroyed with helpers that never ran, some perhaps not yet asleep
    std::vector<int> runs(10, 0);
    auto pool = std::make_unique<WorkerPool>(3);
    ASSERT_EQ(threadCount(), before + 2) << "two helpers";
    if (used) pool->forEach(10, [&](int item, int) { ++runs[item]; });
    const auto start = std::chrono::steady_clock::now();
    pool.reset();
    // the sleeping helpers are woken to stop, not found by a timed poll (a lost wake-up hangs here)
    EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(1)) << "pool " << i;
    EXPECT_EQ(threadCountSettledAt(before), before) << "pool " << i << " left a helper running";
    for (int item = 0; item < 10; ++item)
      EXPECT_EQ(runs[item], used ? 1 : 0) << "pool " << i << ", item " << item << ": once before, never after";
  }
}

}  // namespace
}  // namespace codrive::core
