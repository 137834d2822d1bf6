#pragma once
// A minimal static-partition parallel loop on std::thread: body(i) for i in [0, n), each index
// exactly once, the partition fixed by (n, threads) so results are deterministic. Threads block
// instead of spinning, which matters on a loaded two-core machine.
#include <algorithm>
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
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  const int chunk = (n + threads - 1) / threads;
  for (int t = 1; t < threads; ++t)
    pool.emplace_back([&, t] {
      for (int i = t * chunk; i < std::min(n, (t + 1) * chunk); ++i) body(i);
    });
  for (int i = 0; i < std::min(n, chunk); ++i) body(i);
  for (auto& th : pool) th.join();
}

}  // namespace codrive::core
