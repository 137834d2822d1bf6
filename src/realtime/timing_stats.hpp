#pragma once
// Durations recorded on a real-time thread (a step's lateness or compute time, a message's
// latency) and their median, 99th percentile and maximum. A fixed histogram of 1 µs bins up to
// 100 ms (beyond it the last bin, the maximum stays exact): recording never allocates, and the
// memory is bounded however long the run.
#include <cstdint>
#include <vector>

namespace codrive::rt {

struct TimingSummary {
  std::uint64_t count = 0;
  double p50_s = 0.0, p99_s = 0.0, max_s = 0.0;
};

class TimingStats {
 public:
  TimingStats();
  void record(double duration_s);
  TimingSummary summary() const;
  std::uint64_t count() const { return count_; }

 private:
  double quantile(double q) const;
  std::vector<std::uint32_t> bins_;
  std::uint64_t count_ = 0;
  double max_s_ = 0.0;
};

}  // namespace codrive::rt
