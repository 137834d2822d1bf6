#pragma once
// A minimal parallel loop on std::thread for long loops (TRO's derivatives: hundreds of stages,
// microseconds each): body(i) for i in [0, n), each index exactly once. The threads claim chunks
// from a shared counter, so a thread whose core is busy takes fewer of them instead of holding
// the loop up; results are deterministic when body(i) writes only item i's outputs. Threads are
// started per call and block instead of spinning, which matters on a loaded two-core machine.
// (core::WorkerPool keeps its threads, for loops of a few microseconds in a real-time tick.)
#include <algorithm>
#include <atomic>
#include <thread>
#include <vector>

namespace codrive::core {

template <class Body>
void parallelFor(int n, int threads, const Body& body) {
  threads = std::max(1, std::min(threads, n / 16));  // not worth a thread for a few items
  if (threads == 1) {
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
  const int chunk = std::max(1, n / (16 * threads));  // a few claims per thread, fine enough to balance
  std::atomic<int> next{0};
  const auto work = [&] {
    for (int i0 = next.fetch_add(chunk); i0 < n; i0 = next.fetch_add(chunk))
      for (int i = i0; i < std::min(n, i0 + chunk); ++i) body(i);
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (int t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
}

}  // namespace codrive::core
