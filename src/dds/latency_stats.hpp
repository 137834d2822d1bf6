#pragma once
// The latencies of one link (a DDS subscription): how many samples, their median, 99th
// percentile and extremes. Thread-safe: a listener thread records while another reads. Memory is
// fixed at construction: a histogram of 10 us bins up to 1 s (400 kB), the exact extremes beside.
#include <cstdint>
#include <mutex>
#include <vector>

namespace codrive::dds {

struct LatencySummary {
  std::uint64_t count = 0;
  double p50_s = 0.0;  ///< median, the upper edge of its 10 us bin (at most max_s)
  double p99_s = 0.0;  ///< 99th percentile, likewise; max_s beyond the histogram's 1 s
  double max_s = 0.0;  ///< largest, exact
  double min_s = 0.0;  ///< smallest, exact (negative when the sender's clock is ahead)
};

class LatencyStats {
 public:
  static constexpr double kBin_s = 10e-6;
  static constexpr int kBins = 100000;  ///< [0, 1 s); a longer latency counts in count and max only

  LatencyStats();
  /// One sample's latency (a negative one counts in the first bin; NaN not at all).
  void record(double latency_s);
  LatencySummary summary() const;
  void reset();

 private:
  double quantileLocked(double q) const;

  mutable std::mutex mutex_;
  std::vector<std::uint32_t> bins_;
  std::uint64_t count_ = 0;
  double max_s_ = 0.0;
  double min_s_ = 0.0;
};

}  // namespace codrive::dds
