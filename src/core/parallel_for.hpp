#pragma once
// A parallel loop for long loops (TRO's derivatives: hundreds of stages, microseconds each):
// body(i) for i in [0, n), each index exactly once, on a WorkerPool started for the call. Its
// threads claim chunks from a shared counter, so a thread whose core is busy takes fewer of them
// instead of holding the loop up; results are deterministic when body(i) writes only item i's
// outputs. The threads block instead of spinning, which matters on a loaded two-core machine.
// (A real-time tick keeps its WorkerPool instead: starting threads would cost as much as its loops.)
#include <algorithm>

#include "core/worker_pool.hpp"

namespace codrive::core {

template <class Body>
void parallelFor(int n, int threads, const Body& body) {
  threads = std::max(1, std::min(threads, n / 16));  // not worth a thread for a few items
  if (threads == 1) {
    for (int i = 0; i < n; ++i) body(i);
    return;
  }
  WorkerPool pool(threads);
  const int chunk = std::max(1, n / (16 * threads));  // a few claims per thread, fine enough to balance
  pool.forEach(n, [&body](int i, int) { body(i); }, chunk);
}

}  // namespace codrive::core
