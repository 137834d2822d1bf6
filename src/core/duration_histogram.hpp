#pragma once
// Durations (a step's lateness or compute time, a message's latency) and their median, 99th
// percentile and extremes, in fixed memory: a histogram of equal bins from 0, the exact extremes
// beside it. Recording never allocates, so a real-time thread may record; not thread-safe.
#include <cstdint>
#include <vector>

namespace codrive::core {

struct DurationSummary {
  std::uint64_t count = 0;
  double p50_s = 0.0;  ///< the upper edge of the median's bin (at most max_s)
  double p99_s = 0.0;  ///< likewise; max_s when it lies beyond the histogram
  double max_s = 0.0;  ///< exact
  double min_s = 0.0;  ///< exact (a negative duration counts in the first bin)
};

class DurationHistogram {
 public:
  DurationHistogram(double bin_s, std::size_t bins);
  /// One duration (NaN is not counted; one beyond the histogram counts in count and max only).
  void record(double duration_s);
  DurationSummary summary() const;
  std::uint64_t count() const { return count_; }
  void reset();

 private:
  double quantile(double q) const;

  double bin_s_;
  std::vector<std::uint32_t> bins_;
  std::uint64_t count_ = 0;
  double max_s_ = 0.0, min_s_ = 0.0;
};

}  // namespace codrive::core
